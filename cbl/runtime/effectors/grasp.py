"""Grasp effectors: how the force and moment residuals change as contacts move (section 4.1.4).

Each contact's frictionless force is its unit normal n_i. Under Coelho's assumptions a contact
moving over the surface changes n_i as on a unit sphere tangent at the contact, and its moment
as on the tangent plane (eq. 4.3-4.8). With (r_theta, r_phi) = T_i an orthonormal basis of the
tangent plane (eq. 4.27):

* tau_fr: df/dpsi_i = -T_i (a contact moving along t turns its inward normal by -t), eq. 4.12;
* tau_mr: dm/dpsi_i = [t_1 x n_i, t_2 x n_i] (the lever arm moves along t), eq. 4.16;
* tau_frx, tau_mrx: the same mapped to Cartesian tangent displacements, eq. 4.27-4.29:
  -T_i T_i^T and -[n_i]x T_i T_i^T;
* tau_frr, tau_mrr: rotations w of the controlled contacts about their centroid (eq. 4.38-4.39):
  dn_i = w x n_i, dm_i = w x m_i, so -sum [n_i]x and -sum [m_i]x.

A virtual contact uses its averaged normal and point (eq. 4.32-4.34). Contacts that touch
nothing have no normal and contribute zero columns. These map by the transpose (eq. 4.13,
4.17) and compose in the gradient null space (eq. 4.19).
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.effectors.base import Effector
from cbl.runtime.implements import implements
from cbl.robot.transforms import cross3, norm
from cbl.runtime.linalg import column_pair, skew, tangent_basis
from cbl.runtime.sensors.contact import touching_average
from cbl.runtime.state import once_per_cycle


def _normal(cycle, r) -> np.ndarray:
    n = touching_average(cycle, r)[1]
    size = norm(n)
    return n / size if size > 1e-9 else np.zeros(3)


def _plane(cycle, r) -> tuple[np.ndarray, np.ndarray]:
    """A resource's unit normal n and tangent basis T (eq. 4.27), once per cycle: the force and
    moment terms of a grasp controller (tau_frx and tau_mrx) share them."""
    return once_per_cycle(cycle, ("plane", r.leaves), _normal_and_basis, r)


def _normal_and_basis(cycle, r) -> tuple[np.ndarray, np.ndarray]:
    n = _normal(cycle, r)
    return n, tangent_basis(n)


class _Grasp(Effector):
    kinds = frozenset({"contact"})
    inverse, null_space, actuated = "transpose", "gradient", False

    def blocks(self, cycle, resources) -> list[np.ndarray]:
        raise NotImplementedError

    def jacobian(self, cycle, resources):
        return np.concatenate(self.blocks(cycle, resources), axis=1)  # np.hstack of 2-D blocks


@implements("tau_fr", "4.12")
class ForceResidualSurface(_Grasp):
    """tau_fr(contact+): Force -> Surface each (eq. 4.12)."""


    def blocks(self, cycle, resources):
        return [-_plane(cycle, r)[1] for r in resources]


@implements("tau_mr", "4.16")
class MomentResidualSurface(_Grasp):
    """tau_mr(contact+): Moment -> Surface each (eq. 4.16)."""


    def blocks(self, cycle, resources):
        out = []
        for r in resources:
            n, t = _plane(cycle, r)
            out.append(column_pair(cross3(t[:, 0], n), cross3(t[:, 1], n)))
        return out


@implements("tau_frx", "4.28")
class ForceResidualCartesian(_Grasp):
    """tau_frx(contact+): Force -> Displacement each (eq. 4.28)."""


    def blocks(self, cycle, resources):
        out = []
        for r in resources:
            t = _plane(cycle, r)[1]
            out.append(-t @ t.T)
        return out


@implements("tau_mrx", "4.29")
class MomentResidualCartesian(_Grasp):
    """tau_mrx(contact+): Moment -> Displacement each (eq. 4.29)."""


    def blocks(self, cycle, resources):
        out = []
        for r in resources:
            n, t = _plane(cycle, r)
            out.append(-skew(n) @ t @ t.T)
        return out


@implements("tau_frr", "4.38")
class ForceResidualRotation(_Grasp):
    """tau_frr(contact+): Force -> Rotation (eq. 4.38)."""


    def blocks(self, cycle, resources):
        return [-sum(skew(_normal(cycle, r)) for r in resources)]


@implements("tau_mrr", "4.39")
class MomentResidualRotation(_Grasp):
    """tau_mrr(contact+): Moment -> Rotation (eq. 4.39), moments about the contact centroid."""

    def blocks(self, cycle, resources):
        points = [touching_average(cycle, r)[0] for r in resources]
        c = np.mean(points, axis=0)
        return [-sum(skew(cross3(p - c, _normal(cycle, r))) for p, r in zip(points, resources))]
