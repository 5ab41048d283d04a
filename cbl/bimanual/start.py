"""The held start of the bimanual case study (thesis section 5.5.3): the beach ball resting on the
open left hand, palm up beneath it (the left hand opposing gravity), the right hand palm down
just above it, so that a guarded move of the right hand and the grasp force controller reach
the start state 10000001111 (held left/right, left/gravity grasp, both hands touching).

This is the experiment's set-up, as the reach before the thesis's manipulation was: it knows
where the ball is. Joint angles come from damped least squares on each palm frame; the scene
file stores them (``scenes/beach_ball_held.json``, written by ``experiments/bimanual/start.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.robot import names
from cbl.robot.coupling import full_from_actuated
from cbl.robot.resources import contact_frame

# Palm frame z points from the palm toward the fingers: up for the cradling left hand, down for
# the right hand above the ball. F3 (palm +y) toward the robot's left on both.
PALM_UP = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
PALM_DOWN = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])


def facing_centre(angle_deg: float, spin_rad: float) -> np.ndarray:
    """A palm rotation whose z axis points at the ball's centre from the contact at
    ``angle_deg`` around it in the frontal (y, z) plane (0 below, 90 on the robot's right,
    180 on top), turned by ``spin_rad`` about that axis."""
    t = math.radians(angle_deg)
    z = np.array([0.0, math.sin(t), math.cos(t)])
    x0 = np.array([1.0, 0.0, 0.0])
    x = math.cos(spin_rad) * x0 + math.sin(spin_rad) * np.cross(z, x0)
    return np.column_stack([x, np.cross(z, x), z])


@dataclass(frozen=True)
class HandPlacement:
    """One hand of the start: its palm rotation, the motor angle of F1 and F2 and of F3 (set so
    that the three tips touch a sphere together), the spread, and the gap [m] between the nearest
    fingertip surface and the ball (0: touching)."""

    side: str
    rotation: np.ndarray
    flexion_rad: float
    f3_flexion_rad: float
    spread_rad: float
    gap_m: float


def hand_joints(side: str, flexion_rad: float, f3_flexion_rad: float, spread_rad: float,
                params) -> dict[str, float]:
    """Joint angles of an open hand: F1 and F2 at ``flexion_rad``, F3 at ``f3_flexion_rad``."""
    act = {f"{side}_spread": spread_rad, f"{side}_f1": flexion_rad, f"{side}_f2": flexion_rad,
           f"{side}_f3": f3_flexion_rad}
    return full_from_actuated(act, params=params)


def _tips(side: str) -> tuple[str, ...]:
    return ("l1", "l2", "l3") if side == "left" else ("r1", "r2", "r3")


def palm_offset(kin, q: np.ndarray, side: str, ball_radius_m: float, tip_radius_m: float) -> float:
    """Distance [m] along the palm's z axis from the palm to the centre of a ball that the open
    fingertips of the hand in ``q`` touch without any tip inside it (the farthest tip decides)."""
    palm = kin.frame_pose(q, names.palm_link(side))
    tips = [palm.rotation.T @ (kin.frame_pose(q, contact_frame(c)).position - palm.position) for c in _tips(side)]
    reach = ball_radius_m + tip_radius_m
    return max(float(t[2]) + math.sqrt(max(reach ** 2 - t[0] ** 2 - t[1] ** 2, 0.0)) for t in tips)


def solve_hand(kin, params, q: np.ndarray, hand: HandPlacement, centre: np.ndarray, ball_radius_m: float,
               iterations: int = 400) -> tuple[np.ndarray, float]:
    """Arm joints putting ``hand``'s palm so its open fingertips touch (or clear by ``gap_m``) the
    ball at ``centre``, by damped least squares on the palm frame.

    Returns:
        (configuration, remaining palm error [m + rad]).
    """
    q = q.copy()
    for joint, v in hand_joints(hand.side, hand.flexion_rad, hand.f3_flexion_rad, hand.spread_rad, params).items():
        q[kin.index(joint)] = v
    offset = palm_offset(kin, q, hand.side, ball_radius_m + hand.gap_m, params.hand.tip_radius_m)
    target = centre - offset * hand.rotation[:, 2]
    cols = [kin.index(j) for j in names.arm_joints(hand.side)]
    lo = np.array([params.wam.limits[i].lower_rad for i in range(7)]) + 0.05
    hi = np.array([params.wam.limits[i].upper_rad for i in range(7)]) - 0.05
    frame = names.palm_link(hand.side)
    err = float("inf")
    for _ in range(iterations):
        fp = kin.frame_pose(q, frame)
        e_pos = target - fp.position
        r_err = hand.rotation @ fp.rotation.T
        angle = math.acos(max(-1.0, min(1.0, (np.trace(r_err) - 1) / 2)))
        axis = np.array([r_err[2, 1] - r_err[1, 2], r_err[0, 2] - r_err[2, 0], r_err[1, 0] - r_err[0, 1]])
        e_rot = axis / (2 * math.sin(angle)) * angle if angle > 1e-9 else 0.5 * axis
        err = float(np.linalg.norm(e_pos) + np.linalg.norm(e_rot))
        if err < 1e-6:
            break
        j = kin.frame_jacobian(q, frame)[:, cols]
        dq = j.T @ np.linalg.solve(j @ j.T + 1e-4 * np.eye(6), np.concatenate([e_pos, e_rot]))
        q[cols] = np.clip(q[cols] + 0.5 * dq, lo, hi)
    return q, err
