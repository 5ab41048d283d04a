"""The pan-tilt unit for vision: its image Jacobian (eq. 7.1) and a look-at by geometry.

The tracking controller of eq. 7.1 servos the blob centroid to the image centre with the
Jacobian of image position over (pan, tilt) as its effector transform. Turning a joint by dq
about a unit axis a through a point p moves the camera; a fixed world point X then moves in the
optical frame as if the world turned by -dq: dX_c/dq = R_cw (-a x (X - p)). With the pinhole
(u, v) = (f_x x / z + c_x, f_y y / z + c_y):

    d(u, v)/dX_c = [[f_x / z, 0, -f_x x / z^2], [0, f_y / z, -f_y y / z^2]].

The closed-loop tracking controller is the runtime's; :func:`look_at` points the head by
geometry, for tests and measurements that need the object in view.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cbl.robot.resources import HEAD_JOINTS
from cbl.robot.transforms import cross3
from cbl.vision.triangulate import PinholeCamera


@dataclass(frozen=True)
class JointAxis:
    """A revolute joint's axis in the world.

    Attributes:
        joint: joint name.
        axis: unit direction (world).
        point_m: a point on the axis (world) [m].
    """

    joint: str
    axis: np.ndarray
    point_m: np.ndarray


def head_axes(world, joints: Sequence[str] = HEAD_JOINTS) -> tuple[JointAxis, ...]:
    """The current world axes of the head joints (default pan, tilt) of a simulated world."""
    pb, cid = world.pb, world.cid
    axes = []
    for joint in joints:
        info = pb.getJointInfo(world.robot_id, world.joint_index[joint], physicsClientId=cid)
        pos, rot = world.link_pose(info[12].decode())  # child link frame = joint frame
        axis = rot @ np.asarray(info[13], float)
        axes.append(JointAxis(joint, axis / np.linalg.norm(axis), pos))
    return tuple(axes)


def image_jacobian(camera: PinholeCamera, point_m, axes: Sequence[JointAxis]) -> np.ndarray:
    """2 x n Jacobian [px/rad] of the pixel of a world point over the joints of ``axes``."""
    x_w = np.asarray(point_m, float)
    r_cw = camera.world_to_camera[:3, :3]
    x, y, z = r_cw @ x_w + camera.world_to_camera[:3, 3]
    fx, fy = camera.intrinsics[0, 0], camera.intrinsics[1, 1]
    d_uv = np.array([[fx / z, 0.0, -fx * x / z ** 2], [0.0, fy / z, -fy * y / z ** 2]])
    cols = [d_uv @ (r_cw @ -cross3(ax.axis, x_w - ax.point_m)) for ax in axes]
    return np.column_stack(cols)


def image_centre_px(camera: PinholeCamera) -> np.ndarray:
    """Where the camera looks in its image, the principal point (``sigma_p(head)``) [px]."""
    return camera.intrinsics[:2, 2].copy()


def look_at_angles(world, target_m) -> tuple[float, float]:
    """(pan, tilt) [rad] that point the head's optical axes' midline at a world point.

    The cameras sit ahead of the tilt axis along their optical axes and the tilt axis meets the
    pan axis, so the midline passes through the pan-tilt pivot: pan = atan2(dy, dx), tilt =
    atan2(-dz, sqrt(dx^2 + dy^2)) from the pivot (positive tilt looks down).
    """
    info = world.pb.getJointInfo(world.robot_id, world.joint_index["head_tilt"],
                                 physicsClientId=world.cid)
    pivot, _ = world.link_pose(info[12].decode())
    d = np.asarray(target_m, float) - pivot
    return math.atan2(d[1], d[0]), math.atan2(-d[2], math.hypot(d[0], d[1]))


def look_at(world, target_m, servo=None) -> tuple[float, float]:
    """Teleport pan and tilt so the head looks at ``target_m`` (and make them the servo's
    targets, if given); return (pan, tilt) [rad]. Vergence is left as it is."""
    pan, tilt = look_at_angles(world, target_m)
    world.set_joint_positions({"head_pan": pan, "head_tilt": tilt})
    if servo is not None:
        servo.command({"head_pan": pan, "head_tilt": tilt})
    return pan, tilt
