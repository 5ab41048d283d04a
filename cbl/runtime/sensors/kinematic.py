"""Kinematic sensors: contact positions (eq. 3.10), orientations, joint postures, and where the
head looks."""

from __future__ import annotations

import numpy as np

from cbl.errors import RuntimeFailure
from cbl.robot.resources import ACTUATED_GROUPS, HEAD_RESOURCES, contact_frame
from cbl.runtime.implements import implements
from cbl.runtime.linalg import matrix_to_rotvec
from cbl.runtime.sensors.base import EachSensor, Sensor


@implements("sigma_p", "3.10")
class ContactPosition(EachSensor):
    """sigma_p(contact+): fingertip sphere centres [m], world frame (eq. 3.10)."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        return cycle.frame_position(contact_frame(name))


@implements("sigma_r")
class ContactOrientation(EachSensor):
    """sigma_r(contact+): fingertip frame orientations, axis-angle [rad], world frame."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        return matrix_to_rotvec(cycle.frame_rotation(contact_frame(name)))


@implements("sigma_k", "3.26")
class Posture(Sensor):
    """sigma_k(joints+): actuated joint coordinates of the groups [rad] (hands: spread and the
    three finger motors)."""

    kinds = frozenset({"joints"})

    def read(self, cycle, resources):
        idx = dof_indices(cycle.robot, resources)
        return cycle.q_act[idx]

    def neutral(self, resources, robot):
        """The middle of the joint ranges, farthest from the limits (eq. 3.24)."""
        idx = dof_indices(robot, resources)
        return (robot.lower[idx] + robot.upper[idx]) / 2


def dof_indices(robot, resources) -> np.ndarray:
    """Indices into the actuated DOFs of the joint groups in ``resources`` (read-only: the same
    array every cycle), kept on the robot by the groups' names (a posture term reads them every
    cycle)."""
    names = resources[0].name if len(resources) == 1 else tuple(r.name for r in resources)
    memo = robot.__dict__.setdefault("_dof_indices", {})
    idx = memo.get(names)
    if idx is None:
        index = {d: i for i, d in enumerate(robot.dofs)}
        idx = memo[names] = np.array([index[d] for r in resources for d in ACTUATED_GROUPS[r.name]])
        idx.setflags(write=False)
    return idx


def check_head(resources) -> None:
    """Refuse head resources the runtime does not know (plan time)."""
    for r in resources:
        if r.name not in HEAD_RESOURCES:
            raise RuntimeFailure(f"head resource {r.name} has no camera and joints in the runtime",
                                 code="vocabulary", hint="head resources are "
                                 + ", ".join(f"{k} ({c}: {' '.join(j)})" for k, (c, j) in HEAD_RESOURCES.items()))


@implements("sigma_p", "7.1")
class HeadGaze(Sensor):
    """sigma_p(head): the image position the head resource points at, the principal point of its
    camera [px] (section 7.1.1): ``pan_tilt`` and ``verge_l`` cam_l's, ``verge_r`` cam_r's."""

    kinds = frozenset({"head"})

    def check(self, resources, context):
        check_head(resources)

    def read(self, cycle, resources):
        hp = cycle.robot.params.head
        return np.concatenate([np.array([hp.width_px / 2.0, hp.height_px / 2.0]) for _ in resources])
