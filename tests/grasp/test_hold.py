"""Holding and lifting (thesis section 5.2, the lift of 7.4.2): the grasp force controller in the
object frame (eq. 5.7), and ``cbl experiment hold`` on the towel roll and the lying butter-cracker
box grasped near and far from its centre of gravity."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.experiments.hold import HOLD_THRESHOLD_N, LIFT_M, hold_errors
from cbl.runtime.effectors.force import rigid_motions
from tests.cli import cbl


def test_object_frame_removes_exactly_the_rigid_motions():
    """On random contact sets, P = I - Q Q^T of tau_gf is an idempotent symmetric projector that
    annihilates every rigid motion v + w x (x_i - c) and keeps a squeeze along the contact line."""
    rng = np.random.default_rng(3)
    for k in (2, 3):
        for _ in range(20):
            points = [rng.normal(scale=0.05, size=3) for _ in range(k)]
            q = rigid_motions(points)
            assert q.shape[1] == (5 if k == 2 else 6)
            p = np.eye(3 * k) - q @ q.T
            assert np.allclose(p @ p, p) and np.allclose(p, p.T)
            v, w = rng.normal(size=3), rng.normal(size=3)
            c = np.mean(points, axis=0)
            rigid = np.concatenate([v + np.cross(w, x - c) for x in points])
            assert np.allclose(p @ rigid, 0.0, atol=1e-12)
            d = points[1] - points[0]
            squeeze = np.zeros(3 * k)
            squeeze[:3], squeeze[3:6] = d, -d
            assert np.allclose(p @ squeeze, squeeze, atol=1e-12)


def test_hold_error_ignores_the_weight_share_and_sees_a_couple():
    """A lifted object's weight shared equally by the two sides leaves the internal-force error
    at zero, while equal and opposite tangential forces (a moment about the centroid) raise it."""
    p = [np.array([0.05, 0.0, 0.0]), np.array([-0.05, 0.0, 0.0])]
    weight = [np.array([-3.0, 0.0, 1.9]), np.array([3.0, 0.0, 1.9])]
    internal, raw, squeeze = hold_errors(p, weight, 60.0)
    assert internal < 1e-12 and squeeze < 1e-12 and raw == pytest.approx(1.9 * math.sqrt(2))
    couple = [np.array([-3.0, 0.0, 1.9 + 0.5]), np.array([3.0, 0.0, 1.9 - 0.5])]
    internal, _, squeeze = hold_errors(p, couple, 60.0)
    assert internal == pytest.approx(0.5 * math.sqrt(2)) and squeeze < 1e-12


def test_bad_arguments_are_diagnosed_with_exit_2():
    """An offset on the upright roll and an unknown object end with a message and exit 2, not
    a traceback."""
    def run(*a):
        return cbl("experiment", "hold", *a)

    r = run("--object", "towel_roll", "--offset-m", "0.05")
    assert r.returncode == 2 and "stands upright" in r.stderr and "Traceback" not in r.stderr
    r = run("--object", "teapot")
    assert r.returncode == 2 and "invalid choice" in r.stderr
    r = run("--object", "cracker_box", "--offset-m", "0.3")
    assert r.returncode == 2 and "too far" in r.stderr and "Traceback" not in r.stderr
    def cli(*a):
        return cbl("experiment", *a)

    r = cli("hold", "--object", "towel_roll", "--offset-m", "0.05")
    assert r.returncode == 2 and "stands upright" in r.stderr and "Traceback" not in r.stderr
    r = cli("grasp", "--trials", "0")
    assert r.returncode == 2 and "--trials must be at least 1" in r.stderr


pytest.importorskip("pybullet")


@pytest.fixture(scope="module")
def roll():
    """One grasp-hold-lift trial of the towel roll."""
    from cbl.experiments.hold import run_hold

    return run_hold("towel_roll")


@pytest.fixture(scope="module")
def box():
    """The lying box grasped at its centre and 8 cm from it along its long axis."""
    from cbl.experiments.hold import run_hold

    return run_hold("cracker_box", 0.0), run_hold("cracker_box", 0.08)


@pytest.mark.sim
def test_towel_roll_is_lifted_10_cm_and_held(roll):
    """The roll ends at least 9.5 cm higher, never dropped, with the hold objective's internal-
    force error under its threshold for the whole 2 s hold and each side pressing over 2.1 N."""
    assert roll.grasped and roll.lifted and not roll.dropped
    assert roll.lift_m >= 0.95 * LIFT_M
    assert roll.held and roll.hold_error_max_hold_n < HOLD_THRESHOLD_N
    assert [s.status for s in roll.steps[-2:]] == ["objective-holds", "completed"]
    hold = [s for s in roll.trace if s.phase == "hold"]
    assert hold[-1].t_s - hold[0].t_s >= 1.9
    assert min(roll.force_mean_n) > 2.1


@pytest.mark.sim
def test_grasp_force_controller_drives_the_squeeze_to_its_reference(roll):
    """During the hold the squeeze along the contact line, the part of the error tau_gf acts on,
    stays within 0.1 N of sigma_c, and the roll turns less than 5 degrees in the grasp."""
    assert roll.squeeze_error_max_hold_n < 0.1
    assert roll.object_tilt_max_rad < math.radians(5)


@pytest.mark.sim
def test_box_far_from_its_centre_drops_the_hold_objective_near_it_holds(box):
    """Grasped at its centre the box is lifted and held; grasped 8 cm from it, the box pivots
    in the grasp, its internal-force error exceeds the threshold during the hold (several times
    the near grasp's), and the lift falls short."""
    near, far = box
    assert near.grasped and far.grasped
    assert near.lifted and near.held
    assert [s.status for s in near.steps[-2:]] == ["objective-holds", "completed"]
    # far: the transport's `while held` ends it, the thesis's drop-out, in the program itself,
    # once the box is off the table (the clear step lifted it first, whether or not its tips
    # reached the clear targets within their 5 mm)
    assert far.steps[-2].status == "dropped"
    clear = [s for s in far.trace if s.phase == "clear"]
    assert clear and clear[-1].lift_m > 0.005
    lift = [s for s in far.trace if s.phase == "transport"]
    assert lift and all(s.lift_m > 0.005 and s.hold_error_n > HOLD_THRESHOLD_N for s in lift)
    assert all(s.hold_error_n < HOLD_THRESHOLD_N for s in near.trace if s.phase == "transport")
    assert near.object_tilt_max_rad < math.radians(5)
    assert not far.held and far.hold_error_median_hold_n > HOLD_THRESHOLD_N
    assert far.hold_error_median_hold_n > 3 * near.hold_error_median_hold_n
    assert far.object_tilt_max_rad > math.radians(10)
    assert far.lift_m < 0.95 * LIFT_M
