"""Compiled controllers on the simulated Dexter: reaches, composition, sets, force, stall, state."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.robot.resources import contact_frame
from tests.runtime.runtime_helpers import empty_scene, run_text, upright_fingers_scene


def tip_position(robot, contact: str) -> np.ndarray:
    """Where PyBullet (not the controller's Pinocchio model) says a fingertip centre is [m]."""
    return robot.world.link_pose(contact_frame(contact))[0]


@pytest.mark.sim
def test_eq_3_5_gradient_matches_finite_differences():
    """J^T K e of the position controller equals -d phi/d q by central differences (eq. 3.5, 3.14)."""
    from cbl.runtime.effectors.kinematic import PositionJacobian
    from cbl.runtime.potentials.quadratic import PositionPotential
    from cbl.runtime.resources import BoundResource
    from cbl.runtime.state import Robot
    from cbl.sim.scene_world import SceneWorld

    sw = SceneWorld(empty_scene(), settle_s=0.0)
    try:
        robot = Robot(sw)
        rng = np.random.default_rng(1)
        r1 = (BoundResource("r1", "contact", None, (("r1", 1.0),)),)
        kin, phi, k = robot.kin, PositionPotential(), 4.0
        for _ in range(3):
            q_act = robot._readout @ robot.sense().q + rng.normal(0, 0.2, robot.n)
            s = robot.coupling()
            q = s @ q_act + (robot.sense().q - s @ (robot._readout @ robot.sense().q))
            target = kin.frame_pose(q, contact_frame("r1")).position + rng.normal(0, 0.05, 3)

            def potential(dq):
                x = kin.frame_pose(q + s @ dq, contact_frame("r1")).position
                return phi.value(target - x, k)

            robot.pin.computeJointJacobians(kin.model, kin.data, q)
            robot.pin.updateFramePlacements(kin.model, kin.data)
            from cbl.runtime.state import Cycle

            cycle = Cycle(robot, q, {}, 0.0)
            x = cycle.frame_position(contact_frame("r1"))
            analytic = PositionJacobian().jacobian(cycle, r1).T @ phi.gradient(target - x, k)
            h = 1e-6
            numeric = np.array([-(potential(h * e) - potential(-h * e)) / (2 * h) for e in np.eye(robot.n)])
            assert np.abs(analytic - numeric).max() < 1e-6 * max(1.0, np.abs(numeric).max())
    finally:
        sw.close()


@pytest.mark.parametrize("contact,target", [("r1", (0.50, -0.30, 0.90)), ("l1", (0.45, 0.20, 0.85))])
@pytest.mark.sim
def test_position_reach_converges_within_millimetres(contact, target):
    """phi_p|tau_p(c)^sigma_p(c)(x) converges and the fingertip ends within 5 mm of x."""
    x = ", ".join(f"{v:.2f}" for v in target)
    run, _, robot = run_text(f"use dexter\nrun phi_p|tau_p({contact})^sigma_p({contact})([{x}]) timeout 5\n")
    step = run.steps[0]
    assert step.status == "converged" and step.low_error
    measured = np.linalg.norm(robot.final_tip[contact] - np.array(target))
    assert measured < 0.005
    assert step.objectives[0].error < 0.005


@pytest.mark.sim
def test_posture_subject_to_position_keeps_the_fingertip():
    """A posture controller under a position controller lowers the posture error while the
    fingertip stays within 5 mm of its target (task null space of tau_p)."""
    run, program, _ = run_text("use dexter\n"
                               "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) timeout 5\n"
                               "run phi_k|tau_k(right_arm)^sigma_k(right_arm) <| "
                               "phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) timeout 3\n",
                               scene=upright_fingers_scene())  # open flat fingers would brush the table
    tracks = {t.name: t for t in program.executor.tracks}
    tip = tracks["phi_p^sigma_p(r1)([0.5, -0.3, 0.9])"]
    posture = tracks["phi_k^sigma_k(right_arm)"]
    assert max(tip.errors) < 0.005
    assert posture.errors[-1] < 0.5 * posture.errors[0]


@pytest.mark.sim
def test_set_reference_servos_to_the_nearest_member():
    """With two reference positions the controller goes to the one nearer the fingertip (eq. 3.5)."""
    run, _, robot = run_text("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)"
                             "({[0.30, -0.60, 1.20], [0.50, -0.30, 0.90]}) timeout 5\n")
    assert run.steps[0].status == "converged"
    assert np.linalg.norm(robot.final_tip["r1"] - [0.50, -0.30, 0.90]) < 0.005


@pytest.mark.sim
def test_plane_reference_puts_three_contacts_on_a_plane():
    """plane(centroid, cone(z, pi/2)) moves r1, r2, r3 onto a vertical plane through their
    centroid (eq. 7.10-7.13): the smallest spread of the contacts off that plane vanishes."""
    run, _, robot = run_text("use dexter\nrun phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)"
                             "(plane(sigma_p({r1, r2, r3}), cone(unit([0.0, 0.0, 1.0]), pi / 2))) timeout 4\n",
                             scene=upright_fingers_scene())
    assert run.steps[0].objectives[0].error < 0.005
    pts = np.array([robot.final_tip[c] for c in ("r1", "r2", "r3")])
    d = pts - pts.mean(axis=0)
    # the best vertical plane leaves the least horizontal spread along its normal
    horizontal = d[:, :2]
    assert np.linalg.svd(horizontal, compute_uv=False)[-1] < 0.005


@pytest.mark.sim
def test_virtual_contact_moves_the_centroid_of_its_members():
    """phi_p on r23 = {r2, r3} moves the average of r2 and r3 to the target (eq. 4.32-4.34)."""
    run, _, robot = run_text("use dexter\nrun phi_p|tau_p(r23)^sigma_p(r23)([0.45, -0.30, 0.88]) timeout 5\n")
    assert run.steps[0].status == "converged"
    centroid = (robot.final_tip["r2"] + robot.final_tip["r3"]) / 2
    assert np.linalg.norm(centroid - [0.45, -0.30, 0.88]) < 0.005


@pytest.mark.sim
def test_force_controller_presses_the_table_to_its_reference():
    """After a reach just above the table, phi_f on r1 reaches a 2 N downward force within 10%."""
    run, _, robot = run_text("use dexter\n"
                             "run phi_p|tau_p(r1)^sigma_p(r1)([0.47, -0.25, 0.765]) timeout 5\n"
                             "run phi_f|tau_f(r1)^sigma_f(r1)([0.0, 0.0, -2.0]) timeout 5\n")
    assert [s.status for s in run.steps] == ["converged", "converged"]
    from cbl.runtime.sensors.contact import ContactForce

    f = ContactForce().leaf(robot.final, "r1")
    assert abs(np.linalg.norm(f) - 2.0) < 0.2 and f[2] < -1.8


@pytest.mark.sim
def test_state_bit_drops_when_an_objective_stops_holding():
    """An objective that held after its step drops out of the state when the next step moves
    the fingertip away (eq. 3.38-3.39, re-evaluated for controllers no longer running)."""
    run, _, _ = run_text("use dexter\n"
                         "objective at_a = phi_p^sigma_p(r1)([0.50, -0.30, 0.90])\n"
                         "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) until at_a timeout 5\n"
                         "run phi_p|tau_p(r1)^sigma_p(r1)([0.45, -0.20, 0.85]) timeout 5\n")
    assert run.objectives[0] == "at_a"
    first, second = run.steps
    assert first.status == "objective-holds" and first.state_bits.endswith("1")
    assert second.status == "converged" and second.state_bits[-1] == "0"
    assert run.state_bits == second.state_bits


@pytest.mark.sim
def test_unreachable_target_stalls_before_its_timeout():
    """A reach far outside the workspace ends as stalled (not converged) well before the limit."""
    run, _, _ = run_text("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([2.0, -0.30, 0.90]) timeout 20\n")
    step = run.steps[0]
    assert step.status == "stalled" and not step.converged and not step.low_error
    assert not run.ok
    assert step.simulated_s < 10.0
