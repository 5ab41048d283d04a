"""Helpers shared by the benchmark scripts: timing, and the checkout of the base they compare with."""

from __future__ import annotations

import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def per_call(fn, n: int) -> float:
    """Mean wall time of one call of ``fn`` [s] over ``n`` calls, after one warm-up call."""
    fn()
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def base_tree(commit: str) -> Path:
    """A worktree of ``commit`` under the system's temp folder, made once per commit: a name
    such as ``HEAD`` is resolved first, so a later ``HEAD`` gets its own tree, not the last."""
    sha = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--verify", f"{commit}^{{commit}}"],
                         check=True, capture_output=True, text=True).stdout.strip()
    path = Path(tempfile.gettempdir()) / f"cbl-bench-{sha[:12]}"
    if not path.exists():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(path), sha],
                       check=True, capture_output=True)
    return path
