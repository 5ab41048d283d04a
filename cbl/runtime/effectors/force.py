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
from cbl.runtime.effectors.kinematic import PositionJacobian
from cbl.runtime.implements import implements
from cbl.runtime.linalg import skew
from cbl.runtime.sensors.kinematic import ContactPosition


@implements("tau_f", "3.19")
class ForceJacobian(EachEffector):
    """tau_f(contact+): K_j^-1 J per contact (eq. 3.19)."""

    kinds = frozenset({"contact"})
    inverse, null_space = "transpose", "direction"

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[:3] / cycle.robot.stiffness

    def constraint_jacobian(self, cycle, resources):
        """J per contact (unscaled): the rows that move each contact along its force."""
        return PositionJacobian().jacobian(cycle, resources)

    def member_blocks(self, cycle, resources) -> list[list[np.ndarray]]:
        """Per resource, K_j^-1 J (3 x 26) of each physical member."""
        return [[self.leaf(cycle, name) for name, _ in r.leaves] for r in resources]

    def member_jacobians(self, cycle, resources) -> list[list[np.ndarray]]:
        """Per resource, the position Jacobian (3 x 26) of each physical member."""
        pj = PositionJacobian()
        return [[pj.leaf(cycle, name) for name, _ in r.leaves] for r in resources]


@implements("tau_m")
class MomentJacobian(EachEffector):
    """tau_m(contact+): K_j^-1 J_w per contact."""

    kinds = frozenset({"contact"})
    inverse, null_space = "transpose", "gradient"

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[3:] / cycle.robot.stiffness


def rigid_motions(points: list[np.ndarray]) -> np.ndarray:
    """Orthonormal basis (3k x r) of the contact velocities a rigid motion of the held object
    gives contacts at ``points``: v + w x (x_i - c) for every translation v and rotation w about
    the centroid c. r is 6, or 5 for two contacts (a spin about their line moves neither).

    >>> rigid_motions([np.zeros(3), np.array([0.1, 0.0, 0.0])]).shape
    (6, 5)
    """
    c = np.mean(points, axis=0)
    basis = np.vstack([np.hstack([np.eye(3), -skew(p - c)]) for p in points])
    u, s, _ = np.linalg.svd(basis, full_matrices=False)
    return u[:, s > 1e-9 * max(float(s[0]), 1e-12)]


@implements("tau_gf", "5.7")
class GraspForceJacobian(Effector):
    """tau_gf(contact+): K_j^-1 (oJ_1, ..., oJ_k), the contact Jacobians in the frame of the held
    object (eq. 5.7): the contacts' motion relative to a frame that moves rigidly with them.

    oJ = P J, with J the stacked position Jacobians and P the projector onto the complement of
    :func:`rigid_motions`. Its rows are the contact motions that change the grasp: for two
    contacts the one squeeze along their line, for three the three pairwise distances. Mapped by
    the transpose, the force controller of eq. 5.8 acts on P e, the part of the force error that
    lies in the null space of the grasp map (the internal forces of section 5.2); the net force
    and moment on the object (its weight once lifted) are not its to correct. Every rigid motion
    of the contacts is in its task null space, the "expanded" null space in which a transport
    (eq. 5.9) moves the held object.

    Measured on the towel roll lifted 10 cm (experiments/hold/README.md): with a translating but
    not rotating object frame (oJ_i = J_i - mean J) the controller kept pushing one side up and
    the other down against the unequal share of the weight their friction carried, a couple it
    cannot change; the wrist wound up at 0.05-0.08 rad/s until J5 met its limit and the roll
    slipped."""

    kinds = frozenset({"contact"})
    inverse, null_space = "transpose", "task"

    def projector(self, cycle, resources) -> np.ndarray:
        """P (3k x 3k): the complement of the rigid motions at the contacts' positions."""
        key = ("tau_gf.P", tuple(r.name for r in resources))
        p = cycle.cache.get(key)
        if p is None:
            points = [ContactPosition().item(cycle, r) for r in resources]
            q = rigid_motions(points)
            p = cycle.cache[key] = np.eye(3 * len(points)) - q @ q.T
        return p

    def jacobian(self, cycle, resources):
        pj = PositionJacobian()
        j = np.vstack([pj.block(cycle, r) for r in resources])
        return self.projector(cycle, resources) @ j / cycle.robot.stiffness
