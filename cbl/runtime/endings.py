"""How a step ends: one condition object per clause of ``run``, checked every control cycle in
one ordered tuple (:func:`conditions_of`), and the statuses a step can end with.

The order is the clauses' priority: a dropped ``while`` objective first (the step failed even if
something else holds this cycle), then ``for`` (which alone decides when its step ends), then
convergence or the ``until`` objective (eq. 3.37), then ``timeout``, then the stall check.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

from cbl.runtime.limits import limits_message


class Status(StrEnum):
    """How a step ended; the value is what ``result.json`` stores."""

    CONVERGED = "converged"  # the controller converged (``until converged``)
    OBJECTIVE_HOLDS = "objective-holds"  # the ``until`` objective holds
    COMPLETED = "completed"  # a ``for`` step ran its time
    CONVERGED_WITHOUT_OBJECTIVE = "converged-without-objective"
    DROPPED = "dropped"  # a ``while`` objective was not low for a settling window
    TIMEOUT = "timeout"
    STALLED = "stalled"
    INTERRUPTED = "interrupted"  # Ctrl-C
    FAULT = "fault"  # a runtime failure (a sensor without a value in a running controller)
    PHYSICS_FAULT = "physics-fault"  # the physics watchdog raised cbl.errors.PhysicsFault


SUCCESS = frozenset({Status.CONVERGED, Status.OBJECTIVE_HOLDS, Status.COMPLETED})


@dataclass(frozen=True)
class Ending:
    """A step's end: its status and why, in the user's terms (None when it succeeded)."""

    status: Status
    message: str | None = None

    @property
    def converged(self) -> bool:
        return self.status in SUCCESS


class _Running:
    """A clause that alone decides that the step goes on this cycle (``for`` before its time)."""


RUNNING = _Running()


@dataclass
class Cycle:
    """What the conditions read each cycle: seconds into the step, and whether every running
    primitive has converged."""

    elapsed_s: float
    converged: bool


@dataclass
class While:
    """``while OBJECTIVE``: dropped once a kept objective has been at or above its low-error
    threshold (or without a value) for a whole settling window."""

    keeps: list
    window_s: float
    not_low: dict = field(default_factory=dict)  # since when each kept objective is not low

    def check(self, c: Cycle):
        for t in self.keeps:
            before = self.not_low.get(t.ident)
            self.not_low[t.ident] = None if t.low else (c.elapsed_s if before is None else before)
        gone = [t for t in self.keeps if self.not_low[t.ident] is not None
                and c.elapsed_s - self.not_low[t.ident] >= self.window_s - 1e-9]
        if not gone:
            return None
        names = ", ".join(f"{t.name} ({_value(t.error)} >= {t.low_error:g})" for t in gone)
        return Ending(Status.DROPPED, f"{names}: not low for {self.window_s:g} s, {c.elapsed_s:.2f} s into the step")


@dataclass(frozen=True)
class For:
    """``for T``: the step runs exactly T seconds and then succeeds."""

    duration_s: float

    def check(self, c: Cycle):
        return Ending(Status.COMPLETED) if c.elapsed_s >= self.duration_s - 1e-9 else RUNNING


@dataclass(frozen=True)
class UntilConverged:
    """``until converged`` (or no ``until``): every running primitive has converged."""

    def check(self, c: Cycle):
        return Ending(Status.CONVERGED) if c.converged else None


@dataclass(frozen=True)
class LimitBlocked:
    """Converged only because joint limits lock the superior (:mod:`cbl.runtime.limits`): a
    posture or position beyond the limits ends ``stalled`` naming them, not ``converged``. An
    ``until`` objective that holds still succeeds first."""

    blocked: Callable[[], list[str]]
    ends: list

    def check(self, c: Cycle):
        if not c.converged or (self.ends and all(t.holds for t in self.ends)):
            return None
        limits = self.blocked()
        return Ending(Status.STALLED, limits_message(limits)) if limits else None


@dataclass(frozen=True)
class UntilObjective:
    """``until OBJECTIVE``: its terms hold (eq. 3.37); the controller converging first, with the
    objective not holding, is a failure."""

    ends: list

    def check(self, c: Cycle):
        if all(t.holds for t in self.ends):
            return Ending(Status.OBJECTIVE_HOLDS)
        if c.converged:
            return Ending(Status.CONVERGED_WITHOUT_OBJECTIVE, "the controller converged but the objective does not hold")
        return None


@dataclass(frozen=True)
class Timeout:
    """``timeout T``: no success within T seconds."""

    timeout_s: float

    def check(self, c: Cycle):
        if c.elapsed_s >= self.timeout_s - 1e-9:
            return Ending(Status.TIMEOUT, f"no convergence within {self.timeout_s:g} s")
        return None


@dataclass
class Stall:
    """No progress over ``window_s``: the errors of the watched objectives (over their
    thresholds) and the running primitives' gradients (over their tolerances) both fell by less
    than ``progress`` (relative), and not every judged objective is at low error. Progress is a
    falling error or a falling gradient: a subordinate approaching its constrained optimum keeps
    its error while its projected gradient decays. With an ``until``, a step whose end objectives
    are all at low error is settling, not stalled (a sliding grasp's force term stays noisy while
    its residuals hold)."""

    mine: list
    watched: list
    judged: list
    window_s: float
    progress: float
    blocked: Callable[[], list[str]] | None = None  # the limits a stalled step pushes against
    history: deque = field(default_factory=deque)

    def check(self, c: Cycle):
        score = sum(t.error / t.low_error for t in self.watched)
        push = sum(t.gradient / t.tolerance for t in self.mine)
        h = self.history
        h.append((c.elapsed_s, score, push))
        while len(h) > 1 and h[1][0] <= c.elapsed_s - self.window_s:
            h.popleft()
        old_t, old, old_push = h[0]
        keep = 1 - self.progress
        if c.elapsed_s - old_t >= self.window_s - 1e-9 and score > keep * old and push > keep * old_push \
                and not all(t.low for t in self.judged):
            limits = self.blocked() if self.blocked is not None else []
            return Ending(Status.STALLED, f"no progress in {self.window_s:g} s (errors {old:.3g} -> {score:.3g} thresholds)"
                          + (f"; {limits_message(limits)}" if limits else ""))
        return None


def conditions_of(mine, ends, keeps, settings, timeout_s: float, duration_s: float | None,
                  blocked: Callable[[], list[str]] | None = None) -> tuple:
    """The ordered end conditions of one step.

    Args:
        mine: tracks of the running primitives; ends: of the ``until`` objective (empty:
        ``until converged``); keeps: of the ``while`` objective; settings: the runtime settings;
        timeout_s, duration_s: the ``timeout`` and ``for`` clauses; blocked: the joint limits
        that alone hold the controller back this cycle (empty when none do).
    """
    out: list = []
    if keeps:
        out.append(While(keeps, settings.settling_window_s))
    if duration_s is not None:
        return (*out, For(duration_s))
    if blocked is not None:
        out.append(LimitBlocked(blocked, ends))
    out.append(UntilObjective(ends) if ends else UntilConverged())
    watched = mine + [t for t in ends if t not in mine]
    out += [Timeout(timeout_s),
            Stall(mine, watched, ends if ends else watched, settings.stall_window_s, settings.stall_progress,
                  blocked)]
    return tuple(out)


def first_ending(conditions: tuple, c: Cycle) -> Ending | None:
    """The first condition that ends the step this cycle, or None."""
    for condition in conditions:
        v = condition.check(c)
        if v is RUNNING:
            return None
        if v is not None:
            return v
    return None


def _value(x: float) -> str:
    return "no value" if x != x else f"{x:.3g}"
