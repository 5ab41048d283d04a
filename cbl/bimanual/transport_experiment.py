"""``cbl experiment transport``: section 5.5.4's learning experiment, in three sweeps of the
parallel trial runner (:mod:`cbl.experiments.runner`), each kept on disk as it goes.

1. The survey: every grasp at goals every ``step`` along the line (one attempt each). It finds
   the span of the line that at least one grasp reaches, over which the trials' goals are drawn,
   and it is the measured truth the figure draws under the estimates.
2. The learning experiments (:func:`cbl.bimanual.transport.learn`): one work item per
   experiment, its trials in order; every trial is written to disk as it ends, so a killed
   experiment resumes at its next trial.
3. The baseline: on the goals of the trials evaluated (21-30 by default) the grasps not chosen,
   each with that trial's seed, so that every grasp's outcome on those goals is known and a
   uniformly random choice of grasp succeeds with the mean of the three.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl.bimanual.transport import (GRASPS, GRASP_NAMES, Attempt, Trial, attempt, grasp, learn, model_of,
                                    programs_digest, trial_seed)
from cbl.errors import CblError
from cbl.experiments.backend import Backend
from cbl.experiments.progress import Progress
from cbl.experiments.runner import run_sweep
from cbl.experiments.work import Trials, WorkItem
from cbl.fileio import write_atomic

LINE_HALF_SPAN_M = 0.8  # the survey's line: y from -0.8 to 0.8 [m], beyond both arms' reach


class AttemptParams(NamedTuple):
    grasp: str
    goal_y_m: float


@dataclass(frozen=True)
class TransportAttempts(Trials):
    """One transport attempt per item (the survey's, the baseline's)."""

    kind = "transport-attempt"
    result_type = Attempt

    def run(self, item, state):
        return attempt(item.params.grasp, item.params.goal_y_m, item.seed)

    def describe(self, item, result):
        return f"{result.grasp} to y {result.goal_y_m:+.2f}: " + ("reached" if result.success else result.reason)


class Experiment(BaseModel):
    """One learning experiment: its seed and its trials in order."""

    model_config = ConfigDict(frozen=True)

    seed: int
    trials: list[Trial]


class LearnParams(NamedTuple):
    trials: int
    span: tuple[float, float]
    folder: str  # where each trial is written as it ends
    radius_m: float | None  # the optimistic estimate's radius, or None for the thesis's


def _trial_path(folder: Path, index: int) -> Path:
    return folder / f"trial_{index:02d}.json"


@dataclass(frozen=True)
class TransportLearning(Trials):
    """One learning experiment per item, resumed from the trials its folder holds."""

    kind = "transport-learning"
    result_type = Experiment
    timing_fields = frozenset()

    def run(self, item, state):
        folder = Path(item.params.folder)
        folder.mkdir(parents=True, exist_ok=True)
        done = []
        while _trial_path(folder, len(done) + 1).exists():
            done.append(Trial.model_validate_json(_trial_path(folder, len(done) + 1).read_text()))
        trials = learn(item.seed, item.params.trials, tuple(item.params.span), done=done, radius_m=item.params.radius_m,
                       on_trial=lambda t: write_atomic(_trial_path(folder, t.index), t.model_dump_json(indent=1)))
        return Experiment(seed=item.seed, trials=trials)

    def describe(self, item, result):
        won = sum(t.attempt.success for t in result.trials)
        return f"experiment seed {item.seed}: {won}/{len(result.trials)} transports reached their goals"


class GraspSpan(BaseModel):
    """Where one grasp reached its goals in the survey."""

    grasp: str
    reached_y_m: list[float]
    failed_y_m: list[float]


class Evaluation(BaseModel):
    """Trials ``first``-``last`` of one experiment against a uniformly random choice of grasp."""

    seed: int
    first: int
    last: int
    chosen_success: float
    random_success: float
    chosen_y_m: dict[str, list[float]]  # the goals each grasp was chosen for, over all trials


class TransportResult(BaseModel):
    """What ``transport.json`` holds."""

    survey_step_m: float
    radius_m: float | None  # the optimistic estimate's radius, None for the thesis's estimate
    spans: list[GraspSpan]
    span_m: tuple[float, float]
    experiments: list[Experiment]
    evaluations: list[Evaluation]
    baseline: list[Attempt]
    survey: list[Attempt]


def survey_items(seed: int, step: float) -> list[WorkItem]:
    """Every grasp at every ``step`` of the line; the attempts at one goal share a seed."""
    n = int(round(2 * LINE_HALF_SPAN_M / step))
    ys = np.linspace(-LINE_HALF_SPAN_M, LINE_HALF_SPAN_M, n + 1)
    return [WorkItem(f"survey_{g}_{k:02d}", int(np.random.SeedSequence([seed, 2, k]).generate_state(1)[0]),
                     AttemptParams(g, round(float(y), 6)))
            for k, y in enumerate(ys) for g in GRASP_NAMES]


def spans_of(survey: list[Attempt]) -> list[GraspSpan]:
    """Each grasp's reached and failed goals."""
    return [GraspSpan(grasp=g, reached_y_m=sorted(a.goal_y_m for a in survey if a.grasp == g and a.success),
                      failed_y_m=sorted(a.goal_y_m for a in survey if a.grasp == g and not a.success))
            for g in GRASP_NAMES]


def reachable_span(spans: list[GraspSpan]) -> tuple[float, float]:
    """The line's span that at least one grasp reached: from the least to the greatest goal any
    grasp reached in the survey.

    Raises:
        CblError: no grasp reached any goal.
    """
    reached = [y for s in spans for y in s.reached_y_m]
    if not reached:
        raise CblError("no grasp reached any goal of the survey: there is no span to draw goals from")
    return min(reached), max(reached)


def evaluate(experiment: Experiment, baseline: dict[tuple[int, int, str], Attempt], first: int, last: int) -> Evaluation:
    """Trials ``first``-``last``: the chosen grasp's success rate and the random choice's
    expected one (the mean over the three grasps' outcomes on each goal)."""
    window = [t for t in experiment.trials if first <= t.index <= last]
    rand = []
    for t in window:
        outcome = {g: (t.attempt if g == t.chosen else baseline[(experiment.seed, t.index, g)]).success
                   for g in GRASP_NAMES}
        rand.append(np.mean(list(outcome.values())))
    chosen = {g: [t.goal_y_m for t in experiment.trials if t.chosen == g] for g in GRASP_NAMES}
    return Evaluation(seed=experiment.seed, first=first, last=last,
                      chosen_success=float(np.mean([t.attempt.success for t in window])),
                      random_success=float(np.mean(rand)), chosen_y_m=chosen)


def estimate_name(radius_m: float | None) -> str:
    """Names the estimate in the output's file and folder names: ``nearest`` (the thesis's) or
    ``optimistic_R``."""
    return "nearest" if radius_m is None else f"optimistic_{radius_m:g}"


def run_transport(*, seed: int, experiments: int, trials: int, step: float, first: int, out: Path,
                  backend: Backend, resume: bool, progress: Progress, radius_m: float | None = None) -> TransportResult:
    """The three sweeps, their records under ``out``: ``survey/``, and per estimate
    ``experiments_NAME/``, ``learning_NAME/`` and ``baseline_NAME/`` (:func:`estimate_name`), so
    that a run with the other estimate and ``resume`` reuses the survey."""
    name = estimate_name(radius_m)
    digest = programs_digest()
    items = survey_items(seed, step)
    survey = run_sweep(TransportAttempts(), items, backend=backend, out=out, resume=resume, progress=progress,
                       records="survey", parameters={"seed": seed, "step": step, "programs": digest})
    spans = spans_of(survey)
    span = reachable_span(spans)
    seeds = [seed + k for k in range(experiments)]
    learning_items = [WorkItem(f"seed_{s}", s, LearnParams(trials, span, str(out / f"learning_{name}" / f"seed_{s}"),
                                                           radius_m))
                      for s in seeds]
    runs = run_sweep(TransportLearning(), learning_items, backend=backend, out=out, resume=resume,
                     progress=progress, records=f"experiments_{name}",
                     parameters={"seed": seed, "experiments": experiments, "trials": trials, "span": span,
                                 "radius_m": radius_m, "programs": digest})
    keys = [(e.seed, t.index, g) for e in runs for t in e.trials if first <= t.index for g in GRASP_NAMES
            if g != t.chosen]
    goal_of_trial = {(e.seed, t.index): t.goal_y_m for e in runs for t in e.trials}
    base_items = [WorkItem(f"baseline_s{s}_t{i:02d}_{g}", trial_seed(s, i), AttemptParams(g, goal_of_trial[(s, i)]))
                  for s, i, g in keys]
    base = run_sweep(TransportAttempts(), base_items, backend=backend, out=out, resume=resume, progress=progress,
                     records=f"baseline_{name}", parameters={"seed": seed, "experiments": experiments,
                                                             "trials": trials, "first": first, "radius_m": radius_m,
                                                             "programs": digest})
    keyed = dict(zip(keys, base))
    evals = [evaluate(e, keyed, first, trials) for e in runs]
    return TransportResult(survey_step_m=step, radius_m=radius_m, spans=spans, span_m=span, experiments=runs, evaluations=evals,
                           baseline=base, survey=survey)


def describe(result: TransportResult) -> list[str]:
    """The report: each grasp's span, and per experiment the evaluated trials against random."""
    estimate = ("the thesis's estimate (the two nearest experiences)" if result.radius_m is None else
                f"the optimistic estimate (the two nearest within {result.radius_m:g} m, else the prior)")
    lines = [f"{estimate}; goals drawn over y {result.span_m[0]:+.2f} .. {result.span_m[1]:+.2f} m (the span some grasp "
             f"reached in the survey, every {result.survey_step_m:g} m)"]
    for s in result.spans:
        reached = ", ".join(f"{y:+.2f}" for y in s.reached_y_m) or "none"
        lines.append(f"  {grasp(s.grasp).label}: reached y {reached}")
    for e, ev in zip(result.experiments, result.evaluations):
        where = "; ".join(f"{grasp(g).label} {len(ys)} (mean y {np.mean(ys):+.2f})" if ys else f"{grasp(g).label} 0"
                          for g, ys in ev.chosen_y_m.items())
        lines.append(f"experiment seed {e.seed}: chosen {where}")
        lines.append(f"  trials {ev.first}-{ev.last}: the chosen grasp reached the goal {100 * ev.chosen_success:.0f}% "
                     f"of the time, a uniformly random grasp {100 * ev.random_success:.0f}% "
                     f"({100 * (ev.chosen_success - ev.random_success):+.0f} points)")
    return lines


def plot_fig_5_8(result: TransportResult) -> bytes:
    """Fig. 5.8: per grasp, the estimated success against the goal after the last trial (the
    first experiment), its experiences as heavy dots, the survey's outcomes as crosses."""
    import matplotlib  # imported where it is used (its import cost)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    e = result.experiments[0]
    model = model_of(e.trials, result.radius_m)
    ys = np.linspace(result.span_m[0], result.span_m[1], 400)
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for ax, g in zip(axes, GRASPS):
        ax.plot(ys, model.estimate(g.name, ys), color="C0", label="estimated P(success)")
        mine = [t for t in e.trials if t.chosen == g.name]
        ax.plot([t.goal_y_m for t in mine], [float(t.attempt.success) for t in mine], "o", color="k", ms=7,
                label=f"experience ({len(mine)} trials)")
        sv = [a for a in result.survey if a.grasp == g.name]
        ax.plot([a.goal_y_m for a in sv], [float(a.success) for a in sv], "x", color="C3", alpha=0.6,
                label="survey")
        ax.axvspan(result.span_m[0], result.span_m[1], color="0.93", zorder=0)
        ax.set_ylim(-0.1, 1.1)
        ax.set_ylabel("P(success)")
        ax.set_title(f"({'abc'[GRASPS.index(g)]}) {g.label}", fontsize=10)
        ax.legend(fontsize=7, loc="center right")
    axes[-1].set_xlabel("goal y [m] (+y: Dexter's left)")
    fig.suptitle(f"Fig. 5.8: transport success by grasp and goal ({estimate_name(result.radius_m)} estimate, "
                 f"seed {e.seed}, {len(e.trials)} trials)", fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return buf.getvalue()


def write_results(result: TransportResult, out: Path) -> None:
    """``transport_NAME.json`` and ``fig_5_8_NAME.png`` in ``out`` (:func:`estimate_name`), each
    written atomically."""
    name = estimate_name(result.radius_m)
    write_atomic(out / f"transport_{name}.json", json.dumps(result.model_dump(mode="json"), indent=1) + "\n")
    write_atomic(out / f"fig_5_8_{name}.png", plot_fig_5_8(result))
