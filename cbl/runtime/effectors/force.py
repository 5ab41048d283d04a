"""Force effectors: K_j^-1 J for forces and moments at the contacts (eq. 3.19), and the grasp
force effector with Jacobians relative to the held object (eq. 5.7).

K_j is the servo's position gain per actuated DOF (eq. 3.15): a joint displacement dq held
against a contact becomes a torque K_j dq. These map by the transpose by default (eq. 3.21) and
leave their subordinates the motions that do not move a contact along its force reference
(``direction`` null space, eq. 4.23-4.24: a sliding contact moves in its tangent plane while the
force term alone sets how hard it presses).
"""

from __future__ import annotations

import numpy as np

from cbl.robot.resources import contact_frame
from cbl.runtime.effectors.base import EachEffector, Effector


class ForceJacobian(EachEffector):
    """tau_f(contact+): K_j^-1 J per contact (eq. 3.19)."""

    name, kinds, equation = "tau_f", frozenset({"contact"}), "3.19"
    inverse, null_space = "transpose", "direction"

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[:3] / cycle.robot.stiffness

    def constraint_jacobian(self, cycle, resources):
        """J per contact (unscaled): the rows that move each contact along its force."""
        from cbl.runtime.effectors.kinematic import PositionJacobian

        return PositionJacobian().jacobian(cycle, resources)

    def member_blocks(self, cycle, resources) -> list[list[np.ndarray]]:
        """Per resource, K_j^-1 J (3 x 26) of each physical member."""
        return [[self.leaf(cycle, name) for name, _ in r.leaves] for r in resources]

    def member_jacobians(self, cycle, resources) -> list[list[np.ndarray]]:
        """Per resource, the position Jacobian (3 x 26) of each physical member."""
        from cbl.runtime.effectors.kinematic import PositionJacobian

        pj = PositionJacobian()
        return [[pj.leaf(cycle, name) for name, _ in r.leaves] for r in resources]


class MomentJacobian(EachEffector):
    """tau_m(contact+): K_j^-1 J_w per contact."""

    name, kinds = "tau_m", frozenset({"contact"})
    inverse, null_space = "transpose", "gradient"

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[3:] / cycle.robot.stiffness


class GraspForceJacobian(Effector):
    """tau_gf(contact+): K_j^-1 (oJ_1, ..., oJ_k) with the Jacobians relative to an object frame
    at the contact centroid (eq. 5.7): oJ_i = J_i - mean_j J_j. Moving all contacts together
    leaves these rows unchanged, so the task null space of this effector is the "expanded" null
    space of section 5.2 in which a transport (eq. 5.9) moves the held object. (The object
    frame translates with the centroid; its rotation is not removed.)"""

    name, kinds, equation = "tau_gf", frozenset({"contact"}), "5.7"
    inverse, null_space = "transpose", "task"
    _position = None

    def jacobian(self, cycle, resources):
        from cbl.runtime.effectors.kinematic import PositionJacobian

        pj = PositionJacobian()
        blocks = [pj.block(cycle, r) for r in resources]
        mean = sum(blocks) / len(blocks)
        return np.vstack([(b - mean) for b in blocks]) / cycle.robot.stiffness
