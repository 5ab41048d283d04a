"""Section 7.5's test phase: every test object of the plan shown ``per_object`` times with the
training experience and as many times without it.

With experience, the learner the training run left (``TRAINING/learner.json`` and its
experience, read once per process and never changed) runs its greedy policy
(:meth:`SchemaLearner.run_greedy`): it interpolates an instantiation from the training objects
near the test object's context. Without experience, a learner with none runs the same way: every
estimate is the prior, so it picks among its random samples, "essentially random
instantiations" as the thesis says. Trial k of object i runs at the same place with and without
(the jitter is seeded from the training learner's experiment and trial i * per_object + k), so
the two are paired by place. Each trial is one work item of the parallel runner: the records do
not depend on the number of workers.

The training run is a learning run of ``cbl experiment lrg-learning`` on the plan's training
objects (``--present`` from :meth:`GeneralizationPlan.present`); its learner folder is the
training experience.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, NamedTuple

from pydantic import BaseModel, ConfigDict

from cbl.errors import UsageError
from cbl.experiments.backend import Backend
from cbl.experiments.lrg_learning import RECORDS_FILE, LrgRecord, experiment_records, trial_record
from cbl.experiments.lrg_learning import RESULTS_FILE as LRG_RESULTS_FILE
from cbl.experiments.lrg_learning import load_results as load_lrg_results
from cbl.experiments.lrg_process import Grade, RobotProcess
from cbl.experiments.presentation import parse_schedule
from cbl.experiments.progress import Progress
from cbl.experiments.runner import run_sweep
from cbl.experiments.work import Trials, WorkItem
from cbl.fileio import write_atomic
from cbl.learning.learner import RUN_FILE, LearnerConfig, SchemaLearner
from cbl.learning.schema import AbstractSchema
from cbl.learning.view import load_learner

SCHEMA_VERSION = 1
RESULTS_FILE = "generalization.json"
MODES = ("with", "without")   # the training experience, or none


class TestItem(NamedTuple):
    """One test trial: ``mode`` (:data:`MODES`), the presentation, the object's index in the
    plan's test list and the repeat k."""

    mode: str
    shown: str
    index: int
    k: int


class GeneralizationResults(BaseModel):
    """``generalization.json``: what was tested and every test trial's record (mode ``with`` or
    ``without``, ``experiment`` the object's index, ``trial`` the repeat)."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    seed: int
    per_object: int
    training: str
    test: list[str]            # the presentations, in the plan's order
    records: list[LrgRecord] = []

    def of(self, mode: str, shown: str | None = None) -> list[LrgRecord]:
        return [r for r in self.records if r.mode == mode and (shown is None or r.shown == shown)]


@dataclass(frozen=True)
class GeneralizationTrials(Trials):
    """The test trials for the parallel runner.

    Attributes:
        schema_json: the action schema (as JSON: hashable and picklable).
        make_runner: builds a process's :class:`Runner` for a schedule (``schedule=`` keyword).
        training: the training run's learner folder.
        seed: the seed of the learner without experience.
        per_object: trials of each mode per object (places the trials: trial index * per_object + k).
        grade: what grades the grasp (:class:`RobotProcess`).
    """

    kind: ClassVar[str] = "generalize-test"
    result_type: ClassVar[type] = LrgRecord
    schema_json: str
    make_runner: Callable
    training: str
    seed: int
    per_object: int
    grade: Grade = "initial"

    def setup(self) -> tuple[AbstractSchema, SchemaLearner]:
        return AbstractSchema.model_validate_json(self.schema_json), load_learner(Path(self.training))

    def run(self, item: WorkItem[TestItem], state) -> LrgRecord:
        schema, trained = state
        p = item.params
        learner = trained if p.mode == "with" else \
            SchemaLearner(schema, LearnerConfig(seed=self.seed, experiment=trained.config.experiment))
        process = RobotProcess(schema, self.make_runner(schedule=parse_schedule(p.shown)), self.grade)
        try:
            rec = learner.run_greedy(process, p.index * self.per_object + p.k)
            # the process keeps its measures under the learner's experiment; the record names the object
            r = trial_record(schema, process, p.mode, learner.config.experiment, rec)
            return r.model_copy(update={"experiment": p.index, "trial": p.k, "shown": p.shown})
        finally:
            process.close()

    def describe(self, item, r: LrgRecord) -> str:
        imr = "-" if r.initial_moment_residual_nm is None else f"{r.initial_moment_residual_nm:.4g}"
        return (f"{r.mode} {r.shown} trial {r.trial + 1}: {r.instantiation} "
                + " ".join(f"{k} {v:.3f}" for k, v in r.parameters.items())
                + f" states {' '.join(r.states)} initial moment residual {imr} N m success {r.success}"
                + (" PHYSICS FAULT" if r.physics_fault else ""))


def run_test_phase(schema: AbstractSchema, make_runner: Callable, training: Path, test: Sequence[str], out: Path, *,
                   per_object: int, seed: int, grade: Grade = "initial", backend: Backend | None = None,
                   resume: bool = False, progress: Progress | None = None,
                   partial_training: bool = False) -> GeneralizationResults:
    """Every presentation of ``test`` ``per_object`` times in each mode; each trial recorded in
    ``out/trials/`` as it ends (``resume`` keeps those), the whole in ``out/generalization.json``.
    A training run that stopped short of its planned trials is refused unless
    ``partial_training``."""
    training = Path(training)
    if not (training / RUN_FILE).exists():
        raise UsageError(f"--training {training}: no {RUN_FILE}: not a learner's folder (a learning run's "
                         f"MODE/expK, e.g. runs/train/schema/exp0)")
    trained = load_learner(training)
    if trained.schema.model_dump() != schema.model_dump():
        raise UsageError(f"--training {training}: its learner learned {trained.schema.name}, not {schema.name}")
    progress_of = training_progress(training)
    if progress_of is not None and progress_of[0] < progress_of[1] and not partial_training:
        raise UsageError(f"--training {training}: its learning run stopped at {progress_of[0]} of {progress_of[1]} "
                         f"trials; finish it with the same `cbl experiment lrg-learning` command and --resume, "
                         f"or pass --partial-training to test the experience as it is")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    items = [WorkItem(f"{mode}-{i:02d}-{k}", seed, TestItem(mode, shown, i, k))
             for i, shown in enumerate(test) for k in range(per_object) for mode in MODES]
    work = GeneralizationTrials(schema.model_dump_json(), make_runner, str(training.resolve()), seed, per_object, grade)
    # the training folder as seen from here, so that a phase resumes from any checkout's root
    parameters = {"schema": schema.name, "training": _as_seen(training), "test": list(test),
                  "per_object": per_object, "seed": seed, "grade": grade}
    records = run_sweep(work, items, backend=backend, out=out, parameters=parameters, resume=resume,
                        progress=progress)
    results = GeneralizationResults(seed=seed, per_object=per_object, training=str(training), test=list(test),
                                    records=records)
    write_atomic(out / RESULTS_FILE, results.model_dump_json(indent=1) + "\n")
    return results


def _as_seen(path: Path) -> str:
    """``path`` relative to the working directory when it lies under it, else absolute."""
    full = path.resolve()
    try:
        return full.relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(full)


def training_progress(training: Path) -> tuple[int, int] | None:
    """(trials recorded, trials planned) of the learning experiment whose learner folder is
    ``training`` (``RUN/MODE/expK``), from its records and its run's ``lrg_learning.json``; None
    when the folder is not inside a learning run's output folder."""
    run = training.parent.parent
    if not ((training / RECORDS_FILE).exists() and (run / LRG_RESULTS_FILE).exists()):
        return None
    try:
        return len(experiment_records(training)), load_lrg_results(run).trials
    except ValueError:   # pydantic's ValidationError: not files of a learning run
        return None


def load_results(out: Path) -> GeneralizationResults:
    path = Path(out) / RESULTS_FILE
    if not path.exists():
        raise UsageError(f"{out}: no {RESULTS_FILE} (run the test phase first)")
    return GeneralizationResults.model_validate_json(path.read_text(encoding="utf-8"))
