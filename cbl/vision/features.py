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
from typing import NamedTuple

import numpy as np

from cbl.vision.moments import Ellipse2
from cbl.vision.sphere import Sphere, sphere_of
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


class _Frame(NamedTuple):
    """The axes of :func:`_frame`.

    Attributes:
        axes: rows, the major direction and two directions across it.
        rims: the object stands and its outline is mostly its two upright rims.
        squat: the object stands but its outline reaches further across than its rims rise.
        footprint: for a squat or lying object, the unit direction of the long side of the
            smallest rectangle around the points seen from above and that side's length [m];
            None for one standing on its rims (it is not needed there).
    """

    axes: np.ndarray
    rims: bool
    squat: bool
    footprint: tuple[np.ndarray, float] | None


def _frame(points: np.ndarray, view_dir: np.ndarray, image_axis=None) -> _Frame:
    """The major direction and two directions across it, chosen by gravity (:class:`_Frame`).

    An object stands when its outline rises at least as far as it reaches across the table: the
    points' vertical extent against the long side of the smallest rectangle around them seen
    from above. The points' principal axis cannot tell: a squat standing carton's outline is two
    upright rims further apart than they are tall, with the top face's far edge between them, so
    its principal axis lies down (measured: judged by it, 6.3 x 6.3 x 10 cm and 13 x 13 x 17 cm
    cartons read as lying, eccentricity 0.67-0.94 against 1.58 and 1.30, while their outlines'
    vertical extents are within 1.2 cm of their heights).

    A lying object's major direction is that rectangle's long side (an outline's principal axis
    leans toward its densest edges), tilted by the points' height slope along it; across it are
    the horizontal and "up". A standing object whose principal axis stands too (its rims
    dominate) takes ``image_axis`` if that is given and standing, else the principal axis; a
    squat one the vertical (its image axes lean with the top face: measured 6-13 degrees).
    Across a standing object's: the horizontal directions across and along the view.
    """
    d = points - points.mean(axis=0)
    _, vecs = np.linalg.eigh(d.T @ d)
    a1 = vecs[:, -1]
    up = np.array([0.0, 0.0, 1.0])
    rise = float(np.ptp(d[:, 2]))
    # No direction reaches further than the diagonal of the points' x-y box (Cauchy-Schwarz), so
    # an outline rising that far stands without the rectangle: the search over 180 directions
    # (about 6 ms) is left out of every frame of a standing roll.
    h = None if rise >= math.hypot(*np.ptp(d[:, :2], axis=0)) else _min_area_direction(d[:, :2])
    standing = h is None or rise >= float(np.ptp(d[:, :2] @ h))
    rims = standing and abs(a1[2]) >= math.sqrt(0.5)
    if h is None and not rims:
        h = _min_area_direction(d[:, :2])
    if rims and image_axis is not None:
        hint = np.asarray(image_axis, float)
        hint = hint / max(float(np.linalg.norm(hint)), 1e-12)
        if abs(hint[2]) >= math.sqrt(0.5):
            a1 = hint
    if standing:
        a1 = a1 if rims else up
        e2 = np.cross(up, np.array([view_dir[0], view_dir[1], 0.0]))
        e2 -= a1 * (e2 @ a1)
    else:
        s = d[:, :2] @ h
        slope = float(s @ d[:, 2] / max(s @ s, 1e-12))
        a1 = np.array([h[0], h[1], slope])
        a1 /= np.linalg.norm(a1)
        e2 = np.cross(up, a1)
    e2 /= np.linalg.norm(e2)
    footprint = None if h is None else (np.array([h[0], h[1], 0.0]), float(np.ptp(d[:, :2] @ h)))
    return _Frame(np.array([a1, e2, np.cross(a1, e2)]), rims, standing and not rims, footprint)


def _up_or_forward(v: np.ndarray) -> np.ndarray:
    return -v if v[2] < 0 or (v[2] == 0 and v[0] < 0) else v


def sphere_features(sphere: Sphere, view_dir) -> Features3:
    """The features of a sphere (:mod:`cbl.vision.sphere`): every axis its radius, the major one
    horizontal and across the view (elevation 0, as a sphere's truth is written), the minor one
    across both; eccentricity 1."""
    v = np.asarray(view_dir, float)
    across = np.cross([0.0, 0.0, 1.0], v)
    across = across / max(float(np.linalg.norm(across)), 1e-12)
    minor = np.cross(v, across)
    minor = minor / max(float(np.linalg.norm(minor)), 1e-12)
    r = sphere.radius_m
    return Features3(np.asarray(sphere.centre_m, float), _up_or_forward(across * r), _up_or_forward(minor * r),
                     1.0, 0.0, 2.0 * r)


def features3_contour(points_m: np.ndarray, view_dir, image_axis=None, eye_m=None) -> Features3:
    """3-D features from the stereo outline points (see :mod:`cbl.vision.contour`).

    With ``eye_m`` (the point between the cameras), an outline that is a sphere's occluding
    contour gives that sphere's features (:func:`sphere_features`, :func:`cbl.vision.sphere.sphere_of`):
    a sphere rests on no face, and the axes chosen by gravity below would measure its tilted
    outline circle short across the view.

    The major direction is the points' principal axis, or for a standing object the direction
    ``image_axis`` triangulated from the two images' major axes (eq. 7.3, :func:`features3`);
    the two across it are chosen by gravity
    (:func:`_frame`), as fits objects resting on a table: a lying box's outline is an L (front
    edge and top edge), whose principal axes are diagonal, but whose extents along the
    horizontal and the vertical are the box's depth and height. The half-axes are half the
    points' extents, so the ends c +- maj3 are the object's extremes (what eq. 7.3-7.4
    approximate); ``sigma_min3`` is the larger of the two half-extents across the major axis,
    the width a camera sees. The centre is the middle of the extents; along the viewing
    direction of a standing object whose outline is mostly its two upright rims it is the median
    of the points instead, since those rims touch the object at its mid-depth (exact for a
    cylinder; a carton seen face-on comes out up to half its depth too near). A squat carton's
    outline also runs along its top face's far edge, so the extents span its depth: the middle
    (measured on the 13 x 13 x 17 cm carton over four poses: a mean of 4.7 mm off its centre by
    the middle, 19.8 mm by the median).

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
        eye_m: the point between the two cameras [m], or None (no test for a sphere).
    """
    pts = np.asarray(points_m, float)
    if eye_m is not None and (sphere := sphere_of(pts, eye_m)) is not None:
        return sphere_features(sphere, view_dir)
    frame = _frame(pts, np.asarray(view_dir, float), image_axis)
    axes = frame.axes
    proj = pts @ axes.T
    lo, hi = proj.min(axis=0), proj.max(axis=0)
    mid = (lo + hi) / 2.0
    if frame.rims:
        # Standing: the outline's far top and near bottom are rims seen edge-on, poorly
        # matched; its vertical sides are the tangent lines at the object's mid-depth.
        mid[2] = float(np.median(proj[:, 2]))
    centre = mid @ axes
    half = (hi - lo) / 2.0
    k = 1 if half[1] >= half[2] else 2
    major = _up_or_forward(axes[0] * half[0])
    minor = _up_or_forward(axes[k] * half[k])
    if frame.squat:
        # A squat carton turned about the vertical shows its footprint's diagonal across the
        # view: its width is the footprint's long side (measured on the 13 x 13 x 17 cm carton
        # at four yaws: 14.5-14.6 cm, against 14.6-17.5 cm across the view).
        direction, side = frame.footprint
        half[k] = side / 2.0
        minor = _up_or_forward(direction * half[k])
    return Features3(centre, major, minor, float(half[0] / max(half[k], 1e-12)),
                     elevation_rad(major), float(2.0 * half[0]))
