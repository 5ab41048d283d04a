"""The sphere test of the outline method (cbl.vision.sphere), on exact occluding contours: a
sphere's is recognised and gives its centre and radius back; a box's, a standing cylinder's and
a tilted circle's are not."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.vision.features import features3_contour
from cbl.vision.sphere import sphere_of

EYE = np.array([0.05, 0.0, 1.45])   # about Dexter's head, looking down at 41 degrees


def grazing_circle(centre, radius, eye, n=90, drop_deg=45.0):
    """Points where rays from ``eye`` graze the sphere, without the arcs within ``drop_deg`` of
    the image's top and bottom (what the stereo outline leaves out)."""
    c, e = np.asarray(centre, float), np.asarray(eye, float)
    ray = c - e
    dist = np.linalg.norm(ray)
    axis = ray / dist
    sin_a = radius / dist
    cos_a = math.sqrt(1 - sin_a * sin_a)
    mid = e + axis * dist * cos_a * cos_a
    rho = radius * cos_a
    u = np.cross(axis, [0.0, 0.0, 1.0])
    u /= np.linalg.norm(u)
    w = np.cross(u, axis)          # the image's "up" in the circle's plane
    pts = []
    for t in np.linspace(0, 2 * math.pi, n, endpoint=False):
        if abs(math.degrees(math.atan2(math.cos(t), math.sin(t)))) < drop_deg \
                or abs(math.degrees(math.atan2(-math.cos(t), math.sin(t)))) < drop_deg:
            continue           # t near 0 (top, along w) or pi (bottom)
        pts.append(mid + rho * (math.sin(t) * u + math.cos(t) * w))
    return np.array(pts)


@pytest.mark.parametrize("radius", [0.08, 0.18])
def test_a_spheres_outline_gives_the_sphere_back(radius):
    centre = np.array([0.55, 0.02, 0.75 + radius])
    found = sphere_of(grazing_circle(centre, radius, EYE), EYE)
    assert found is not None
    assert np.linalg.norm(found.centre_m - centre) < 1e-9 and found.radius_m == pytest.approx(radius, abs=1e-9)
    f = features3_contour(grazing_circle(centre, radius, EYE), centre - EYE, eye_m=EYE)
    assert f.eccentricity == 1.0 and f.length_m == pytest.approx(2 * radius)
    assert np.linalg.norm(f.centroid_m - centre) < 1e-9


def test_a_noisy_outline_within_the_bound_is_still_a_sphere():
    """1 mm of noise on an 8 cm ball (1.2 % of the radius, under the 4 % bound): found, its
    centre within 2 mm."""
    centre = np.array([0.55, 0.0, 0.83])
    pts = grazing_circle(centre, 0.08, EYE)
    pts = pts + np.random.default_rng(1).normal(0, 0.001 / math.sqrt(3), pts.shape)
    found = sphere_of(pts, EYE)
    assert found is not None and np.linalg.norm(found.centre_m - centre) < 0.002


def _box_outline(lo, hi, n=20):
    """Points along the front vertical edges and the top front edge of a box (an L and two
    uprights), as its outline crosses them."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    s = np.linspace(0, 1, n)[:, None]
    left = np.hstack([np.full((n, 1), x0), np.full((n, 1), y0), z0 + s * (z1 - z0)])
    right = np.hstack([np.full((n, 1), x0), np.full((n, 1), y1), z0 + s * (z1 - z0)])
    top = np.hstack([x0 + s * (x1 - x0), np.full((n, 1), y0), np.full((n, 1), z1)])
    return np.vstack([left, right, top])


def test_a_box_a_standing_cylinder_and_a_circle_facing_away_are_not_spheres():
    assert sphere_of(_box_outline((0.5, -0.05, 0.75), (0.57, 0.05, 0.85)), EYE) is None
    t = np.linspace(0, 0.2, 30)[:, None]
    rims = np.vstack([np.hstack([np.full((30, 1), 0.55), np.full((30, 1), y), 0.75 + t]) for y in (-0.055, 0.055)])
    assert sphere_of(rims, EYE) is None
    flat = np.array([[0.55 + 0.08 * math.cos(a), 0.08 * math.sin(a), 0.76] for a in np.linspace(0, 6.2, 60)])
    assert sphere_of(flat, EYE) is None    # a round rim lying on the table, seen 41 degrees from its axis
    assert sphere_of(flat[:8], EYE) is None  # too few points
