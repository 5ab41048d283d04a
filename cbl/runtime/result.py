"""What ``cbl run`` stores: result.json, a pydantic model with a schema version."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict

from cbl.runtime.endings import Status as StepStatus

SCHEMA_VERSION = 2

# The statuses of cbl.runtime.endings.Status, as the strings result.json stores.
Status = Literal[tuple(s.value for s in StepStatus)]


# How a run stands: ``running`` while steps remain (result.json is rewritten after every step, so
# a killed run leaves the steps it finished under this status), then ``completed`` (every step
# succeeded), ``failed`` (a step failed) or ``interrupted`` (SIGINT or SIGTERM, at any time).
RunStatus = Literal["running", "completed", "failed", "interrupted"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ObjectiveResult(_Model):
    """An objective at the end of a step: error |e| (domain units), threshold, convergence.

    ``error`` is None when the objective's sensor has no value: a residual over contacts one of
    which touches nothing (see :mod:`cbl.runtime.sensors.residual`); such an objective is never
    converged."""

    name: str
    error: float | None
    low_error_threshold: float
    converged: bool
    low_error: bool


class StepResult(_Model):
    """One ``run`` step.

    Attributes:
        controller: canonical text of the controller as written (``cbl fmt`` form).
        until: the objective name or text, or "converged".
        status: how the step ended; ``converged``, ``objective-holds`` and ``completed`` (a ``for``
            step that ran its time) succeed; ``dropped``: a ``while`` objective stopped holding;
            ``physics-fault``: the simulator's watchdog saw a blow-up (not a control outcome).
        holding: the ``while`` objective's name or text, if any.
        duration_s: a ``for`` step's time [s] (then ``timeout_s`` is the same).
        converged: the step's end condition was met.
        low_error: every objective of the step ended with low error.
        simulated_s, wall_s: simulated and wall-clock time of the step [s].
        objectives: the step's objectives (its controller's, and the ``until`` objective's).
        state_bits: b(s) over the program's objectives at the end of the step (eq. 3.39).
        abstract_state: f(s) of the run's schema at the end of the step (eq. 6.21 bits), None
            without a schema.
        action_class: the schema's class the step's controller is in (eq. 6.17), None if none.
    """

    index: int
    line: int
    controller: str
    until: str
    timeout_s: float
    holding: str | None = None
    duration_s: float | None = None
    status: Status
    converged: bool
    low_error: bool
    cycles: int
    simulated_s: float
    wall_s: float
    objectives: list[ObjectiveResult]
    state_bits: str
    abstract_state: str | None = None
    action_class: str | None = None
    message: str | None = None
    plot: str | None = None


class AbstractStateChange(_Model):
    """f(s) took the value ``bits`` at simulated time ``time_s`` [s] of the run, in step ``step``."""

    time_s: float
    step: int
    bits: str


class RunResult(_Model):
    """A program run.

    Attributes:
        status: see :data:`RunStatus`; a file with ``running`` is of a run that is still going
            or was killed.
        objectives: M, the objectives the state bits are over, in bit order (first = rightmost).
        state_bits: b(s) at the end of the last step run (empty before the first ends).
        ok: every step succeeded and the run was not interrupted (``status`` ``completed``).
        real_time_factor: simulated seconds per wall second spent running steps (set-up and
            plotting excluded).
        action_schema: the schema whose abstract state the run computed (None: none).
        classes: its classes in bit order (the first is the rightmost bit of eq. 6.21).
        abstract_state: f(s) at the end of the run (eq. 6.22).
        abstract_states: f(s) on the first cycle and every cycle it changed.
    """

    schema_version: int = SCHEMA_VERSION
    program: str
    scene: str
    seed: int
    status: RunStatus
    ok: bool
    steps: list[StepResult]
    objectives: list[str]
    state_bits: str
    simulated_s: float
    wall_s: float
    real_time_factor: float
    action_schema: str | None = None
    classes: list[str] | None = None
    abstract_state: str | None = None
    abstract_states: list[AbstractStateChange] | None = None
