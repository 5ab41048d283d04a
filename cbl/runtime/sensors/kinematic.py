"""Kinematic sensors: contact positions (eq. 3.10), orientations, joint postures, and where the
head looks."""

from __future__ import annotations

import numpy as np

from cbl.robot.resources import ACTUATED_GROUPS, contact_frame
from cbl.runtime.linalg import matrix_to_rotvec
from cbl.runtime.sensors.base import EachSensor, Sensor


class ContactPosition(EachSensor):
    """sigma_p(contact+): fingertip sphere centres [m], world frame (eq. 3.10)."""

    name, kinds, equation = "sigma_p", frozenset({"contact"}), "3.10"

    def leaf(self, cycle, name):
        return cycle.frame_position(contact_frame(name))


class ContactOrientation(EachSensor):
    """sigma_r(contact+): fingertip frame orientations, axis-angle [rad], world frame."""

    name, kinds = "sigma_r", frozenset({"contact"})

    def leaf(self, cycle, name):
        return matrix_to_rotvec(cycle.frame_rotation(contact_frame(name)))


class Posture(Sensor):
    """sigma_k(joints+): actuated joint coordinates of the groups [rad] (hands: spread and the
    three finger motors)."""

    name, kinds, equation = "sigma_k", frozenset({"joints"}), "3.26"

    def read(self, cycle, resources):
        idx = dof_indices(cycle.robot, resources)
        return cycle.q_act[idx]

    def neutral(self, resources, robot):
        """The middle of the joint ranges, farthest from the limits (eq. 3.24)."""
        idx = dof_indices(robot, resources)
        return (robot.lower[idx] + robot.upper[idx]) / 2


def dof_indices(robot, resources) -> np.ndarray:
    """Indices into the actuated DOFs of the joint groups in ``resources``."""
    return np.array([robot.dof_index[d] for r in resources for d in ACTUATED_GROUPS[r.name]])


class HeadGaze(Sensor):
    """sigma_p(head): the image position the pan-tilt head points at, the principal point of
    the left camera [px] (section 7.1.1)."""

    name, kinds, equation = "sigma_p", frozenset({"head"}), "7.1"

    def read(self, cycle, resources):
        hp = cycle.robot.params.head
        return np.array([hp.width_px / 2.0, hp.height_px / 2.0])
