"""Wall time per trial of the two trial commands of issue 12, this checkout against a base
commit, measured A/B interleaved in the same run (a benchmark, not a timed test).

    .venv/bin/python benchmarks/trial_bench.py grasp --rounds 3 --trials 2
    .venv/bin/python benchmarks/trial_bench.py vision --rounds 3 [--workers 2]

``--workers`` is passed to the commands: 1 (the default) runs each trial alone on the machine,
as the figures the goals start from were taken (``cbl vision trials -n 1``, 27 s; a sequential
grasp experiment, 5.5 s a trial); 2 runs two trials at once on the two cores, each slower by the
other's load, the throughput doubled.

The base commit is checked out once with ``git worktree`` (default ``0e6ec6d``, the commit before
the control-loop work; ``--base 167fea0`` for the one before the servo, load-cell and vision work)
and run with this venv's packages on ``PYTHONPATH``. Each round runs the base,
then this checkout, so a shared machine's load falls on both alike. Printed: the median wall
time per trial of each side (read from each trial's own record), the median CPU time
per trial (user + sys of the child, which load inflates less), the speed-ups, and whether the
trials' outcomes (their lines without the wall time) are identical.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from timing import base_tree  # benchmarks/timing.py, next to this script

ROOT = Path(__file__).resolve().parent.parent
BASE = "0e6ec6d"  # the commit before the control-loop work
GRASP = ["experiment", "grasp", "--object", "towel_roll", "--contacts", "2", "--max-tilt-deg", "60"]
# The runner's line per finished trial (output not a terminal), e.g. "[3/30] trial 2: ..., 4.1 s
# wall (13s elapsed, ETA 1m30s)" and "[1/10] trial 0000, roll at ...: ... [11 s wall] (11s elapsed)".
WALL = {"grasp": re.compile(r", ([0-9.]+) s wall( \(.*\))?$"), "vision": re.compile(r" \[([0-9.]+) s wall\]( \(.*\))?$")}
TRIAL = {"grasp": re.compile(r"^\[\d+/\d+\] trial \d+:"), "vision": re.compile(r"^\[\d+/\d+\] trial ")}


def run_once(tree: Path, kind: str, args: list[str], out: Path) -> tuple[list[float], float, list[str]]:
    """One command on ``tree``: per-trial wall times [s] (from the trial records), CPU time [s],
    outcome lines."""
    env = dict(os.environ, PYTHONPATH=str(tree), MPLBACKEND="Agg")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run([sys.executable, "-m", "cbl", *args, "--out", str(out)], cwd=tree, env=env,
                          capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"{tree}: exit {proc.returncode}\n{proc.stderr[-2000:]}")
    lines = [ln.strip() for ln in (proc.stdout + proc.stderr).splitlines() if TRIAL[kind].match(ln.strip())]
    if not lines:
        raise SystemExit(f"{tree}: no per-trial lines in the output\n{(proc.stdout + proc.stderr)[-2000:]}")
    # each trial's own record has its wall time unrounded (the vision line rounds to 1 s)
    records = sorted((out / "trials").glob("[0-9]*.json"))
    if len(records) != len(lines):
        raise SystemExit(f"{tree}: {len(records)} trial records for {len(lines)} trial lines in {out}")
    walls = [float(json.loads(f.read_text())["result"]["wall_s"]) for f in records]
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    # the outcome of each trial, by trial: workers finish them in any order ("[k/n] " is the order)
    return walls, cpu, sorted(re.sub(r"^\[\d+/\d+\] ", "", WALL[kind].sub("", ln)) for ln in lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=["grasp", "vision"])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--trials", type=int, default=2, help="trials per command run")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--base", default=BASE, help="base commit (default %(default)s)")
    ap.add_argument("--workers", type=int, default=1,
                    help="trials at once (default 1: each trial alone on the machine)")
    a = ap.parse_args()
    args = (GRASP + ["--trials", str(a.trials)] if a.kind == "grasp" else ["vision", "trials", "-n", str(a.trials)])
    args += ["--seed", str(a.seed), "--workers", str(a.workers)]
    sides = {"base": base_tree(a.base), "this": ROOT}
    walls: dict[str, list[float]] = {k: [] for k in sides}
    cpus: dict[str, list[float]] = {k: [] for k in sides}
    outcomes: dict[str, list[str]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.rounds):
            for name, tree in sides.items():
                w, cpu, lines = run_once(tree, a.kind, args, Path(tmp) / f"{name}{i}")
                walls[name] += w
                cpus[name].append(cpu / max(len(w), 1))
                outcomes.setdefault(name, lines)
                print(f"round {i + 1} {name}: wall per trial {', '.join(f'{x:.2f}' for x in w)} s; "
                      f"CPU {cpu:.1f} s for {len(w)} trial(s)", flush=True)
    load = os.getloadavg()[0]
    mw = {k: statistics.median(v) for k, v in walls.items()}
    mc = {k: statistics.median(v) for k, v in cpus.items()}
    print(f"\n{a.kind} trial, {a.rounds} rounds x {a.trials} trial(s), {a.workers} at once, base {a.base}, load average {load:.1f} "
          f"on {os.cpu_count()} cores")
    print(f"  median wall per trial: base {mw['base']:.2f} s, this {mw['this']:.2f} s, "
          f"speed-up {mw['base'] / mw['this']:.2f}x")
    print(f"  median CPU per trial (incl. start-up): base {mc['base']:.2f} s, this {mc['this']:.2f} s, "
          f"speed-up {mc['base'] / mc['this']:.2f}x")
    same = outcomes["base"] == outcomes["this"]
    print(f"  outcomes identical: {'yes' if same else 'NO'}")
    if not same:
        for x, y in zip(outcomes["base"], outcomes["this"]):
            print(f"    base: {x}\n    this: {y}")


if __name__ == "__main__":
    main()
