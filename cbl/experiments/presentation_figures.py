"""What a learner made of each presentation of a run that showed several (section 7.4): the
estimated success of the reach over (kappa, theta) in each presentation's context, as the
thesis's Fig. 7.9 (the cracker box lying and standing), and section 7.4.2's acceptance.

Each learning experiment of the run (``out/MODE/expK``) is read back as it was after its last
trial (:func:`cbl.learning.view.load_learner`, nothing written). A presentation's context is the
mean of the contexts its trials read (the schema's sensors after the track). The grid is P* of
the reach (eq. 6.14: the estimated probability that the whole trial succeeds after it, so for
S_lrght2 that the box is lifted and held), its other parameters at their ranges' middles, in the
state the greedy policy reaches the reach in; over experiments the grids are averaged
(:func:`presentation_grids`), and each learner's own grids are kept too (:func:`learner_grids`):
a mean over a learner that found where the lift holds and one that never did halves the first's
estimate there, so the acceptance is judged for the mean and for each learner.

Section 7.4.2's acceptance, for a run that showed one object lying and standing:
- lying, the best estimate near the centre (kappa < 0.3; kappa runs from the centre to one end,
  eq. 7.8) exceeds the best near the ends (kappa > 0.6) by at least 0.3;
- standing, by less than 0.15;
- both grids peak with the opposition within 0.3 rad of perpendicular to the major axis (theta
  pi/2 for two contacts, 0 for three: :data:`PERPENDICULAR`).
The re-runs of the two peaks (``--at THETA KAPPA``, a sweep of those points) are judged by
:func:`rerun_acceptance`: measured success within 0.15 of the estimate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cbl.experiments.figures import write_fig
from cbl.learning.view import load_learner, success_grid

# theta at which the opposition is perpendicular to the major axis, by number of contacts
# (schemas/localize_reach_grasp.cbl: the line r1-r23 at pi/2, the contacts' plane at 0).
PERPENDICULAR = {2: math.pi / 2, 3: 0.0}
CENTRE_BELOW, ENDS_ABOVE = 0.3, 0.6
LYING_GAP, STANDING_GAP, PEAK_WITHIN, RERUN_WITHIN = 0.3, 0.15, 0.3, 0.15


@dataclass(frozen=True)
class PresentationGrid:
    """The reach's estimated success in one presentation's context, averaged over experiments.

    Attributes:
        shown: ``OBJECT:POSE``.
        kappas, thetas: the grid's values.
        values: ``values[i, j]`` at ``thetas[i]``, ``kappas[j]``.
        experiments: how many learners the mean is over.
        trials: that presentation's trials behind them (physics faults left out).
        points: (kappa, theta, success) of each of its trials.
        learner: the experiment whose learner this is, None for the mean over them.
    """

    shown: str
    kappas: np.ndarray
    thetas: np.ndarray
    values: np.ndarray
    experiments: int
    trials: int
    points: list[tuple[float, float, float]]
    learner: int | None = None

    def peak(self) -> tuple[float, float, float]:
        """(theta, kappa, estimate) of the grid's largest estimate: the middle of the cells that
        share it. A k-NN estimate is flat wherever the same k trials are nearest, so its largest
        value is often a plateau, and the first cell of it (numpy's argmax) sits on the
        plateau's edge: 0.39 rad from where the lifts were, on the lying box of section 7.4.2."""
        top = self.values >= float(self.values.max()) - 1e-9
        rows, cols = np.nonzero(top)
        return float(self.thetas[rows].mean()), float(self.kappas[cols].mean()), float(self.values.max())

    def plateau(self) -> tuple[float, float, float, float] | None:
        """(theta low, theta high, kappa low, kappa high) of the cells sharing the largest
        estimate, None when every cell does (the grid is flat: it has no peak)."""
        top = self.values >= float(self.values.max()) - 1e-9
        if top.all():
            return None
        rows, cols = np.nonzero(top)
        return (float(self.thetas[rows].min()), float(self.thetas[rows].max()),
                float(self.kappas[cols].min()), float(self.kappas[cols].max()))

    def best_where(self, lo: float, hi: float) -> float:
        """The largest estimate over the columns with ``lo <= kappa <= hi``."""
        cols = (self.kappas >= lo) & (self.kappas <= hi)
        return float(self.values[:, cols].max())


def presentations(records: Sequence) -> list[str]:
    """The presentations the records show, in the order first shown."""
    return list(dict.fromkeys(r.shown for r in records if r.shown is not None))


def presentation_contexts(out: Path, results, mode: str = "schema"):
    """For each experiment of ``mode`` with a learner and each presentation its trials showed:
    (experiment, its learner read back once, the presentation, that presentation's trials
    without a physics fault, the mean of their contexts). Nothing when the run shows one
    presentation."""
    records = [r for r in results.of(mode) if not r.physics_fault]
    shows = presentations(records)
    if len(shows) < 2:
        return
    for e in sorted({r.experiment for r in records}):
        folder = Path(out) / mode / f"exp{e}"
        if not (folder / "learner.json").exists():
            continue
        learner = load_learner(folder)   # it replays its experience: once per experiment
        for shown in shows:
            mine = [r for r in records if r.experiment == e and r.shown == shown]
            contexts = [r.context for r in mine if r.context is not None]
            if contexts:
                yield e, learner, shown, mine, np.mean(contexts, axis=0)


def learner_grids(out: Path, results, mode: str = "schema", reach: str | None = None,
                  n: int = 21) -> dict[int, list[PresentationGrid]]:
    """Each experiment's :class:`PresentationGrid` per presentation it showed, by experiment
    (empty when the run shows one presentation, has no such experiments, or its schema has no
    reach over theta and kappa)."""
    out_grids: dict[int, list[PresentationGrid]] = {}
    for e, learner, shown, mine, context in presentation_contexts(out, results, mode):
        key = reach or next((t.key for t in learner.schema.instantiations["reach"]
                             if {"kappa", "theta"} <= {q.name for q in t.parameters}), None)
        if key is None:
            return {}
        grid = success_grid(learner, key, "kappa", "theta", context, n=n)
        points = [(r.parameters["kappa"], r.parameters["theta"], r.success or 0.0) for r in mine
                  if r.instantiation == key]
        out_grids.setdefault(e, []).append(
            PresentationGrid(shown, grid.xs, grid.ys, grid.values, 1, len(mine), points, learner=e))
    return out_grids


def mean_grids(per_learner: dict[int, list[PresentationGrid]]) -> list[PresentationGrid]:
    """One grid per presentation: the learners' grids averaged, their trials pooled."""
    shows = list(dict.fromkeys(g.shown for grids in per_learner.values() for g in grids))
    out = []
    for shown in shows:
        gs = [g for grids in per_learner.values() for g in grids if g.shown == shown]
        out.append(PresentationGrid(shown, gs[0].kappas, gs[0].thetas, np.mean([g.values for g in gs], axis=0),
                                    len(gs), sum(g.trials for g in gs), [p for g in gs for p in g.points]))
    return out


def presentation_grids(out: Path, results, mode: str = "schema", reach: str | None = None,
                       n: int = 21) -> list[PresentationGrid]:
    """One :class:`PresentationGrid` per presentation of ``mode``'s experiments, averaged over
    them (empty when the run shows one presentation or has no such experiments)."""
    return mean_grids(learner_grids(out, results, mode, reach, n))


def draw_presentations(grids: Sequence[PresentationGrid], out: Path, name: str = "fig_7_9.png",
                       per_learner: dict[int, list[PresentationGrid]] | None = None) -> Path | None:
    """Filled contours of each grid side by side, trials as dots coloured by their success: the
    mean over learners on the first row, then one row per learner when ``per_learner`` has more
    than one."""
    if not grids:
        return None
    import matplotlib  # imported where a figure is drawn (its import cost)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [list(grids)]
    if per_learner and len(per_learner) > 1:
        rows += [per_learner[e] for e in sorted(per_learner)]
    cols = max(len(r) for r in rows)
    fig, axes = plt.subplots(len(rows), cols, figsize=(5.2 * cols, 4.2 * len(rows)), squeeze=False)
    levels = np.linspace(0.0, 1.0, 11)
    for row, axs in zip(rows, axes):
        for ax in axs[len(row):]:
            ax.set_visible(False)
        for ax, g in zip(axs, row):
            cs = ax.contourf(g.kappas, g.thetas, g.values, levels=levels, cmap="viridis", vmin=0, vmax=1)
            if g.points:
                px, py, pv = zip(*g.points)
                ax.scatter(px, py, c=pv, cmap="viridis", vmin=0, vmax=1, edgecolors="white", s=22, linewidths=0.8)
            ax.set_xlabel("kappa (0 centre, 1 end of the major axis)")
            ax.set_ylabel("theta [rad]")
            who = f"mean of {g.experiments} learner(s)" if g.learner is None else f"learner {g.learner}"
            ax.set_title(f"{g.shown}: {g.trials} trials, {who}", fontsize=9)
        fig.colorbar(cs, ax=axs[len(row) - 1], label="estimated P* (lifted and held)")
    fig.suptitle("Fig. 7.9: estimated success of the reach, per presentation")
    return write_fig(fig, Path(out) / name)


def cg_acceptance(grids: Sequence[PresentationGrid], contacts: int = 2) -> str:
    """Section 7.4.2's acceptance as text (empty unless the grids include an object lying and
    standing)."""
    by = {g.shown: g for g in grids}
    pairs = [(g.shown, g.shown.replace(":lying", ":standing")) for g in grids if g.shown.endswith(":lying")]
    lines = []
    perpendicular = PERPENDICULAR[contacts]
    for lying, standing in ((a, b) for a, b in pairs if b in by):
        for shown, want, ok_if in ((lying, f"at least {LYING_GAP}", lambda d: d >= LYING_GAP),
                                   (standing, f"less than {STANDING_GAP}", lambda d: d < STANDING_GAP)):
            g = by[shown]
            centre, ends = g.best_where(0.0, CENTRE_BELOW), g.best_where(ENDS_ABOVE, 1.0)
            theta, kappa, value = g.peak()
            off = abs(theta - perpendicular)
            if (top := g.plateau()) is None:
                peak = f"flat at {value:.3f}: no peak (not met)"
            else:
                spread = "" if top[0] == top[1] and top[2] == top[3] else \
                    f" (the middle of theta {top[0]:.3f}-{top[1]:.3f}, kappa {top[2]:.2f}-{top[3]:.2f})"
                peak = (f"peak {value:.3f} at theta {theta:.3f}, kappa {kappa:.2f}{spread}, {off:.3f} rad from "
                        f"perpendicular ({'met' if off <= PEAK_WITHIN else 'not met'})")
            lines.append(f"{shown}: best estimate near the centre (kappa < {CENTRE_BELOW}) {centre:.3f}, near the ends "
                         f"(kappa > {ENDS_ABOVE}) {ends:.3f}: difference {centre - ends:+.3f} (wanted {want}: "
                         f"{'met' if ok_if(centre - ends) else 'not met'}); {peak}")
    return "\n".join(lines)


def rerun_acceptance(grids: Sequence[PresentationGrid], reruns) -> str:
    """Each re-run point's measured success (mean over its trials without a physics fault) against
    the estimate at the grid point nearest to it, for the presentation it was run on."""
    by = {g.shown: g for g in grids}
    cells: dict[tuple, list[float]] = {}
    for r in reruns.of("sweep"):
        if r.physics_fault or r.shown not in by or "theta" not in r.parameters:
            continue   # a position-only reach's re-run has no point on a (kappa, theta) grid
        cells.setdefault((r.shown, r.parameters["theta"], r.parameters["kappa"]), []).append(r.success or 0.0)
    lines = []
    for (shown, theta, kappa), vals in sorted(cells.items()):
        g = by[shown]
        i, j = int(np.argmin(abs(g.thetas - theta))), int(np.argmin(abs(g.kappas - kappa)))
        est, got = float(g.values[i, j]), float(np.mean(vals))
        lines.append(f"re-run {shown} theta {theta:.3f} kappa {kappa:.2f}: measured {got:.3f} over {len(vals)} trials, "
                     f"estimated {est:.3f}: {'within' if abs(got - est) <= RERUN_WITHIN else 'not within'} {RERUN_WITHIN}")
    return "\n".join(lines)

