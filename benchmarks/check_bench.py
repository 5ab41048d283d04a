"""Benchmark of the front end (not a test): checks a generated file of N controllers and
prints controllers per second next to a bare Lark LALR parse of the same text, and the wall
time of `cbl check` on one small file from a fresh process.

    python benchmarks/check_bench.py [--controllers 10000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import random
import re
import subprocess
import sys
import time
from pathlib import Path

from cbl.compiler.api import check_source
from cbl.compiler.generate import candidate_controllers
from cbl.compiler.parse import parser
from cbl.compiler.vocabulary import load_scope

ROOT = Path(__file__).resolve().parents[1]


def program(n: int) -> str:
    scope = load_scope(("dexter",))
    runs = []
    for text, expanded in candidate_controllers(scope, budget=1500):
        r = check_source(f"use dexter\nrun {text}\n", "<gen>")
        if r.ok:
            runs.append(text)
    # Fresh numbers on every line, so repeated controllers differ wherever they have constants.
    rng = random.Random(0)
    number = re.compile(r"\d+\.\d+")
    lines = ["use dexter"]
    for i in range(n):
        lines.append("run " + number.sub(lambda m: f"{rng.uniform(0.0, 0.6):.3f}", runs[i % len(runs)]))
    return "\n".join(lines) + "\n"


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controllers", type=int, default=10_000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    text = program(args.controllers)
    lark = parser()
    t_parse = best(lambda: lark.parse(text), args.repeat)
    result = check_source(text, "<gen>")
    assert result.ok, result.diagnostics[:3]
    t_check = best(lambda: check_source(text, "<gen>"), args.repeat)
    n = args.controllers
    print(f"controllers:              {n}")
    print(f"bare Lark LALR parse:     {t_parse:.3f} s  ({n / t_parse:,.0f} controllers/s)")
    print(f"cbl check (full):         {t_check:.3f} s  ({n / t_check:,.0f} controllers/s)")
    print(f"throughput ratio check/parse: {t_parse / t_check:.2f}  (floor 0.5)")
    small = ROOT / "programs" / "towel_roll_grasp.cbl"
    cold = []
    for _ in range(5):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "cbl", "check", str(small)], check=True, capture_output=True)
        cold.append(time.perf_counter() - t)
    print(f"`cbl check {small.relative_to(ROOT)}` from a fresh process: best {min(cold):.3f} s, "
          f"median {sorted(cold)[2]:.3f} s (target < 0.5 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
