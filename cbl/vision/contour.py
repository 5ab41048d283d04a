"""Stereo contour points: the blob's left and right edges matched along epipolar lines.

Triangulating the image centroid and the ends c +- maj2 (eq. 7.2-7.4) assumes that those image
points in the two cameras see the same 3-D point. Under perspective and with two faces of an
object in view (the top of a standing roll, the front and top of a lying box) they do not:
from Dexter-like head heights a 20 cm roll measures 27 cm and a 27 x 7 x 7 cm box an
eccentricity of 2.9. The blob's occluding contour does correspond between the cameras: on each
epipolar line the blob's leftmost pixel edge in one image and in the other image are views of
the object's left rim (up to the small shift of the tangent point between viewpoints), and
likewise the rightmost. Triangulating those pairs for every image row gives 3-D points on the
object's outline, from which :mod:`cbl.vision.features` takes the axes.
"""

from __future__ import annotations

import numpy as np

from cbl.vision.triangulate import PinholeCamera, triangulate_many


def fundamental(left: PinholeCamera, right: PinholeCamera) -> np.ndarray:
    """F with x_r^T F x_l = 0 for corresponding pixels (homogeneous [u v 1])."""
    r_l, t_l = left.world_to_camera[:3, :3], left.world_to_camera[:3, 3]
    r_r, t_r = right.world_to_camera[:3, :3], right.world_to_camera[:3, 3]
    r = r_r @ r_l.T
    t = t_r - r @ t_l
    tx = np.array([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]])
    return np.linalg.inv(right.intrinsics).T @ tx @ r @ np.linalg.inv(left.intrinsics)


def row_edges(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each row with blob pixels: v at the row centre, u of the left and right edges [px]
    (pixel boundaries: the left edge of the first pixel, the right edge of the last)."""
    rows = np.nonzero(mask.any(axis=1))[0]
    sub = mask[rows]
    first = sub.argmax(axis=1)
    last = mask.shape[1] - 1 - sub[:, ::-1].argmax(axis=1)
    return rows + 0.5, first.astype(float), last + 1.0


def edges_on_lines(mask: np.ndarray, lines: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Where each image line a u + b v + c = 0 (rows of ``lines``) crosses the blob: its first
    and last blob pixel along u, as (keep, left (N, 2), right (N, 2)) [px], the left edge of the
    first pixel and the right edge of the last; ``keep`` False where a line misses the blob or
    is nearly vertical (|b| < 1e-9). All lines at once, each sampled at every column's centre."""
    a, b, c = (lines[:, i] for i in range(3))
    usable = np.abs(b) >= 1e-9
    h, w = mask.shape
    u = np.arange(w) + 0.5
    with np.errstate(divide="ignore", invalid="ignore"):
        v = -(a[:, None] * u[None, :] + c[:, None]) / b[:, None]
    ok = usable[:, None] & np.isfinite(v) & (v >= 0) & (v < h)
    rows = np.where(ok, np.floor(np.where(ok, v, 0.0)), 0).astype(int)
    cols = np.broadcast_to(np.arange(w), v.shape)
    hit = np.zeros(v.shape, dtype=bool)
    hit[ok] = mask[rows[ok], cols[ok]]
    keep = hit.any(axis=1)
    first = hit.argmax(axis=1).astype(float)
    last = (w - hit[:, ::-1].argmax(axis=1)).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        left = np.column_stack([first, -(a * first + c) / b])
        right = np.column_stack([last, -(a * last + c) / b])
    return keep, left, right


MAX_EDGE_SLOPE = 1.0  # |du/dv| of an outline usable for matching: steeper than 45 degrees


def contour_points(left: PinholeCamera, mask_l: np.ndarray, right: PinholeCamera,
                   mask_r: np.ndarray, max_slope: float = MAX_EDGE_SLOPE) -> np.ndarray:
    """(N, 3) world points [m] on the object's outline: each left-image row's blob edges
    matched with the right blob's edges on their epipolar lines, left with left.

    Where the outline runs nearly along the epipolar lines (the long top edge of a lying box)
    the match slides along it and depth is ill-conditioned; such edge points, with
    |du/dv| > ``max_slope`` in the left image, are left out.
    """
    f = fundamental(left, right)
    vs, u_first, u_last = row_edges(mask_l)
    if vs.size < 3:
        return np.zeros((0, 3))
    slopes = (np.abs(np.gradient(u_first, vs)), np.abs(np.gradient(u_last, vs)))
    # each left-image row's edges whose outline is not too steep, in row order, left edge first
    picks = [(u, v, side) for i, (v, ul, ur) in enumerate(zip(vs, u_first, u_last))
             for side, u in ((0, ul), (1, ur)) if slopes[side][i] <= max_slope]
    if not picks:
        return np.zeros((0, 3))
    seen_l = np.array([(u, v) for u, v, _ in picks])
    lines = np.array([f @ np.array([u, v, 1.0]) for u, v, _ in picks])   # epipolar lines in the right image
    keep, first, last = edges_on_lines(mask_r, lines)
    seen_r = np.where(np.array([side for *_, side in picks])[:, None] == 0, first, last)
    if not keep.any():
        return np.zeros((0, 3))
    seen_l, seen_r = seen_l[keep], seen_r[keep]
    return triangulate_many(left, seen_l, right, seen_r)
