"""A step's end conditions as data: one object per clause in one ordered tuple (no simulator)."""

from __future__ import annotations

from types import SimpleNamespace

from cbl.runtime.endings import Cycle, For, Stall, Status, Timeout, While, conditions_of, first_ending
from cbl.runtime.settings import Settings


def track(name="t", low=True, holds=False, converged=False, error=0.1, gradient=0.1):
    return SimpleNamespace(ident=name, name=name, low=low, holds=holds, converged=converged, error=error,
                           gradient=gradient, low_error=0.2, tolerance=0.01)


def test_a_for_step_ignores_its_timeout_until_its_time():
    """`for 2` decides alone: at 5 s past a 1 s timeout it is still running, at 2 s it completes."""
    conds = conditions_of([track()], [], [], Settings(), timeout_s=1.0, duration_s=2.0)
    assert [type(c) for c in conds] == [For]
    assert first_ending(conds, Cycle(1.5, True)) is None
    assert first_ending(conds, Cycle(2.0, False)).status == Status.COMPLETED


def test_dropped_comes_before_everything_else():
    """A kept objective not low for a settling window ends the step dropped even in the cycle
    the controller converges."""
    kept = track("held", low=False)
    conds = conditions_of([track(converged=True)], [], [kept], Settings(), timeout_s=5.0, duration_s=None)
    assert isinstance(conds[0], While)
    assert first_ending(conds, Cycle(0.0, True)).status == Status.CONVERGED  # not low for 0 s yet
    ending = first_ending(conds, Cycle(0.25, True))
    assert ending.status == Status.DROPPED and not ending.converged and "held" in ending.message


def test_until_objective_converged_without_it_is_a_failure():
    """With `until X`, the controller converging while X does not hold ends the step failed;
    X holding succeeds."""
    end = track("x", holds=False)
    conds = conditions_of([track()], [end], [], Settings(), timeout_s=5.0, duration_s=None)
    assert first_ending(conds, Cycle(0.1, True)).status == Status.CONVERGED_WITHOUT_OBJECTIVE
    end.holds = True
    assert first_ending(conds, Cycle(0.1, False)).status == Status.OBJECTIVE_HOLDS


def test_timeout_then_stall_in_order():
    """The timeout is checked before the stall, and a step with flat errors and gradients stalls
    after one stall window."""
    mine = [track(low=False, error=1.0, gradient=1.0)]
    conds = conditions_of(mine, [], [], Settings(stall_window_s=2.0), timeout_s=10.0, duration_s=None)
    assert [type(c) for c in conds[-2:]] == [Timeout, Stall]
    assert all(first_ending(conds, Cycle(t / 10, False)) is None for t in range(20))
    assert first_ending(conds, Cycle(2.0, False)).status == Status.STALLED
    assert first_ending(conds, Cycle(10.0, False)).status == Status.TIMEOUT
