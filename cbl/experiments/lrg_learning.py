"""Experiment 7.3: learning localize-reach-grasp on the towel roll (thesis section 7.3, Fig. 7.3, 7.4).

The roll stands at about the same place (:func:`cbl.experiments.presentation.jittered`,
jittered up to 2 cm), vision only, the right hand's three contacts; the reach instantiations are
``pi_rmaj3(theta) <| pi_pmaj(kappa)``, theta in [0, pi/2], kappa in [0, 1] (S_lrg of
``schemas/localize_reach_grasp.cbl``); with ``contacts`` 2 the schema is S_lrg2, r1 against r23
and ``pi_rmaj2(theta) <| pi_pmaj(kappa)``. Three ways to choose the reach, the same trial budget:

- ``schema``: the schema learner of Table 6.2 with the optimistic explorer, its default
  (:class:`cbl.learning.learner.SchemaLearner`, :mod:`cbl.learning.exploration`);
- ``random``: the same learner choosing uniformly from g^{-1}(a') (no learning in the choice);
- ``flat``: tabular SARSA(lambda) over the controller state bits and the sampled instantiations of
  every class, in any order (:class:`cbl.learning.flat.FlatSarsaLearner`, section 6.1);
- ``greedy`` and ``curiosity`` (chapter 8): the schema learner with the thesis's greedy choice
  (Tables 6.1, 6.2) or with curiosity-based exploration (eq. 8.1, look-back ``curiosity_k``
  trials). With a schema whose grasp class has several instantiations (S_lrg23: two or three
  contacts) every learning trial also records the estimated success of the best policy
  instantiation for each grasp (:meth:`cbl.learning.learner.SchemaLearner.best_by_key`), which
  :mod:`cbl.experiments.exploration_figures` draws as Fig. 8.1, 8.3 and 8.4.

And the floor: a sweep of the reach parameters over a grid, no learning (:func:`run_sweep`).

The work items (one learning experiment, or one sweep trial: :class:`LrgTrials`) run on a backend
of the parallel runner (:mod:`cbl.experiments.backend`); every item carries its seeds, so the
records are the same for any number of workers. Every trial gives one :class:`LrgRecord`: a
learning experiment writes its own to ``MODE/expK/lrg_records.json`` as each trial ends, and
``lrg_learning.json`` in the output folder gathers them all, rewritten (atomically) as items
finish, so a killed run keeps what it measured. The figures are drawn from that file
(:func:`draw_figures`) and can be redrawn from it.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, Literal, NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl.errors import UsageError
from cbl.experiments.backend import Backend, InProcess
from cbl.experiments.exploration_figures import draw_exploration, exploration_summary
from cbl.experiments.figures import write_fig
from cbl.experiments.lrg_process import Grade, RobotProcess, Runner
from cbl.experiments.work import Trials, WorkItem
from cbl.fileio import write_atomic
from cbl.learning.flat import FlatConfig, FlatSarsaLearner, FlatSnapshot
from cbl.learning.instantiation import Action, Instantiation
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.outcome import graded_outcome
from cbl.learning.schema import AbstractSchema

SCHEMA_VERSION = 1
RESULTS_FILE = "lrg_learning.json"
RECORDS_FILE = "lrg_records.json"
REACH, GRASP = "reach", "grasp"
Mode = Literal["schema", "greedy", "curiosity", "random", "flat", "sweep"]
MODES = ("schema", "greedy", "curiosity", "random", "flat", "sweep")
LEARNING_MODES = MODES[:-1]
# The schema learner's exploration in each of its modes (cbl.learning.exploration).
EXPLORE_OF_MODE = {"schema": "optimistic", "greedy": "greedy", "curiosity": "curiosity", "random": "random"}


class LrgRecord(BaseModel):
    """One trial of the experiment (or one cell trial of the sweep).

    Attributes:
        mode: one of :data:`MODES`.
        experiment, trial: which (both from 0).
        instantiation: the reach's template key; ``parameters`` its values (theta [rad], kappa).
        grasp: the grasp's template key (None: no grasp ran).
        estimates: after the trial, the estimated success of the best policy instantiation with
            each grasp key, in the trial's context (schemas with several grasps; chapter 8).
        context: sigma_cent3 and sigma_maj3 [m] as the track left them (None: never read).
        initial_moment_residual_nm: the moment residual on the slide's first cycle [N m].
        final_force_residual, final_moment_residual_nm: at the slide's end.
        angle_deg: the contacts' plane to the roll's true axis at the start of the grasp [deg].
        states: the abstract states of the trial (eq. 6.21 bit strings, or the flat learner's).
        grasped: the grasp's class bit set (its objective held).
        outcome: the grasp's outcome (1 / (1 + e / e0)); 0 when no grasp ran.
        physics_fault: the trial ended in a physics fault (kept out of experience).
        roll_xy_m: where the object stood; shown: what it was (``OBJECT:POSE``,
            :mod:`cbl.experiments.presentation`; None: the towel roll standing, not written down).
        success: the product of the trial's action outcomes, what P* estimates (eq. 6.8-6.14):
            the grasp's graded outcome when every later action succeeded, 0 when one failed.
        wall_s: the trial's wall time [s].
        steps: ``name status`` of every step that ran, in order.
    """

    model_config = ConfigDict(extra="forbid")

    mode: str
    experiment: int
    trial: int
    instantiation: str | None = None
    parameters: dict[str, float] = {}
    grasp: str | None = None
    estimates: dict[str, float] = {}
    context: list[float] | None = None
    initial_moment_residual_nm: float | None = None
    final_force_residual: float | None = None
    final_moment_residual_nm: float | None = None
    angle_deg: float | None = None
    states: list[str] = []
    grasped: bool = False
    outcome: float = 0.0
    physics_fault: bool = False
    roll_xy_m: tuple[float, float] | None = None
    shown: str | None = None
    success: float | None = None
    wall_s: float = 0.0
    steps: list[str] = []


class LrgResults(BaseModel):
    """``lrg_learning.json``: the run's settings and every record so far."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    seed: int
    experiments: int
    trials: int
    contacts: int = 3
    grade: Literal["initial", "final"] = "initial"
    schema_name: str | None = None   # None: the schema of ``contacts`` (S_lrg, S_lrg2)
    curiosity_k: int = 3             # eq. 8.1's look-back [trials], for mode curiosity
    present: str = "towel_roll:standing"  # what trial t shows: entry t mod n (cbl.experiments.presentation)
    reach: str | None = None         # the reach template a sweep runs (None: the schema's first)
    records: list[LrgRecord] = []

    def of(self, mode: str) -> list[LrgRecord]:
        return [r for r in self.records if r.mode == mode]


def _measured(process: RobotProcess, mode: str, experiment: int, trial: int, **fields) -> LrgRecord:
    m = process.measures.get((experiment, trial))
    return LrgRecord(mode=mode, experiment=experiment, trial=trial,
                     initial_moment_residual_nm=m.initial_moment_residual_nm if m else None,
                     final_force_residual=m.final_force_residual if m else None,
                     final_moment_residual_nm=m.final_moment_residual_nm if m else None,
                     angle_deg=m.angle_deg if m else None, roll_xy_m=m.roll_xy_m if m else None,
                     shown=m.shown if m else None,
                     steps=[f"{s['name']} {s['status']}" for s in m.steps] if m else [], **fields)


def _save(out: Path, results: LrgResults) -> None:
    results.records.sort(key=lambda r: (MODES.index(r.mode) if r.mode in MODES else len(MODES), r.experiment, r.trial))
    write_atomic(out / RESULTS_FILE, results.model_dump_json(indent=1) + "\n")


def load_results(out: Path) -> LrgResults:
    """The records of a run folder's ``lrg_learning.json``."""
    return LrgResults.model_validate_json((Path(out) / RESULTS_FILE).read_text(encoding="utf-8"))


def gather(out: Path) -> LrgResults:
    """The records of a run folder with those its learning experiments wrote since
    ``lrg_learning.json`` was last rewritten (a run stopped while experiments were under way)."""
    results = load_results(out)
    _merge(results, _folder_records(Path(out)))
    return results


class LrgItem(NamedTuple):
    """One work item: a learning experiment of ``trials`` trials (``mode`` schema, random, flat),
    or one sweep trial (``mode`` sweep, ``experiment`` the cell, ``trial`` its repeat)."""

    mode: str
    experiment: int
    trial: int = 0
    trials: int = 0
    theta: float | None = None
    kappa: float | None = None
    reach: str | None = None   # a sweep trial's reach template (None: the schema's first)


class _ExperimentRecords(BaseModel):
    """``MODE/expK/lrg_records.json``: the records of one learning experiment so far."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    records: list[LrgRecord] = []
    flat: FlatSnapshot | None = None   # the flat learner after the last record (mode flat)


@dataclass(frozen=True)
class LrgTrials(Trials):
    """Experiment 7.3's work items for the parallel runner (:mod:`cbl.experiments.backend`).

    Attributes:
        schema_json: the action schema (:class:`AbstractSchema` as JSON: hashable and picklable).
        make_runner: builds the :class:`Runner` of a process (module-level, so it pickles).
        out: the run folder; a learning experiment keeps its experience and records under
            ``out/MODE/expK``.
        seed: the series' seed (the learners are seeded from it and their experiment).
        grade: what grades the grasp (:class:`RobotProcess`).
        say: print each trial's line on stderr as it ends (workers share the terminal).
        curiosity_k: eq. 8.1's look-back [trials] for mode curiosity.
    """

    kind: ClassVar[str] = "lrg-learning"
    result_type: ClassVar[type] = list[LrgRecord]
    schema_json: str
    make_runner: Callable[[], Runner]
    out: str
    seed: int
    grade: Grade = "initial"
    say: bool = False
    curiosity_k: int = 3

    def setup(self) -> AbstractSchema:
        return AbstractSchema.model_validate_json(self.schema_json)

    def run(self, item: WorkItem[LrgItem], schema: AbstractSchema) -> list[LrgRecord]:
        p = item.params
        process = RobotProcess(schema, self.make_runner(), self.grade)
        progress = (lambda line: print(line, file=sys.stderr, flush=True)) if self.say else (lambda _: None)
        try:
            if p.mode == "sweep":
                return [_sweep_trial(schema, process, p)]
            return _experiment(schema, process, p, Path(self.out), self.seed, progress, self.curiosity_k)
        finally:
            process.close()

    def describe(self, item, result: list[LrgRecord]) -> str:
        return _line(result[-1]) if result else f"{item.id}: no trials"


def _results(out: Path, seed: int, experiments: int, trials: int, contacts: int, grade: str,
             resume: bool, schema_name: str | None = None, curiosity_k: int = 3,
             present: str = "towel_roll:standing", reach: str | None = None) -> LrgResults:
    """The folder's results so far (with every learning experiment's own records merged), or
    new ones; a folder made with other settings is refused."""
    if not (out / RESULTS_FILE).exists():
        return LrgResults(seed=seed, experiments=experiments, trials=trials, contacts=contacts, grade=grade,
                          schema_name=schema_name, curiosity_k=curiosity_k, present=present, reach=reach)
    results = load_results(out)
    if not resume:
        raise UsageError(f"{out} holds results ({len(results.records)} trials): --resume continues them, "
                         f"or choose another --out")
    stored = {"seed": results.seed, "contacts": results.contacts, "grade": results.grade,
              "schema": results.schema_name, "curiosity look-back": results.curiosity_k,
              "presentation": results.present, "reach": results.reach}
    asked = {"seed": seed, "contacts": contacts, "grade": grade, "schema": schema_name,
             "curiosity look-back": curiosity_k, "presentation": present, "reach": reach}
    diff = [f"{k} {stored[k]} there, {asked[k]} here" for k in stored if stored[k] != asked[k]]
    if diff:
        raise UsageError(f"{out}: cannot resume: it was made with other settings ({'; '.join(diff)})")
    _merge(results, _folder_records(out))
    results.experiments, results.trials = max(results.experiments, experiments), max(results.trials, trials)
    return results


def experiment_records(folder: Path) -> list[LrgRecord]:
    """The records a learning experiment's folder (``MODE/expK``) holds so far."""
    return _ExperimentRecords.model_validate_json((Path(folder) / RECORDS_FILE).read_text(encoding="utf-8")).records


def _folder_records(out: Path) -> list[LrgRecord]:
    return [r for f in sorted(out.glob("*/exp*/" + RECORDS_FILE)) for r in experiment_records(f.parent)]


def _merge(results: LrgResults, records: Sequence[LrgRecord]) -> None:
    have = {(r.mode, r.experiment, r.trial): k for k, r in enumerate(results.records)}
    for r in records:
        k = have.get((r.mode, r.experiment, r.trial))
        if k is None:
            have[(r.mode, r.experiment, r.trial)] = len(results.records)
            results.records.append(r)
        else:
            results.records[k] = r


def _silent(_: str) -> None:
    pass


def _run_items(trials: LrgTrials, items: list[WorkItem], results: LrgResults, out: Path, backend: Backend | None,
               progress: Callable[[str], None]) -> LrgResults:
    try:
        for _, records in (backend or InProcess()).map(trials, items):
            _merge(results, records)
            _save(out, results)
            if not trials.say:
                for r in records:
                    progress(_line(r))
    finally:
        _merge(results, _folder_records(out))   # what a stopped experiment recorded
        _save(out, results)
    return results


def run_learning(schema: AbstractSchema, make_runner: Callable[[], Runner], out: Path, *, experiments: int,
                 trials: int, seed: int, modes: Sequence[str] = ("schema",), contacts: int = 3,
                 grade: Grade = "initial", resume: bool = False, backend: Backend | None = None,
                 progress: Callable[[str], None] = _silent, schema_name: str | None = None,
                 curiosity_k: int = 3, present: str = "towel_roll:standing") -> LrgResults:
    """``experiments`` x ``trials`` of each mode, one work item per (mode, experiment), run by
    ``backend`` (default: in this process); each experiment's learner starts afresh (seeded
    from seed and the experiment), its experience and records in ``out/MODE/expK``.

    With ``resume`` a folder with results continues: a schema or random learner resumes from its
    experience file, a flat learner from the snapshot stored with its records (both give the same
    results as a run never stopped); finished experiments are not run again. ``contacts`` (2 or 3: which schema ``schema`` is) is stored with the results.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    bad = [m for m in modes if m not in LEARNING_MODES]
    if bad:
        raise UsageError(f"no learning mode {', '.join(bad)}; there are {', '.join(LEARNING_MODES)}")
    results = _results(out, seed, experiments, trials, contacts, grade, resume, schema_name, curiosity_k, present)
    _save(out, results)   # the settings, before any trial: a run stopped early can be gathered
    counts: dict[tuple[str, int], int] = {}
    for r in results.records:
        counts[(r.mode, r.experiment)] = counts.get((r.mode, r.experiment), 0) + 1
    # experiment-major, so that a run stopped early has as many experiments of each mode as it could
    items = [WorkItem(f"{mode}-{e}", seed, LrgItem(mode, e, trials=trials)) for e in range(experiments)
             for mode in modes if counts.get((mode, e), 0) < trials]
    # each trial's line is printed where it runs (an experiment's trials end long before it does)
    lrg = LrgTrials(schema.model_dump_json(), make_runner, str(out), seed, grade, say=progress is not _silent,
                    curiosity_k=curiosity_k)
    return _run_items(lrg, items, results, out, backend, progress)


def grasp_class(schema: AbstractSchema) -> str:
    """The class whose action is the grasp: the graded one, or ``grasp`` in a schema that grades
    none (S_lrght2, whose success is the lift)."""
    return next(iter(schema.graded), GRASP)


def _experiment(schema: AbstractSchema, process: RobotProcess, p: LrgItem, out: Path, seed: int,
                progress: Callable[[str], None], curiosity_k: int = 3) -> list[LrgRecord]:
    """One learning experiment's trials in order, each recorded in ``out/MODE/expK`` as it ends."""
    folder = out / p.mode / f"exp{p.experiment}"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / RECORDS_FILE
    kept = _ExperimentRecords.model_validate_json(path.read_text(encoding="utf-8")) \
        if path.exists() else _ExperimentRecords()
    if p.mode == "flat":
        _flat(schema, process, kept, path, p.experiment, p.trials, seed, progress)
        return kept.records
    done = {r.trial for r in kept.records}

    def keep(r: LrgRecord) -> None:
        kept.records.append(r)
        write_atomic(path, kept.model_dump_json(indent=1) + "\n")
        progress(_line(r))

    config = LearnerConfig(seed=seed, experiment=p.experiment, explore=EXPLORE_OF_MODE[p.mode], curiosity_k=curiosity_k)
    graded = grasp_class(schema)
    several = len(schema.instantiations[graded]) > 1
    learner = SchemaLearner.resume(folder, schema, config) if (folder / "learner.json").exists() \
        else SchemaLearner(schema, config, folder)
    while len(learner.records) < p.trials:
        rec = learner.run_trial(process)
        if rec.trial in done:
            continue
        context = None if rec.context is None else tuple(rec.context)
        keep(trial_record(schema, process, p.mode, p.experiment, rec,
                          estimates=learner.best_by_key(context, graded) if several else {}))
    return kept.records


def trial_record(schema: AbstractSchema, process: RobotProcess, mode: str, experiment: int, rec,
                 estimates: dict[str, float] | None = None) -> LrgRecord:
    """The :class:`LrgRecord` of a learner's trial ``rec`` (a :class:`TrialRecord`) on ``process``:
    its reach and grasp, what the process measured, and its success (the product of its actions'
    outcomes when it reached the absorbing state, None after a physics fault)."""
    graded = grasp_class(schema)
    reach = next((a for a in rec.actions if a.cls == REACH), None)
    grasp = next((a for a in rec.actions if a.cls == graded), None)
    return _measured(process, mode, experiment, rec.trial, instantiation=reach.key if reach else None,
                     parameters=reach.parameters if reach else {}, grasp=grasp.key if grasp else None,
                     estimates=estimates or {}, context=rec.context, states=rec.states,
                     grasped=bool(int(rec.states[-1], 2) >> schema.classes.index(graded) & 1) and rec.physics_fault is None,
                     outcome=grasp.outcome if grasp else 0.0,
                     success=None if rec.physics_fault is not None else
                     float(np.prod([a.outcome for a in rec.actions])) if rec.reached_absorbing else 0.0,
                     physics_fault=rec.physics_fault is not None, wall_s=rec.wall_s)


def _flat(schema, process, kept: _ExperimentRecords, path: Path, e: int, trials: int, seed: int,
          progress: Callable[[str], None]) -> None:
    """The flat learner's episodes for experiment ``e``, each record written to ``path`` with the
    learner's snapshot after it (one atomic write), so that a stopped experiment goes on from its
    last record. Records without a matching snapshot (an older file) are run again."""
    config = FlatConfig(seed=seed, experiment=e)
    if kept.flat is not None and kept.flat.episodes == len(kept.records):
        learner = FlatSarsaLearner.resume(schema, config, kept.flat)
    else:
        learner = FlatSarsaLearner(schema, config)
        kept.records, kept.flat = [], None
    grasp_bit = 1 << schema.classes.index(grasp_class(schema))
    while learner.done < trials:
        t0 = time.perf_counter()
        ep = learner.run_episode(process)
        reach = next((a for a in ep.actions if a.cls == REACH), None)
        r = _measured(process, "flat", e, learner.done - 1, instantiation=reach.key if reach else None,
                      parameters=reach.parameters(schema.template(REACH, reach.key)) if reach else {},
                      states=[schema.bits(s) for s in ep.states], grasped=bool(ep.states[-1] & grasp_bit),
                      outcome=ep.outcome, physics_fault=ep.fault, wall_s=time.perf_counter() - t0)
        kept.records.append(r)
        kept.flat = learner.snapshot()
        write_atomic(path, kept.model_dump_json(indent=1) + "\n")
        progress(_line(r))


SWEPT = ("theta", "kappa")  # the reach parameters a sweep item carries


def sweep_reach(schema: AbstractSchema, key: str | None = None) -> Instantiation:
    """The reach template a sweep runs: ``key``, or the schema's first reach. Its parameters
    must be among :data:`SWEPT`."""
    reaches = schema.instantiations[REACH]
    template = reaches[0] if key is None else next((t for t in reaches if t.key == key), None)
    if template is None:
        raise UsageError(f"the schema has no reach {key!r}; its reaches are {', '.join(t.key for t in reaches)}")
    if odd := [q.name for q in template.parameters if q.name not in SWEPT]:
        raise UsageError(f"reach {template.key}: a sweep sets {' and '.join(SWEPT)}, not {', '.join(odd)}")
    return template


def sweep_point(template: Instantiation, values: Sequence[float]) -> tuple[float | None, float | None]:
    """(theta, kappa) of one point given as ``template``'s parameter values in order (None for
    a parameter it does not have), each checked against its range."""
    names = [q.name for q in template.parameters]
    if len(values) != len(names):
        raise UsageError(f"reach {template.key} has {len(names)} parameter(s) ({' '.join(n.upper() for n in names)}): "
                         f"--at {' '.join(f'{v:g}' for v in values)} gives {len(values)}")
    for q, v in zip(template.parameters, values):
        if not q.low - 1e-9 <= v <= q.high + 1e-9:
            raise UsageError(f"reach {template.key}: {q.name} {v:g} is outside [{q.low:g}, {q.high:g}]")
    by = dict(zip(names, (float(v) for v in values)))
    return by.get("theta"), by.get("kappa")


def sweep_grid(template: Instantiation, n_theta: int, n_kappa: int) -> list[tuple[float | None, float | None]]:
    """(theta, kappa) over an even grid of the reach's ranges, theta-major (None for a parameter
    the reach does not have: a position-only reach sweeps kappa alone)."""
    axes = {q.name: np.linspace(q.low, q.high, n) for q, n in
            ((q, n_theta if q.name == "theta" else n_kappa) for q in template.parameters)}
    thetas = axes.get("theta", [None])
    kappas = axes.get("kappa", [None])
    return [(None if t is None else float(t), None if k is None else float(k)) for t in thetas for k in kappas]


def run_sweep(schema: AbstractSchema, make_runner: Callable[[], Runner], out: Path, *, n_theta: int, n_kappa: int,
              per_cell: int, seed: int, cells: Sequence[int] | None = None, contacts: int = 3,
              points: Sequence[Sequence[float]] | None = None, reach: str | None = None,
              grade: Grade = "initial", resume: bool = False, backend: Backend | None = None,
              progress: Callable[[str], None] = _silent, present: str = "towel_roll:standing") -> LrgResults:
    """The floor: every grid cell's reach (or only the cells numbered in ``cells``, theta-major
    from 0, in that order), then the grasp, ``per_cell`` times; no learning. A cell trial is
    "experiment" cell index, "trial" its repeat; the roll's jitter is seeded from them. Each
    trial is a work item for ``backend``: every cell's first repeat is queued before any
    second one, so a stopped sweep has covered the grid as evenly as it could. With ``points``
    (each the reach's parameter values in order: theta, kappa for the position-and-orientation
    reaches, kappa for the position-only one) those are the cells instead of the grid: the
    re-runs of chosen instantiations (section 7.4's check of the estimates). ``reach`` names
    the reach template (default the schema's first)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    template = sweep_reach(schema, reach)
    grid = [sweep_point(template, p) for p in points] if points else sweep_grid(template, n_theta, n_kappa)
    results = _results(out, seed, len(grid), per_cell, contacts, grade, resume, present=present, reach=reach)
    _save(out, results)
    done = {(r.mode, r.experiment, r.trial) for r in results.records}
    if cells is not None and (bad := [c for c in cells if not 0 <= c < len(grid)]):
        raise UsageError(f"--cells {' '.join(map(str, bad))}: the sweep has cells 0-{len(grid) - 1}")
    order = list(range(len(grid)) if cells is None else cells)
    items = [WorkItem(f"sweep-{cell}-{rep}", seed, LrgItem("sweep", cell, rep, theta=grid[cell][0], kappa=grid[cell][1],
                                                           reach=reach))
             for rep in range(per_cell) for cell in order if ("sweep", cell, rep) not in done]
    lrg = LrgTrials(schema.model_dump_json(), make_runner, str(out), seed, grade)
    return _run_items(lrg, items, results, out, backend, progress)


def _sweep_trial(schema: AbstractSchema, process: RobotProcess, p: LrgItem) -> LrgRecord:
    """One sweep trial: the schema's chain with the reach at (theta, kappa), no learning."""
    reach = sweep_reach(schema, p.reach)
    at = {"theta": p.theta, "kappa": p.kappa}
    chain = [(cls, reach if cls == REACH else schema.instantiations[cls][0])
             for cls in (schema.policy[schema.bits(s)] for s in schema.chain() if not schema.is_absorbing(s))]
    t0 = time.perf_counter()
    state, fault, outcome = process.start(p.experiment, p.trial).state, False, 0.0
    states = [schema.bits(state)]
    res = None
    for cls, template in chain:
        # the reach at the cell; any other action's parameters at their ranges' middles
        values = tuple(at[q.name] for q in template.parameters) if template.key == reach.key else \
            tuple((q.low + q.high) / 2 for q in template.parameters)
        res = process.execute(Action(cls, template.key, values))
        states.append(schema.bits(res.state))
        if res.fault is not None:
            fault = True
            break
        if cls in schema.graded and res.error is not None:
            outcome = graded_outcome(res.error, schema.graded[cls])
        elif cls == grasp_class(schema) and not schema.graded:   # an ungraded grasp succeeds 1 by T' (S_lrght2)
            outcome = float(bool(res.state & (1 << schema.classes.index(cls))))
        if not res.state & (1 << schema.classes.index(cls)):
            break
    absorbed = res is not None and schema.is_absorbing(res.state) and not fault
    return _measured(process, "sweep", p.experiment, p.trial, instantiation=reach.key,
                     parameters={q.name: at[q.name] for q in reach.parameters}, states=states,
                     grasped=absorbed, outcome=outcome, success=None if fault else outcome if absorbed else 0.0,
                     physics_fault=fault, wall_s=time.perf_counter() - t0)


def _line(r: LrgRecord) -> str:
    p = " ".join(f"{k} {v:.3f}" for k, v in r.parameters.items())
    imr = "-" if r.initial_moment_residual_nm is None else f"{r.initial_moment_residual_nm:.4g}"
    ang = "-" if r.angle_deg is None else f"{r.angle_deg:.1f}"
    grasp = (f" grasp {r.grasp}; best estimated " + ", ".join(f"{k} {v:.2f}" for k, v in r.estimates.items())
             if r.estimates else "")
    return (f"{r.mode} exp {r.experiment} trial {r.trial + 1}: {p} states {' '.join(r.states)} initial moment "
            f"residual {imr} N m angle {ang} deg outcome {r.outcome:.3f}{grasp}"
            f"{' PHYSICS FAULT' if r.physics_fault else ''} ({r.wall_s:.0f} s)")


# ---- figures and summaries --------------------------------------------------------------------

def by_trial(records: Sequence[LrgRecord], field: str, trials: int) -> list[list[float]]:
    """Per trial index, the finite values of ``field`` over experiments (physics faults left out)."""
    out: list[list[float]] = [[] for _ in range(trials)]
    for r in records:
        v = getattr(r, field)
        if not r.physics_fault and v is not None and math.isfinite(v) and r.trial < trials:
            out[r.trial].append(float(v))
    return out


def sweep_cells(records: Sequence[LrgRecord]) -> list[dict]:
    """Per sweep cell: theta, kappa, trials, grasped, median initial moment residual (None: no value)."""
    cells: dict[int, list[LrgRecord]] = {}
    for r in records:
        cells.setdefault(r.experiment, []).append(r)
    rows = []
    for cell, rs in sorted(cells.items()):
        vals = [r.initial_moment_residual_nm for r in rs if r.initial_moment_residual_nm is not None and not r.physics_fault]
        rows.append({"cell": cell, "theta": rs[0].parameters.get("theta"), "kappa": rs[0].parameters.get("kappa"),
                     "trials": len(rs), "grasped": sum(r.grasped for r in rs),
                     "faults": sum(r.physics_fault for r in rs),
                     "median_initial_moment_residual_nm": float(np.median(vals)) if vals else None,
                     "mean_angle_deg": float(np.mean([r.angle_deg for r in rs if r.angle_deg is not None]))
                     if any(r.angle_deg is not None for r in rs) else None})
    return rows


def cell_text(cell: dict, digits: int = 3) -> str:
    """"theta T rad kappa K" of a sweep cell, kappa alone for a position-only reach."""
    theta = "" if cell["theta"] is None else f"theta {cell['theta']:.{digits}f} rad "
    return f"{theta}kappa {cell['kappa']:.2f}"


def best_cells(sweep: LrgResults) -> list[tuple[str, dict]]:
    """The sweep's best cell (lowest median initial moment residual) and, when its grasps held in
    fewer than half its trials, the best cell whose grasps held in at least half, each with a name."""
    rows = [r for r in sweep_cells(sweep.of("sweep")) if r["median_initial_moment_residual_nm"] is not None]
    if not rows:
        return []
    best = min(rows, key=lambda r: r["median_initial_moment_residual_nm"])
    out = [("the sweep's best cell", best)]
    holding = [r for r in rows if 2 * r["grasped"] >= r["trials"]]
    if holding and best not in holding:
        out.append(("the best cell whose grasps held in at least half its trials",
                    min(holding, key=lambda r: r["median_initial_moment_residual_nm"])))
    return out


def draw_figures(results: LrgResults, out: Path, sweep: LrgResults | None = None) -> list[Path]:
    """Fig. 7.3 (median initial moment residual by trial) and Fig. 7.4 (mean angle of the contacts'
    plane to the major axis by trial, one standard deviation) per mode present, with the best
    cells of ``sweep`` as horizontal lines in Fig. 7.3; the sweep's cell medians as a heat map when
    the run has a sweep. Returns the files written."""
    import matplotlib  # matplotlib is imported where a figure is drawn: its import cost
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    modes = [m for m in LEARNING_MODES if results.of(m)]
    if modes:
        trials = results.trials
        fig, ax = plt.subplots(figsize=(6, 3.6))
        for mode in modes:
            per = by_trial(results.of(mode), "initial_moment_residual_nm", trials)
            xs = [i + 1 for i, v in enumerate(per) if v]
            ax.plot(xs, [float(np.median(per[i - 1])) for i in xs], marker="o", ms=3, label=mode)
        for (which, cell), style in zip(best_cells(sweep) if sweep is not None else [], ("--", ":")):
            ax.axhline(cell["median_initial_moment_residual_nm"], color="grey", ls=style, lw=1,
                       label=f"sweep, {cell_text(cell, 2)}"
                             f"{' (held)' if 2 * cell['grasped'] >= cell['trials'] else ''}")
        ax.set_yscale("log")
        ax.set_xlabel("trial")
        ax.set_ylabel("median initial moment residual [N m]")
        ax.set_title("Fig. 7.3: initial moment residual by trial")
        ax.legend()
        written.append(write_fig(fig, out / "fig_7_3.png"))
        fig, ax = plt.subplots(figsize=(6, 3.6))
        for mode in modes:
            per = by_trial(results.of(mode), "angle_deg", trials)
            xs = [i + 1 for i, v in enumerate(per) if v]
            mean = np.array([np.mean(per[i - 1]) for i in xs])
            sd = np.array([np.std(per[i - 1]) for i in xs])
            ax.errorbar(xs, mean, yerr=sd, marker="o", ms=3, capsize=2, label=mode)
        ax.set_xlabel("trial")
        ax.set_ylabel(("contacts' plane" if results.contacts == 3 else "line r1-r23") + " to major axis [deg]")
        ax.set_title("Fig. 7.4: orientation by trial (mean, 1 sd)")
        ax.legend()
        written.append(write_fig(fig, out / "fig_7_4.png"))
    if (fig8 := draw_exploration(results, out)) is not None:
        written.append(fig8)
    rows = sweep_cells(results.of("sweep"))
    if rows:
        thetas = sorted({r["theta"] for r in rows})
        kappas = sorted({r["kappa"] for r in rows})
        grid = np.full((len(kappas), len(thetas)), np.nan)
        for r in rows:
            if r["median_initial_moment_residual_nm"] is not None:
                grid[kappas.index(r["kappa"]), thetas.index(r["theta"])] = r["median_initial_moment_residual_nm"]
        fig, ax = plt.subplots(figsize=(6, 3.6))
        im = ax.imshow(np.log10(grid), origin="lower", aspect="auto",
                       extent=(thetas[0], thetas[-1], kappas[0], kappas[-1]) if len(thetas) > 1 and len(kappas) > 1 else None)
        fig.colorbar(im, ax=ax, label="log10 median initial moment residual [N m]")
        ax.set_xlabel("theta [rad]")
        ax.set_ylabel("kappa")
        ax.set_title("floor sweep (no learning)")
        written.append(write_fig(fig, out / "sweep.png"))
    return written


def trial_values(records: Sequence[LrgRecord], first: int, last: int,
                 field: str = "initial_moment_residual_nm") -> list[float]:
    """The finite values of ``field`` (a record field, or ``theta``) in trials ``first``-``last``
    (1-based), physics faults left out."""
    out = []
    for r in records:
        v = r.parameters.get("theta") if field == "theta" else getattr(r, field)
        if not r.physics_fault and first <= r.trial + 1 <= last and v is not None and math.isfinite(v):
            out.append(float(v))
    return out


def summary(results: LrgResults) -> str:
    """Text: per mode, the median initial moment residual of trials 1-3 and of the last ten trials,
    the grasps and faults, and per experiment its last ten trials; for the sweep, the best cell."""
    lines = []
    for mode in LEARNING_MODES:
        rs = [r for r in results.of(mode) if not r.physics_fault]
        if not rs:
            continue
        first = trial_values(rs, 1, 3)
        late0 = max(0, results.trials - 10)
        late, theta_late = (trial_values(rs, late0 + 1, results.trials, f) for f in ("initial_moment_residual_nm", "theta"))
        med = lambda v: f"{np.median(v):.4g}" if v else "-"  # noqa: E731
        lines.append(f"{mode}: {len(rs)} trials, {sum(r.grasped for r in rs)} grasped, "
                     f"{sum(r.physics_fault for r in results.of(mode))} physics faults; median initial moment "
                     f"residual trials 1-3 {med(first)} N m (n={len(first)}), trials {late0 + 1}-{results.trials} "
                     f"{med(late)} N m (n={len(late)}); median theta there {med(theta_late)} rad")
        for e in sorted({r.experiment for r in rs}):
            mine = [r for r in rs if r.experiment == e]
            late_e, theta_e = (trial_values(mine, late0 + 1, results.trials, f)
                               for f in ("initial_moment_residual_nm", "theta"))
            lines.append(f"  exp {e}: {len(mine)} trials, {sum(r.grasped for r in mine)} grasped; trials "
                         f"{late0 + 1}-{results.trials} median {med(late_e)} N m (n={len(late_e)}), "
                         f"median theta {med(theta_e)} rad")
        lines += presentation_summary(rs)
    if text := exploration_summary(results):
        lines.append(text)
    if results.of("sweep"):
        cells = sweep_cells(results.of("sweep"))
        lines.append(f"sweep: {len(cells)} cells, {sum(c['trials'] for c in cells)} trials, "
                     f"{sum(c['grasped'] for c in cells)} grasped, {sum(c['faults'] for c in cells)} physics faults")
        for _, best in best_cells(results)[:1]:
            lines.append(f"sweep best cell: {cell_text(best)}: median initial "
                         f"moment residual {best['median_initial_moment_residual_nm']:.4g} N m")
    return "\n".join(lines)


def presentation_summary(records: list[LrgRecord], last: int = 10) -> list[str]:
    """Lines per presentation of a run that shows more than one (``--present``): its trials, the
    grasps that held, the trials that succeeded (success > 0: every action did, the lift too
    where the schema has one) and the mean success, over all its trials and over its last
    ``last`` trial indices (late in the run). Empty for a run of one presentation.

    >>> r = lambda t, shown, ok: LrgRecord(mode="schema", experiment=0, trial=t, instantiation="i", parameters={}, grasp=None,
    ...     estimates={}, context=[], initial_moment_residual_nm=None, final_force_residual=None, final_moment_residual_nm=None,
    ...     angle_deg=None, states=[], grasped=ok, outcome=float(ok), physics_fault=False, roll_xy_m=[0.0, 0.0],
    ...     shown=shown, success=float(ok), wall_s=1.0, steps=[])
    >>> print("\\n".join(presentation_summary([r(0, "box:lying", True), r(1, "roll:standing", False), r(2, "box:lying", False)], last=1)))
      box:lying: 2 trials, 1 grasped, 1 succeeded, mean success 0.500; its last 1: 0 succeeded, mean 0.000
      roll:standing: 1 trials, 0 grasped, 0 succeeded, mean success 0.000; its last 1: 0 succeeded, mean 0.000
    """
    first: dict[str, int] = {}
    for r in sorted(records, key=lambda r: r.trial):
        if r.shown is not None:
            first.setdefault(r.shown, r.trial)
    if len(first) < 2:
        return []
    lines = []
    for shown in sorted(first, key=first.get):
        mine = [r for r in records if r.shown == shown]
        indices = sorted({r.trial for r in mine})[-last:]
        tail = [r for r in mine if r.trial >= indices[0]]
        lines.append(f"  {shown}: {len(mine)} trials, {sum(r.grasped for r in mine)} grasped, "
                     f"{sum(r.success > 0 for r in mine)} succeeded, mean success "
                     f"{sum(r.success for r in mine) / len(mine):.3f}; its last {len(indices)}: "
                     f"{sum(r.success > 0 for r in tail)} succeeded, mean {sum(r.success for r in tail) / len(tail):.3f}")
    return lines


def acceptance(results: LrgResults, sweep: LrgResults, mode: str = "schema") -> str:
    """Section 7.3's acceptance of ``mode``'s trials against the sweep's best cell, as text: the
    median initial moment residual of trials 17-26 over the experiments (at most 1.5 x the best
    cell's), that of trials 1-3 (at least 3 x that of 17-26), and the median chosen theta of
    trials 17-26 (within 0.2 rad of the best cell's). A figure without trials says so. When the
    best cell's grasps held in fewer than half its trials (a low residual from which the grasp does
    not hold), the same figures follow against the best cell whose grasps held in at least half."""
    cells = best_cells(sweep)
    if not cells:
        return "acceptance: the sweep has no initial moment residual yet"
    return "\n".join(line for which, cell in cells for line in _acceptance_against(results, mode, cell, which))


def _acceptance_against(results: LrgResults, mode: str, best: dict, which: str) -> list[str]:
    floor = best["median_initial_moment_residual_nm"]
    rs = [r for r in results.of(mode) if not r.physics_fault]
    early, late, theta = trial_values(rs, 1, 3), trial_values(rs, 17, 26), trial_values(rs, 17, 26, "theta")
    lines = [f"acceptance of {mode} ({len({r.experiment for r in rs})} experiments) against {which} "
             f"theta {best['theta']:.3f} rad kappa {best['kappa']:.2f}, {floor:.4g} N m "
             f"(held {best['grasped']} of {best['trials']}):"]
    if late:
        m = float(np.median(late))
        lines.append(f"  trials 17-26: median {m:.4g} N m (n={len(late)}), {m / floor:.2f} x the best cell "
                     f"({'within' if m <= 1.5 * floor else 'over'} 1.5 x)")
        if early:
            e = float(np.median(early))
            lines.append(f"  trials 1-3: median {e:.4g} N m (n={len(early)}), {e / m:.2f} x trials 17-26 "
                         f"({'at least' if e >= 3 * m else 'under'} 3 x)")
        t = float(np.median(theta)) if theta else float("nan")
        lines.append(f"  trials 17-26: median theta {t:.3f} rad, {abs(t - best['theta']):.3f} rad from the best cell's "
                     f"({'within' if abs(t - best['theta']) <= 0.2 else 'over'} 0.2 rad)")
    else:
        lines.append(f"  no trial 17-26 with an initial moment residual yet (trials 1-3: "
                     f"{f'median {np.median(early):.4g} N m, n={len(early)}' if early else 'none'})")
    return lines


WINDOW = 3   # trials pooled when a run's level is read from its median by trial


def first_trial_at(records: Sequence[LrgRecord], level: float, trials: int) -> int | None:
    """The first trial t (1-based) at which the median initial moment residual of trials
    t-2..t, pooled over the experiments, is at most ``level``; None if no window reaches it."""
    per = by_trial([r for r in records if r.initial_moment_residual_nm is not None], "initial_moment_residual_nm",
                   trials)
    for t in range(WINDOW, trials + 1):
        pooled = [v for vs in per[t - WINDOW:t] for v in vs]
        if pooled and float(np.median(pooled)) <= level:
            return t
    return None


def learning_curve(results: LrgResults) -> str:
    """Where the schema learner levels off, and how the baselines compare (section 7.3).

    The level is the median initial moment residual of the schema learner's trials 17-26. The
    schema learner levels off at the first trial whose 3-trial window (pooled over experiments)
    is within 1.5 x of it; each baseline is judged by the first trial whose window reaches the
    level itself (the issue's "needs at least three times as many trials"), and its trials 17-26
    against the learner's by a one-sided Mann-Whitney U test (scipy): a small p says the
    baseline's residuals are larger."""
    learner = [r for r in results.of("schema") if not r.physics_fault]
    late = trial_values(learner, 17, 26)
    if not late:
        return "learning curve: the schema learner has no trial 17-26 with an initial moment residual yet"
    level = float(np.median(late))
    t = first_trial_at(learner, 1.5 * level, results.trials)
    lines = [f"learning curve: schema trials 17-26 median {level:.4g} N m; the {WINDOW}-trial window first within "
             f"1.5 x of it at trial {t if t is not None else '- (never)'}"]
    reached = first_trial_at(learner, level, results.trials)
    for mode in ("random", "flat"):
        rs = [r for r in results.of(mode) if not r.physics_fault]
        if not rs:
            continue
        b = first_trial_at(rs, level, results.trials)
        when = f"at trial {b}" if b is not None else f"never within {results.trials} trials"
        ratio = f", {b / reached:.1f} x the schema learner's {reached}" if b is not None and reached else ""
        base_late = trial_values(rs, 17, 26)
        line = f"  {mode}: reaches the schema learner's level {when}{ratio}"
        if base_late:
            from scipy.stats import mannwhitneyu  # scipy is imported where a test is run: its import cost

            u = mannwhitneyu(base_late, late, alternative="greater")
            line += (f"; trials 17-26 median {np.median(base_late):.4g} N m (n={len(base_late)}), "
                     f"{np.median(base_late) / level:.1f} x the learner's; Mann-Whitney U {u.statistic:.0f}, "
                     f"one-sided p {u.pvalue:.2g}")
        lines.append(line)
    return "\n".join(lines)


def records_table(results: LrgResults) -> str:
    """Every record as a Markdown table row: mode, experiment, trial, theta, kappa, states, how
    the grasp's close and slide ended (or the reach's last step, when no grasp ran), the initial and final moment residuals, the opposition's
    angle to the axis, the outcome, wall seconds."""
    head = ("| mode | exp | trial | theta [rad] | kappa | states | close, slide | initial moment residual "
            "[N m] | final moment residual [N m] | opposition to axis [deg] | outcome | wall [s] |")
    rows = [head, "|" + " --- |" * 12]
    num = lambda v, f: "-" if v is None else format(v, f)  # noqa: E731
    for r in results.records:
        close = next((k for k, s in enumerate(r.steps) if s.startswith("opposed")), None)
        ended = ", ".join(s.split(" ", 1)[-1] for s in r.steps[close:]) if close is not None else \
            "reach " + r.steps[-1].split(" ", 1)[-1] if r.steps else "-"
        rows.append(f"| {r.mode} | {r.experiment} | {r.trial + 1} | {num(r.parameters.get('theta'), '.3g')} | "
                    f"{num(r.parameters.get('kappa'), '.3g')} | {' '.join(r.states)} | {ended} | "
                    f"{num(r.initial_moment_residual_nm, '.4g')} | {num(r.final_moment_residual_nm, '.4g')} | "
                    f"{num(r.angle_deg, '.1f')} | {r.outcome:.3f} | {r.wall_s:.0f} |")
    return "\n".join(rows)
