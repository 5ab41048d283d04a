"""Sample-based schema structured learning (Table 6.2) over an :class:`AbstractSchema`.

One trial, as Table 6.2 numbers its steps:

1-2. the process starts a trial: state s_t and (when known) context c;
3.   B(s_t) = D_{s_t,c}(pi'(f(s_t))), the sample of the class the policy takes;
4.   the exploration strategy picks from it (greedy: argmax P*(a | s_t, c), eq. 6.11, 6.14;
     the default, optimistic, the same over optimistic estimates, :mod:`cbl.learning.exploration`);
5-6. the process executes it and reports s_{t+1} (and c, once the localize action has read it);
7.   the outcome (1/0 by T', graded for a graded class) joins the k-NN data;
8.   D of the class is re-drawn toward the maxima of P* under the updated model;
9.   a failed action (s_{t+1} is not T'(f(s_t), g(a)), eq. 6.9) ends the trial;
10.  so does an absorbing state.

P* is memoised for as long as the model and D are unchanged: from the start of a trial to its
first update, and afresh after each update and re-draw (in a chain schema the remaining decisions of a trial never read
the estimates an update changes, so this is the per-trial memo of section 6.6).

A trial whose process reports a physics fault ends there; it is written to the file with
``physics_fault`` set, and the estimator and D go back to what they were before the trial, so the
fault's data never reach the estimates (the generator is not rewound: a resumed run draws the same
numbers, because the snapshot in each record is taken after the trial).

With ``out_dir`` every trial is appended to ``out_dir/experience.jsonl`` as it ends, and
``out_dir/learner.json`` holds the schema and configuration the run was started with;
:meth:`SchemaLearner.resume` continues such a run with the same results as a run never stopped.
:meth:`SchemaLearner.run_greedy` runs what was learned (greedy choices, no updates, nothing written).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cbl.errors import PhysicsFault
from cbl.learning.errors import ExperienceError, LearningError
from cbl.learning.experience import (EXPERIENCE_FILE, ActionRecord, FaultRecord, LearnerSnapshot, TrialRecord,
                                     append_trial, drop_damaged_tail, experiences, read_experience)
from cbl.learning.exploration import Choice, Greedy, make_explorer
from cbl.fileio import write_atomic
from cbl.learning.instantiation import Action
from cbl.learning.knn import Experience, KnnConfig, KnnEstimator
from cbl.learning.outcome import action_outcome
from cbl.learning.process import ActionResult, Process
from cbl.learning.pstar import PStar
from cbl.learning.samples import SampleConfig, initial_samples, redraw
from cbl.learning.schema import AbstractSchema
from cbl.learning.state import UnderlyingState

SCHEMA_VERSION = 1
RUN_FILE = "learner.json"


class LearnerConfig(BaseModel):
    """Everything a learning run's results depend on besides the schema and the process.

    Attributes:
        seed: seeds the learner's generator (with ``experiment``).
        experiment: which experiment of a series this run is.
        explore: the exploration strategy (:mod:`cbl.learning.exploration`).
        curiosity_k: the look-back of curiosity, in trials (eq. 8.1).
        knn: the P(success) estimator.
        samples: the sample sets D.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    schema_version: int = SCHEMA_VERSION
    seed: int = 0
    experiment: int = 0
    explore: Literal["optimistic", "greedy", "random", "curiosity"] = "optimistic"
    curiosity_k: int = Field(3, ge=1)
    knn: KnnConfig = KnnConfig()
    samples: SampleConfig = SampleConfig()


def successor(schema: AbstractSchema):
    """T_s of eq. 6.13: a successful action sets its class's bit (T', eq. 7.24) and joins the path."""
    def t_s(state: UnderlyingState, action: Action) -> UnderlyingState:
        return UnderlyingState(schema.transition(state.abstract, action.cls), state.path + (action,))
    return t_s


class RunHeader(BaseModel):
    """``learner.json``: the schema and configuration of the run in a folder."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    action_schema: AbstractSchema
    config: LearnerConfig


class SchemaLearner:
    """Schema structured learning with a fixed-size sample D per class (Table 6.2).

    Args:
        schema: the action schema.
        config: seed, strategy, estimator and sample settings.
        out_dir: where experience is written (nothing is written without it).
    """

    def __init__(self, schema: AbstractSchema, config: LearnerConfig, out_dir: Path | None = None):
        self.schema = schema
        self.config = config
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.rng = np.random.default_rng([config.seed, config.experiment])
        self.samples = initial_samples(schema, config.samples, self.rng)
        self.records: list[TrialRecord] = []
        self.estimator = KnnEstimator(schema, config.knn)
        self.explorer = make_explorer(config.explore, config.curiosity_k)
        if self.out_dir is not None and not (self.out_dir / RUN_FILE).exists():
            if (self.out_dir / EXPERIENCE_FILE).exists():
                raise ExperienceError("holds experience but no learner.json", str(self.out_dir / EXPERIENCE_FILE))
            self.out_dir.mkdir(parents=True, exist_ok=True)
            header = RunHeader(action_schema=schema, config=config)
            write_atomic(self.out_dir / RUN_FILE, header.model_dump_json(indent=2) + "\n")

    @classmethod
    def resume(cls, out_dir: Path, schema: AbstractSchema | None = None,
               config: LearnerConfig | None = None) -> "SchemaLearner":
        """Continue the run in ``out_dir`` from its last complete record.

        The schema and configuration are read from ``learner.json``; when given they must equal
        it. A damaged last line is reported, kept in ``experience.damaged.txt`` and dropped from
        the file (that trial runs again).
        """
        out_dir = Path(out_dir)
        header_path = out_dir / RUN_FILE
        if not header_path.exists():
            raise ExperienceError("no learner.json: nothing to resume", str(out_dir))
        header = RunHeader.model_validate_json(header_path.read_text(encoding="utf-8"))
        for given, stored, what in ((schema, header.action_schema, "schema"), (config, header.config, "configuration")):
            if given is not None and given != stored:
                raise ExperienceError(f"the {what} differs from the one this run was started with", str(header_path))
        learner = cls(header.action_schema, header.config, out_dir)
        path = out_dir / EXPERIENCE_FILE
        loaded = read_experience(path)
        drop_damaged_tail(path, loaded)
        learner.restore(loaded.records)
        return learner

    def restore(self, records: list[TrialRecord]) -> None:
        """Take the state the run had after ``records``: its experience, D and generator."""
        self.records = list(records)
        if self.records:
            snap = self.records[-1].learner
            self.rng.bit_generator.state = snap.rng_state
            self.samples = snap.sample_sets()
        self.estimator = KnnEstimator(self.schema, self.config.knn, experiences(self.schema, self.records))

    def pstar(self, context: tuple[float, ...] | None, estimator: KnnEstimator | None = None,
              optimistic: bool = False, only: Mapping[str, str] | None = None) -> PStar:
        """Eq. 6.14 with B(s) the sample D of pi'(f(s)) and T_s(s, a) = (T'(f(s), g(a)), path + a),
        over the estimator's P(success), or its optimistic estimate; with ``only`` (class ->
        instantiation key), B(s) of each class named holds only that key's actions."""
        est = estimator if estimator is not None else self.estimator
        schema = self.schema

        def choices(state: UnderlyingState):
            cls = schema.abstract_action(state.abstract)
            d = self.samples.get(cls, ()) if cls else ()
            return [a for a in d if a.key == only[cls]] if only and cls in only else d

        return PStar(lambda s, a: est.estimates(context, [(s, a)], optimistic)[0], choices, successor(schema),
                     lambda s: schema.is_absorbing(s.abstract),
                     p_many=lambda pairs: est.estimates(context, pairs, optimistic))

    def best_by_key(self, context: tuple[float, ...] | None, cls: str) -> dict[str, float]:
        """For each instantiation key of ``cls``: the largest P* from the start state over the
        policy instantiations whose ``cls`` action has that key, i.e. the estimated success of the
        best of them (chapter 8's Fig. 8.3 and 8.4: the best two- and three-finger grasps)."""
        start = UnderlyingState(self.schema.start_state)
        keys = dict.fromkeys(t.key for t in self.schema.instantiations[cls])
        return {key: self.pstar(context, only={cls: key}).value_of_state(start) for key in keys}

    def greedy_action(self, state: UnderlyingState, context: tuple[float, ...] | None) -> tuple[Action | None, float]:
        """pi*(s, c) over D and its P*: what was learned, chosen without exploring."""
        return self.pstar(context).best(state)

    def _past_estimator(self) -> KnnEstimator | None:
        k = self.explorer.lookback_trials
        if not k:
            return None
        return KnnEstimator(self.schema, self.config.knn, experiences(self.schema, self.records[:max(0, len(self.records) - k)]))

    def run(self, process: Process, trials: int) -> list[TrialRecord]:
        """Run trials until ``trials`` are recorded (none if a resumed run already has them)."""
        while len(self.records) < trials:
            self.run_trial(process)
        return self.records

    def run_trial(self, process: Process) -> TrialRecord:
        """One trial of Table 6.2; appended to the experience file when there is one."""
        record = self._trial(process, len(self.records), learn=True)
        self.records.append(record)
        if self.out_dir is not None:
            append_trial(self.out_dir / EXPERIENCE_FILE, record)
        return record

    def run_greedy(self, process: Process, trial: int) -> TrialRecord:
        """Run what was learned once, learning nothing: the greedy choice from D at every state.

        The estimator, D, the generator, the records and the file are left as they were (ties
        are broken by a generator of this call's own, seeded from seed, experiment and ``trial``).
        """
        return self._trial(process, trial, learn=False)

    def _trial(self, process: Process, trial: int, learn: bool) -> TrialRecord:
        t0 = time.perf_counter()
        schema = self.schema
        samples_before = dict(self.samples)
        explorer = self.explorer if learn else Greedy()
        rng = self.rng if learn else np.random.default_rng([self.config.seed, self.config.experiment, trial, 1])
        start = process.start(self.config.experiment, trial)
        state = UnderlyingState(start.state)
        context = None if start.context is None else tuple(float(x) for x in start.context)
        past = self._past_estimator() if explorer.lookback_trials else None
        states, actions, fault = [schema.bits(state.abstract)], [], None
        optimistic = explorer.optimistic
        pstar = self.pstar(context, optimistic=optimistic)
        while not schema.is_absorbing(state.abstract):
            cls = schema.abstract_action(state.abstract)
            if cls is None:
                break
            choice = Choice(cls, state, self.samples[cls], schema.instantiations[cls], pstar,
                            self.pstar(context, past) if past is not None else None)
            action = explorer.choose(choice, rng)                                             # steps 3-4
            try:
                result = process.execute(action)                                             # steps 5-6
            except PhysicsFault as exc:   # a process may raise the fault rather than report it
                result = ActionResult(state.abstract, fault=exc)
            if result.state < 0 or result.state >> schema.width:
                raise LearningError(f"the process reported state {result.state} after {action.key}, which is not a "
                                    f"state of the {schema.width} classes of {schema.name}")
            expected = schema.transition(state.abstract, cls)
            adhered = result.fault is None and result.state == expected
            outcome = 0.0 if result.fault else action_outcome(adhered, result.error, schema.graded.get(cls))
            template = schema.template(cls, action.key)
            actions.append(ActionRecord(cls=cls, key=action.key, parameters=action.parameters(template),
                                        state_before=schema.bits(state.abstract), state_after=schema.bits(result.state),
                                        expected=schema.bits(expected), error=result.error, outcome=outcome,
                                        context=None if context is None else list(context)))
            states.append(schema.bits(result.state))
            if result.fault is not None:
                fault = FaultRecord.of(result.fault)
                break
            if learn:
                self.estimator.add(Experience(state, context, action, outcome))              # step 7
            if context is None and result.context is not None:
                context = tuple(float(x) for x in result.context)
            pstar = self.pstar(context, optimistic=optimistic)
            if learn:                                                                         # step 8
                self.samples[cls] = redraw(schema, cls, self.samples[cls], pstar.values(state, self.samples[cls]),
                                           self.config.samples, self.rng)
                pstar = self.pstar(context, optimistic=optimistic)   # B(s) of this class changed: a fresh memo
            state = UnderlyingState(result.state, state.path + (action,))
            if not adhered:                                                                   # step 9
                break
        if fault is not None and learn:
            self.samples = samples_before
            self.estimator = KnnEstimator(schema, self.config.knn, experiences(schema, self.records))
        return TrialRecord(experiment=self.config.experiment, trial=trial, states=states,
                           context=None if context is None else list(context), actions=actions,
                           reached_absorbing=schema.is_absorbing(state.abstract) and fault is None,
                           physics_fault=fault, wall_s=time.perf_counter() - t0,
                           learner=LearnerSnapshot(rng_state=self.rng.bit_generator.state,
                                                   samples=LearnerSnapshot.encode(self.samples)))
