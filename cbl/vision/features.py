"""Three-dimensional coarse features of a blob seen by both cameras (eq. 7.2-7.7).

The centroid is triangulated from the two image centroids (eq. 7.2). The ends of the major and
minor axes are triangulated from the image centroid plus and minus the image half-axis in both
images (eq. 7.3, 7.4); the image half-axes are paired so that both point the same way. The 3-D
half-axis is half the vector between the two triangulated ends. Eccentricity (eq. 7.5),
elevation of the major axis (eq. 7.6) and length (eq. 7.7) follow. All vectors are in the robot
base frame (the world frame, see :mod:`cbl.vision`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.vision.moments import Ellipse2
from cbl.vision.triangulate import PinholeCamera, triangulate


@dataclass(frozen=True)
class Features3:
    """The 3-D features of one object.

    Attributes:
        centroid_m: ``sigma_cent3``, triangulated centroid [m] (eq. 7.2).
        major_m: ``sigma_maj3``, centroid to one end of the major axis [m] (eq. 7.3), the
            end with the larger z (so the elevation is in [0, pi/2]).
        minor_m: ``sigma_min3``, centroid to one end of the minor axis [m] (eq. 7.4).
        eccentricity: ``sigma_ecc`` = |major| / |minor| (eq. 7.5).
        elevation_rad: ``sigma_phi``, elevation of the major axis above the base x-y plane
            [rad] (eq. 7.6).
        length_m: ``sigma_len`` = 2 |major| [m] (eq. 7.7).
    """

    centroid_m: np.ndarray
    major_m: np.ndarray
    minor_m: np.ndarray
    eccentricity: float
    elevation_rad: float
    length_m: float


def _paired(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``b`` or ``-b``, whichever points the same way as ``a``."""
    return b if float(a @ b) >= 0 else -b


def triangulate_axis(left: PinholeCamera, el: Ellipse2, right: PinholeCamera, er: Ellipse2,
                     axis_l: np.ndarray, axis_r: np.ndarray) -> np.ndarray:
    """Half of the vector between the triangulated ends c + a and c - a [m] (eq. 7.3-7.4)."""
    axis_r = _paired(axis_l, axis_r)
    plus = triangulate(left, el.centroid_px + axis_l, right, er.centroid_px + axis_r)
    minus = triangulate(left, el.centroid_px - axis_l, right, er.centroid_px - axis_r)
    half = (plus - minus) / 2.0
    if half[2] < 0 or (half[2] == 0 and half[0] < 0):
        half = -half
    return half


def elevation_rad(axis) -> float:
    """Elevation of a direction above the x-y plane: atan(z / sqrt(x^2 + y^2)) (eq. 7.6)."""
    x, y, z = (float(v) for v in axis)
    return math.atan2(z, math.hypot(x, y))


def features3(left: PinholeCamera, el: Ellipse2, right: PinholeCamera, er: Ellipse2
              ) -> Features3:
    """All 3-D features from the two cameras' blob ellipses (eq. 7.2-7.7)."""
    centroid = triangulate(left, el.centroid_px, right, er.centroid_px)
    major = triangulate_axis(left, el, right, er, el.major_px, er.major_px)
    minor = triangulate_axis(left, el, right, er, el.minor_px, er.minor_px)
    maj, mnr = float(np.linalg.norm(major)), float(np.linalg.norm(minor))
    return Features3(centroid, major, minor, maj / max(mnr, 1e-12), elevation_rad(major),
                     2.0 * maj)


def _min_area_direction(xy: np.ndarray, steps: int = 180) -> np.ndarray:
    """Unit 2-D direction of the long side of the smallest-area rectangle around ``xy``."""
    best, best_area = np.array([1.0, 0.0]), np.inf
    for theta in np.arange(steps) * math.pi / steps:
        d = np.array([math.cos(theta), math.sin(theta)])
        a, b = xy @ d, xy @ np.array([-d[1], d[0]])
        area = np.ptp(a) * np.ptp(b)
        if area < best_area:
            best_area, best = area, (d if np.ptp(a) >= np.ptp(b) else np.array([-d[1], d[0]]))
    return best


def _frame(points: np.ndarray, view_dir: np.ndarray, image_axis=None) -> np.ndarray:
    """Rows: the major direction and two directions across it, chosen by gravity.

    The principal axis of the points decides lying (elevation below 45 degrees) or standing.
    A lying object's major direction is the long side of the smallest rectangle around the
    points seen from above (an outline's principal axis leans toward its densest edges),
    tilted by the points' height slope along it; across it are the horizontal and "up". A
    standing object's major direction is ``image_axis`` if it is given and standing too,
    else the points' principal axis; across it, the horizontal directions across and along
    the view.
    """
    d = points - points.mean(axis=0)
    _, vecs = np.linalg.eigh(d.T @ d)
    a1 = vecs[:, -1]
    up = np.array([0.0, 0.0, 1.0])
    standing = abs(a1[2]) >= math.sqrt(0.5)
    if standing and image_axis is not None:
        hint = np.asarray(image_axis, float)
        hint = hint / max(float(np.linalg.norm(hint)), 1e-12)
        if abs(hint[2]) >= math.sqrt(0.5):
            a1 = hint
    if not standing:
        h = _min_area_direction(d[:, :2])
        s = d[:, :2] @ h
        slope = float(s @ d[:, 2] / max(s @ s, 1e-12))
        a1 = np.array([h[0], h[1], slope])
        a1 /= np.linalg.norm(a1)
        e2 = np.cross(up, a1)
    else:
        e2 = np.cross(up, np.array([view_dir[0], view_dir[1], 0.0]))
        e2 -= a1 * (e2 @ a1)
    e2 /= np.linalg.norm(e2)
    return np.array([a1, e2, np.cross(a1, e2)])


def _up_or_forward(v: np.ndarray) -> np.ndarray:
    return -v if v[2] < 0 or (v[2] == 0 and v[0] < 0) else v


def features3_contour(points_m: np.ndarray, view_dir, image_axis=None) -> Features3:
    """3-D features from the stereo outline points (see :mod:`cbl.vision.contour`).

    The major direction is the points' principal axis, or for a standing object the direction
    ``image_axis`` triangulated from the two images' major axes (eq. 7.3, :func:`features3`);
    the two across it are chosen by gravity
    (:func:`_frame`), as fits objects resting on a table: a lying box's outline is an L (front
    edge and top edge), whose principal axes are diagonal, but whose extents along the
    horizontal and the vertical are the box's depth and height. The half-axes are half the
    points' extents, so the ends c +- maj3 are the object's extremes (what eq. 7.3-7.4
    approximate); ``sigma_min3`` is the larger of the two half-extents across the major axis,
    the width a camera sees. The centre is the middle of the extents; along the viewing
    direction of a standing object it is the median of the points instead, since the outline's
    vertical sides touch the object at its mid-depth (exact for a cylinder; a carton seen
    face-on comes out up to half its depth too near).

    Why the image axes for a standing object: a solid of revolution and the camera's centre
    are mirror-symmetric about the plane through the centre and the object's axis, so each
    image's blob is symmetric about the projected axis and its major axis *is* that
    projection; two such lines fix the 3-D direction. The outline points' principal axis
    leans instead, toward the far top rim and the near bottom rim (seen edge-on, poorly
    matched). Measured on the upright towel roll at the ten ``cbl vision trials`` positions:
    3.5-5.2 deg from the true axis by the outline's principal axis, 0.2-1.1 deg by the image
    axes. A lying object keeps the outline's own direction (its image blob is not symmetric).

    Args:
        points_m: (N, 3) outline points in the base frame [m].
        view_dir: direction from the cameras to the object (base frame).
        image_axis: the major direction triangulated from the image axes (eq. 7.3), or None.
    """
    pts = np.asarray(points_m, float)
    axes = _frame(pts, np.asarray(view_dir, float), image_axis)
    proj = pts @ axes.T
    lo, hi = proj.min(axis=0), proj.max(axis=0)
    mid = (lo + hi) / 2.0
    if abs(axes[0][2]) >= math.sqrt(0.5):
        # Standing: the outline's far top and near bottom are rims seen edge-on, poorly
        # matched; its vertical sides are the tangent lines at the object's mid-depth.
        mid[2] = float(np.median(proj[:, 2]))
    centre = mid @ axes
    half = (hi - lo) / 2.0
    k = 1 if half[1] >= half[2] else 2
    major = _up_or_forward(axes[0] * half[0])
    minor = _up_or_forward(axes[k] * half[k])
    return Features3(centre, major, minor, float(half[0] / max(half[k], 1e-12)),
                     elevation_rad(major), float(2.0 * half[0]))
