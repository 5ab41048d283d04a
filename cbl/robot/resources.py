"""The resource names the language uses for Dexter, and what each one is in the model.

Contacts: ``l1 l2 l3`` (left hand), ``r1 r2 r3`` (right hand). Contact 1 is finger F3, the one
that opposes F1 and F2; contacts 2 and 3 are F1 and F2. So the virtual contact ``r23`` = {r2, r3}
opposes ``r1`` (thesis 4.5.1, gamma_1 against gamma_23). Each contact is the centre of a
fingertip sphere (a model frame named by :func:`cbl.robot.names.tip_link`).

Also: virtual contacts ``l23 r23 left right``, gravity ``grav``, cameras ``cam_l cam_r``, the head
``pan_tilt`` and joint groups ``left_arm right_arm left_hand right_hand head``.
"""

from __future__ import annotations

from cbl.robot import names
from cbl.robot.names import finger_dof, spread_dof

# contact -> (side, finger)
CONTACTS: dict[str, tuple[str, str]] = {
    "l1": ("left", "f3"), "l2": ("left", "f1"), "l3": ("left", "f2"),
    "r1": ("right", "f3"), "r2": ("right", "f1"), "r3": ("right", "f2"),
}

VIRTUAL_CONTACTS: dict[str, tuple[str, ...]] = {
    "l23": ("l2", "l3"),
    "r23": ("r2", "r3"),
    "left": ("l1", "l2", "l3"),
    "right": ("r1", "r2", "r3"),
}

GRAVITY = "grav"

# camera resource -> optical frame (z forward, x right, y down)
CAMERAS: dict[str, str] = dict(names.CAMERA_LINKS)

HEAD = "pan_tilt"

JOINT_GROUPS: dict[str, tuple[str, ...]] = {
    "left_arm": names.arm_joints("left"),
    "right_arm": names.arm_joints("right"),
    "left_hand": names.hand_joints("left"),
    "right_hand": names.hand_joints("right"),
    "head": names.HEAD_JOINTS,
}

# The actuated DOFs of each group (the hands are 4: spread and three finger motors).
ACTUATED_GROUPS: dict[str, tuple[str, ...]] = {
    "left_arm": names.arm_joints("left"),
    "right_arm": names.arm_joints("right"),
    "left_hand": (spread_dof("left"),) + tuple(finger_dof("left", f) for f in names.FINGERS),
    "right_hand": (spread_dof("right"),) + tuple(finger_dof("right", f) for f in names.FINGERS),
    "head": names.HEAD_JOINTS,
}

# Head resources: the camera whose image they servo and the joints they turn. ``pan_tilt`` is
# Dexter's (the vocabulary's); ``verge_l`` and ``verge_r`` turn one camera about its vergence
# axis, for programs that declare them (``resource head verge_r(1)``) to centre the blob in the
# second image too (see ``programs/track_stereo.cbl``).
HEAD_RESOURCES: dict[str, tuple[str, tuple[str, ...]]] = {
    "pan_tilt": ("cam_l", ("head_pan", "head_tilt")),
    "verge_l": ("cam_l", ("cam_l_verge",)),
    "verge_r": ("cam_r", ("cam_r_verge",)),
}

# The head resource moves the pan and tilt joints.
HEAD_JOINTS: tuple[str, ...] = ("head_pan", "head_tilt")


def contact_frame(contact: str) -> str:
    """Model frame of a fingertip contact (its sphere centre), e.g. ``r1`` -> ``right_f3_tip``."""
    return _CONTACT_FRAMES[contact]


# Every kinematic sensor and effector looks its frame up every control cycle.
_CONTACT_FRAMES: dict[str, str] = {c: names.tip_link(side, finger) for c, (side, finger) in CONTACTS.items()}


def contacts_of(resource: str) -> tuple[str, ...]:
    """The physical contacts a contact or virtual contact stands for."""
    if resource in CONTACTS:
        return (resource,)
    return VIRTUAL_CONTACTS[resource]


def group_of(joint: str) -> str:
    """The joint group a joint belongs to."""
    for group, joints in JOINT_GROUPS.items():
        if joint in joints:
            return group
    raise KeyError(joint)
