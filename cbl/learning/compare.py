"""Trials to threshold on the synthetic process: schema learner, random instantiations, flat SARSA(lambda).

A run's figure is the first trial t at which the mean grasp outcome of trials t-w+1..t (a window of
``window`` trials; a trial that ends before its grasp scores 0) reaches ``threshold``, or None if
it never does within the budget. ``python -m cbl.learning.compare`` prints the table.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from cbl.learning.flat import FlatConfig, FlatSarsaLearner
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.synthetic import BROAD, TWO_BASINS, Landscape, SyntheticProcess, synthetic_schema

LANDSCAPES = {"broad": (BROAD, 0.2), "two-basins": (TWO_BASINS, 0.5)}   # landscape, noise

THRESHOLD = 0.5
WINDOW = 5


def trials_to_threshold(outcomes: Sequence[float], threshold: float = THRESHOLD, window: int = WINDOW) -> int | None:
    """The first 1-based trial whose trailing window of outcomes has a mean of at least ``threshold``.

    Example:
        >>> trials_to_threshold([0, 0, 1, 1, 1], threshold=0.6, window=3)
        4
        >>> trials_to_threshold([0, 1, 0, 1], threshold=0.9, window=2) is None
        True
    """
    y = np.asarray(outcomes, float)
    for t in range(window, len(y) + 1):
        if y[t - window:t].mean() >= threshold - 1e-12:
            return t
    return None


def grasp_outcomes(records) -> list[float]:
    """Per trial of a schema learner: the grasp's outcome, 0 when the trial ended before it."""
    return [r.actions[-1].outcome if r.actions and r.actions[-1].cls == "grasp" else 0.0 for r in records]


class LearnerRun(NamedTuple):
    """One learner's outcomes by trial on one seed."""

    learner: str
    seed: int
    outcomes: list[float]


def run_all(seeds: Sequence[int], trials: int, landscape: Landscape = BROAD, noise: float = 0.2) -> list[LearnerRun]:
    """The learners on each seed, on the synthetic process of that seed."""
    schema = synthetic_schema()
    out = []
    for seed in seeds:
        def process():
            return SyntheticProcess(seed, noise=noise, landscape=landscape)
        for name, explore in (("schema optimistic", "optimistic"), ("schema greedy", "greedy"),
                              ("schema random", "random")):
            learner = SchemaLearner(schema, LearnerConfig(seed=seed, explore=explore))
            out.append(LearnerRun(name, seed, grasp_outcomes(learner.run(process(), trials))))
        flat = FlatSarsaLearner(schema, FlatConfig(seed=seed))
        out.append(LearnerRun("flat SARSA(lambda)", seed, [e.outcome for e in flat.run(process(), trials)]))
    return out


def summary(runs: Sequence[LearnerRun], trials: int) -> list[str]:
    """One line per learner: trials to threshold per seed, their median (a run that never reaches
    it counts as budget + 1), how many never did, and the mean outcome of the last 20 trials."""
    lines = [f"threshold {THRESHOLD} (mean grasp outcome over {WINDOW} trials), budget {trials} trials"]
    for name in dict.fromkeys(r.learner for r in runs):
        mine = [r for r in runs if r.learner == name]
        t = [trials_to_threshold(r.outcomes) for r in mine]
        med = float(np.median([trials + 1 if x is None else x for x in t]))
        last = float(np.mean([np.mean(r.outcomes[-20:]) for r in mine]))
        shown = " ".join("-" if x is None else str(x) for x in t)
        lines.append(f"{name:20s} per seed: {shown:40s} median {med:5.1f}  never {sum(x is None for x in t)}/{len(t)}"
                     f"  mean outcome last 20: {last:.3f}")
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--landscape", choices=sorted(LANDSCAPES), default="broad")
    args = parser.parse_args(argv)
    landscape, noise = LANDSCAPES[args.landscape]
    runs = run_all(range(args.seeds), args.trials, landscape, noise)
    print("\n".join(summary(runs, args.trials)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
