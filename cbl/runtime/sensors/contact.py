"""Contact sensors from the fingertip load cells: forces (eq. 3.17), moments and normals (4.10).

Sign convention: forces and moments are those the contact applies to what it touches (minus
the load cell's external wrench), so a force controller pushing with 1 N along a surface
normal has the reference kappa_f * sigma_n (eq. 4.24). sigma_n is the fingertip's outward
normal at the located contact, the direction a frictionless contact pushes; zero when the tip
touches nothing.
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.sensors.base import EachSensor


class ContactForce(EachSensor):
    """sigma_f(contact+): force applied by each contact [N], world frame (eq. 3.17)."""

    name, kinds, equation = "sigma_f", frozenset({"contact"}), "3.17"

    def leaf(self, cycle, name):
        r = cycle.readings[name]
        return -(r.rotation @ r.force_n)


class ContactMoment(EachSensor):
    """sigma_m(contact+): moment applied by each contact about its tip centre [N m], world."""

    name, kinds = "sigma_m", frozenset({"contact"})

    def leaf(self, cycle, name):
        r = cycle.readings[name]
        return -(r.rotation @ r.moment_nm)


class ContactNormal(EachSensor):
    """sigma_n(contact+): unit contact normal, pointing into the touched surface (eq. 4.10);
    zero without contact. A virtual contact averages the normals of its members that touch
    (eq. 4.32; see :func:`cbl.runtime.sensors.residual.touching_average`)."""

    name, kinds, equation = "sigma_n", frozenset({"contact"}), "4.10"

    def leaf(self, cycle, name):
        return contact_normal(cycle, name)

    def item(self, cycle, r):
        from cbl.runtime.sensors.residual import touching_average

        return touching_average(cycle, r)[1]


def contact_normal(cycle, name: str) -> np.ndarray:
    """The located contact's normal of a physical contact (zeros without contact)."""
    est = cycle.readings[name].estimate
    return np.zeros(3) if est is None else np.asarray(est.normal_world, float)


def contact_point(cycle, name: str) -> np.ndarray:
    """The located contact point, or the tip centre without contact [m]."""
    r = cycle.readings[name]
    return np.asarray(r.estimate.point_world if r.estimate is not None else r.centre_world, float)
