"""The internal part of the contact forces, for judging a hold (section 5.2, 7.4.2).

The grasp force controller applies sigma_c (eq. 5.4-5.5), forces toward the contact centroid
that sum to zero: internal forces, which squeeze the object without pushing it. Once the object
is lifted the contacts also carry its weight, so the measured sigma_f no longer matches sigma_c
even when the squeeze is exactly right (measured on the towel roll lifted 10 cm: |sigma_c -
sigma_f| 1.74 N against phi_f's 0.15 N threshold; experiments/hold/README.md). The thesis judges a
lift by whether "the grasp force controller continues to be able to apply reference internal
forces" (section 7.5); sigma_fi is the force it can be judged on: each contact's force less an
equal share of the contacts' net force. Held near its centre of gravity, an object's weight
splits evenly and sigma_fi is the squeeze alone; held far from it, the contacts must also resist
the weight's moment with a couple (or the object pivots in the grasp), which sigma_fi keeps, so
``phi_f^sigma_fi(M)(sigma_c(M))`` drops out, the mechanism section 7.4.2 relies on.

cbl's addition to the thesis's transforms (Appendix A has no such sensor).
"""

from __future__ import annotations

from cbl.runtime.implements import implements
from cbl.runtime.sensors.base import Sensor
from cbl.runtime.sensors.contact import ContactForce


@implements("sigma_fi", "5.4")
class InternalForce(Sensor):
    """sigma_fi(contact+): each contact's force less an equal share of their net force [N],
    world frame; a virtual contact's force is its members' sum, as in sigma_f."""

    kinds = frozenset({"contact"})
    _force = ContactForce()

    def read(self, cycle, resources):
        f = self._force.read(cycle, resources).reshape(len(resources), 3)
        return (f - f.mean(axis=0)).ravel()
