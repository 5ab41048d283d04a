"""Lowered references (section 3.2) and their evaluation in a control cycle.

A reference is a constant, a sensor re-read every cycle (eq. 3.27), a nested controller whose
output displacement, added to the superior's current sensor value, is the reference (eq. 3.29),
arithmetic on those, or a set of references: the controller servos to the member nearest the
sensor value each cycle (eq. 3.5). Sets are explicit (``{a, b}``), ``c +- d`` (eq. 7.8), or the
lines and planes through a point whose direction lies on a cone (eq. 7.9-7.13).

``unit(v)`` is zero, not a direction, for an item whose magnitude is at or under a floor or has
no value (NaN). The floor is 1e-12 except for a sensor that reads a load cell: ``unit(sigma_f(M))``
uses ``Settings.contact_threshold_n``, since a fingertip touching nothing reads noise and its
inertia (up to 0.15 N) in a random direction, and the guarded move's force term
``kappa_gm * unit(sigma_f(M))`` (eq. 5.13) would push that way (see :func:`unit_floor`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from cbl.robot.transforms import cross3


@dataclass(frozen=True)
class RefConst:
    value: tuple[float, ...]


@dataclass(frozen=True)
class RefSensor:
    sensor: object  # plan.BoundSensor


@dataclass(frozen=True)
class RefController:
    node: object  # a plan node whose output is a displacement of the superior's domain


@dataclass(frozen=True)
class RefOp:
    op: str  # neg + - * / unit norm stack
    args: tuple


@dataclass(frozen=True)
class RefSet:
    members: tuple


@dataclass(frozen=True)
class RefCone:
    """cone(axis, angle): unit vectors at ``angle`` [rad] from the unit ``axis`` (eq. 7.11)."""

    axis: object
    angle: object


@dataclass(frozen=True)
class RefFlat:
    """line(point, direction) (eq. 7.9) or plane(point, normal) (eq. 7.10); ``direction`` may be
    a cone of directions (eq. 7.12-7.13)."""

    shape: str  # line | plane
    point: object
    direction: object


RefNode = RefConst | RefSensor | RefController | RefOp | RefSet | RefCone | RefFlat


class Candidates:
    """A set of reference values: ``nearest(x, diff)`` picks the member closest to x."""

    def __init__(self, members: list[np.ndarray]):
        self.members = members

    def nearest(self, x: np.ndarray, diff) -> np.ndarray:
        return min(self.members, key=lambda m: float(np.linalg.norm(diff(m, x))))


class Cone:
    """Directions at ``angle`` from unit ``axis``, sampled for the nearest-member search."""

    def __init__(self, axis: np.ndarray, angle: float, samples: int = 360):
        a = axis / max(np.linalg.norm(axis), 1e-12)
        helper = np.array([0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        b1 = cross3(a, helper)
        b1 /= np.linalg.norm(b1)
        b2 = cross3(a, b1)
        phi = np.linspace(0, 2 * np.pi, samples, endpoint=False)
        self.directions = (np.cos(angle) * a[None, :]
                           + np.sin(angle) * (np.cos(phi)[:, None] * b1 + np.sin(phi)[:, None] * b2))


class Flat:
    """Lines or planes through ``point`` (eq. 7.9-7.10) with one or a cone of directions.

    The nearest member to k contact positions x_i, d_i = x_i - point: a line keeps the
    component of d_i along n (cost sum |d_i|^2 - (d_i.n)^2), a plane removes it (cost
    sum (d_i.n)^2); over a cone the best n is searched on the sampled circle.
    """

    def __init__(self, shape: str, point: np.ndarray, directions: np.ndarray):
        self.shape, self.point, self.directions = shape, point, np.atleast_2d(directions)

    def nearest(self, x: np.ndarray, diff=None) -> np.ndarray:
        d = x.reshape(-1, 3) - self.point
        dirs = self.directions / np.linalg.norm(self.directions, axis=1, keepdims=True)
        along = d @ dirs.T  # k x m
        score = (along ** 2).sum(axis=0)
        best = int(np.argmax(score) if self.shape == "line" else np.argmin(score))
        n = dirs[best]
        if self.shape == "line":
            y = self.point + np.outer(d @ n, n)
        else:
            y = x.reshape(-1, 3) - np.outer(d @ n, n)
        return y.reshape(-1)


def _items(v: np.ndarray, dim: int = 3) -> np.ndarray:
    return v.reshape(-1, dim)


def unit_floor(node, settings) -> float:
    """Magnitude at or under which ``unit`` of the reference ``node`` is zero: the contact
    threshold [N] for a force sensor (``sigma_f``: a tip touching nothing has no force
    direction), else 1e-12."""
    if isinstance(node, RefSensor) and getattr(node.sensor, "kind", None) == "Force":
        return float(settings.contact_threshold_n)
    return 1e-12


def apply_op(op: str, args: list, floor: float = 1e-12):
    """Arithmetic on evaluated references; sets map member-wise. ``floor``: see ``unit``
    (module docstring)."""
    if any(isinstance(a, Candidates) for a in args):
        sets = [a.members if isinstance(a, Candidates) else [a] for a in args]

        return Candidates([apply_op(op, list(c), floor) for c in itertools.product(*sets)])
    if op == "neg":
        return -args[0]
    if op == "stack":
        return np.concatenate(args)
    if op == "unit":
        v = _items(np.asarray(args[0], float))
        n = np.linalg.norm(v, axis=1, keepdims=True)
        ok = np.isfinite(n) & (n > max(floor, 1e-12))
        return np.where(ok, np.nan_to_num(v) / np.where(ok, n, 1.0), 0.0).reshape(-1)
    if op == "norm":
        return np.linalg.norm(_items(args[0]), axis=1)
    a, b = args
    if op == "+":
        return a + b
    if op == "-":
        return a - b
    if op == "*":
        return a * b
    if op == "/":
        return a / b
    raise ValueError(f"unknown reference operation {op!r}")
