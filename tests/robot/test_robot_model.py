"""The generated URDF against the DH table, PyBullet against Pinocchio, Jacobians and coupling."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.robot import names
from cbl.robot.coupling import (FingerClutch, actuated_dofs, coupling_matrix, finger_dof,
                                full_from_actuated)
from cbl.robot.params import default_params
from cbl.robot.resources import CONTACTS, contact_frame
from cbl.robot.transforms import dh_chain


def _random_q(kin, rng):
    return rng.uniform(kin.lower, kin.upper)


@pytest.mark.parametrize("side", names.SIDES)
def test_urdf_matches_dh_table(kin, side):
    """Each WAM's DH frames computed from the table equal the generated URDF's frames."""
    rng = np.random.default_rng(1)
    p = default_params()
    worst = 0.0
    for _ in range(50):
        q = _random_q(kin, rng)
        arm = [q[kin.index(names.arm_joint(side, i))] for i in range(1, 8)]
        base = kin.frame_pose(q, names.arm_link(side, 0))
        t0 = np.eye(4)
        t0[:3, :3], t0[:3, 3] = base.rotation, base.position
        t0[:3, 3] += base.rotation @ np.array([0, 0, p.wam.base_to_shoulder_m])
        dh = dh_chain(p.wam.dh, arm)
        hand = t0 @ dh[-1]  # DH frame 7 is the hand mount
        palm = kin.frame_pose(q, names.palm_link(side), update=False)
        worst = max(worst, np.abs(hand[:3, 3] - palm.position).max(),
                    np.abs(hand[:3, :3] - palm.rotation).max())
        for i in (2, 4):  # shoulder and elbow DH frames equal link frames i+1 at zero angle
            link = kin.frame_pose(q, names.arm_link(side, i + 1), update=False)
            worst = max(worst, np.abs((t0 @ dh[i - 1])[:3, 3] - link.position).max())
    assert worst < 1e-12


def _pybullet_fk_and_jacobians(q_by_name):
    import pybullet as pb

    from cbl.sim.world import World

    w = World()
    try:
        w.set_joint_positions(q_by_name)
        # calculateJacobian wants (and returns) movable joints in PyBullet index order
        order = sorted(w.movable_joints, key=w.joint_index.get)
        q = np.array([q_by_name[n] for n in order])
        out = {}
        for c in CONTACTS:
            link = w.link_index[contact_frame(c)]
            st = pb.getLinkState(w.robot_id, link, computeForwardKinematics=True,
                                 physicsClientId=w.cid)
            jl, ja = pb.calculateJacobian(w.robot_id, link, [0, 0, 0], q.tolist(),
                                          [0.0] * len(q), [0.0] * len(q), physicsClientId=w.cid)
            out[c] = (np.array(st[4]), np.array(st[5]), np.vstack([np.array(jl), np.array(ja)]))
        return out, order
    finally:
        w.close()


@pytest.mark.sim
def test_pybullet_and_pinocchio_agree_on_fingertips(kin):
    """Fingertip positions, orientations and Jacobians agree between PyBullet and Pinocchio."""
    import pybullet as pb

    rng = np.random.default_rng(2)
    worst_p = worst_r = worst_j = 0.0
    for _ in range(5):
        q = _random_q(kin, rng)
        by_name = {n: q[kin.index(n)] for n in kin.joint_names}
        bullet, order = _pybullet_fk_and_jacobians(by_name)
        cols = [kin.index(n) for n in order]
        for c, (pos, orn, jac) in bullet.items():
            pose = kin.frame_pose(q, contact_frame(c))
            rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
            worst_p = max(worst_p, np.abs(pose.position - pos).max())
            worst_r = max(worst_r, np.abs(pose.rotation - rot).max())
            worst_j = max(worst_j, np.abs(kin.frame_jacobian(q, contact_frame(c))[:, cols]
                                          - jac).max())
    print(f"max |FK| deviation {worst_p:.2e} m, rotation {worst_r:.2e}, Jacobian {worst_j:.2e}")
    assert worst_p < 1e-6 and worst_r < 1e-6 and worst_j < 1e-6


def test_jacobians_match_finite_differences(kin):
    """Fingertip frame Jacobians equal central finite differences of forward kinematics."""
    rng = np.random.default_rng(3)
    h = 1e-6
    worst = 0.0
    for _ in range(5):
        q = _random_q(kin, rng)
        for c in CONTACTS:
            frame = contact_frame(c)
            jac = kin.frame_jacobian(q, frame)
            num = np.zeros((6, kin.nq))
            for k in range(kin.nq):
                dq = np.zeros(kin.nq)
                dq[k] = h
                a, b = kin.frame_pose(q + dq, frame), kin.frame_pose(q - dq, frame)
                num[:3, k] = (a.position - b.position) / (2 * h)
                dr = a.rotation @ b.rotation.T  # small rotation, world axes
                num[3:, k] = np.array([dr[2, 1] - dr[1, 2], dr[0, 2] - dr[2, 0],
                                       dr[1, 0] - dr[0, 1]]) / (4 * h)
            worst = max(worst, np.abs(jac - num).max())
    assert worst < 1e-6


def test_point_jacobian_of_contact_point(kin):
    """The Jacobian of a point on the fingertip sphere matches finite differences."""
    rng = np.random.default_rng(4)
    q = _random_q(kin, rng)
    offset = np.array([0.0, 0.006, 0.008])
    frame = contact_frame("r1")
    jac = kin.point_jacobian(q, frame, offset)

    def point(qq):
        pose = kin.frame_pose(qq, frame)
        return pose.position + pose.rotation @ offset

    num = np.column_stack([(point(q + e) - point(q - e)) / 2e-6
                           for e in np.eye(kin.nq) * 1e-6])
    assert np.abs(jac - num).max() < 1e-6


def test_coupling_matrix_regimes(kin):
    """S couples distal = proximal/3 before breakaway, distal alone after; spread moves F1, F2."""
    dofs = actuated_dofs()
    s = coupling_matrix(kin.joint_names)
    assert s.shape == (34, 26)
    col = dofs.index(finger_dof("right", "f3"))
    prox, dist = kin.index("right_f3_prox"), kin.index("right_f3_dist")
    assert s[prox, col] == 1.0 and s[dist, col] == pytest.approx(1 / 3)
    assert np.count_nonzero(s[:, col]) == 2
    broken = coupling_matrix(kin.joint_names, {"right_f3": FingerClutch(True, 0.8)})
    assert broken[prox, col] == 0.0 and broken[dist, col] == pytest.approx(1 / 3)
    sc = dofs.index("right_spread")
    assert s[kin.index("right_f1_spread"), sc] == 1 and s[kin.index("right_f2_spread"), sc] == 1
    assert np.count_nonzero(s[:, sc]) == 2
    q = full_from_actuated({"right_f3": 1.2}, {"right_f3": FingerClutch(True, 0.8)})
    assert q == {"right_f3_prox": 0.8, "right_f3_dist": pytest.approx(0.4)}


def test_actuated_jacobian_is_full_times_coupling(kin):
    """J_act = J_full S predicts the fingertip motion of a small actuated finger move."""
    rng = np.random.default_rng(5)
    q_act = {"right_f1": 0.7, "right_spread": 0.4}
    q = kin.q(full_from_actuated(q_act))
    q[[kin.index(j) for j in names.arm_joints("right")]] = rng.uniform(-1, 1, 7)
    s = coupling_matrix(kin.joint_names)
    j_act = kin.frame_jacobian(q, contact_frame("r2"))[:3] @ s
    dofs = actuated_dofs()
    delta = 1e-5
    moved = dict(q_act, right_f1=0.7 + delta)
    q2 = q.copy()
    for name, v in full_from_actuated(moved).items():
        q2[kin.index(name)] = v
    dp = kin.frame_pose(q2, contact_frame("r2")).position - \
        kin.frame_pose(q, contact_frame("r2")).position
    assert np.allclose(dp / delta, j_act[:, dofs.index("right_f1")], atol=1e-4)


def test_every_link_has_positive_definite_inertia():
    """Every generated link has a positive mass and a positive definite inertia."""
    from cbl.robot.urdf import build_model

    for link in build_model().links:
        assert link.mass_kg > 0
        assert np.all(np.linalg.eigvalsh(link.inertia) > 0), link.name
