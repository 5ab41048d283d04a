"""Joint and link names of the generated Dexter model, in one place.

Sides are ``left`` and ``right``; Barrett fingers are ``f1``, ``f2`` (on the spread axes) and
``f3`` (fixed, opposing them). Every joint name is also the name of its Pinocchio joint and of the
PyBullet joint; every link name is a Pinocchio frame.
"""

from __future__ import annotations

SIDES = ("left", "right")
FINGERS = ("f1", "f2", "f3")
ARM_JOINTS = tuple(f"j{i}" for i in range(1, 8))
HEAD_JOINTS = ("head_pan", "head_tilt", "cam_l_verge", "cam_r_verge")
CAMERA_LINKS = {"cam_l": "cam_l_optical", "cam_r": "cam_r_optical"}


def finger_dof(side: str, finger: str) -> str:
    """Name of a finger's motor DOF, e.g. ``right_f3``."""
    return f"{side}_{finger}"


def spread_dof(side: str) -> str:
    """Name of a hand's spread DOF, e.g. ``right_spread``."""
    return f"{side}_spread"


def arm_joint(side: str, i: int) -> str:
    """Name of WAM joint ``i`` (1..7) of ``side``."""
    return f"{side}_j{i}"


def arm_link(side: str, i: int) -> str:
    """Name of the WAM link moved by joint ``i`` (0 is the fixed base)."""
    return f"{side}_link{i}"


def spread_joint(side: str, finger: str) -> str:
    """Spread joint of F1 or F2."""
    return f"{side}_{finger}_spread"


def proximal_joint(side: str, finger: str) -> str:
    """Proximal flexion joint of a finger."""
    return f"{side}_{finger}_prox"


def distal_joint(side: str, finger: str) -> str:
    """Distal flexion joint (relative to the proximal link) of a finger."""
    return f"{side}_{finger}_dist"


def tip_link(side: str, finger: str) -> str:
    """Fingertip link: its origin is the centre of the hemispherical cap.

    It hangs from the distal link on a fixed joint named ``<tip>_loadcell``; PyBullet's force/torque
    sensor on that joint is the six-axis load cell.
    """
    return f"{side}_{finger}_tip"


def loadcell_joint(side: str, finger: str) -> str:
    """Fixed joint between the distal link and the fingertip: the load cell."""
    return f"{tip_link(side, finger)}_loadcell"


def palm_link(side: str) -> str:
    """Palm link of a hand; its frame is the hand mount (z out of the palm, y towards F3)."""
    return f"{side}_palm"


def hand_joints(side: str) -> tuple[str, ...]:
    """All eight hand joints of ``side`` in model order."""
    names = [spread_joint(side, "f1"), spread_joint(side, "f2")]
    for finger in FINGERS:
        names += [proximal_joint(side, finger), distal_joint(side, finger)]
    return tuple(names)


def arm_joints(side: str) -> tuple[str, ...]:
    """The seven WAM joints of ``side``."""
    return tuple(arm_joint(side, i) for i in range(1, 8))


def all_joints() -> tuple[str, ...]:
    """Every movable joint of the model (34), grouped arm, hand per side, then head."""
    names: list[str] = []
    for side in SIDES:
        names += arm_joints(side) + hand_joints(side)
    return tuple(names) + HEAD_JOINTS
