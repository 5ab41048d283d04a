"""What the learner runs its actions on: a process that starts trials and executes actions.

The robot (through ``Program.run`` and compiler-bound parameters) and the synthetic process of the
tests both present this interface. A process owns its own randomness, seeded from (experiment,
trial), so that a trial's result does not depend on what ran before it: this is what makes a
resumed run equal to one never killed, and results independent of how trials are spread over
workers.
"""

from __future__ import annotations

from typing import NamedTuple, Protocol

from cbl.errors import PhysicsFault
from cbl.learning.instantiation import Action


class TrialStart(NamedTuple):
    """A trial's first state and, when it is known before any action runs, its context."""

    state: int
    context: tuple[float, ...] | None = None


class ActionResult(NamedTuple):
    """What executing one action gave.

    Attributes:
        state: the abstract state after the action, f(s_{t+1}).
        error: the controller's error at convergence (for a graded class: the grasp's residual).
        context: the context c, when this action read it (the localize action, section 7.2.3).
        fault: a physics fault that ended the action; the trial is then flagged and kept out of
            the estimator's data.
    """

    state: int
    error: float | None = None
    context: tuple[float, ...] | None = None
    fault: PhysicsFault | None = None


class Process(Protocol):
    """Something schema structured learning can run trials on."""

    def start(self, experiment: int, trial: int) -> TrialStart:
        """Reset for a new trial (seeded from ``experiment`` and ``trial``)."""

    def execute(self, action: Action) -> ActionResult:
        """Run one action (a controller or a macro action) to its end."""
