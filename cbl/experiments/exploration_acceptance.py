"""Chapter 8's acceptance from ``lrg_learning.json`` records of a schema with several grasps
(S_lrg23), against separate evaluations of each grasp's best instantiation.

- Greedy exploration (Tables 6.1, 6.2) settles on one grasp: an experiment settles when at least
  8 of its last 10 trials ran one grasp; the other grasp's estimate at its last trial then stays
  below what that grasp's best instantiation achieves when evaluated on its own (section 8.2:
  greedy never learns how good the other grasp is).
- Curiosity (eq. 8.1) against random exploration: the mean estimate of the grasp found first is
  higher over trials 5-15, that of the other over trials 20-40 (section 8.4's windows), and
  curiosity ends with estimates of both grasps near their separate evaluations.

A separate evaluation (:class:`Evaluation`) is a sweep of one grasp's reach parameters
(``cbl experiment lrg-learning --sweep``): its cell with the highest mean success, a trial's
success being what P* estimates, its graded outcome if the grasp held and 0 if it did not. With
one or three trials a cell, the highest of many cell means is biased upward; the text says how
many trials the cell has.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from cbl.experiments.exploration_figures import WINDOWS, estimate_by_trial, grasp_keys, window_mean

SETTLED_SHARE = 0.8          # of an experiment's last ten trials, for "settles on one grasp"
GOOD_WITHIN = 0.15           # "good instantiations": an estimate within this of the evaluation


@dataclass(frozen=True)
class Evaluation:
    """One grasp's best instantiation measured on its own.

    Attributes:
        grasp: the grasp key (``close_slide2``).
        parameters: the reach parameters of the best cell.
        success: its mean success (:func:`trial_success`).
        trials: the trials that mean is over.
        source: the sweep folder it comes from.
    """

    grasp: str
    parameters: Mapping[str, float]
    success: float
    trials: int
    source: str


def trial_success(r) -> float:
    """What P* estimates of a trial: its recorded success, or (records without one) the graded
    outcome when the grasp held and 0 when it did not."""
    if r.success is not None:
        return r.success
    return r.outcome if r.grasped else 0.0


def evaluation_from_sweep(grasp: str, sweep, source: str) -> Evaluation | None:
    """The sweep's cell with the highest mean success over its trials without a physics fault
    (ties: more trials), or None when the sweep has no such trial."""
    cells: dict[tuple, list[float]] = defaultdict(list)
    for r in sweep.of("sweep"):
        if not r.physics_fault:
            cells[tuple(r.parameters.items())].append(trial_success(r))   # a sweep writes them in one order
    if not cells:
        return None
    key = max(cells, key=lambda k: (float(np.mean(cells[k])), len(cells[k])))
    return Evaluation(grasp, dict(key), float(np.mean(cells[key])), len(cells[key]), source)


def _experiments(records: Sequence) -> dict[int, list]:
    by: dict[int, list] = defaultdict(list)
    for r in records:
        by[r.experiment].append(r)
    return {e: sorted(rs, key=lambda r: r.trial) for e, rs in sorted(by.items())}


def _evaluation_text(e: Evaluation) -> str:
    where = ", ".join(f"{k} {v:.3f}" for k, v in e.parameters.items())
    return f"{e.success:.3f} ({where}; {e.trials} trial{'s' if e.trials != 1 else ''}, {e.source})"


def greedy_acceptance(records: Sequence, evaluations: Mapping[str, Evaluation]) -> list[str]:
    """Per experiment: the grasp it settled on, and the other grasp's last estimate against its
    separate evaluation."""
    keys = grasp_keys(records)
    exps = _experiments(records)
    lines = [f"greedy ({len(exps)} experiments): settles on one grasp (at least {SETTLED_SHARE:.0%} of its "
             "last ten trials), the other's estimate below its separate evaluation"]
    met = 0
    for e, rs in exps.items():
        late = [r for r in rs[-10:] if not r.physics_fault]
        counts = {k: sum(r.grasp == k for r in late) for k in keys}
        chosen = max(keys, key=lambda k: counts[k])
        settled = bool(late) and counts[chosen] >= SETTLED_SHARE * len(late)
        parts = [f"exp {e}: {chosen} {counts[chosen]}/{len(late)} ({'settled' if settled else 'not settled'})"]
        below = settled
        for other in (k for k in keys if k != chosen):
            last = rs[-1].estimates.get(other)
            ev = evaluations.get(other)
            if last is None or ev is None:
                parts.append(f"{other} {'no estimate' if last is None else f'{last:.3f}'}, "
                             f"{'no separate evaluation' if ev is None else _evaluation_text(ev)}")
                below = False
                continue
            parts.append(f"{other} estimated {last:.3f} {'<' if last < ev.success else '>='} evaluated {ev.success:.3f}")
            below = below and last < ev.success
        met += below
        lines.append("  " + "; ".join(parts))
    lines.append(f"  met in {met} of {len(exps)} experiments")
    return lines


def curiosity_acceptance(curious: Sequence, random: Sequence, trials: int,
                         evaluations: Mapping[str, Evaluation]) -> list[str]:
    """Curiosity's mean estimates against random's over section 8.4's windows, and curiosity's
    last estimates against the separate evaluations."""
    keys = grasp_keys(curious)
    means = {m: {k: estimate_by_trial(rs, k, trials)[0] for k in keys} for m, rs in (("curiosity", curious), ("random", random))}
    (a, b), (c, d) = WINDOWS
    first = max(keys, key=lambda k: window_mean(means["curiosity"][k], a, b))
    def count(rs) -> str:   # a stopped experiment counts in the trials it reached
        per = Counter(r.experiment for r in rs)
        partial = sum(1 for n in per.values() if n < trials)
        return f"{len(per)}" + (f" ({partial} partial)" if partial else "")

    lines = [f"curiosity against random ({count(curious)} and {count(random)} experiments):"]
    faster = True
    for key, (lo, hi) in ((first, (a, b)), *((k, (c, d)) for k in keys if k != first)):
        cur, rnd = window_mean(means["curiosity"][key], lo, hi), window_mean(means["random"][key], lo, hi)
        ahead = cur > rnd
        faster = faster and ahead
        which = "found first" if key == first else "the other"
        lines.append(f"  {key} ({which}), trials {lo}-{hi}: mean estimate curiosity {cur:.3f}, random {rnd:.3f}: "
                     f"{'curiosity ahead' if ahead else 'curiosity not ahead'}")
    lines.append(f"  curiosity's estimates rise faster: {'yes' if faster else 'no'}")
    good = True
    for key in keys:
        finite = means["curiosity"][key][np.isfinite(means["curiosity"][key])]
        ev = evaluations.get(key)
        if not finite.size or ev is None:
            lines.append(f"  {key}: {'no estimate' if not finite.size else f'last {finite[-1]:.3f}'}, no separate evaluation")
            good = False
            continue
        near = finite[-1] >= ev.success - GOOD_WITHIN
        good = good and near
        lines.append(f"  {key}: curiosity's last mean estimate {finite[-1]:.3f}, evaluated {_evaluation_text(ev)}: "
                     f"{'good' if near else 'not good'} (within {GOOD_WITHIN} below or above)")
    lines.append(f"  curiosity ends with good instantiations of both grasps: {'yes' if good else 'no'}")
    return lines


def exploration_acceptance(results, evaluations: Mapping[str, Evaluation]) -> str:
    """Chapter 8's acceptance as text, for the modes ``results`` has (empty when it has neither
    greedy nor curiosity-and-random records estimating two grasps)."""
    lines: list[str] = []
    greedy = results.of("greedy")
    if len(grasp_keys(greedy)) > 1:
        lines += greedy_acceptance(greedy, evaluations)
    curious, rnd = results.of("curiosity"), results.of("random")
    if len(grasp_keys(curious)) > 1 and len(grasp_keys(rnd)) > 1:
        lines += curiosity_acceptance(curious, rnd, results.trials, evaluations)
    for key, ev in evaluations.items():
        lines.append(f"separate evaluation of {key}: {_evaluation_text(ev)}")
    return "\n".join(lines)
