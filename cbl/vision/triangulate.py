"""Calibrated stereo triangulation, ``sigma_tri`` (eq. 7.2): two pixels to one 3-D point.

Each camera is a pinhole with projection matrix P = K [R | t] (world to optical frame, z
forward), so [u v 1]^T ~ P [X 1]^T. A point seen at (u, v) in both cameras is the linear
least-squares solution of the four DLT equations u P_3 - P_1 = 0, v P_3 - P_2 = 0 (Hartley
and Zisserman, section 12.2), computed in coordinates normalised by K so that the system is
well conditioned. On exact projections it recovers the point to rounding error.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cbl.vision.errors import VisionError


@dataclass(frozen=True)
class PinholeCamera:
    """A calibrated camera.

    Attributes:
        name: camera resource (``cam_l``, ``cam_r``).
        intrinsics: 3x3 K [px].
        world_to_camera: 4x4 transform from the world (= robot base) to the optical frame.
    """

    name: str
    intrinsics: np.ndarray
    world_to_camera: np.ndarray

    @classmethod
    def of_image(cls, name: str, image) -> "PinholeCamera":
        """The camera that took a :class:`cbl.sim.camera.CameraImage`."""
        return cls(name, np.asarray(image.intrinsics, float),
                   np.asarray(image.world_to_camera, float))

    @property
    def projection(self) -> np.ndarray:
        """3x4 P = K [R | t]."""
        return self.intrinsics @ self.world_to_camera[:3, :]

    @property
    def centre_m(self) -> np.ndarray:
        """Optical centre in the world [m]."""
        r, t = self.world_to_camera[:3, :3], self.world_to_camera[:3, 3]
        return -r.T @ t

    def project(self, point_m) -> np.ndarray:
        """Pixel (u, v) of a world point [m]."""
        x = self.world_to_camera[:3, :3] @ np.asarray(point_m, float) + self.world_to_camera[:3, 3]
        if x[2] <= 0:
            raise VisionError(f"point {np.round(point_m, 3).tolist()} is behind {self.name}")
        uvw = self.intrinsics @ x
        return uvw[:2] / uvw[2]


def triangulate(left: PinholeCamera, uv_left, right: PinholeCamera, uv_right) -> np.ndarray:
    """World point [m] seen at pixel ``uv_left`` [px] in ``left`` and ``uv_right`` in ``right``
    (linear DLT, ``sigma_tri``)."""
    return triangulate_many(left, np.asarray(uv_left, float)[None], right, np.asarray(uv_right, float)[None])[0]


def triangulate_many(left: PinholeCamera, uv_left: np.ndarray, right: PinholeCamera,
                     uv_right: np.ndarray) -> np.ndarray:
    """(N, 3) world points [m] of N pixel pairs, (N, 2) each: :func:`triangulate` on every
    pair at once (one stacked SVD instead of N: an outline's hundreds of points cost as much
    as the rest of its frame)."""
    uv_left, uv_right = np.asarray(uv_left, float), np.asarray(uv_right, float)
    n = uv_left.shape[0]
    a = np.empty((n, 4, 4))
    for i, (cam, uv) in enumerate(((left, uv_left), (right, uv_right))):
        k_inv = np.linalg.inv(cam.intrinsics)
        xy = np.column_stack([uv, np.ones(n)]) @ k_inv.T
        x, y = xy[:, :1], xy[:, 1:2]
        p = cam.world_to_camera[:3, :]  # normalised camera: K = I
        a[:, 2 * i] = x * p[2] - p[0]
        a[:, 2 * i + 1] = y * p[2] - p[1]
    _, _, vt = np.linalg.svd(a)
    h = vt[:, -1]
    if np.any(np.abs(h[:, 3]) < 1e-12 * np.linalg.norm(h, axis=1)):
        raise VisionError("rays are parallel: the point is at infinity")
    return h[:, :3] / h[:, 3:4]


def reprojection_error_px(left: PinholeCamera, uv_left, right: PinholeCamera, uv_right,
                          point_m) -> float:
    """Largest distance [px] between a triangulated point's projections and the two pixels."""
    return float(max(np.linalg.norm(left.project(point_m) - np.asarray(uv_left)),
                     np.linalg.norm(right.project(point_m) - np.asarray(uv_right))))
