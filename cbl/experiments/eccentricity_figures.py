"""What a learner made of a round and an eccentric object shown in turn (section 7.4.1): the best
estimated success of each reach type per object (Fig. 7.6), the position-only reach's estimate
along kappa for the round object (Fig. 7.7a) and the position-and-orientation reach's over
(kappa, theta) for the eccentric one (Fig. 7.7b), and the section's acceptance.

A reach type is a reach template of the schema: S_lrgecc has the position-only ``pmaj3``
(kappa alone) and ``rmaj3_pmaj`` (theta and kappa). Each learning experiment (``out/MODE/expK``)
is read back as after its last trial; a presentation's context is the mean of the contexts its
trials read. The estimate is P* of the reach (eq. 6.14: the estimated probability that the grasp
after it succeeds), its best the largest over a grid of the template's parameters; where the
largest value is a plateau (k-NN estimates are flat where the same trials are nearest) its
instantiation is the plateau's middle. Which presentation is round is the objects' geometry
(:func:`cbl.vision.placement.truth_of`: eccentricity under :data:`ROUND_BELOW`), used to judge,
never shown to the learner.

Acceptance (the issue's, from the thesis's Fig. 7.6):
- eccentric: the best position-and-orientation estimate beats the best position-only one by at
  least :data:`ECCENTRIC_GAP`;
- round: the two are within :data:`ROUND_WITHIN`;
- each best instantiation re-run (``--reruns``: sweeps with ``--reach`` and ``--at``) succeeds
  within :data:`RERUN_WITHIN` of its estimate.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cbl.experiments.figures import write_fig
from cbl.experiments.presentation import parse_schedule
from cbl.experiments.presentation_figures import presentation_contexts
from cbl.learning.view import success_curve, success_grid
from cbl.vision.placement import truth_of
from cbl.world.objects import get_object

ROUND_BELOW = 1.2          # true eccentricity under which an object counts as round
ECCENTRIC_GAP, ROUND_WITHIN, RERUN_WITHIN = 0.2, 0.15, 0.15
POSITION_AND_ORIENTATION, POSITION = "position and orientation", "position"


@dataclass(frozen=True)
class ReachEstimate:
    """One reach template's estimated success in one presentation's context.

    Attributes:
        shown: ``OBJECT:POSE``.
        key: the reach template.
        kind: :data:`POSITION` (kappa alone) or :data:`POSITION_AND_ORIENTATION`.
        kappas, thetas: the grid (``thetas`` empty for a position-only reach).
        values: ``values[i, j]`` at ``thetas[i]``, ``kappas[j]`` (one row without theta).
        learner: the experiment, None for the mean over them.
        trials: that presentation's trials of this reach behind it.
        points: (kappa, theta or None, success) of each of those trials.
    """

    shown: str
    key: str
    kind: str
    kappas: np.ndarray
    thetas: np.ndarray
    values: np.ndarray
    learner: int | None
    trials: int
    points: tuple[tuple[float, float | None, float], ...] = ()

    @property
    def best(self) -> float:
        return float(self.values.max())

    @property
    def flat(self) -> bool:
        """The same estimate everywhere: no instantiation is best."""
        return float(self.values.max() - self.values.min()) < 1e-9

    def best_at(self) -> dict[str, float]:
        """The best instantiation's parameters: the middle of the cells sharing the best value."""
        rows, cols = np.nonzero(self.values >= self.best - 1e-9)
        at = {"kappa": float(self.kappas[cols].mean())}
        if self.thetas.size:
            at["theta"] = float(self.thetas[rows].mean())
        return at

    def at(self, parameters: dict[str, float]) -> float:
        """The estimate at the grid point nearest to ``parameters``."""
        j = int(np.argmin(abs(self.kappas - parameters["kappa"])))
        i = int(np.argmin(abs(self.thetas - parameters["theta"]))) if self.thetas.size else 0
        return float(self.values[i, j])


def is_round(shown: str) -> bool:
    """Whether the presentation's object is round (its true eccentricity under ROUND_BELOW)."""
    (s,) = parse_schedule(shown)
    return truth_of(get_object(s.object), np.zeros(3), np.eye(3)).eccentricity < ROUND_BELOW


def reach_estimates(out: Path, results, mode: str = "schema", n: int = 21) -> dict[int, list[ReachEstimate]]:
    """Each experiment's estimates per presentation and reach type, by experiment (empty unless
    the run shows several presentations and the schema has both a position-only reach and a
    position-and-orientation one)."""
    out_estimates: dict[int, list[ReachEstimate]] = {}
    for e, learner, shown, mine, context in presentation_contexts(out, results, mode):
        kinds = {t.key: {q.name for q in t.parameters} for t in learner.schema.instantiations["reach"]}
        if {"kappa"} not in kinds.values() or {"kappa", "theta"} not in kinds.values():
            return {}
        for key, names in kinds.items():
            points = tuple((r.parameters["kappa"], r.parameters.get("theta"), r.success or 0.0)
                           for r in mine if r.instantiation == key)
            if names == {"kappa"}:
                c = success_curve(learner, key, "kappa", context, n=2 * n - 1)
                est = ReachEstimate(shown, key, POSITION, c.xs, np.array([]), c.values[None, :], e, len(points), points)
            elif names == {"kappa", "theta"}:
                g = success_grid(learner, key, "kappa", "theta", context, n=n)
                est = ReachEstimate(shown, key, POSITION_AND_ORIENTATION, g.xs, g.ys, g.values, e, len(points), points)
            else:
                continue
            out_estimates.setdefault(e, []).append(est)
    return out_estimates


def mean_estimates(per_learner: dict[int, list[ReachEstimate]]) -> list[ReachEstimate]:
    """Per presentation and reach: the learners' estimates averaged."""
    keys = list(dict.fromkeys((x.shown, x.key) for xs in per_learner.values() for x in xs))
    out = []
    for shown, key in keys:
        xs = [x for ys in per_learner.values() for x in ys if (x.shown, x.key) == (shown, key)]
        out.append(ReachEstimate(shown, key, xs[0].kind, xs[0].kappas, xs[0].thetas,
                                 np.mean([x.values for x in xs], axis=0), None, sum(x.trials for x in xs),
                                 tuple(p for x in xs for p in x.points)))
    return out


def _by(estimates: Sequence[ReachEstimate]) -> dict[tuple[str, str], ReachEstimate]:
    return {(x.shown, x.kind): x for x in estimates}


def ecc_acceptance(estimates: Sequence[ReachEstimate], reruns: Sequence = ()) -> str:
    """Section 7.4.1's acceptance as text: per presentation the best estimate of each reach type
    and where, the gap the section asks for, and each re-run against its estimate."""
    by = _by(estimates)
    lines = []
    for shown in dict.fromkeys(x.shown for x in estimates):
        po, p = by.get((shown, POSITION_AND_ORIENTATION)), by.get((shown, POSITION))
        if po is None or p is None:
            continue
        gap = po.best - p.best
        where = "; ".join((f"{x.kind} flat at {x.best:.3f}" if x.flat else
                           f"{x.kind} best {x.best:.3f} at " + ", ".join(f"{k} {v:.3f}" for k, v in sorted(x.best_at().items())))
                          + f" ({x.trials} trials)" for x in (po, p))
        if is_round(shown):
            verdict = f"round: within {ROUND_WITHIN} ({'met' if abs(gap) <= ROUND_WITHIN else 'not met'})"
        else:
            verdict = f"eccentric: at least {ECCENTRIC_GAP} ({'met' if gap >= ECCENTRIC_GAP else 'not met'})"
        lines.append(f"{shown}: {where}; position and orientation minus position {gap:+.3f}, wanted {verdict}")
    for rerun in reruns:
        cells: dict[tuple, list[float]] = {}
        for r in rerun.of("sweep"):
            if not r.physics_fault:
                cells.setdefault((r.shown, r.instantiation, tuple(sorted(r.parameters.items()))), []).append(r.success or 0.0)
        for (shown, key, params), vals in sorted(cells.items()):
            x = next((x for x in estimates if (x.shown, x.key) == (shown, key)), None)
            if x is None:
                continue
            est, got = x.at(dict(params)), float(np.mean(vals))
            at = ", ".join(f"{k} {v:.3f}" for k, v in params)
            lines.append(f"re-run {shown} {key} at {at}: measured {got:.3f} over {len(vals)} trials, estimated "
                         f"{est:.3f}: {'within' if abs(got - est) <= RERUN_WITHIN else 'not within'} {RERUN_WITHIN}")
    return "\n".join(lines)


def draw_ecc(estimates: Sequence[ReachEstimate], out: Path) -> list[Path]:
    """Fig. 7.6 (bars: best estimate per reach type and object) and Fig. 7.7 (a: the round
    object's position-only estimate along kappa; b: the eccentric object's position-and-
    orientation estimate over kappa and theta) from the mean estimates."""
    if not estimates:
        return []
    import matplotlib  # imported where a figure is drawn (its import cost)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by = _by(estimates)
    shows = list(dict.fromkeys(x.shown for x in estimates))
    kinds = (POSITION_AND_ORIENTATION, POSITION)
    fig, ax = plt.subplots(figsize=(6, 3.8))
    width = 0.8 / len(shows)
    for k, shown in enumerate(shows):
        vals = [by[(shown, kind)].best if (shown, kind) in by else np.nan for kind in kinds]
        ax.bar(np.arange(len(kinds)) + (k - (len(shows) - 1) / 2) * width, vals, width,
               label=f"{shown} ({'round' if is_round(shown) else 'eccentric'})")
    ax.set_xticks(range(len(kinds)), [k.capitalize() for k in kinds])
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("maximum estimated P*")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7.6: conditioning on eccentricity")
    written = [write_fig(fig, Path(out) / "fig_7_6.png")]

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for shown in shows:
        if is_round(shown) and (x := by.get((shown, POSITION))) is not None:
            a.plot(x.kappas, x.values[0], label=f"{shown}, {x.key}")
            if x.points:
                a.scatter([p[0] for p in x.points], [p[2] for p in x.points], s=18, label="its trials' success")
        elif not is_round(shown) and (x := by.get((shown, POSITION_AND_ORIENTATION))) is not None:
            cs = b.contourf(x.kappas, x.thetas, x.values, levels=np.linspace(0, 1, 11), cmap="viridis", vmin=0, vmax=1)
            fig.colorbar(cs, ax=b, label="estimated P*")
            if x.points:
                b.scatter([p[0] for p in x.points], [p[1] for p in x.points], c=[p[2] for p in x.points],
                          cmap="viridis", vmin=0, vmax=1, edgecolors="white", s=22, linewidths=0.8)
            b.set_title(f"(b) {shown}, {x.key}", fontsize=9)
    a.set_xlabel("kappa (0 centre, 1 end of the major axis)")
    a.set_ylabel("estimated P*")
    a.set_ylim(0, 1.05)
    a.set_title("(a) the round object, position only", fontsize=9)
    if a.lines:
        a.legend(fontsize=8)
    b.set_xlabel("kappa")
    b.set_ylabel("theta [rad]")
    fig.suptitle("Fig. 7.7: estimated success of the reach")
    written.append(write_fig(fig, Path(out) / "fig_7_7.png"))
    return written
