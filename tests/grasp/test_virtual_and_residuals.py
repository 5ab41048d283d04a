"""Virtual contacts and residual sensors on stub load-cell readings (no simulator)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from cbl.runtime.convergence import Track
from cbl.runtime.resources import BoundResource
from cbl.runtime.sensors.contact import ContactForce, ContactNormal
from cbl.runtime.sensors.residual import ForceResidual, MomentResidual

R1 = BoundResource("r1", "contact", None, (("r1", 1.0),))
R23 = BoundResource("r23", "contact", None, (("r2", 0.5), ("r3", 0.5)))


def _reading(force, point=None, normal=None):
    est = None if normal is None else SimpleNamespace(point_world=np.asarray(point, float),
                                                      normal_world=np.asarray(normal, float))
    return SimpleNamespace(rotation=np.eye(3), force_n=-np.asarray(force, float), moment_nm=np.zeros(3),
                           estimate=est, centre_world=np.zeros(3) if point is None else np.asarray(point, float))


def _cycle(readings, t=0.0):
    robot = SimpleNamespace(settings=SimpleNamespace(contact_memory_s=0.5))
    return SimpleNamespace(readings=readings, robot=robot, time_s=t)


def _roll_grasp(touch3=True):
    """r1 on one side of a 5 cm roll, r2 and r3 25 mm either side of the opposite point."""
    a = math.asin(0.025 / 0.05)
    n2, n3 = np.array([math.cos(a), math.sin(a), 0.0]), np.array([math.cos(a), -math.sin(a), 0.0])
    return {"r1": _reading([-1, 0, 0], [0.05, 0, 0], [-1, 0, 0]),
            "r2": _reading(0.5 * n2, -0.05 * n2, n2),
            "r3": _reading(0.5 * n3, -0.05 * n3, n3) if touch3 else _reading([0, 0, 0])}


def test_virtual_force_is_members_net_force():
    """sigma_f of a virtual contact is the net force of its members, so r23 tracking the same
    kappa_f as r1 balances it instead of pressing twice as hard."""
    c = _cycle(_roll_grasp())
    f = ContactForce().read(c, (R1, R23)).reshape(2, 3)
    f2, f3 = (-c.readings[n].force_n for n in ("r2", "r3"))
    assert np.allclose(f[1], f2 + f3, atol=1e-12)
    assert np.allclose(f[0], [-1, 0, 0])


def test_virtual_normal_averages_members_and_is_unit():
    """A virtual contact's normal is the (unit) average of its touching members' normals (eq. 4.32),
    so opposed virtual fingers on a roll have zero force residual."""
    c = _cycle(_roll_grasp())
    n = ContactNormal().read(c, (R23,))
    assert np.allclose(n, [1, 0, 0], atol=1e-12)
    assert ForceResidual().read(c, (R1, R23)) == pytest.approx(np.zeros(3), abs=1e-12)
    assert MomentResidual().read(c, (R1, R23)) == pytest.approx(np.zeros(3), abs=1e-12)


def test_virtual_normal_ignores_a_member_off_the_surface():
    """A member that touches nothing does not enter the virtual contact's average normal."""
    c = _cycle(_roll_grasp(touch3=False))
    n2 = c.readings["r2"].estimate.normal_world
    assert np.allclose(ContactNormal().read(c, (R23,)), n2)


def test_residuals_have_no_value_without_contact():
    """With a virtual finger touching nothing the residuals have no value (so 'grasped' cannot
    hold vacuously); with both touching they have one."""
    open_hand = _cycle({n: _reading([0, 0, 0]) for n in ("r1", "r2", "r3")})
    one_side = _cycle({**_roll_grasp(), "r1": _reading([0, 0, 0])})
    both = _cycle(_roll_grasp(touch3=False))
    for sensor in (ForceResidual(), MomentResidual()):
        assert not sensor.has_value(open_hand, (R1, R23))
        assert not sensor.has_value(one_side, (R1, R23))
        assert sensor.has_value(both, (R1, R23))


def test_track_without_value_never_holds():
    """An objective whose error is NaN (no value) is neither low nor converged, and recovers
    once the value returns."""
    t = Track("x", "x", low_error=0.1, tolerance=0.01)
    for k in range(100):
        t.update(k * 0.005, float("nan"), None, 0.25)
    assert not t.holds and not t.low
    for k in range(100, 200):
        t.update(k * 0.005, 0.01, None, 0.25)
    assert t.holds


def test_lost_contact_keeps_last_normal_briefly():
    """sigma_n keeps a contact's last located normal for contact_memory_s after it loses the
    surface (so the sliding force term presses it back), then reads zero."""
    touching = _roll_grasp()
    lost = {**touching, "r1": _reading([0, 0, 0])}
    robot = SimpleNamespace(settings=SimpleNamespace(contact_memory_s=0.5))
    s = ContactNormal()
    s.read(SimpleNamespace(readings=touching, robot=robot, time_s=1.0), (R1,))
    assert np.allclose(s.read(SimpleNamespace(readings=lost, robot=robot, time_s=1.3), (R1,)), [-1, 0, 0])
    assert np.allclose(s.read(SimpleNamespace(readings=lost, robot=robot, time_s=1.6), (R1,)), 0.0)


def test_internal_force_removes_an_equal_share_of_the_weight_and_keeps_a_couple():
    """sigma_fi: two tips squeezing 3 N while carrying a 2.45 N weight equally read the squeeze
    alone; carried unequally (a grasp off the centre of gravity) the difference stays."""
    from cbl.runtime.sensors.internal import InternalForce

    r2 = BoundResource("r2", "contact", None, (("r2", 1.0),))
    up = np.array([0.0, 0.0, 2.45 / 2])
    even = _cycle({"r1": _reading(np.array([3.0, 0, 0]) + up), "r2": _reading(np.array([-3.0, 0, 0]) + up)})
    assert np.allclose(InternalForce().read(even, (R1, r2)), [3, 0, 0, -3, 0, 0], atol=1e-12)
    skew_up = np.array([0.0, 0.0, 0.8])
    uneven = _cycle({"r1": _reading(np.array([3.0, 0, 0]) + up + skew_up),
                     "r2": _reading(np.array([-3.0, 0, 0]) + up - skew_up)})
    fi = InternalForce().read(uneven, (R1, r2)).reshape(2, 3)
    assert np.allclose(fi[0], [3, 0, 0.8]) and np.allclose(fi[1], [-3, 0, -0.8])
