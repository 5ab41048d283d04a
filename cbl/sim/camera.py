"""Stereo cameras on Dexter's pan/tilt head, rendered by PyBullet's TinyRenderer (DIRECT mode).

Each camera resource (``cam_l``, ``cam_r``) renders from its optical frame (z forward, x right,
y down, the OpenCV convention) at the head's current pan, tilt and vergence. Images come with
the pinhole intrinsics K and the world-to-camera transform, so a vision layer can triangulate:
a world point X projects to pixel (u, v) by [u v 1]^T ~ K (R_cw X + t_cw).

Depth is linearised from the OpenGL buffer: depth = far near / (far - (far - near) z).
The segmentation mask holds PyBullet body ids, -1 for background.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.errors import SimulationError
from cbl.robot.resources import CAMERAS


@dataclass(frozen=True)
class CameraImage:
    """One rendered image.

    Attributes:
        rgb: (H, W, 3) uint8.
        depth_m: (H, W) float32 distance along the optical axis [m].
        segmentation: (H, W) int32 body id per pixel, -1 background.
        intrinsics: 3x3 pinhole matrix K [px].
        world_to_camera: 4x4 transform from world to the optical frame.
        near_m, far_m: clipping planes [m].
        region: (u0, v0, width, height) [px] of the part that was rendered, or None for the
            whole image; outside it rgb is 0, depth far_m and segmentation -1.
    """

    rgb: np.ndarray
    depth_m: np.ndarray
    segmentation: np.ndarray
    intrinsics: np.ndarray
    world_to_camera: np.ndarray
    near_m: float
    far_m: float
    region: tuple[int, int, int, int] | None = None

    def project(self, point_world) -> np.ndarray:
        """Pixel (u, v) of a world point [m]."""
        x = self.world_to_camera[:3, :3] @ np.asarray(point_world, float) \
            + self.world_to_camera[:3, 3]
        uvw = self.intrinsics @ x
        return uvw[:2] / uvw[2]


def intrinsics(width_px: int, height_px: int, vertical_fov_deg: float) -> np.ndarray:
    """Pinhole K for square pixels and the principal point at the image centre."""
    f = height_px / (2.0 * math.tan(math.radians(vertical_fov_deg) / 2))
    return np.array([[f, 0.0, width_px / 2.0], [0.0, f, height_px / 2.0], [0.0, 0.0, 1.0]])


def _gl_projection(k: np.ndarray, width: int, height: int, near: float, far: float,
                   corner: tuple[int, int] = (0, 0)):
    # Column-major OpenGL projection equivalent to K for the width x height window whose top
    # left pixel is ``corner`` of K's image (the whole image: principal point at the centre,
    # the off-axis terms exactly 0).
    fx, fy = k[0, 0], k[1, 1]
    cx, cy = k[0, 2] - corner[0], k[1, 2] - corner[1]
    proj = np.array([[2 * fx / width, 0, 1 - 2 * cx / width, 0], [0, 2 * fy / height, 2 * cy / height - 1, 0],
                     [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
                     [0, 0, -1, 0]])
    return proj.T.reshape(-1).tolist()


def render_view(world, camera_to_world: np.ndarray, width_px: int, height_px: int,
                vertical_fov_deg: float, near_m: float = 0.05, far_m: float = 5.0,
                region: tuple[int, int, int, int] | None = None) -> CameraImage:
    """Render from any optical-frame pose (4x4 camera to world, z forward, y down).

    ``region`` (u0, v0, width, height) renders only that window of the image, through an
    off-axis projection of the same camera: TinyRenderer's cost follows the pixels drawn, so a
    window around a blob costs a tenth of the image (measured: 96 x 64 px 2.9 ms against
    31 ms for 320 x 240), and its pixels are the whole image's (0 of 6,144 differed; of a
    160 x 120 window 2 pixels by one level of 255)."""
    pb = world.pb
    k = intrinsics(width_px, height_px, vertical_fov_deg)
    world_to_cam = np.linalg.inv(camera_to_world)
    # OpenGL's camera looks down -z with y up: flip the optical frame's y and z.
    gl_view = np.diag([1.0, -1.0, -1.0, 1.0]) @ world_to_cam
    u0, v0, w, h = region if region is not None else (0, 0, width_px, height_px)
    _, _, rgba, depth, seg = pb.getCameraImage(
        w, h, viewMatrix=gl_view.T.reshape(-1).tolist(),
        projectionMatrix=_gl_projection(k, w, h, near_m, far_m, (u0, v0)),
        renderer=pb.ER_TINY_RENDERER,
        physicsClientId=world.cid)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3]
    z = np.asarray(depth, dtype=np.float32).reshape(h, w)
    depth_m = (far_m * near_m / (far_m - (far_m - near_m) * z)).astype(np.float32)
    segmentation = np.asarray(seg, dtype=np.int32).reshape(h, w)
    if region is not None:
        rgb, depth_m, segmentation = (paste_window(a, fill, (height_px, width_px), u0, v0)
                                      for a, fill in ((rgb, 0), (depth_m, far_m), (segmentation, -1)))
    return CameraImage(rgb, depth_m, segmentation, k, world_to_cam, near_m, far_m, region)


def paste_window(window: np.ndarray, fill, shape: tuple[int, int], u0: int, v0: int) -> np.ndarray:
    """A full ``shape`` image holding ``window`` at column u0, row v0 and ``fill`` elsewhere."""
    out = np.full(shape + window.shape[2:], fill, dtype=window.dtype)
    out[v0:v0 + window.shape[0], u0:u0 + window.shape[1]] = window
    return out


class StereoHead:
    """The two head cameras of a :class:`~cbl.sim.world.World`.

    Args:
        world: the world.
        width_px, height_px: resolution (default: the head parameters, 320 x 240).
    """

    def __init__(self, world, width_px: int | None = None, height_px: int | None = None):
        hp = world.params.head
        self.world = world
        self.width_px = width_px or hp.width_px
        self.height_px = height_px or hp.height_px
        self.vertical_fov_deg = hp.vertical_fov_deg
        self.near_m, self.far_m = hp.near_m, hp.far_m

    @property
    def intrinsics(self) -> np.ndarray:
        """K of both cameras [px]."""
        return intrinsics(self.width_px, self.height_px, self.vertical_fov_deg)

    def camera_to_world(self, camera: str) -> np.ndarray:
        """4x4 pose of a camera's optical frame in the world."""
        if camera not in CAMERAS:
            raise SimulationError(f"no camera named {camera!r}; cameras are {sorted(CAMERAS)}")
        pos, rot = self.world.link_pose(CAMERAS[camera])
        t = np.eye(4)
        t[:3, :3], t[:3, 3] = rot, pos
        return t

    def render(self, camera: str, region: tuple[int, int, int, int] | None = None) -> CameraImage:
        """Render ``cam_l`` or ``cam_r`` now (only ``region``, see :func:`render_view`)."""
        return render_view(self.world, self.camera_to_world(camera), self.width_px,
                           self.height_px, self.vertical_fov_deg, self.near_m, self.far_m, region)

    def render_stereo(self) -> tuple[CameraImage, CameraImage]:
        """Render both cameras (left, right)."""
        return self.render("cam_l"), self.render("cam_r")

    def baseline_m(self) -> float:
        """Current distance between the optical centres [m]."""
        return float(np.linalg.norm(self.camera_to_world("cam_l")[:3, 3]
                                    - self.camera_to_world("cam_r")[:3, 3]))


def overview_pose(eye=(1.9, -1.5, 1.75), target=(0.45, 0.0, 0.85)) -> np.ndarray:
    """Optical-frame pose (4x4) of an outside camera at ``eye`` looking at ``target`` [m]."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    t = np.eye(4)
    t[:3, :3] = np.column_stack([x, y, z])
    t[:3, 3] = eye
    return t
