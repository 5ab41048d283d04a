"""Round objects: an outline that is a sphere's occluding contour.

The outline method of :mod:`cbl.vision.features` chooses the axes across the major one by
gravity, as fits objects resting on a face. A sphere has no such face: its outline is the circle
where the rays from the eye graze it, in a plane facing the eye, and the extents of that tilted
circle along the horizontal and the vertical are both shorter than its diameter (measured: the
16 cm plastic ball read an eccentricity of 1.42-1.63, seen from 41 degrees above).

:func:`sphere_of` tests whether the outline points lie on such a circle and, if they do, gives
the sphere behind it. Eye at O, sphere centre C at distance D, radius R: the grazing rays make
the half-angle alpha with sin(alpha) = R / D, and touch the sphere on a circle of radius
rho = R cos(alpha) centred at distance D cos^2(alpha) from O, on the ray O-C. So from the fitted
circle (centre c, radius rho, at distance d = |c - O|): tan(alpha) = rho / d, R = rho / cos(alpha),
and C = c + (d tan^2(alpha)) (c - O) / d.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

# Measured with the stereo outline of every library object at the four poses of
# ``cbl vision measure`` (cbl.vision.survey.POSES); the balls against the rest:
# - rms distance from the fitted circle / its radius: balls 0.014-0.020; the boxes, bottles and
#   rolls 0.074-0.40, except three lying boxes seen end-on (butter_cracker_box, grocery_02 and 12:
#   0.011-0.020, their outline two arcs at the ends, decided by the next two figures);
MAX_CIRCLE_RESIDUAL = 0.04
# - spread along the plane's normal / within it: balls 0.11-0.20, those three boxes 0.40-0.51
#   (the two cameras graze a sphere on slightly different circles);
MAX_NORMAL_SPREAD = 0.30
# - widest angle between neighbouring points about the centre: balls 68-93 degrees, those boxes
#   110-144. The outline drops the arcs within 45 degrees of the top and bottom of a round blob,
#   which run along the epipolar lines (cbl.vision.contour.MAX_EDGE_SLOPE), so about 90 degrees
#   is what a full circle leaves;
MAX_ANGLE_GAP_RAD = math.radians(100.0)
# - angle between the plane's normal and the direction to the eye: balls 0-4 degrees.
MAX_NORMAL_TILT_RAD = math.radians(15.0)


class Sphere(NamedTuple):
    """A sphere found behind an outline: centre [m] and radius [m]."""

    centre_m: np.ndarray
    radius_m: float


def _circle_2d(xy: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares circle through 2-D points (Kasa's algebraic fit): centre, radius."""
    a = np.column_stack([2.0 * xy, np.ones(len(xy))])
    b = (xy * xy).sum(axis=1)
    (cx, cy, c), *_ = np.linalg.lstsq(a, b, rcond=None)
    return np.array([cx, cy]), math.sqrt(max(c + cx * cx + cy * cy, 0.0))


class CircleFit(NamedTuple):
    """How well outline points make a circle facing the eye (the figures :func:`sphere_of` tests).

    Attributes:
        normal_spread: rms spread along the points' plane normal / the smaller spread in it.
        tilt_rad: angle between that normal and the direction to the eye.
        residual: rms of the points' distances from the fitted circle / its radius.
        gap_rad: the widest angle about the fitted centre between neighbouring points.
        centre_m: the circle's centre [m].
        radius_m: its radius [m].
    """

    normal_spread: float
    tilt_rad: float
    residual: float
    gap_rad: float
    centre_m: np.ndarray
    radius_m: float


def outline_circle(points_m: np.ndarray, eye_m: np.ndarray) -> CircleFit | None:
    """The circle best fitting the outline points (N, 3) in their own plane; None for fewer than
    12 points or a degenerate fit."""
    pts = np.asarray(points_m, float)
    if len(pts) < 12:
        return None
    mean = pts.mean(axis=0)
    d = pts - mean
    vals, vecs = np.linalg.eigh(d.T @ d)
    normal, e1, e2 = vecs[:, 0], vecs[:, 2], vecs[:, 1]
    spread = math.sqrt(max(vals[0], 0.0) / max(vals[1], 1e-18))
    to_eye = np.asarray(eye_m, float) - mean
    cos_tilt = abs(float(normal @ to_eye)) / max(float(np.linalg.norm(to_eye)), 1e-12)
    xy = np.column_stack([d @ e1, d @ e2])
    c2, rho = _circle_2d(xy)
    if rho <= 0.0:
        return None
    r = np.linalg.norm(xy - c2, axis=1)
    angles = np.sort(np.arctan2(xy[:, 1] - c2[1], xy[:, 0] - c2[0]))
    gaps = np.diff(np.concatenate([angles, angles[:1] + 2.0 * math.pi]))
    return CircleFit(spread, math.acos(min(cos_tilt, 1.0)), math.sqrt(float(np.mean((r - rho) ** 2))) / rho,
                     float(gaps.max()), mean + c2[0] * e1 + c2[1] * e2, float(rho))


def sphere_of(points_m: np.ndarray, eye_m: np.ndarray) -> Sphere | None:
    """The sphere whose occluding contour seen from ``eye_m`` the outline ``points_m`` (N, 3)
    are, or None when they are not a circle facing the eye (see the module docstring)."""
    fit = outline_circle(points_m, eye_m)
    if fit is None or fit.normal_spread > MAX_NORMAL_SPREAD or fit.tilt_rad > MAX_NORMAL_TILT_RAD \
            or fit.residual > MAX_CIRCLE_RESIDUAL or fit.gap_rad > MAX_ANGLE_GAP_RAD:
        return None
    ray = fit.centre_m - np.asarray(eye_m, float)
    tan_a = fit.radius_m / float(np.linalg.norm(ray))
    radius = fit.radius_m * math.sqrt(1.0 + tan_a * tan_a)     # rho / cos(alpha)
    return Sphere(fit.centre_m + ray * tan_a * tan_a, float(radius))
