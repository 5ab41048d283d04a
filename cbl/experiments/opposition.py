"""The opposition's orientation, the figure the grasp experiments judge a grasp by (Fig. 4.4,
4.8, 7.4): measured on the simulator's fingertip positions after a run, never fed to a controller."""

from __future__ import annotations

import math

import numpy as np


def opposition_angle(points, axis) -> float:
    """Angle [rad] in [0, pi/2] between an opposition's direction and ``axis``: for two contacts
    the line through them (eq. 7.9), for three the normal of their plane (eq. 7.10).

    >>> round(opposition_angle([[0, 0, 0], [1, 0, 0]], [0, 0, 1]), 4)
    1.5708
    """
    p = np.asarray(points, float)
    n = p[1] - p[0] if len(p) == 2 else np.cross(p[1] - p[0], p[2] - p[0])
    n = n / max(float(np.linalg.norm(n)), 1e-12)
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    return math.acos(min(1.0, abs(float(n @ a))))


def contact_line_orientation(points: list[np.ndarray], contacts: int,
                             touching: list[bool] | None = None) -> float:
    """Fig. 4.4 / 4.8: the opposition's angle [rad] to the object's (vertical) axis, for the
    virtual contacts r1 and r23 (``contacts`` 2) or r1, r2, r3 (3), ``points`` per r1, r2, r3.
    With ``touching`` (per r1, r2, r3), r23 is where its touching members are, as the virtual
    contact averages them (eq. 4.32): a member off the object's top does not tilt the line."""
    if contacts == 2:
        members = [p for p, t in zip(points[1:], (touching or [])[1:]) if t] or points[1:]
        points = [points[0], np.mean(members, axis=0)]
    return opposition_angle(points, (0.0, 0.0, 1.0))
