"""A synthetic sweep for the trial runner's tests: no simulation, results that depend only on
each item's seed and parameters, and the process that ran it (which is allowed to differ)."""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, NamedTuple

import numpy as np
from pydantic import BaseModel

from cbl.experiments.work import Trials, WorkItem


class Draw(NamedTuple):
    """An item's parameters: how many numbers to draw, how long to take [s], whether to fail."""

    n: int
    sleep_s: float = 0.0
    fail: bool = False


class DrawResult(BaseModel):
    """What a synthetic item yields."""

    id: str
    total: float
    draws: list[float]
    undefined: float  # NaN for odd n: NaN must survive the records
    wall_s: float
    pid: int


@dataclass(frozen=True)
class Draws(Trials):
    """Draw ``n`` normal numbers from the item's seed; ``scale`` is the sweep's one parameter."""

    kind: ClassVar[str] = "draws"
    result_type: ClassVar[type] = DrawResult
    # where and how long an item ran may differ between runs; nothing else may
    timing_fields: ClassVar[frozenset[str]] = frozenset({"wall_s", "pid"})
    scale: float = 1.0

    def setup(self):
        return {"items_run": 0}

    def run(self, item: WorkItem[Draw], state) -> DrawResult:
        t0 = time.perf_counter()
        state["items_run"] += 1
        if item.params.fail:
            raise ValueError(f"item {item.id} was told to fail")
        time.sleep(item.params.sleep_s)
        draws = [float(v) * self.scale for v in np.random.default_rng(item.seed).normal(size=item.params.n)]
        return DrawResult(id=item.id, total=sum(draws), draws=draws,
                          undefined=float("nan") if item.params.n % 2 else 0.0,
                          wall_s=time.perf_counter() - t0, pid=os.getpid())

    def describe(self, item, result):
        return f"item {item.id}: total {result.total:.3f}"


def items(count: int, seed: int = 7, sleep_s: float = 0.0) -> list[WorkItem]:
    """``count`` items with seeds derived from ``seed`` (numpy SeedSequence)."""
    seeds = np.random.SeedSequence(seed).generate_state(count)
    return [WorkItem(f"{k:04d}", int(s), Draw(k % 4 + 1, sleep_s)) for k, s in enumerate(seeds)]


def expected(item: WorkItem, scale: float = 1.0) -> list[float]:
    """The draws an item must yield, computed here without the runner."""
    return [float(v) * scale for v in np.random.default_rng(item.seed).normal(size=item.params.n)]


def add_arguments(p) -> None:
    """The synthetic sweep as a ``cbl`` subcommand, so that tests can run it through
    :func:`cbl.cli.main.main` (its signal handling and exit codes)."""
    p.add_argument("out")
    p.add_argument("workers", type=int)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--sleep", type=float, default=0.4, help="seconds each item takes")


def run(args) -> int:
    """Run 12 items (``count`` 12) into ``args.out``."""
    # this module's own classes, not __main__'s: workers import them by this name
    from runner_helpers import Draws as SweepDraws, items as sweep_items

    from cbl.experiments.progress import LineProgress
    from cbl.experiments.runner import backend_for, run_sweep

    run_sweep(SweepDraws(), sweep_items(12, sleep_s=args.sleep), backend=backend_for(args.workers),
              out=Path(args.out), parameters={"count": 12}, resume=args.resume, progress=LineProgress(sys.stdout))
    return 0


if __name__ == "__main__":  # a sweep to kill: python runner_helpers.py OUT WORKERS [--resume] [--sleep S]
    import argparse

    parser = argparse.ArgumentParser()
    add_arguments(parser)
    raise SystemExit(run(parser.parse_args()))
