"""Section 7.5's comparison of the test trials with and without the training experience, from
``generalization.json``: per object and over all objects the initial moment residual (its mean
and a 95% t interval) and the lift probability (a 95% Wilson interval), Welch's two-sample t
test per object (one-sided: experience lowers the residual), Fig. 7.12-7.14, Table 7.1 and the
acceptance.

A trial's initial moment residual exists when its reach ended and the grasp's close ran; trials
without one count in the lift probability (as failures to lift) but not in the residual means.
Trials with a physics fault count in neither.

Acceptance (the issue's): over all test objects the mean initial moment residual with
experience is at most half of that without, with 95% intervals that do not overlap; the lift
probability is higher with experience overall and for at least three quarters of the test
objects, a tie counting as no improvement.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cbl.experiments.figures import write_fig

CONFIDENCE = 0.95
RESIDUAL_RATIO, OBJECTS_IMPROVED = 0.5, 0.75


@dataclass(frozen=True)
class Interval:
    """A mean (or proportion) over ``n`` values and its 95% interval (NaN where undefined)."""

    mean: float
    low: float
    high: float
    n: int


def mean_interval(values: Sequence[float]) -> Interval:
    """The mean and its t interval (scipy.stats.t)."""
    from scipy import stats  # scipy is imported where a statistic is taken: its import cost

    v = np.asarray(values, float)
    if v.size == 0:
        return Interval(math.nan, math.nan, math.nan, 0)
    if v.size == 1:
        return Interval(float(v[0]), math.nan, math.nan, 1)
    sem = float(stats.sem(v))
    if sem == 0.0:   # every value the same: the interval is that value
        return Interval(float(v[0]), float(v[0]), float(v[0]), int(v.size))
    low, high = stats.t.interval(CONFIDENCE, v.size - 1, loc=float(v.mean()), scale=sem)
    return Interval(float(v.mean()), float(low), float(high), int(v.size))


def proportion_interval(successes: int, n: int) -> Interval:
    """The proportion and its Wilson interval (scipy.stats.binomtest)."""
    from scipy import stats

    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0)
    ci = stats.binomtest(successes, n).proportion_ci(CONFIDENCE, method="wilson")
    return Interval(successes / n, float(ci.low), float(ci.high), n)


@dataclass(frozen=True)
class Comparison:
    """One test object (or all of them, ``shown`` "all"), with and without experience.

    Attributes:
        t, p: Welch's two-sample t test of the residuals, one-sided (without greater than with);
            None with fewer than two residuals on a side.
    """

    shown: str
    residual_with: Interval
    residual_without: Interval
    lift_with: Interval
    lift_without: Interval
    t: float | None
    p: float | None


def _residuals(records) -> list[float]:
    return [r.initial_moment_residual_nm for r in records if not r.physics_fault and r.initial_moment_residual_nm is not None]


def _lifts(records) -> tuple[int, int]:
    counted = [r for r in records if not r.physics_fault]
    return sum(1 for r in counted if (r.success or 0.0) > 0), len(counted)


def compare(shown: str, with_: Sequence, without: Sequence) -> Comparison:
    from scipy import stats

    a, b = _residuals(with_), _residuals(without)
    t = p = None
    if len(a) >= 2 and len(b) >= 2 and (np.var(a) > 0 or np.var(b) > 0):
        res = stats.ttest_ind(b, a, equal_var=False, alternative="greater")
        t, p = float(res.statistic), float(res.pvalue)
    return Comparison(shown, mean_interval(a), mean_interval(b), proportion_interval(*_lifts(with_)),
                      proportion_interval(*_lifts(without)), t, p)


def comparisons(results) -> tuple[list[Comparison], Comparison]:
    """Per test object in the plan's order, and over all of them."""
    per = [compare(s, results.of("with", s), results.of("without", s)) for s in results.test]
    return per, compare("all", results.of("with"), results.of("without"))


def acceptance(per: Sequence[Comparison], overall: Comparison) -> str:
    """The section's acceptance as text."""
    w, wo = overall.residual_with, overall.residual_without
    ratio = w.mean / wo.mean if wo.mean else math.nan
    apart = w.high < wo.low
    improved = sum(1 for c in per if c.lift_with.mean > c.lift_without.mean)
    need = math.ceil(OBJECTS_IMPROVED * len(per))
    return "\n".join([
        f"initial moment residual over all objects: with {w.mean:.4g} N m [{w.low:.4g}, {w.high:.4g}] (n={w.n}), "
        f"without {wo.mean:.4g} N m [{wo.low:.4g}, {wo.high:.4g}] (n={wo.n}): ratio {ratio:.2f} (wanted at most "
        f"{RESIDUAL_RATIO}: {'met' if ratio <= RESIDUAL_RATIO else 'not met'}), intervals "
        f"{'apart (met)' if apart else 'overlap (not met)'}",
        f"lift probability over all objects: with {overall.lift_with.mean:.3f} (n={overall.lift_with.n}), without "
        f"{overall.lift_without.mean:.3f} (n={overall.lift_without.n}): "
        f"{'higher (met)' if overall.lift_with.mean > overall.lift_without.mean else 'not higher (not met)'}",
        f"objects lifted more often with experience: {improved} of {len(per)} (wanted at least {need}: "
        f"{'met' if improved >= need else 'not met'}; a tie is no improvement)"])


def table_7_1(per: Sequence[Comparison]) -> str:
    """Table 7.1 as Markdown: per object the residual means and Welch's t and p."""
    rows = ["| object | residual with [N m] (n) | residual without [N m] (n) | Welch t | p (one-sided) | lifted with | lifted without |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    for c in per:
        t = "-" if c.t is None else f"{c.t:.2f}"
        p = "-" if c.p is None else f"{c.p:.3g}"
        rows.append(f"| {c.shown} | {c.residual_with.mean:.4g} ({c.residual_with.n}) | {c.residual_without.mean:.4g} "
                    f"({c.residual_without.n}) | {t} | {p} | {c.lift_with.mean:.2f} | {c.lift_without.mean:.2f} |")
    return "\n".join(rows)


def _bars(ax, names, pairs, ylabel):
    x = np.arange(len(names))
    for off, (label, vals) in zip((-0.2, 0.2), pairs):
        means = np.array([v.mean for v in vals])
        err = np.array([[m - v.low if math.isfinite(v.low) else 0 for m, v in zip(means, vals)],
                        [v.high - m if math.isfinite(v.high) else 0 for m, v in zip(means, vals)]])
        ax.bar(x + off, means, 0.4, yerr=err, capsize=2, label=label)
    ax.set_xticks(x, names, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)


def draw(per: Sequence[Comparison], overall: Comparison, out: Path) -> list[Path]:
    """Fig. 7.12 (per object residuals), 7.13 (over all objects: residual, lift) and 7.14 (per
    object lift probability), 95% intervals as error bars."""
    import matplotlib  # imported where a figure is drawn (its import cost)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [c.shown.split(":")[0].replace("grocery_", "g") for c in per]
    written = []
    fig, ax = plt.subplots(figsize=(10, 4))
    _bars(ax, names, [("with experience", [c.residual_with for c in per]),
                      ("without", [c.residual_without for c in per])], "initial moment residual [N m]")
    ax.set_title("Fig. 7.12: initial moment residual per test object (95% intervals)")
    written.append(write_fig(fig, Path(out) / "fig_7_12.png"))
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.6))
    _bars(a, ["all objects"], [("with experience", [overall.residual_with]), ("without", [overall.residual_without])],
          "initial moment residual [N m]")
    _bars(b, ["all objects"], [("with experience", [overall.lift_with]), ("without", [overall.lift_without])],
          "lift probability")
    b.set_ylim(0, 1.05)
    fig.suptitle("Fig. 7.13: over all test objects (95% intervals)")
    written.append(write_fig(fig, Path(out) / "fig_7_13.png"))
    fig, ax = plt.subplots(figsize=(10, 4))
    _bars(ax, names, [("with experience", [c.lift_with for c in per]), ("without", [c.lift_without for c in per])],
          "lift probability")
    ax.set_ylim(0, 1.05)
    ax.set_title("Fig. 7.14: lift probability per test object (95% Wilson intervals)")
    written.append(write_fig(fig, Path(out) / "fig_7_14.png"))
    return written
