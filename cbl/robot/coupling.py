"""Barrett hand coupling: actuated DOFs to joint coordinates, q_full = f(q_act), J_act = J_full S.

Each finger has one motor coordinate ``m`` [rad], measured in proximal-joint radians:

* before breakaway the proximal joint follows the motor, q_prox = m, and the distal joint
  (relative to the proximal link) follows at a third, q_dist = m / 3;
* when the proximal link is blocked the clutch breaks away: the proximal joint stays where it was
  stopped and the motor keeps closing the distal joint alone, still q_dist = m / 3.

So q_dist = m / 3 always, and only the proximal column of S changes (1 before, 0 after). The
spread motor turns F1 and F2 together by the same angle (their URDF axes are mirrored). Arm and
head joints are actuated one to one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from cbl.robot import names
from cbl.robot.names import finger_dof, spread_dof
from cbl.robot.params import RobotParams, default_params


def actuated_dofs() -> tuple[str, ...]:
    """The 26 actuated DOFs: per side 7 arm joints, spread, three fingers; then the head."""
    dofs: list[str] = []
    for side in names.SIDES:
        dofs += list(names.arm_joints(side))
        dofs.append(spread_dof(side))
        dofs += [finger_dof(side, f) for f in names.FINGERS]
    return tuple(dofs) + names.HEAD_JOINTS


@dataclass(frozen=True)
class FingerClutch:
    """Clutch state of one finger: broken away or not, and where the proximal joint stopped."""

    broken: bool = False
    proximal_hold_rad: float = 0.0


Clutches = Mapping[str, FingerClutch]


def _driven(dof: str) -> list[tuple[str, str]]:
    """(joint, role) pairs a DOF drives; role is one of direct, spread, proximal, distal."""
    for side in names.SIDES:
        if dof == spread_dof(side):
            return [(names.spread_joint(side, "f1"), "spread"),
                    (names.spread_joint(side, "f2"), "spread")]
        for f in names.FINGERS:
            if dof == finger_dof(side, f):
                return [(names.proximal_joint(side, f), "proximal"),
                        (names.distal_joint(side, f), "distal")]
    return [(dof, "direct")]


def coupling_matrix(joint_names: Sequence[str], clutches: Clutches | None = None,
                    dofs: Sequence[str] | None = None,
                    params: RobotParams | None = None) -> np.ndarray:
    """S with dq_full = S dq_act, rows in ``joint_names`` order, columns in ``dofs`` order.

    Args:
        joint_names: order of the full joint vector (e.g. :attr:`Kinematics.joint_names`).
        clutches: clutch state by finger DOF name; missing fingers are not broken away.
        dofs: actuated DOF order (default :func:`actuated_dofs`).
        params: for the coupling ratio.
    """
    ratio = (params or default_params()).hand.distal_per_proximal
    dofs = tuple(dofs or actuated_dofs())
    clutches = clutches or {}
    row = {n: i for i, n in enumerate(joint_names)}
    s = np.zeros((len(joint_names), len(dofs)))
    for col, dof in enumerate(dofs):
        broken = clutches.get(dof, FingerClutch()).broken
        for joint, role in _driven(dof):
            if joint not in row:
                continue
            if role == "distal":
                s[row[joint], col] = ratio
            elif role == "proximal":
                s[row[joint], col] = 0.0 if broken else 1.0
            else:
                s[row[joint], col] = 1.0
    return s


def full_from_actuated(q_act: Mapping[str, float], clutches: Clutches | None = None,
                       params: RobotParams | None = None) -> dict[str, float]:
    """Joint coordinates [rad] by joint name for actuated coordinates by DOF name."""
    ratio = (params or default_params()).hand.distal_per_proximal
    clutches = clutches or {}
    out: dict[str, float] = {}
    for dof, value in q_act.items():
        clutch = clutches.get(dof, FingerClutch())
        for joint, role in _driven(dof):
            if role == "distal":
                out[joint] = ratio * value
            elif role == "proximal" and clutch.broken:
                out[joint] = min(value, clutch.proximal_hold_rad)
            else:
                out[joint] = value
    return out


def actuated_from_full(q_full: Mapping[str, float],
                       params: RobotParams | None = None) -> dict[str, float]:
    """Actuated coordinates recovered from joint coordinates (finger motor = distal / ratio)."""
    ratio = (params or default_params()).hand.distal_per_proximal
    out: dict[str, float] = {}
    for dof in actuated_dofs():
        driven = _driven(dof)
        roles = {role: joint for joint, role in driven}
        if "distal" in roles:
            out[dof] = q_full.get(roles["distal"], 0.0) / ratio
        else:
            out[dof] = q_full.get(driven[0][0], 0.0)
    return out
