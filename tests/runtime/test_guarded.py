"""The guarded move's rules that need no simulation (cbl/runtime/guarded.py and the executor's
stop where a tip strikes); tests/grasp/test_guarded_move.py measures them on the table."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from cbl.runtime.execute import stopped_where_struck
from cbl.runtime.guarded import cap_speed


def test_the_approach_is_scaled_down_to_the_cap_and_never_up():
    """A subordinate moving a guarded tip at 0.3 m/s is scaled to 0.1 m/s, direction kept; one
    at 0.05 m/s is left alone; a cap of 0 bounds nothing."""
    tip = np.array([[1.0, 0.0], [0.0, 2.0], [0.0, 0.0]])
    fast = np.array([0.3, 0.0])
    assert np.allclose(cap_speed(fast, [tip], 0.1), [0.1, 0.0])
    slow = np.array([0.0, 0.025])
    assert cap_speed(slow, [tip], 0.1) is slow
    assert cap_speed(fast, [tip], 0.0) is fast


def test_a_strike_stops_only_the_arm_joints_that_move_the_struck_tip():
    """The targets of the arm joints in the struck tip's Jacobian become where those joints
    are; a finger DOF in it and an arm joint outside it keep their targets."""
    j = np.zeros((6, 4))
    j[:3, 0] = [0.1, 0.0, 0.2]  # an arm joint that moves the tip
    j[:3, 2] = [0.0, 0.3, 0.0]  # the tip's finger
    cycle = SimpleNamespace(robot=SimpleNamespace(n=4, arm=np.array([True, True, False, False])),
                            q_act=np.array([1.0, 2.0, 3.0, 4.0]), jacobian=lambda frame: j)
    targets = np.array([1.5, 2.5, 3.5, 4.5])
    assert stopped_where_struck(cycle, targets, {"r1"}).tolist() == [1.0, 2.5, 3.5, 4.5]
