"""The rotation grasp's effector: turning the controlled hands about the held object's centre of
mass, the object and every other hand on it carried along (section 4.4.2).

The thesis's rotation grasp "should rotate the controllable contact resource (and the entire
object along with it) so that the wrench residual between gravity and the controlled contact
resource tends toward zero", assuming "the opposing contact is fixtured to the object". The
orientation Jacobian ``tau_r`` turns a hand about its own frame, which barely moves where its
tips touch the object (measured on the beach ball: 1.9 degrees in 10 s, the hand then off the
ball; experiments/bimanual/README.md). ``tau_rc`` carries the hand round the object instead.

For a rotation w of the object about its centre of mass c (eq. 4.35), a hand whose palm is at p
moves with the twist A w = (w x (p - c), w). Every hand with a fingertip on the object moves so
(the fixtured opposing contact), the controlled hands and the others alike. A 7-joint arm has
one joint motion to spare for a palm twist; the carrying motion spends it away from the joint
limits, as the weighted least-norm solution of Chan and Dubey: with J the stacked 6-row palm
Jacobians of those hands and W the joint weights 1 + |dH/dq| of the joint-limit cost
H = sum (u - l)^2 / (4 (u - q)(q - l)),

    B = W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 A

is the joint motion per unit rotation; the effector's rows are M = B^+, whose pseudo-inverse,
which the runtime applies, is B again. (Without the weights a carried rotation from where the
slide of eq. 5.14 leaves the right hand drove its j3 and then the left arm's j6 to their limits
and dropped the ball.) A superior's task null space would remove M's rows, which move every
hand on the object: a rotation grasp above a slide of the other hand (controller 7 under
controller 1) would lock the sliding hand. As a superior it leaves the null space of its
gradient instead, one row, as the grasp controllers it is made of do (eq. 4.19): its
subordinates may do anything that does not raise its residual.
"""

from __future__ import annotations

import numpy as np

from cbl.robot import names
from cbl.robot.resources import CONTACTS
from cbl.runtime.effectors.base import Effector
from cbl.runtime.implements import implements
from cbl.runtime.linalg import skew
from cbl.runtime.sensors.contact import touching_average
from cbl.runtime.sensors.residual import held_object_com


def _sides(resource) -> list[str]:
    """The hands a resource's members belong to, in order."""
    out: list[str] = []
    for leaf, _ in resource.leaves:
        side = CONTACTS[leaf][0]
        if side not in out:
            out.append(side)
    return out


def _touching_sides(cycle) -> list[str]:
    """Hands with at least one fingertip touching something (the load cells do not say what;
    in the bimanual scenes nothing else is within a hand's reach of the ball)."""
    return [side for side in names.SIDES
            if any(CONTACTS[c][0] == side and cycle.readings[c].estimate is not None for c in CONTACTS)]


def limit_weights(q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Chan and Dubey's joint weights 1 + |dH/dq| for H = sum (u - l)^2 / (4 (u - q)(q - l)):
    1 at the middle of a joint's range, growing without bound at its limits."""
    span = upper - lower
    out = np.ones_like(q)
    ranged = span > 0
    lo, hi, sp = lower[ranged], upper[ranged], span[ranged]
    inside = np.clip(q[ranged], lo + 1e-6 * sp, hi - 1e-6 * sp)
    out[ranged] += np.abs(sp ** 2 * (2 * inside - hi - lo) / (4 * (hi - inside) ** 2 * (inside - lo) ** 2))
    return out


def carried_rows(j: np.ndarray, a: np.ndarray, damping: float, weights: np.ndarray | None = None) -> np.ndarray:
    """M = B^+ with B = W^-1 J^T (J W^-1 J^T + damping^2 I)^-1 A (W = diag(weights), I without):
    the rows whose pseudo-inverse maps a rotation w to B w, the joint motion giving the twists
    A w that moves the heavily weighted joints least."""
    j_w = j if weights is None else j / weights
    b = j_w.T @ np.linalg.solve(j_w @ j.T + damping ** 2 * np.eye(j.shape[0]), a)
    return np.linalg.pinv(b)


@implements("tau_rc", "4.41")
class CarriedRotation(Effector):
    """tau_rc(contact+): Orientation -> Joint, one 3 x 26 block per resource: its hands and every
    other hand touching the object turned together about the object's centre of mass.

    A DOF the executor locks at its limit leaves the rows made from the remaining DOFs (the
    carrying motion they can still make), not the free rows with a column zeroed: those would
    no longer carry the hand round the ball (measured: the right arm's j3 at its limit, the hand
    slid 40 degrees over the ball in 0.6 s and let it fall)."""

    kinds = frozenset({"contact"})
    null_space = "gradient"

    def block(self, cycle, resource, mask=None) -> np.ndarray:
        point = touching_average(cycle, resource)[0]
        c = held_object_com(cycle, [point])
        sides = _sides(resource)
        sides += [s for s in _touching_sides(cycle) if s not in sides]
        j = np.vstack([cycle.jacobian(names.palm_link(s)) for s in sides])
        if mask is not None:
            j = j * mask
        a = np.vstack([np.vstack([-skew(cycle.frame_position(names.palm_link(s)) - c), np.eye(3)])
                       for s in sides])
        robot = cycle.robot
        weights = limit_weights(cycle.q_act, robot.lower, robot.upper)
        return carried_rows(j, a, robot.settings.damping, weights)

    def jacobian(self, cycle, resources):
        return self.masked_jacobian(cycle, resources, None)

    def masked_jacobian(self, cycle, resources, mask):
        blocks = [self.block(cycle, r, mask) for r in resources]
        return blocks[0] if len(blocks) == 1 else np.vstack(blocks)
