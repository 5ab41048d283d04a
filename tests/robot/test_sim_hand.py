"""Servo, finger coupling and breakaway in simulation; load-cell contact sensing."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.robot.resources import contact_frame
from cbl.robot.transforms import quat_from_matrix
from cbl.sim.contacts import merged_contact, tip_contacts
from cbl.sim.loadcell import LoadCells, estimate_contact


@pytest.mark.sim
def test_servo_holds_ready_pose(world):
    """With gravity compensation the servo holds the ready pose to within 1e-4 rad."""
    q0, _ = world.joint_state()
    world.settle(0.5)
    q1, _ = world.joint_state()
    assert np.abs(q1 - q0).max() < 1e-4


@pytest.mark.sim
def test_servo_tracks_commands_and_clips_to_limits(world):
    """Arm and finger targets are reached and a target beyond a limit stops at the limit."""
    s = world.servo
    s.command({"right_j4": s.target["right_j4"] - 0.3, "right_f2": 1.0, "left_j6": 5.0})
    world.settle(1.5)
    q = world.joint_positions()
    assert q["right_j4"] == pytest.approx(s.target["right_j4"], abs=2e-3)
    assert q["right_f2_prox"] == pytest.approx(1.0, abs=0.02)
    assert q["right_f2_dist"] == pytest.approx(1.0 / 3, abs=0.02)
    assert q["left_j6"] <= 1.6 + 1e-3 and q["left_j6"] == pytest.approx(1.6, abs=5e-3)


@pytest.mark.sim
def test_spread_moves_f1_and_f2_together(world):
    """One spread command turns F1 and F2 by the same angle."""
    world.servo.command({"right_spread": 0.8})
    world.settle(1.0)
    q = world.joint_positions()
    assert q["right_f1_spread"] == pytest.approx(0.8, abs=0.01)
    assert q["right_f2_spread"] == pytest.approx(q["right_f1_spread"], abs=0.005)


@pytest.mark.sim
def test_breakaway_proximal_stops_distal_keeps_closing(world):
    """A finger closing on an obstacle at its proximal link breaks away: the proximal joint
    stops, the distal joint closes on alone."""
    pb = world.pb
    pos, rot = world.link_pose("right_palm")
    h = world.params.hand
    centre = pos + rot @ np.array([0.0, 0.0, h.flexion_height_m + 0.030])
    half = [0.03, 0.025, 0.006]  # palm axes: F3 sits at +y, 25 mm beyond the block's face
    block = pb.createMultiBody(
        0, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=world.cid),
        -1, basePosition=centre.tolist(), baseOrientation=list(quat_from_matrix(rot)),
        physicsClientId=world.cid)
    world.servo.command({"right_f3": 2.4})
    world.settle(2.5)
    q = world.joint_positions()
    clutch = world.servo.clutches()["right_f3"]
    assert pb.getContactPoints(bodyA=world.robot_id, bodyB=block, physicsClientId=world.cid)
    assert clutch.broken
    # stopped by the block, far from the 2.4 target (the open finger lies nearly flat, so it
    # meets the block above the palm only after passing upright at proximal_rest_rad)
    assert h.proximal_rest_rad < q["right_f3_prox"] < 2.1
    assert q["right_f3_prox"] <= clutch.proximal_hold_rad + 0.02  # never closed further
    # the distal kept closing past the coupling (toward its 0.84 rad limit)
    assert q["right_f3_dist"] > clutch.proximal_hold_rad / 3 + 0.1
    # opening re-engages the clutch and the coupling returns
    world.servo.command({"right_f3": 0.0})
    world.settle(2.0)
    q = world.joint_positions()
    assert not world.servo.clutches()["right_f3"].broken
    assert q["right_f3_prox"] < 0.02 and q["right_f3_dist"] < 0.02


@pytest.mark.sim
def test_free_finger_does_not_break_away(world):
    """A finger closing in free space keeps distal = proximal / 3 all the way."""
    world.servo.command({"right_f2": 2.4})
    for _ in range(6):
        world.settle(0.3)
        q = world.joint_positions()
        assert q["right_f2_dist"] == pytest.approx(q["right_f2_prox"] / 3, abs=0.02)
    assert not world.servo.clutches()["right_f2"].broken
    assert q["right_f2_prox"] > 2.3


@pytest.mark.parametrize("seed", range(20))
def test_contact_formula_recovers_point_and_torsion(seed):
    """The intrinsic contact sensing formula inverts m = p' x f + s p' on the sphere."""
    rng = np.random.default_rng(seed)
    radius = 0.01
    normal = rng.normal(size=3)
    normal /= np.linalg.norm(normal)
    p = radius * normal
    tangent = np.cross(normal, rng.normal(size=3))
    force = -rng.uniform(0.5, 5) * normal + rng.uniform(0, 0.5) * tangent  # pushes inward
    torsion = rng.uniform(-1e-3, 1e-3) if seed % 2 else 0.0
    moment = np.cross(p, force) + torsion * normal
    est, s_est = estimate_contact(force, moment, radius)
    assert np.allclose(est, p, atol=1e-9)
    assert s_est == pytest.approx(torsion, abs=1e-9)


def _press_case(world, kind, press):
    s, cells = world.servo, LoadCells(world)
    s.command({"right_f1": 1.2, "right_f2": 1.2})  # lift F1 and F2 away; r1 points down
    world.settle(1.0)
    if kind == "box":
        pos, _ = world.link_pose(contact_frame("r1"))
        world.add_object("box", "butter_cracker_box", [pos[0], pos[1], 0.786])
    else:
        press(world, s, cells, "r1", [0, 0, 1], speed_m_s=0.1, force_n=1e9, timeout_s=0.8)
        pos, _ = world.link_pose(contact_frame("r1"))
        # a towel roll lying along x, fixed (mass 0), its axis 2 cm beside the fingertip so
        # the tip lands on the curved side with a tilted normal
        world.add_object("roll", "towel_roll", [pos[0], pos[1] + 0.02, 0.80],
                         [0, 0.7071067811865476, 0, 0.7071067811865476], mass_kg=0.0)
    world.settle(0.3)
    return cells, np.array([0.0, 0.0, -1.0]), 2.0


@pytest.mark.parametrize("kind", ["box", "towel_roll"])
@pytest.mark.sim
def test_loadcell_contact_matches_ground_truth(world, kind, press):
    """A fingertip pressed on a box and on the towel roll: the load-cell contact point lies
    within 2 mm of PyBullet's contact and its normal within 5 degrees."""
    tip = "r1"
    cells, direction, force = _press_case(world, kind, press)
    assert press(world, world.servo, cells, tip, direction, speed_m_s=0.02, force_n=force,
                 timeout_s=5.0)
    reading = cells.read(tip)
    truth = merged_contact(tip_contacts(world, tip))
    assert reading.estimate is not None and truth is not None
    err_mm = 1000 * np.linalg.norm(reading.estimate.point_world - truth[0])
    err_deg = np.degrees(np.arccos(np.clip(-reading.estimate.normal_world @ truth[1], -1, 1)))
    print(f"{kind}: contact error {err_mm:.4f} mm, normal error {err_deg:.4f} deg, "
          f"force {np.linalg.norm(reading.force_n):.2f} N")
    assert err_mm < 2.0 and err_deg < 5.0
    others = cells.read_all()
    assert not others["r2"].in_contact and not others["l1"].in_contact
    assert 10 < np.degrees(np.arccos(-truth[1] @ direction)) or kind == "box"  # tilted normal


@pytest.mark.sim
def test_loadcell_reads_zero_without_contact(world):
    """With no contact the weight-compensated load cells read under the threshold."""
    world.settle(0.2)
    for reading in LoadCells(world).read_all().values():
        assert np.linalg.norm(reading.force_n) < 0.01 and reading.estimate is None


@pytest.mark.sim
def test_finger_held_on_its_open_stop_does_not_break_away(world):
    """A finger whose proximal link is held at its open stop while the motor closes does not
    break away (the clutch slips only when the link is blocked while closing): a roll pressed
    onto an open finger once froze its proximal joint at 0 this way."""
    pb = world.pb
    link = world.link_index["right_f2_proximal"]
    palm = world.link_index["right_palm"]
    world.set_joint_positions({"right_f2_prox": 0.0, "right_f2_dist": 0.0})
    world.servo.hold_current()
    # pin the proximal link to the palm where it is: the finger cannot move off its stop
    pin = pb.createConstraint(world.robot_id, palm, world.robot_id, link, pb.JOINT_FIXED, [0, 0, 0],
                              *_relative_frame(world, palm, link), physicsClientId=world.cid)
    pb.changeConstraint(pin, maxForce=1e4, physicsClientId=world.cid)
    world.servo.command({"right_f2": 0.6})
    world.settle(1.0)
    assert world.joint_positions()["right_f2_prox"] < 0.05
    assert not world.servo.clutches()["right_f2"].broken
    pb.removeConstraint(pin, physicsClientId=world.cid)


def _relative_frame(world, parent: int, child: int):
    """Child link frame in the parent link's frame: (parent position, child position,
    parent orientation, child orientation) arguments of a fixed constraint."""
    pb = world.pb
    ps = pb.getLinkState(world.robot_id, parent, physicsClientId=world.cid)
    cs = pb.getLinkState(world.robot_id, child, physicsClientId=world.cid)
    inv_p, inv_o = pb.invertTransform(ps[0], ps[1])
    rel_p, rel_o = pb.multiplyTransforms(inv_p, inv_o, cs[0], cs[1])
    return rel_p, [0, 0, 0], rel_o, [0, 0, 0, 1]
