"""Grasp sensors: force and moment residuals (eq. 4.11, 4.15) and the grasp force reference
(eq. 5.4-5.5), with gravity as a sensor-only virtual contact (eq. 4.35-4.37).

Residuals use frictionless unit forces: each resource contributes its contact normal (a virtual
contact the average of its members', eq. 4.32), gravity the unit vector (0, 0, -1) applied at the
held object's centre of mass. The moment residual is taken about the centroid of the resources'
contact points (r_i in eq. 4.2 is measured in "an arbitrary object frame"; the centroid makes the
value independent of where the object is).

Gravity always refers to an object (section 4.4.2): the scene object whose centre of mass is
nearest the other resources' contact centroid. A program that senses ``grav`` in a scene without
objects is refused at plan time.
"""

from __future__ import annotations

import numpy as np

from cbl.errors import RuntimeFailure
from cbl.runtime.implements import implements
from cbl.robot.transforms import cross3
from cbl.runtime.sensors.base import Sensor
from cbl.runtime.sensors.contact import touching_average
from cbl.runtime.sensors.kinematic import ContactPosition

GRAVITY_NORMAL = np.array([0.0, 0.0, -1.0])  # eq. 4.37


def _needs_object(resources, context) -> None:
    if any(r.kind == "gravity" for r in resources) and context is not None \
            and context.scene is not None and not context.scene.objects:
        raise RuntimeFailure("the gravity contact needs an object to act on, and the scene has none",
                             code="no-object", hint="gravity acts at an object's centre of mass (eq. 4.35); "
                             "add the object to the scene")


def held_object_com(cycle, points: list[np.ndarray]) -> np.ndarray:
    """Centre of mass [m] of the scene object nearest the given contact points (eq. 4.35)."""
    w = cycle.world
    if not w.objects:
        raise RuntimeFailure("the gravity contact needs an object, and the world has none", code="no-object")
    centre = np.mean(points, axis=0) if points else np.zeros(3)
    best = min(w.objects.values(),
               key=lambda h: float(np.linalg.norm(np.array(
                   w.pb.getBasePositionAndOrientation(h.body_id, physicsClientId=w.cid)[0]) - centre)))
    return np.array(w.pb.getBasePositionAndOrientation(best.body_id, physicsClientId=w.cid)[0])


def vector_sum(vectors: list[np.ndarray]) -> np.ndarray:
    """``np.sum(vectors, axis=0)`` of a few equal-length vectors, as numpy sums them (in order),
    without stacking them into an array first (a cost per residual sensor per cycle)."""
    total = vectors[0] + vectors[1] if len(vectors) > 1 else np.array(vectors[0], float)
    for v in vectors[2:]:
        total = total + v
    return total


def points_and_normals(cycle, resources) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Contact point and unit normal of each resource; gravity's at the object's COM."""
    points, normals, grav = [], [], []
    for r in resources:
        if r.kind == "gravity":
            grav.append(len(points))
            points.append(np.zeros(3))
            normals.append(GRAVITY_NORMAL)
            continue
        p, n = touching_average(cycle, r)
        points.append(p)
        normals.append(n)
    if grav:
        com = held_object_com(cycle, [p for i, p in enumerate(points) if i not in grav])
        for i in grav:
            points[i] = com
    return points, normals


def all_touching(cycle, resources) -> bool:
    """Whether every contact resource has a member that touches something (gravity always
    acts). A residual over contacts that do not touch has no value: without this, the sum of
    the normals of nothing reads zero and ``phi_fr`` / ``phi_mr`` converge with the hand open."""
    return all(r.kind == "gravity" or any(cycle.readings[n].estimate is not None for n, _ in r.leaves)
               for r in resources)


class _Residual(Sensor):
    def has_value(self, cycle, resources) -> bool:
        """No value unless every resource touches (:func:`all_touching`)."""
        return all_touching(cycle, resources)


@implements("sigma_fr", "4.11")
class ForceResidual(_Residual):
    """sigma_fr(contact|gravity+): sum of the resources' unit normals (eq. 4.11). No value while
    a contact resource touches nothing (its objective then is not converged)."""

    kinds = frozenset({"contact", "gravity"})

    def check(self, resources, context):
        _needs_object(resources, context)

    def read(self, cycle, resources):
        _, normals = points_and_normals(cycle, resources)
        return vector_sum(normals)


@implements("sigma_mr", "4.15")
class MomentResidual(_Residual):
    """sigma_mr(contact|gravity+): sum of (p_i - c) x n_i about the contact centroid c
    (eq. 4.15). No value while a contact resource touches nothing."""

    kinds = frozenset({"contact", "gravity"})

    def check(self, resources, context):
        _needs_object(resources, context)

    def read(self, cycle, resources):
        points, normals = points_and_normals(cycle, resources)
        c = vector_sum(points) / len(points)  # np.mean(points, axis=0)
        return vector_sum([cross3(p - c, n) for p, n in zip(points, normals)])


@implements("sigma_c", "5.5")
class GraspForceReference(Sensor):
    """sigma_c(contact+): kappa_gf (centroid - x_j) per contact [N] (eq. 5.4-5.5), the holding
    forces toward the contact centroid; kappa_gf [N/m] is ``Settings.kappa_gf``."""

    kinds = frozenset({"contact"})
    _position = ContactPosition()

    def read(self, cycle, resources):
        x = [self._position.item(cycle, r) for r in resources]
        return np.concatenate(holding_forces(x, cycle.robot.settings.kappa_gf))


def holding_forces(points, kappa_gf: float) -> list[np.ndarray]:
    """kappa_gf (centroid - x_j) for each contact position x_j [N] (eq. 5.5).

    >>> [f.tolist() for f in holding_forces([np.zeros(3), np.array([0.1, 0.0, 0.0])], 20.0)]
    [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]
    """
    c = np.mean(points, axis=0)
    return [kappa_gf * (c - xj) for xj in points]
