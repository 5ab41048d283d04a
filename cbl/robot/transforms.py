"""Small vector and homogeneous-transform helpers (numpy only) and the WAM DH chain.

Angles in radians, lengths in metres; transforms are 4x4 numpy arrays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cbl.robot.params import DHRow


def norm(v: np.ndarray) -> float:
    """|v| of a float vector, as ``np.linalg.norm`` computes it (sqrt of v . v), without its
    argument handling (called several times per primitive per control cycle).

    >>> norm(np.array([3.0, 4.0]))
    5.0
    """
    return math.sqrt(float(v.dot(v)))


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b of two 3-vectors, the same products and differences ``np.cross`` takes, without
    its axis handling (1.1 us against its 26: the load cells locate every touching contact with one).

    >>> cross3(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])).tolist()
    [0.0, 0.0, 1.0]
    """
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def rot_x(angle: float) -> np.ndarray:
    """Rotation matrix about x by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle: float) -> np.ndarray:
    """Rotation matrix about y by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rot_z(angle: float) -> np.ndarray:
    """Rotation matrix about z by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rot_axis(axis: Sequence[float], angle: float) -> np.ndarray:
    """Rotation matrix about a unit ``axis`` by ``angle`` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def homogeneous(rotation: np.ndarray | None = None, translation: Sequence[float] = (0, 0, 0)):
    """4x4 transform from a rotation matrix and a translation [m]."""
    t = np.eye(4)
    if rotation is not None:
        t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


def rpy_from_matrix(r: np.ndarray) -> tuple[float, float, float]:
    """URDF roll-pitch-yaw of a rotation matrix, R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    if abs(math.cos(pitch)) < 1e-9:  # gimbal lock: put everything in yaw
        return 0.0, pitch, math.atan2(-r[0, 1], r[1, 1])
    return math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])


def matrix_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation matrix of URDF roll-pitch-yaw angles."""
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def dh_offset(row: DHRow) -> np.ndarray:
    """The constant part of a DH row, Tz(d) Tx(a) Rx(alpha)."""
    return homogeneous(rot_x(row.alpha_rad), (row.a_m, 0.0, row.d_m))


def dh_chain(rows: Sequence[DHRow], q: Sequence[float]) -> list[np.ndarray]:
    """DH frames 1..n relative to frame 0, T_i = prod_k Rz(q_k) Tz(d_k) Tx(a_k) Rx(alpha_k)."""
    t = np.eye(4)
    frames = []
    for row, angle in zip(rows, q):
        t = t @ homogeneous(rot_z(angle)) @ dh_offset(row)
        frames.append(t.copy())
    return frames


def matrix_from_quat(q) -> np.ndarray:
    """Rotation matrix of a unit quaternion (x, y, z, w), PyBullet's order."""
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def quat_from_matrix(r: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (x, y, z, w) of a rotation matrix (PyBullet's order)."""
    r = np.asarray(r, float)
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    return x, y, z, w
