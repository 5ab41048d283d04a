"""Chapter 8's measures of how the learner explores, from ``lrg_learning.json`` records of a
schema with several grasp instantiations (S_lrg23: two or three contacts).

- Fig. 8.1: the probability, over experiments, that trial t runs each grasp;
- Fig. 8.3 and 8.4: the estimated success of the best policy instantiation with each grasp after
  trial t (:attr:`cbl.experiments.lrg_learning.LrgRecord.estimates`), mean and one standard
  deviation over experiments.

Both are drawn per learning mode (greedy, curiosity, random, ...) in one figure,
``fig_8.png``; :func:`exploration_summary` gives the same numbers as text: each mode's share of
each grasp over its last ten trials and its mean estimates over trials 5-15 and 20-40, the
windows section 8.4 compares curiosity and random exploration over.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from cbl.experiments.figures import write_fig

# Section 8.4's windows: curiosity led random exploration over trials 5-15 for the grasp found
# first and 20-40 for the other.
WINDOWS = ((5, 15), (20, 40))


def grasp_keys(records: Sequence) -> list[str]:
    """The grasp keys the records estimate, in the order first seen."""
    return list(dict.fromkeys(k for r in records for k in r.estimates))


def modes_with_estimates(results) -> list[str]:
    """The modes, in the order of the records, whose records estimate two or more grasps."""
    modes = dict.fromkeys(r.mode for r in results.records)
    return [m for m in modes if len(grasp_keys(results.of(m))) > 1]


def choice_by_trial(records: Sequence, key: str, trials: int) -> np.ndarray:
    """Per trial (1..trials): the fraction of the experiments' trials that ran grasp ``key``
    (NaN where no experiment has the trial)."""
    out = np.full(trials, np.nan)
    for t in range(trials):
        rs = [r for r in records if r.trial == t and not r.physics_fault]
        if rs:
            out[t] = sum(r.grasp == key for r in rs) / len(rs)
    return out


def estimate_by_trial(records: Sequence, key: str, trials: int) -> tuple[np.ndarray, np.ndarray]:
    """Per trial: mean and standard deviation over experiments of the estimated success of the
    best policy instantiation with grasp ``key`` after that trial (NaN where none)."""
    mean, sd = np.full(trials, np.nan), np.full(trials, np.nan)
    for t in range(trials):
        v = [r.estimates[key] for r in records if r.trial == t and key in r.estimates]
        if v:
            mean[t], sd[t] = float(np.mean(v)), float(np.std(v))
    return mean, sd


def window_mean(values: np.ndarray, first: int, last: int) -> float:
    """The mean of the finite ``values`` of trials ``first``..``last`` (from 1), NaN if none."""
    part = values[first - 1:last]
    part = part[np.isfinite(part)]
    return float(np.mean(part)) if part.size else float("nan")


def exploration_summary(results) -> str:
    """Text: per mode, each grasp's share of the last ten trials and its mean estimate over the
    windows of :data:`WINDOWS` and at the last trial."""
    lines = []
    for mode in modes_with_estimates(results):
        rs = results.of(mode)
        keys = grasp_keys(rs)
        late = [r for r in rs if r.trial >= results.trials - 10 and not r.physics_fault]
        share = ", ".join(f"{k} {sum(r.grasp == k for r in late)}/{len(late)}" for k in keys)
        lines.append(f"{mode}: grasps run in the last ten trials: {share}")
        for k in keys:
            mean, _ = estimate_by_trial(rs, k, results.trials)
            wins = ", ".join(f"trials {a}-{b} {window_mean(mean, a, b):.3f}" for a, b in WINDOWS)
            last = mean[np.isfinite(mean)]
            lines.append(f"  {k}: estimated best success {wins}, last {last[-1]:.3f}" if last.size
                         else f"  {k}: no estimates")
    return "\n".join(lines)


def draw_exploration(results, out: Path) -> Path | None:
    """``fig_8.png`` (Fig. 8.1 above, Fig. 8.3/8.4 below), or None when no mode estimates two
    grasps."""
    modes = modes_with_estimates(results)
    if not modes:
        return None
    import matplotlib  # imported where a figure is drawn (its import cost)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    trials = results.trials
    xs = np.arange(1, trials + 1)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6.4), sharex=True)
    styles = ("-", "--", ":", "-.")
    for i, mode in enumerate(modes):
        rs = results.of(mode)
        for j, key in enumerate(grasp_keys(rs)):
            colour = f"C{j}"
            top.plot(xs, choice_by_trial(rs, key, trials), ls=styles[i % 4], color=colour, marker="o", ms=2,
                     label=f"{mode}: {key}")
            mean, sd = estimate_by_trial(rs, key, trials)
            bottom.plot(xs, mean, ls=styles[i % 4], color=colour, label=f"{mode}: {key}")
            bottom.fill_between(xs, mean - sd, mean + sd, color=colour, alpha=0.12)
    top.set_ylabel("P(trial runs the grasp)")
    top.set_title("Fig. 8.1: grasp chosen by trial (over experiments)")
    top.set_ylim(-0.05, 1.05)
    top.legend(fontsize=7)
    bottom.set_ylabel("estimated best success")
    bottom.set_xlabel("trial")
    bottom.set_title("Fig. 8.3, 8.4: best policy instantiation per grasp (mean, 1 sd)")
    bottom.set_ylim(-0.05, 1.05)
    bottom.legend(fontsize=7)
    return write_fig(fig, out / "fig_8.png")
