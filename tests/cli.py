"""The cbl command line run inside the test process.

``cbl(*args)`` calls ``cbl.cli.main.main(argv)`` with the standard streams captured and a chosen
current folder, and returns what a subprocess would (exit code, stdout, stderr), without paying a
fresh interpreter's start-up (about a second of imports per call). What the user sees is the
same: ``main`` is the ``cbl`` console script. Tests whose subject is the process itself (a
signal, a kill, which modules a fresh ``cbl check`` imports, ``python -m cbl``) start a real one;
``tests/compiler/test_cli.py`` keeps a subprocess smoke test.
"""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

from cbl.cli.main import main

ROOT = Path(__file__).resolve().parents[1]


class _Capture(io.TextIOWrapper):
    """A text stream over bytes, like a pipe (``.buffer`` exists, ``isatty()`` is false)."""

    def __init__(self, data: bytes = b""):
        super().__init__(io.BytesIO(data), encoding="utf-8", write_through=True)

    def text(self) -> str:
        self.flush()
        return self.buffer.getvalue().decode("utf-8")


def cbl(*args, cwd: str | Path = ROOT, input: str | None = None,
        env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """Run ``cbl ARGS`` in this process from ``cwd``, with ``input`` on standard input and
    ``env`` added to the environment; the exit code, stdout and stderr as a CompletedProcess."""
    argv = [str(a) for a in args]
    out, err = _Capture(), _Capture()
    saved_streams = sys.stdin, sys.stdout, sys.stderr
    saved_env = {k: os.environ.get(k) for k in (env or {})}
    saved_cwd = os.getcwd()
    try:
        os.chdir(cwd)
        os.environ.update(env or {})
        sys.stdin, sys.stdout, sys.stderr = _Capture((input or "").encode("utf-8")), out, err
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse: --help, --version and bad usage exit
            code = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
            if isinstance(exc.code, str):
                print(exc.code, file=sys.stderr)
    finally:
        sys.stdin, sys.stdout, sys.stderr = saved_streams
        for k, v in saved_env.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
        os.chdir(saved_cwd)
    return subprocess.CompletedProcess(argv, code, out.text(), err.text())
