"""Contact sensors from the fingertip load cells: forces (eq. 3.17), moments and normals (4.10).

Sign convention: forces and moments are those the contact applies to what it touches (minus
the load cell's external wrench), so a force controller pushing with 1 N along a surface
normal has the reference kappa_f * sigma_n (eq. 4.24). sigma_n is the fingertip's outward
normal at the located contact, the direction a frictionless contact pushes; zero when the tip
touches nothing.

Virtual contacts (eq. 4.32). Normals, positions and residuals average their members. The force
and moment a virtual finger applies are its members' *sum*: a virtual finger is one finger made
of several, and what it pushes with is the net of its members (Arbib, Iberall and Lyons' virtual
finger). Averaging forces too would make ``r23`` press |alpha| = 2 times as hard as ``r1`` when
both track kappa_f, a net push of kappa_f on the held object (measured: the 0.3 kg towel roll
slid 2.5 cm and tipped under pi_sgx|(r1, r23) with averaged forces). With the sum, opposing
virtual fingers tracking the same force reference are in balance.
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.implements import implements
from cbl.robot.transforms import norm
from cbl.runtime.sensors.base import EachSensor
from cbl.runtime.state import once_per_cycle


class _SummedSensor(EachSensor):
    """A virtual contact's item is the sum of its members' items (see the module docstring)."""

    def item(self, cycle, r):
        return sum(self.leaf(cycle, name) for name, _ in r.leaves)


@implements("sigma_f", "3.17")
class ContactForce(_SummedSensor):
    """sigma_f(contact+): force applied by each contact [N], world frame (eq. 3.17); a
    virtual contact's is its members' net force."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        r = cycle.readings[name]
        return -(r.rotation @ r.force_n)


@implements("sigma_m")
class ContactMoment(_SummedSensor):
    """sigma_m(contact+): moment applied by each contact about its tip centre [N m], world;
    a virtual contact's is its members' sum."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        r = cycle.readings[name]
        return -(r.rotation @ r.moment_nm)


@implements("sigma_n", "4.10")
class ContactNormal(EachSensor):
    """sigma_n(contact+): unit contact normal, pointing into the touched surface (eq. 4.10).
    A virtual contact averages the normals of its members that touch (eq. 4.32; see
    :func:`touching_average`).

    A contact that has just lost its surface keeps its last located normal for
    ``Settings.contact_memory_s``, so the sliding force term kappa_f sigma_n (eq. 4.24) presses
    it back instead of letting it go (the load cell's own recent past, no object model); zero
    after that, or if it never touched."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        return remembered_normal(cycle, name)

    def item(self, cycle, r):
        n = touching_average(cycle, r)[1]
        if norm(n) > 1e-9 or len(r.leaves) == 1:
            return n if len(r.leaves) > 1 else self.leaf(cycle, r.leaves[0][0])
        n = sum(w * self.leaf(cycle, name) for name, w in r.leaves)
        size = norm(n)
        return n / size if size > 1e-9 else n


def remembered_normal(cycle, name: str) -> np.ndarray:
    """The located normal, or the last one within ``contact_memory_s`` of losing contact."""
    robot = cycle.robot
    memory = robot.__dict__.setdefault("_normal_memory", {})
    n = contact_normal(cycle, name)
    if norm(n) > 1e-9:
        memory[name] = (cycle.time_s, n)
        return n
    last = memory.get(name)
    if last is not None and cycle.time_s - last[0] <= robot.settings.contact_memory_s \
            and cycle.time_s >= last[0]:
        return last[1]
    return n


def contact_normal(cycle, name: str) -> np.ndarray:
    """The located contact's normal of a physical contact (zeros without contact)."""
    est = cycle.readings[name].estimate
    return np.zeros(3) if est is None else np.asarray(est.normal_world, float)


def contact_point(cycle, name: str) -> np.ndarray:
    """The located contact point, or the tip centre without contact [m]."""
    r = cycle.readings[name]
    return np.asarray(r.estimate.point_world if r.estimate is not None else r.centre_world, float)


def touching_average(cycle, r) -> tuple[np.ndarray, np.ndarray]:
    """A resource's contact point and normal: a virtual contact averages the members that touch
    (eq. 4.32), so a member off the surface does not halve the virtual finger's normal and
    leave a force residual no sliding can remove; with no member touching, the tip centres'
    average and a zero normal. Computed once per cycle (force and moment terms share it)."""
    return once_per_cycle(cycle, ("touching", r.leaves), _touching_average, r)


def _touching_average(cycle, r) -> tuple[np.ndarray, np.ndarray]:
    touching = [(n, w) for n, w in r.leaves if cycle.readings[n].estimate is not None]
    if not touching:
        return sum(w * contact_point(cycle, n) for n, w in r.leaves), np.zeros(3)
    total = sum(w for _, w in touching)
    point = sum(w * contact_point(cycle, n) for n, w in touching) / total
    normal = sum(w * contact_normal(cycle, n) for n, w in touching) / total
    if len(r.leaves) > 1:
        # A virtual finger applies one unit frictionless force along its average normal: two
        # tips 25 mm either side of a 5 cm roll's diameter average to 0.9, which would leave a
        # force residual of 0.1 that no sliding removes.
        size = float(np.linalg.norm(normal))
        normal = normal / size if size > 1e-9 else normal
    return point, normal
