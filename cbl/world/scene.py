"""Scene files: which objects sit where, and how the robot starts. JSON, validated before use.

JSON because it needs no extra dependency and round-trips exactly (YAML is not a dependency;
TOML would be read-only). A scene::

    {
      "schema_version": 1,
      "description": "towel roll in front of the right hand",
      "objects": [
        {"name": "towel_roll", "id": "roll", "position_m": [0.5, -0.15, 0.85],
         "rpy_rad": [0, 0, 0], "mass_kg": 0.25, "friction": 0.6}
      ],
      "robot": {"pose": "ready", "joints_rad": {"right_f3": 0.4}}
    }

``name`` is a library object (:mod:`cbl.world.objects`); ``id`` defaults to the name; the
orientation is ``rpy_rad`` (URDF roll, pitch, yaw) or ``quat_xyzw``, not both. ``position_m`` is the
object's centre in the world (x forward, y left, z up, floor at z = 0). ``robot.pose`` is ``ready``
(hands above the table) or ``zero``; ``joints_rad`` overrides joints or actuated DOFs by name.

:func:`load_scene` refuses, naming the file and the field, before anything is simulated: bad
JSON, malformed or non-finite numbers, unknown fields, unknown objects or joints, non-positive
masses and masses over :data:`MAX_MASS_KG`, negative friction, joints outside their limits,
objects inside or under the table or in the floor, objects that interpenetrate, and objects out of
reach of both arms.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from cbl.errors import SceneError
from cbl.fileio import FileReadError, field_errors, parse_user_json, read_user_json
from cbl.robot.params import RobotParams, default_params
from cbl.robot import names
from cbl.robot.coupling import actuated_dofs
from cbl.robot.names import all_joints, finger_dof, spread_dof
from cbl.world.objects import collision_shape, library

SCHEMA_VERSION = 1
# Heaviest object a scene may hold [kg]: five times the WAM's 4 kg payload. A 1e30 kg object
# passed once and fell through the floor: the contact solver cannot push back a body that heavy.
MAX_MASS_KG = 20.0
# Deepest overlap of two objects a scene may start with [m]: the solver resolves a deeper one in
# a few steps by pushing the bodies apart fast (two overlapping objects threw one 2.4 m).
OVERLAP_TOLERANCE_M = 1e-3


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, strict=True)


class SceneObject(_Model):
    """One object placed in the scene."""

    name: str
    id: str | None = None
    position_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float] | None = None
    quat_xyzw: tuple[float, float, float, float] | None = None
    mass_kg: float | None = None
    friction: float | None = None

    @model_validator(mode="before")
    @classmethod
    def _ints_are_numbers(cls, data):
        # strict mode refuses ints for floats; JSON writers often drop ".0"
        if isinstance(data, dict):
            for key in ("position_m", "rpy_rad", "quat_xyzw"):
                if isinstance(data.get(key), list):
                    data[key] = tuple(float(v) if type(v) is int else v for v in data[key])
            for key in ("mass_kg", "friction"):
                if type(data.get(key)) is int:
                    data[key] = float(data[key])
        return data

    @property
    def instance(self) -> str:
        """The object's id in the world."""
        return self.id or self.name

    def orientation_xyzw(self) -> tuple[float, float, float, float]:
        """Unit quaternion (x, y, z, w) of the object's orientation."""
        if self.quat_xyzw is not None:
            q = np.asarray(self.quat_xyzw)
            return tuple(float(v) for v in q / np.linalg.norm(q))
        r, p, y = self.rpy_rad or (0.0, 0.0, 0.0)
        cr, sr, cp, sp = math.cos(r / 2), math.sin(r / 2), math.cos(p / 2), math.sin(p / 2)
        cy, sy = math.cos(y / 2), math.sin(y / 2)
        return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)

    def rotation(self) -> np.ndarray:
        """3x3 rotation matrix of the orientation."""
        x, y, z, w = self.orientation_xyzw()
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class RobotStart(_Model):
    """The robot's start configuration."""

    pose: Literal["ready", "zero"] = "ready"
    joints_rad: dict[str, float] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _ints_are_numbers(cls, data):
        if isinstance(data, dict) and isinstance(data.get("joints_rad"), dict):
            data["joints_rad"] = {k: float(v) if type(v) is int else v
                                  for k, v in data["joints_rad"].items()}
        return data


class Scene(_Model):
    """A validated scene file."""

    schema_version: Literal[1] = SCHEMA_VERSION
    description: str = ""
    objects: list[SceneObject] = Field(default_factory=list)
    robot: RobotStart = Field(default_factory=RobotStart)


@dataclass(frozen=True)
class SceneIssue:
    """One problem in a scene file: dotted field path and message."""

    field: str
    message: str


def _pydantic_issues(exc: ValidationError) -> list[SceneIssue]:
    # field names and the types of bad values, not the values: a scene file named by mistake
    # may hold anything
    return [SceneIssue(loc, msg) for loc, msg in field_errors(exc.errors())]


def _shoulders(params: RobotParams) -> list[np.ndarray]:
    lay = params.layout
    out = []
    for sign in (1.0, -1.0):
        axis = np.array([math.sin(lay.arm_mount_yaw_rad), sign * math.cos(lay.arm_mount_yaw_rad),
                         0.0])
        mount = np.array([lay.arm_mount_x_m, sign * lay.arm_mount_y_m, lay.shoulder_height_m])
        out.append(mount + params.wam.base_to_shoulder_m * axis)
    return out


def check_scene(scene: Scene, params: RobotParams | None = None) -> list[SceneIssue]:
    """Semantic checks of a parsed scene: objects, masses, poses, reach, joints."""
    p = params or default_params()
    lay = p.layout
    lib = library()
    issues: list[SceneIssue] = []
    seen: set[str] = set()
    sx, sy, sz = lay.table_size_m
    shoulders = _shoulders(p)
    for i, obj in enumerate(scene.objects):
        at = f"objects[{i}]"
        if obj.name not in lib:
            close = difflib.get_close_matches(obj.name, list(lib), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            issues.append(SceneIssue(f"{at}.name", f"unknown object {obj.name!r}{hint}"))
            continue
        if obj.instance in seen:
            issues.append(SceneIssue(f"{at}.id", f"duplicate object id {obj.instance!r}"))
        seen.add(obj.instance)
        if obj.rpy_rad is not None and obj.quat_xyzw is not None:
            issues.append(SceneIssue(f"{at}.quat_xyzw", "give rpy_rad or quat_xyzw, not both"))
        if obj.quat_xyzw is not None and np.linalg.norm(obj.quat_xyzw) < 1e-9:
            issues.append(SceneIssue(f"{at}.quat_xyzw", "quaternion has zero length"))
            continue
        if obj.mass_kg is not None and obj.mass_kg <= 0:
            issues.append(SceneIssue(f"{at}.mass_kg", f"mass must be positive (got {obj.mass_kg})"))
        elif obj.mass_kg is not None and obj.mass_kg > MAX_MASS_KG:
            issues.append(SceneIssue(f"{at}.mass_kg", f"{obj.instance} is too heavy: {obj.mass_kg:g} kg, "
                                     f"at most {MAX_MASS_KG:g} kg (the simulated contacts cannot "
                                     f"carry more)"))
        if obj.friction is not None and obj.friction < 0:
            issues.append(SceneIssue(f"{at}.friction",
                                     f"friction must not be negative (got {obj.friction})"))
        spec = lib[obj.name]
        pos = np.asarray(obj.position_m)
        rot = obj.rotation()
        half = spec.half_height(rot)
        low, high = pos[2] - half, pos[2] + half
        radius = spec.bounding_radius_m()
        over_table = (lay.table_near_x_m - radius < pos[0] < lay.table_near_x_m + sx + radius
                      and abs(pos[1]) < sy / 2 + radius)
        tol = 1e-3
        if over_table and low < lay.table_top_z_m - tol and high > lay.table_top_z_m - sz:
            issues.append(SceneIssue(
                f"{at}.position_m",
                f"{obj.instance} is inside the table: its bottom is at z={low:.3f} m, the table "
                f"top at z={lay.table_top_z_m:.3f} m (put its centre at z >= "
                f"{lay.table_top_z_m + half:.3f})"))
        elif low < -tol:
            issues.append(SceneIssue(f"{at}.position_m",
                                     f"{obj.instance} is below the floor (bottom at z={low:.3f} m)"))
        elif over_table and high <= lay.table_top_z_m - sz + tol:
            issues.append(SceneIssue(
                f"{at}.position_m",
                f"{obj.instance} is under the table top: its top is at z={high:.3f} m, the top's "
                f"underside at z={lay.table_top_z_m - sz:.3f} m, out of the arms' reach (put its "
                f"centre at z >= {lay.table_top_z_m + half:.3f} to stand it on the table)"))
        dist = min(float(np.linalg.norm(pos - s)) for s in shoulders)
        if dist - radius > lay.reach_m:
            issues.append(SceneIssue(
                f"{at}.position_m",
                f"{obj.instance} is out of reach of both arms: {dist:.2f} m from the nearest "
                f"shoulder, reach is {lay.reach_m:.2f} m"))
    issues += _overlaps(scene, lib)
    joints = set(all_joints())
    dofs = set(actuated_dofs())
    limits = _limits(p)
    for name, value in scene.robot.joints_rad.items():
        at = f"robot.joints_rad.{name}"
        if name not in joints and name not in dofs:
            close = difflib.get_close_matches(name, sorted(joints | dofs), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            issues.append(SceneIssue(at, f"unknown joint {name!r}{hint}"))
        elif name in limits and not limits[name][0] <= value <= limits[name][1]:
            lo, hi = limits[name]
            issues.append(SceneIssue(at, f"{value} rad is outside the joint limits "
                                         f"[{lo}, {hi}]"))
    return issues


def _overlaps(scene: Scene, lib) -> list[SceneIssue]:
    """Pairs of objects that interpenetrate by more than :data:`OVERLAP_TOLERANCE_M`.

    Pairs whose bounding spheres are apart are skipped; the others are measured exactly by
    PyBullet's closest points (GJK / EPA on the primitive shapes) in a client of their own."""
    placed = [(i, o, lib[o.name]) for i, o in enumerate(scene.objects) if o.name in lib
              and (o.quat_xyzw is None or np.linalg.norm(o.quat_xyzw) >= 1e-9)]
    near = [(a, b) for k, a in enumerate(placed) for b in placed[k + 1:]
            if np.linalg.norm(np.subtract(a[1].position_m, b[1].position_m))
            < a[2].bounding_radius_m() + b[2].bounding_radius_m()]
    if not near:
        return []
    import pybullet as pb  # pybullet is imported where a world is made: its import cost

    cid = pb.connect(pb.DIRECT)
    try:
        bodies = {}
        for i, obj, spec in {item[0]: item for pair in near for item in pair}.values():
            bodies[i] = pb.createMultiBody(0, collision_shape(pb, cid, spec),
                                           basePosition=list(obj.position_m),
                                           baseOrientation=list(obj.orientation_xyzw()),
                                           physicsClientId=cid)
        issues = []
        for (i, a, _), (j, b, _) in near:
            points = pb.getClosestPoints(bodies[i], bodies[j], 0.0, physicsClientId=cid)
            depth = -min((p[8] for p in points), default=0.0)
            if depth > OVERLAP_TOLERANCE_M:
                issues.append(SceneIssue(f"objects[{j}].position_m",
                                         f"{b.instance} interpenetrates {a.instance} (objects[{i}]) "
                                         f"by {depth * 1000:.1f} mm; move them apart"))
        return issues
    finally:
        pb.disconnect(physicsClientId=cid)


def _limits(p: RobotParams) -> dict[str, tuple[float, float]]:
    lim: dict[str, tuple[float, float]] = {}
    for side in names.SIDES:
        for i, jl in enumerate(p.wam.limits):
            lim[names.arm_joint(side, i + 1)] = (jl.lower_rad, jl.upper_rad)
        sp = p.hand.spread_limit
        lim[spread_dof(side)] = (sp.lower_rad, sp.upper_rad)
        for f in names.FINGERS:
            lim[names.proximal_joint(side, f)] = (p.hand.proximal_limit.lower_rad,
                                                  p.hand.proximal_limit.upper_rad)
            lim[names.distal_joint(side, f)] = (p.hand.distal_limit.lower_rad,
                                                p.hand.distal_limit.upper_rad)
            lim[finger_dof(side, f)] = (0.0, p.hand.distal_limit.upper_rad
                                        / p.hand.distal_per_proximal)
        for f in ("f1", "f2"):
            lim[names.spread_joint(side, f)] = (sp.lower_rad, sp.upper_rad)
    for joint, jl in (("head_pan", p.head.pan_limit), ("head_tilt", p.head.tilt_limit),
                      ("cam_l_verge", p.head.vergence_limit),
                      ("cam_r_verge", p.head.vergence_limit)):
        lim[joint] = (jl.lower_rad, jl.upper_rad)
    return lim


def validate_scene_text(text: str, params: RobotParams | None = None
                        ) -> tuple[Scene | None, list[SceneIssue]]:
    """Parse and check scene JSON text; returns the scene (None if unusable) and the issues."""
    try:
        data = parse_user_json(text, "<scene>")
    except FileReadError as exc:
        return None, [_read_issue(exc)]
    return validate_scene_data(data, params)


def validate_scene_data(data, params: RobotParams | None = None) -> tuple[Scene | None, list[SceneIssue]]:
    """Check parsed scene JSON; returns the scene (None if unusable) and the issues."""
    if not isinstance(data, dict):
        return None, [SceneIssue("(top level)", "a scene is a JSON object")]
    try:
        scene = Scene.model_validate(data)
    except ValidationError as exc:
        return None, _pydantic_issues(exc)
    issues = check_scene(scene, params)
    return (None if issues else scene), issues


def _read_issue(exc: FileReadError) -> SceneIssue:
    where = f"line {exc.line} column {exc.column}" if exc.line > 0 else "(file)"
    return SceneIssue(where, exc.reason)


def load_scene(path: str | Path, params: RobotParams | None = None) -> Scene:
    """Read and validate a scene file: a regular UTF-8 JSON file of at most
    :data:`cbl.fileio.MAX_USER_FILE_BYTES` (see :func:`cbl.fileio.read_user_json`).

    Raises:
        SceneError: naming the file and the first offending field; ``issues`` lists all, and
            ``line`` and ``column`` (1-based, 0 if unknown) locate a fault in the file's text.
            Messages name fields and the types of bad values, never the file's content.
    """
    path = Path(path)
    try:
        data = read_user_json(path)
    except FileReadError as exc:
        issue = _read_issue(exc)
        message = (f"{path}: {issue.field}: {issue.message}" if exc.line > 0
                   else f"{path}: cannot read scene file: {exc.reason}")
        err = SceneError(message, str(path), issue.field)
        err.issues, err.line, err.column = [issue], exc.line, exc.column
        raise err from None
    scene, issues = validate_scene_data(data, params)
    if issues:
        err = SceneError("\n".join(f"{path}: {i.field}: {i.message}" for i in issues),
                         str(path), issues[0].field)
        err.issues, err.line, err.column = issues, 0, 0
        raise err
    return scene
