"""The experience file: one JSON record per trial, appended to DIR/experience.jsonl as it ends.

Each line is a :class:`TrialRecord` (with ``schema_version``). A line is written, flushed and
fsynced before the next trial starts, so a killed run loses at most the trial in flight. Each
record carries the learner's state after the trial (the generator's ``bit_generator.state`` and
the sample sets D), so a resumed run continues exactly where the last record left off.

Reading: a last line that does not parse (a kill in the middle of a write) is reported with a
:class:`DamagedExperience` warning and skipped; :func:`drop_damaged_tail` moves it to
``experience.damaged.txt`` (kept, never silently dropped) and rewrites the file atomically
without it before the run appends again. A damaged line anywhere else is an
:class:`ExperienceError`: that file was not written by this code alone.

Trials with a physics fault are kept in the file (``physics_fault`` set) and left out of the
estimator's data (:func:`experiences`).
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any, NamedTuple

from pydantic import BaseModel, ConfigDict, ValidationError

from cbl.errors import PhysicsFault
from cbl.learning.errors import ExperienceError
from cbl.fileio import write_atomic
from cbl.learning.files import append_line
from cbl.learning.instantiation import Action
from cbl.learning.knn import Experience
from cbl.learning.schema import AbstractSchema
from cbl.learning.state import UnderlyingState

SCHEMA_VERSION = 1
EXPERIENCE_FILE = "experience.jsonl"
DAMAGED_FILE = "experience.damaged.txt"


class DamagedExperience(UserWarning):
    """The last line of an experience file did not parse and was skipped."""


class ActionRecord(BaseModel):
    """One action of a trial.

    Attributes:
        cls: its abstract action (class).
        key: the instantiation's template key.
        parameters: its parameter values by name.
        state_before, state_after: abstract states as eq. 6.21 prints them.
        expected: T'(state_before, cls), the state that counts as success (eq. 6.9).
        error: the controller's error at convergence, when reported.
        outcome: the value k-NN averages (:mod:`cbl.learning.outcome`).
        context: the context known when it was chosen (None before the context is read).
    """

    model_config = ConfigDict(extra="forbid")

    cls: str
    key: str
    parameters: dict[str, float] = {}
    state_before: str
    state_after: str
    expected: str
    error: float | None = None
    outcome: float
    context: list[float] | None = None

    @property
    def succeeded(self) -> bool:
        """Whether the transition adhered to T'."""
        return self.state_after == self.expected


class FaultRecord(BaseModel):
    """A physics fault that ended a trial (the fields of :class:`cbl.errors.PhysicsFault`)."""

    model_config = ConfigDict(extra="forbid")

    body: str
    quantity: str
    value: float
    bound: float
    sim_time_s: float

    @classmethod
    def of(cls, fault: PhysicsFault) -> "FaultRecord":
        return cls(body=fault.body, quantity=fault.quantity, value=fault.value, bound=fault.bound,
                   sim_time_s=fault.sim_time_s)


class LearnerSnapshot(BaseModel):
    """The learner's state after a trial: enough to continue as if never stopped.

    Attributes:
        rng_state: ``numpy.random.Generator.bit_generator.state``.
        samples: D per class: ``[key, [values...]]`` per action.
    """

    model_config = ConfigDict(extra="forbid")

    rng_state: dict[str, Any]
    samples: dict[str, list[tuple[str, list[float]]]] = {}

    def sample_sets(self) -> dict[str, tuple[Action, ...]]:
        """D per class as actions."""
        return {cls: tuple(Action(cls, k, tuple(v)) for k, v in items) for cls, items in self.samples.items()}

    @staticmethod
    def encode(samples: dict[str, tuple[Action, ...]]) -> dict[str, list[tuple[str, list[float]]]]:
        return {cls: [(a.key, list(a.values)) for a in acts] for cls, acts in samples.items()}


class TrialRecord(BaseModel):
    """One trial of schema structured learning (Table 6.2, steps 1-10)."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    experiment: int
    trial: int
    states: list[str]
    context: list[float] | None = None
    actions: list[ActionRecord]
    reached_absorbing: bool
    physics_fault: FaultRecord | None = None
    wall_s: float
    learner: LearnerSnapshot


class DamagedLine(NamedTuple):
    """A last line that did not parse: its 1-based number, its text and why."""

    line: int
    text: str
    reason: str


class LoadedExperience(NamedTuple):
    """The records of an experience file and the damaged last line, if any."""

    records: list[TrialRecord]
    damaged: DamagedLine | None


def read_experience(path: Path) -> LoadedExperience:
    """Every record of ``path``; a damaged last line is warned about and returned, not parsed."""
    if not path.exists():
        return LoadedExperience([], None)
    raw = path.read_bytes().decode("utf-8", errors="replace")
    lines = raw.split("\n")
    tail_complete = lines[-1] == ""
    if tail_complete:
        lines = lines[:-1]
    records, damaged = [], None
    for i, text in enumerate(lines, start=1):
        last = i == len(lines)
        try:
            record = TrialRecord.model_validate_json(text)
            reason = None if (tail_complete or not last) else "no newline: its write did not finish"
        except ValidationError as exc:
            record, reason = None, str(exc).splitlines()[0]
        if reason is None:
            records.append(record)
            continue
        if not last:
            raise ExperienceError(f"record does not parse ({reason}); only the last line may be damaged",
                                  str(path), i)
        damaged = DamagedLine(i, text, reason)
        warnings.warn(f"{path}:{i}: the last line is damaged ({reason}); skipped", DamagedExperience,
                      stacklevel=2)
    return LoadedExperience(records, damaged)


def drop_damaged_tail(path: Path, loaded: LoadedExperience) -> None:
    """Move a damaged last line to ``experience.damaged.txt`` and rewrite ``path`` without it."""
    if loaded.damaged is None:
        return
    append_line(path.parent / DAMAGED_FILE, f"{path.name}:{loaded.damaged.line}: {loaded.damaged.text}")
    write_atomic(path, "".join(r.model_dump_json() + "\n" for r in loaded.records))


def append_trial(path: Path, record: TrialRecord) -> None:
    """Append one trial's record (flushed and fsynced)."""
    append_line(path, record.model_dump_json())


def experiences(schema: AbstractSchema, records: list[TrialRecord]) -> list[Experience]:
    """The estimator's data: every action of every trial without a physics fault, each from the
    underlying state its trial's earlier actions led to."""
    out = []
    for r in records:
        if r.physics_fault is not None:
            continue
        path: tuple[Action, ...] = ()
        for a in r.actions:
            template = schema.template(a.cls, a.key)
            action = Action(a.cls, a.key, tuple(a.parameters[p.name] for p in template.parameters))
            out.append(Experience(UnderlyingState(schema.state(a.state_before), path),
                                  None if a.context is None else tuple(a.context), action, a.outcome))
            path = path + (action,)
    return out
