"""Start poses of the grasp trials (section 4.5): the right hand open around an upright object,
its two virtual fingers on a line at a chosen angle to the object's axis.

This is the experiment's set-up, not the controller: like the reach that preceded each of the
thesis's trials, it knows where the object is. The grasp controllers that run afterwards see only
the load cells.

The palm frame of the Barrett hand: z from the palm toward the fingers, F3 (contact 1) at +y, F1
and F2 (contacts 2, 3) at -y. Hand orientation (Fig. 4.4) is the angle between the line through
the two virtual contacts and the object's axis: pi/2 when the fingers close horizontally around an
upright object.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.robot.coupling import full_from_actuated
from cbl.robot.params import default_params
from cbl.robot.resources import contact_frame
from cbl.robot.transforms import rot_axis

# Palm down, fingers closing along world x (F3 on the far side): the good two-finger grasp.
PALM_DOWN = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
# Palm facing world +y (the hand beside the object on the right arm's side), palm x up, F3 (palm
# y) at +x: the fingers close along world x, F1 and F2 one above the other. Chosen by IK over
# tilts +-60 deg and azimuths +-20 deg (measured): approaching along +y every pose solved
# with every arm joint at least 0.26 rad inside its limits; along +x (from the robot) the wrist
# ran into its limits for negative tilts (palm errors up to 1.3 m + rad).
PALM_SIDE = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
APPROACHES = ("above", "side")
RIGHT_ARM = tuple(f"right_j{i}" for i in range(1, 8))
BARRETT_OPEN_REST_RAD = math.radians(90.0 - 2.46)


def grasp_params():
    """Dexter with Barrett's finger zero (fully open is flat, ``proximal_rest_rad`` 87.5 deg),
    so the open fingertips span 28 cm and close around a 10 cm roll at about 1 rad. The
    experiments pass it explicitly, so they do not depend on which rest the default table has."""
    p = default_params()
    return p.model_copy(update={"hand": p.hand.model_copy(update={"proximal_rest_rad": BARRETT_OPEN_REST_RAD})})


@dataclass(frozen=True)
class StartPose:
    """A trial's start: the hand tilted by ``tilt_rad`` so that the line of the virtual contacts
    makes pi/2 - |tilt| with a vertical axis, turned by ``azimuth_rad`` about the vertical,
    fingertips centred ``offset_m`` from the object's axis at ``height_m``.

    ``approach`` "above": palm down, tilt about the palm's x axis (the palm-down set-up);
    "side": palm facing the object's axis horizontally, tilt about the approach (palm z) axis,
    so the contact line tilts in the vertical plane across the approach.

    Attributes:
        tilt_rad: tilt of the contact line from horizontal [rad].
        azimuth_rad: rotation about the vertical [rad].
        offset_m: horizontal offset of the fingertip centroid from the axis [m], world (x, y).
        height_m: height of the fingertip centroid [m].
        flexion_rad: finger motor angle of the open hand [rad].
        approach: "above" or "side".
        spread_rad: Barrett spread of F1 and F2 (0: side by side, opposing F3).
    """

    tilt_rad: float
    azimuth_rad: float
    offset_m: tuple[float, float]
    height_m: float
    flexion_rad: float = 0.9  # tip centres about 6.5 cm from a 5 cm roll's axis: 5 mm from its surface
    approach: str = "above"
    spread_rad: float = 0.0

    def palm_rotation(self) -> np.ndarray:
        """World rotation of the palm frame."""
        if self.approach == "side":
            return rot_axis((0, 0, 1), self.azimuth_rad) @ PALM_SIDE @ rot_axis((0, 0, 1), self.tilt_rad)
        return rot_axis((0, 0, 1), self.azimuth_rad) @ PALM_DOWN @ rot_axis((1, 0, 0), self.tilt_rad)


def hand_joints(flexion_rad: float, params, spread_rad: float = 0.0) -> dict[str, float]:
    """Joint angles of the open right hand: every finger at ``flexion_rad``."""
    act = {"right_spread": spread_rad, "right_f1": flexion_rad, "right_f2": flexion_rad, "right_f3": flexion_rad}
    return full_from_actuated(act, params=params)


def tip_offsets(kin, params, pose: StartPose) -> list[np.ndarray]:
    """World offsets [m] of the r1, r2, r3 tip centres from the point ``solve_start`` puts at
    the pose's centre (between the virtual fingers), for the pose's rotation and open hand."""
    q = kin.q(params.ready_pose_rad)
    for joint, v in hand_joints(pose.flexion_rad, params, pose.spread_rad).items():
        q[kin.index(joint)] = v
    palm = kin.frame_pose(q, "right_palm")
    tips = [palm.rotation.T @ (kin.frame_pose(q, contact_frame(c)).position - palm.position)
            for c in ("r1", "r2", "r3")]
    centroid = (tips[0] + (tips[1] + tips[2]) / 2) / 2 if pose.spread_rad == 0 else np.mean(tips, axis=0)
    rot = pose.palm_rotation()
    return [rot @ (t - centroid) for t in tips]


def solve_start(kin, params, pose: StartPose, axis_point: np.ndarray, *, lift_m: float = 0.0,
                back_m: float = 0.0, seed_q: np.ndarray | None = None,
                iterations: int = 200) -> tuple[np.ndarray, float]:
    """Right-arm joint angles putting the open hand at ``pose`` (raised by ``lift_m``, drawn back
    along the palm's approach axis by ``back_m``), by damped least squares on the palm frame.

    Returns:
        (Pinocchio configuration, remaining palm error [m + rad]).
    """
    q = kin.q(params.ready_pose_rad) if seed_q is None else seed_q.copy()
    for joint, v in hand_joints(pose.flexion_rad, params, pose.spread_rad).items():
        q[kin.index(joint)] = v
    rot = pose.palm_rotation()
    # fingertip centroid in the palm frame at this flexion
    palm = kin.frame_pose(q, "right_palm")
    tips = [palm.rotation.T @ (kin.frame_pose(q, contact_frame(c)).position - palm.position)
            for c in ("r1", "r2", "r3")]
    # the point between the virtual fingers; with F1 and F2 spread, the tips' centroid
    centroid_palm = (tips[0] + (tips[1] + tips[2]) / 2) / 2 if pose.spread_rad == 0 else np.mean(tips, axis=0)
    centre = np.array([axis_point[0] + pose.offset_m[0], axis_point[1] + pose.offset_m[1],
                       pose.height_m + lift_m])
    target = centre - rot @ centroid_palm - back_m * rot[:, 2]
    cols = [kin.index(j) for j in RIGHT_ARM]
    lo = np.array([params.wam.limits[i].lower_rad for i in range(7)]) + 0.05
    hi = np.array([params.wam.limits[i].upper_rad for i in range(7)]) - 0.05
    err = float("inf")
    for _ in range(iterations):
        fp = kin.frame_pose(q, "right_palm")
        e_pos = target - fp.position
        r_err = rot @ fp.rotation.T
        angle = math.acos(max(-1.0, min(1.0, (np.trace(r_err) - 1) / 2)))
        axis = np.array([r_err[2, 1] - r_err[1, 2], r_err[0, 2] - r_err[2, 0], r_err[1, 0] - r_err[0, 1]])
        e_rot = axis / (2 * math.sin(angle)) * angle if angle > 1e-9 else 0.5 * axis
        e = np.concatenate([e_pos, e_rot])
        err = float(np.linalg.norm(e_pos) + np.linalg.norm(e_rot))
        if err < 1e-5:
            break
        j = kin.frame_jacobian(q, "right_palm")[:, cols]
        dq = j.T @ np.linalg.solve(j @ j.T + 1e-4 * np.eye(6), e)
        q[cols] = np.clip(q[cols] + dq, lo, hi)
    return q, err
