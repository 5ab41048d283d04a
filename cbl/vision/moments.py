"""Blob centroid and half-axes from the pixel covariance (section 7.1.1, eq. 7.2-7.4).

``sigma_cent2`` is the mean pixel position; ``sigma_maj2`` and ``sigma_min2`` are vectors from
the centroid to the ends of the major and minor axes, along the eigenvectors of the blob's
2x2 covariance, of length ``AXIS_SCALE * sqrt(eigenvalue)``.

Scale convention (the thesis gives none): a filled shape of half-length a along an axis has
variance a^2/4 if it is an ellipse and a^2/3 if it is a rectangle. The library's objects are
boxes and cylinders, and their silhouettes are close to rectangles (a cylinder seen from the
side, a box, a standing can with a sliver of its top), so the half-axis is sqrt(3 lambda):
exact for a rectangle, 13 % short for a filled ellipse (a ball). ``ELLIPSE_SCALE`` = 2 is the
filled-ellipse relation, for comparison.

Pixel coordinates: u right, v down, the centre of pixel (row i, column j) at (j + 0.5, i + 0.5),
the same continuous coordinates in which ``CameraImage.project`` maps a point through K.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

AXIS_SCALE = math.sqrt(3.0)   # rectangle: half-length = sqrt(3 * variance)
ELLIPSE_SCALE = 2.0           # filled ellipse: half-axis = 2 sqrt(variance)


@dataclass(frozen=True)
class Ellipse2:
    """Centroid and half-axes of one blob in one image.

    Attributes:
        centroid_px: (u, v) mean pixel position [px] (``sigma_cent2``).
        major_px: (du, dv) centroid to the end of the major axis [px] (``sigma_maj2``); the
            sign is chosen so that dv <= 0 (pointing up in the image), du >= 0 if dv = 0.
        minor_px: (du, dv) centroid to the end of the minor axis [px] (``sigma_min2``), the
            major axis turned +90 degrees in the image (u right, v down).
        area_px: number of blob pixels.
        covariance_px2: 2x2 pixel covariance [px^2].
    """

    centroid_px: np.ndarray
    major_px: np.ndarray
    minor_px: np.ndarray
    area_px: int
    covariance_px2: np.ndarray

    @property
    def eccentricity(self) -> float:
        """|major| / |minor| in the image."""
        return float(np.linalg.norm(self.major_px) / max(np.linalg.norm(self.minor_px), 1e-12))


def ellipse_of_mask(mask: np.ndarray, axis_scale: float = AXIS_SCALE) -> Ellipse2:
    """Centroid and half-axes of the True pixels of a non-empty (H, W) mask (eq. 7.2)."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        raise ValueError("empty mask has no centroid")
    pts = np.column_stack([cols + 0.5, rows + 0.5])
    centroid = pts.mean(axis=0)
    d = pts - centroid
    # + 1/12 px^2 per axis: a pixel is a unit square, not a point.
    cov = d.T @ d / len(pts) + np.eye(2) / 12.0
    evals, evecs = np.linalg.eigh(cov)  # ascending
    major = evecs[:, 1] * axis_scale * math.sqrt(max(evals[1], 0.0))
    if major[1] > 0 or (major[1] == 0 and major[0] < 0):
        major = -major
    minor_dir = np.array([-major[1], major[0]]) / max(np.linalg.norm(major), 1e-12)
    minor = minor_dir * axis_scale * math.sqrt(max(evals[0], 0.0))
    return Ellipse2(centroid, major, minor, int(rows.size), cov)
