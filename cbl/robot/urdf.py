"""Generate the one URDF of the simulated Dexter from :class:`~cbl.robot.params.RobotParams`.

Conventions:
    * WAM joint i is a revolute joint about its link frame's z axis. Its origin is the constant
      part X_{i-1} = Tz(d) Tx(a) Rx(alpha) of DH row i-1, so URDF link frame L_i equals DH frame
      i-1 turned by q_i, and DH frame i is L_i X_i. libbarrett's centres of mass and inertias,
      given in DH frame i, are therefore moved into L_i by X_i.
    * Primitive geometry only (boxes, cylinders, spheres); every link has an ``<inertial>``.
    * Each fingertip is its own link on a fixed joint (the load cell); its origin and centre of
      mass are the centre of the hemispherical cap, so PyBullet's joint-frame force/torque
      reading is about the sphere centre, and ``calculateJacobian`` at local position 0 is the
      fingertip centre.
    * No ``<mimic>``: the finger coupling lives in the controller and in
      :mod:`cbl.robot.coupling`.
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from cbl.robot import names
from cbl.robot.params import Inertial, JointLimit, RobotParams, default_params
from cbl.robot.transforms import dh_offset, homogeneous, rot_axis, rpy_from_matrix

_COLORS = {
    "torso": (0.20, 0.25, 0.35, 1.0),
    "arm": (0.85, 0.85, 0.82, 1.0),
    "joint": (0.35, 0.35, 0.38, 1.0),
    "hand": (0.25, 0.25, 0.27, 1.0),
    "tip": (0.80, 0.15, 0.10, 1.0),
    "head": (0.10, 0.10, 0.10, 1.0),
    "lens": (0.15, 0.30, 0.60, 1.0),
}


@dataclass(frozen=True)
class Shape:
    """One primitive: kind is box (size), cylinder (radius, length along z) or sphere (radius)."""

    kind: str
    dims: tuple[float, ...]
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    color: str = "arm"
    collide: bool = True


@dataclass
class Link:
    name: str
    mass_kg: float
    com_m: tuple[float, float, float]
    inertia: np.ndarray  # 3x3 about the COM, in link axes
    shapes: list[Shape] = field(default_factory=list)


@dataclass(frozen=True)
class Joint:
    name: str
    kind: str  # revolute or fixed
    parent: str
    child: str
    origin: np.ndarray  # 4x4 parent link frame -> joint frame
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    limit: JointLimit | None = None


def box_inertia(mass_kg: float, sx: float, sy: float, sz: float) -> np.ndarray:
    """Inertia [kg m^2] of a solid box about its centre."""
    return mass_kg / 12.0 * np.diag([sy**2 + sz**2, sx**2 + sz**2, sx**2 + sy**2])


def cylinder_inertia(mass_kg: float, radius: float, length: float) -> np.ndarray:
    """Inertia [kg m^2] of a solid cylinder along z about its centre."""
    side = mass_kg * (3 * radius**2 + length**2) / 12.0
    return np.diag([side, side, mass_kg * radius**2 / 2.0])


def sphere_inertia(mass_kg: float, radius: float) -> np.ndarray:
    """Inertia [kg m^2] of a solid sphere about its centre."""
    return np.eye(3) * 0.4 * mass_kg * radius**2


def _full_inertia(i: tuple[float, ...]) -> np.ndarray:
    ixx, ixy, ixz, iyy, iyz, izz = i
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def _moved_inertial(inertial: Inertial, t: np.ndarray) -> tuple[tuple[float, ...], np.ndarray]:
    """COM and inertia of ``inertial`` (given in frame F) expressed in frame L, where F = L t."""
    com = t[:3, :3] @ np.asarray(inertial.com_m) + t[:3, 3]
    rot = t[:3, :3]
    return tuple(float(c) for c in com), rot @ _full_inertia(inertial.inertia) @ rot.T


def _segment(start: np.ndarray, end: np.ndarray, radius: float, color: str) -> Shape:
    """A cylinder from ``start`` to ``end`` [m] in link coordinates."""
    v = np.asarray(end, float) - np.asarray(start, float)
    length = float(np.linalg.norm(v))
    u = v / length
    axis = np.cross([0.0, 0.0, 1.0], u)
    if np.linalg.norm(axis) < 1e-12:
        rot = np.eye(3) if u[2] > 0 else rot_axis((1, 0, 0), math.pi)
    else:
        rot = rot_axis(axis, math.acos(max(-1.0, min(1.0, u[2]))))
    mid = (np.asarray(start, float) + np.asarray(end, float)) / 2
    return Shape("cylinder", (radius, length), tuple(mid), rpy_from_matrix(rot), color)


class _Builder:
    def __init__(self) -> None:
        self.links: list[Link] = []
        self.joints: list[Joint] = []

    def link(self, name, mass_kg, com_m, inertia, shapes=()) -> None:
        self.links.append(Link(name, mass_kg, tuple(com_m), np.asarray(inertia), list(shapes)))

    def joint(self, *args, **kwargs) -> None:
        self.joints.append(Joint(*args, **kwargs))


def _build_arm(b: _Builder, p: RobotParams, side: str) -> None:
    wam, lay = p.wam, p.layout
    sign = 1.0 if side == "left" else -1.0
    # Mount: J1 points sideways outwards, x0 points down, so q2 = +pi/2 hangs the arm down.
    yaw = lay.arm_mount_yaw_rad
    z0 = np.array([math.sin(yaw), sign * math.cos(yaw), 0.0])
    x0 = np.array([0.0, 0.0, -1.0])
    mount_rot = np.column_stack([x0, np.cross(z0, x0), z0])
    b.joint(f"{side}_mount", "fixed", "torso", names.arm_link(side, 0),
            homogeneous(mount_rot, (lay.arm_mount_x_m, sign * lay.arm_mount_y_m,
                                    lay.shoulder_height_m)))
    b.link(names.arm_link(side, 0), 1.0, (0, 0, 0.02), box_inertia(1.0, 0.16, 0.16, 0.04),
           [Shape("box", (0.18, 0.18, 0.04), (0, 0, 0.02), color="joint")])
    geometry = {
        1: [Shape("cylinder", (0.085, 0.24), (0, 0, -0.19)), Shape("sphere", (0.07,), color="joint")],
        2: [Shape("sphere", (0.075,), color="joint")],
        3: [Shape("cylinder", (0.045, 0.42), (0, 0, 0.27))],
        4: [Shape("sphere", (0.055,), (0.0, 0.0, 0.0), color="joint"),
            Shape("cylinder", (0.04, 0.22), (-0.045, -0.13, 0.0), (math.pi / 2, 0, 0))],
        5: [Shape("cylinder", (0.038, 0.05), (0.0, 0.0, 0.27), color="joint")],
        6: [Shape("sphere", (0.04,), color="joint")],
        7: [Shape("cylinder", (0.045, 0.05), (0.0, 0.0, 0.035), color="joint")],
    }
    parent = names.arm_link(side, 0)
    origin = homogeneous(translation=(0.0, 0.0, wam.base_to_shoulder_m))
    for i in range(1, 8):
        row = wam.dh[i - 1]
        child = names.arm_link(side, i)
        b.joint(names.arm_joint(side, i), "revolute", parent, child, origin,
                limit=wam.limits[i - 1])
        com, inertia = _moved_inertial(wam.inertials[i - 1], dh_offset(row))
        b.link(child, wam.inertials[i - 1].mass_kg, com, inertia, geometry[i])
        parent, origin = child, dh_offset(row)
    b.joint(f"{side}_hand_mount", "fixed", parent, names.palm_link(side), origin)
    _build_hand(b, p, side)


def _build_hand(b: _Builder, p: RobotParams, side: str) -> None:
    h = p.hand
    palm = names.palm_link(side)
    palm_len = h.flexion_height_m - 0.01
    b.link(palm, h.palm_mass_kg, (0, 0, palm_len / 2),
           cylinder_inertia(h.palm_mass_kg, h.palm_radius_m, palm_len),
           [Shape("cylinder", (h.palm_radius_m, palm_len), (0, 0, palm_len / 2), color="hand")])
    for finger in names.FINGERS:
        if finger == "f3":
            base, base_origin = palm, homogeneous(translation=(0, h.f3_offset_m, h.flexion_height_m))
            axis = (1.0, 0.0, 0.0)
        else:
            x = -h.spread_axis_offset_m if finger == "f1" else h.spread_axis_offset_m
            base = f"{side}_{finger}_knuckle"
            b.joint(names.spread_joint(side, finger), "revolute", palm, base,
                    homogeneous(translation=(x, 0.0, h.flexion_height_m)),
                    axis=(0.0, 0.0, -1.0 if finger == "f1" else 1.0), limit=h.spread_limit)
            b.link(base, h.knuckle_mass_kg, (0, -h.knuckle_to_flexion_m / 2, 0),
                   box_inertia(h.knuckle_mass_kg, 0.02, h.knuckle_to_flexion_m, 0.02),
                   [Shape("box", (0.022, h.knuckle_to_flexion_m, 0.02),
                          (0, -h.knuckle_to_flexion_m / 2, 0), color="hand", collide=False)])
            base_origin = homogeneous(translation=(0, -h.knuckle_to_flexion_m, 0))
            axis = (-1.0, 0.0, 0.0)
        _build_finger(b, p, side, finger, base, base_origin, axis)


def _build_finger(b, p: RobotParams, side, finger, base, base_origin, axis) -> None:
    h = p.hand
    prox, dist = f"{side}_{finger}_proximal", f"{side}_{finger}_distal"
    # At zero flexion the proximal link leans outward by proximal_rest_rad (closing is +axis).
    rest = homogeneous(rot_axis(axis, -h.proximal_rest_rad), (0.0, 0.0, 0.0))
    b.joint(names.proximal_joint(side, finger), "revolute", base, prox, base_origin @ rest, axis=axis,
            limit=h.proximal_limit)
    length = h.proximal_length_m
    b.link(prox, h.proximal_mass_kg, (0, 0, length / 2),
           box_inertia(h.proximal_mass_kg, 0.02, 0.02, length),
           [Shape("box", (0.02, 0.02, length), (0, 0, length / 2), color="hand")])
    b.joint(names.distal_joint(side, finger), "revolute", prox, dist,
            homogeneous(translation=(0, 0, length)), axis=axis, limit=h.distal_limit)
    bend = rot_axis(axis, h.distal_bend_rad)
    pointing = bend @ np.array([0.0, 0.0, 1.0])
    closing = bend @ np.cross(axis, [0.0, 0.0, 1.0])
    centre = (h.distal_length_m - h.tip_radius_m) * pointing + h.distal_inner_offset_m * closing
    shaft_radius = 0.9 * h.tip_radius_m
    b.link(dist, h.distal_mass_kg, tuple(centre / 2),
           cylinder_inertia(h.distal_mass_kg, shaft_radius, float(np.linalg.norm(centre))),
           [_segment(np.zeros(3), centre, shaft_radius, "hand")])
    tip = names.tip_link(side, finger)
    b.joint(names.loadcell_joint(side, finger), "fixed", dist, tip, homogeneous(bend, centre))
    b.link(tip, h.tip_mass_kg, (0, 0, 0), sphere_inertia(h.tip_mass_kg, h.tip_radius_m),
           [Shape("sphere", (h.tip_radius_m,), color="tip")])


def _build_head(b: _Builder, p: RobotParams) -> None:
    hd, lay = p.head, p.layout
    top = lay.torso_size_m[2]
    b.joint("head_pan", "revolute", "torso", "head_pan_link",
            homogeneous(translation=(0, 0, top + hd.pan_height_m)), limit=hd.pan_limit)
    b.link("head_pan_link", 0.5, (0, 0, 0.04), box_inertia(0.5, 0.08, 0.08, 0.08),
           [Shape("cylinder", (0.04, 0.08), (0, 0, 0.04), color="head")])
    b.joint("head_tilt", "revolute", "head_pan_link", "head_tilt_link",
            homogeneous(translation=(0, 0, hd.tilt_height_m)), axis=(0.0, 1.0, 0.0),
            limit=hd.tilt_limit)
    b.link("head_tilt_link", hd.mass_kg, (-0.03, 0, 0),
           box_inertia(hd.mass_kg, 0.06, hd.baseline_m + 0.06, 0.06),
           [Shape("box", (0.06, hd.baseline_m + 0.06, 0.05), (-0.03, 0, 0), color="head")])
    optical = homogeneous(np.column_stack([[0, -1.0, 0], [0, 0, -1.0], [1.0, 0, 0]]))
    for cam, sign in (("cam_l", 1.0), ("cam_r", -1.0)):
        b.joint(f"{cam}_verge", "revolute", "head_tilt_link", cam,
                homogeneous(translation=(hd.camera_forward_m, sign * hd.baseline_m / 2, 0)),
                limit=hd.vergence_limit)
        b.link(cam, hd.camera_mass_kg, (-0.04, 0, 0),
               box_inertia(hd.camera_mass_kg, 0.06, 0.04, 0.04),
               [Shape("box", (0.06, 0.045, 0.045), (-0.045, 0, 0), color="head", collide=False),
                Shape("cylinder", (0.015, 0.012), (-0.008, 0, 0), (0, math.pi / 2, 0), "lens",
                      collide=False)])
        b.joint(f"{cam}_optical_joint", "fixed", cam, names.CAMERA_LINKS[cam], optical)
        b.link(names.CAMERA_LINKS[cam], 1e-3, (0, 0, 0), np.eye(3) * 1e-7)


def build_model(params: RobotParams | None = None) -> _Builder:
    """Links and joints of the whole robot, in URDF order (parents before children)."""
    p = params or default_params()
    b = _Builder()
    sx, sy, sz = p.layout.torso_size_m
    b.link("torso", p.layout.torso_mass_kg, (0, 0, sz / 2),
           box_inertia(p.layout.torso_mass_kg, sx, sy, sz),
           [Shape("box", (sx, sy, sz), (-0.02, 0, sz / 2), color="torso")])
    for side in names.SIDES:
        _build_arm(b, p, side)
    _build_head(b, p)
    return b


def _f(x: float) -> str:
    return repr(float(x))


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _shape_xml(tag: str, s: Shape) -> str:
    if s.kind == "box":
        geom = f'<box size="{_vec(s.dims)}"/>'
    elif s.kind == "cylinder":
        geom = f'<cylinder radius="{_f(s.dims[0])}" length="{_f(s.dims[1])}"/>'
    else:
        geom = f'<sphere radius="{_f(s.dims[0])}"/>'
    mat = f'<material name="{s.color}"/>' if tag == "visual" else ""
    return (f'    <{tag}><origin xyz="{_vec(s.xyz)}" rpy="{_vec(s.rpy)}"/>'
            f"<geometry>{geom}</geometry>{mat}</{tag}>")


def to_urdf_xml(params: RobotParams | None = None) -> str:
    """The URDF text of Dexter (deterministic for a given parameter table)."""
    b = build_model(params)
    out = ['<?xml version="1.0"?>', '<robot name="dexter">']
    for name, rgba in _COLORS.items():
        out.append(f'  <material name="{name}"><color rgba="{_vec(rgba)}"/></material>')
    for link in b.links:
        i = link.inertia
        out.append(f"  <link name={quoteattr(link.name)}>")
        out.append(f'    <inertial><origin xyz="{_vec(link.com_m)}" rpy="0 0 0"/>'
                   f'<mass value="{_f(link.mass_kg)}"/>'
                   f'<inertia ixx="{_f(i[0, 0])}" ixy="{_f(i[0, 1])}" ixz="{_f(i[0, 2])}" '
                   f'iyy="{_f(i[1, 1])}" iyz="{_f(i[1, 2])}" izz="{_f(i[2, 2])}"/></inertial>')
        for s in link.shapes:
            out.append(_shape_xml("visual", s))
            if s.collide:
                out.append(_shape_xml("collision", s))
        out.append("  </link>")
    for j in b.joints:
        out.append(f'  <joint name={quoteattr(j.name)} type="{j.kind}">')
        out.append(f'    <parent link="{j.parent}"/><child link="{j.child}"/>')
        out.append(f'    <origin xyz="{_vec(j.origin[:3, 3])}" '
                   f'rpy="{_vec(rpy_from_matrix(j.origin[:3, :3]))}"/>')
        if j.kind == "revolute":
            lim = j.limit
            out.append(f'    <axis xyz="{_vec(j.axis)}"/>')
            out.append(f'    <limit lower="{_f(lim.lower_rad)}" upper="{_f(lim.upper_rad)}" '
                       f'effort="{_f(lim.effort_nm)}" velocity="{_f(lim.velocity_rad_s)}"/>')
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def cache_dir() -> Path:
    """Directory for generated files: ``$CBL_CACHE_DIR`` or a per-user temp directory."""
    env = os.environ.get("CBL_CACHE_DIR")
    path = Path(env) if env else Path(tempfile.gettempdir()) / f"cbl-{os.getuid()}"
    path.mkdir(parents=True, exist_ok=True)
    return path


def write_urdf(params: RobotParams | None = None, directory: Path | None = None) -> Path:
    """Write the URDF (named by a hash of its text) atomically and return its path.

    The same parameters always give the same file, so repeated calls reuse it.
    """
    text = to_urdf_xml(params)
    digest = hashlib.sha256(text.encode()).hexdigest()[:12]
    target = (directory or cache_dir()) / f"dexter-{digest}.urdf"
    if not target.exists() or target.read_text() != text:
        fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".urdf.tmp")
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, target)
    return target
