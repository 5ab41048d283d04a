"""Pure geometry of the vision layer: triangulation, epipolar lines, blob moments, components."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.vision.contour import edges_on_lines, fundamental
from cbl.vision.moments import AXIS_SCALE, ELLIPSE_SCALE, ellipse_of_mask
from cbl.vision.segment import blob_mask, foreground_mask, largest_component
from cbl.vision.errors import VisionError
from cbl.vision.triangulate import PinholeCamera, triangulate, triangulate_many


def _look(name, eye, target, k):
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    r = np.array([x, y, z])  # rows: world to camera
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = r, -r @ eye
    return PinholeCamera(name, k, t)


K = np.array([[230.5, 0, 160.0], [0, 230.5, 120.0], [0, 0, 1]])
LEFT = _look("cam_l", (0.06, 0.1, 1.28), (0.55, 0.0, 0.85), K)
RIGHT = _look("cam_r", (0.06, -0.1, 1.28), (0.55, 0.0, 0.85), K)


def test_triangulation_recovers_points_from_exact_projections():
    """DLT triangulation of exact projections of random table-top points is exact to 1e-9 m."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        p = np.array([0.3, -0.4, 0.75]) + rng.uniform([0, 0, 0], [0.6, 0.8, 0.4])
        est = triangulate(LEFT, LEFT.project(p), RIGHT, RIGHT.project(p))
        assert np.linalg.norm(est - p) < 1e-9


def test_many_pairs_triangulate_as_each_pair_alone_bit_for_bit():
    """An outline's pairs at once (one stacked SVD) give each pair's own point exactly, so an
    outline's features are the same as one point at a time; a pair of parallel rays is refused."""
    rng = np.random.default_rng(5)
    p = np.array([0.3, -0.4, 0.75]) + rng.uniform([0, 0, 0], [0.6, 0.8, 0.4], (300, 3))
    uv_l = np.array([LEFT.project(x) for x in p]) + rng.normal(0, 0.5, (300, 2))
    uv_r = np.array([RIGHT.project(x) for x in p]) + rng.normal(0, 0.5, (300, 2))
    many = triangulate_many(LEFT, uv_l, RIGHT, uv_r)
    assert many.shape == (300, 3)
    assert np.array_equal(many, np.array([triangulate(LEFT, a, RIGHT, b) for a, b in zip(uv_l, uv_r)]))
    beside = _look("cam_r", (0.06, -0.1, 1.28), (0.55, -0.2, 0.85), K)  # LEFT's orientation, 0.2 m aside
    with pytest.raises(VisionError, match="parallel"):  # the same pixel in both: no disparity
        triangulate_many(LEFT, uv_l[:2], beside, uv_l[:2])


def test_triangulation_error_is_bounded_by_the_disparity_resolution():
    """Quarter-pixel errors in both images move a point no further than the depth change of a
    half-pixel disparity, Z^2 / (f B) * 0.5 px (about 5 mm at 0.65 m with a 0.2 m baseline)."""
    rng = np.random.default_rng(4)
    p = np.array([0.55, 0.05, 0.85])
    worst = 0.0
    for _ in range(50):
        nl, nr = rng.uniform(-0.25, 0.25, 2), rng.uniform(-0.25, 0.25, 2)
        est = triangulate(LEFT, LEFT.project(p) + nl, RIGHT, RIGHT.project(p) + nr)
        worst = max(worst, float(np.linalg.norm(est - p)))
    depth = float(np.linalg.norm(p - LEFT.centre_m))
    bound = depth ** 2 / (K[0, 0] * 0.2) * 0.5
    assert 0.2 * bound < worst < 1.1 * bound


def test_fundamental_matrix_satisfies_the_epipolar_constraint():
    """x_r^T F x_l vanishes for the two projections of any point."""
    f = fundamental(LEFT, RIGHT)
    f /= np.linalg.norm(f)
    for p in ([0.5, 0.0, 0.8], [0.7, 0.3, 0.95], [0.4, -0.2, 0.76]):
        xl = np.append(LEFT.project(p), 1.0)
        xr = np.append(RIGHT.project(p), 1.0)
        assert abs(xr @ f @ xl) < 1e-9


def test_rectangle_half_axes_are_exact_with_the_rectangle_scale():
    """A filled 81 x 21 px rectangle turned 30 degrees has half-axes 40.5 and 10.5 px."""
    v, u = np.mgrid[0:240, 0:320] + 0.5
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    a = (u - 160) * c + (v - 120) * s
    b = -(u - 160) * s + (v - 120) * c
    mask = (np.abs(a) <= 40.5) & (np.abs(b) <= 10.5)
    e = ellipse_of_mask(mask, AXIS_SCALE)
    assert np.allclose(e.centroid_px, [160, 120], atol=0.05)
    assert abs(np.linalg.norm(e.major_px) - 40.5) < 0.5
    assert abs(np.linalg.norm(e.minor_px) - 10.5) < 0.5
    direction = e.major_px / np.linalg.norm(e.major_px)
    assert abs(abs(direction @ [c, s]) - 1) < 1e-4


def test_ellipse_half_axes_are_exact_with_the_ellipse_scale():
    """A filled ellipse with semi-axes 50 and 20 px measures 50 and 20 with the 2-sigma scale."""
    v, u = np.mgrid[0:240, 0:320] + 0.5
    mask = ((u - 150) / 50.0) ** 2 + ((v - 110) / 20.0) ** 2 <= 1
    e = ellipse_of_mask(mask, ELLIPSE_SCALE)
    assert abs(np.linalg.norm(e.major_px) - 50) < 0.5
    assert abs(np.linalg.norm(e.minor_px) - 20) < 0.5
    assert e.major_px[1] <= 0 and e.eccentricity == pytest.approx(2.5, rel=0.02)


def test_largest_component_keeps_the_biggest_8_connected_blob():
    """Two blobs and a diagonal chain: the chain joins the larger blob, the small one is dropped."""
    m = np.zeros((20, 20), dtype=bool)
    m[2:6, 2:6] = True          # 16 px
    for i in range(6, 10):      # diagonal chain, 8-connected to the square
        m[i, i] = True
    m[15:18, 15:18] = True      # 9 px, separate
    big = largest_component(m)
    assert big.sum() == 20 and not big[15:18, 15:18].any()


def test_blob_mask_is_none_when_image_equals_background():
    """An image identical to its background has no blob."""
    img = np.full((24, 32, 3), 100, dtype=np.uint8)
    assert blob_mask(img, img.copy()) is None


def test_a_pixel_is_foreground_when_any_channel_differs_by_more_than_the_threshold():
    """Against the definition pixel by pixel, at and around the threshold."""
    rng = np.random.default_rng(6)
    bg = rng.integers(0, 256, (24, 32, 3), dtype=np.uint8)
    img = np.clip(bg.astype(int) + rng.integers(-14, 15, bg.shape), 0, 255).astype(np.uint8)
    want = np.array([[max(abs(int(a) - int(b)) for a, b in zip(img[v, u], bg[v, u])) > 12 for u in range(32)]
                     for v in range(24)])
    got = foreground_mask(img, bg, 12)
    assert got.dtype == bool and np.array_equal(got, want) and 0 < got.sum() < got.size


def test_lines_cross_the_blob_at_its_first_and_last_pixels():
    """Three lines at once: one along row 5 of a blob over columns 3-7, one that passes above
    it, and a vertical one (b = 0), which is not sampled along u."""
    mask = np.zeros((10, 12), dtype=bool)
    mask[4:7, 3:8] = True
    lines = np.array([[0.0, 1.0, -5.5], [0.0, 1.0, -1.5], [1.0, 0.0, -5.0]])   # v = 5.5, v = 1.5, u = 5
    keep, left, right = edges_on_lines(mask, lines)
    assert keep.tolist() == [True, False, False]
    assert left[0].tolist() == [3.0, 5.5] and right[0].tolist() == [8.0, 5.5]
