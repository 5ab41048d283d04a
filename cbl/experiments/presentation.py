"""What a learning experiment shows the robot in each trial: a library object, standing or lying,
at a jittered place on the table (sections 7.3-7.5: the towel roll standing at about the same
place; 7.4 two objects or two poses of one presented alternately).

A :class:`Shown` is one entry of the schedule (``butter_cracker_box:lying``); trial t of an
experiment shows entry ``t mod n`` (the thesis's "alternately"), at :func:`jittered` of the
schedule's place. :func:`scene_of` rests it on the table, turned as its pose says:

- ``standing``: the object's longest dimension vertical;
- ``lying``: its longest dimension horizontal, along the world y axis (across the robot's front,
  as the library's lying boxes and the hold experiment's cracker box lie).

A sphere has one pose; it is written ``standing``. The towel roll standing is the scene the
section 7.3 runs used (:func:`cbl.experiments.vision_trials.towel_roll_scene`), so those runs
keep their results.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from cbl.errors import UsageError
from cbl.robot.transforms import matrix_from_rpy
from cbl.world.objects import get_object, library
from cbl.world.scene import Scene

Pose = Literal["standing", "lying"]
POSES: tuple[str, ...] = ("standing", "lying")
# Where the object stands [m] (section 7.3: "at about the same place"), jittered up to JITTER_M.
PLACE_XY = (0.53, -0.07)
JITTER_M = 0.02
# The scene id of the shown object (the towel roll's, which the 7.3 runs' scenes use).
INSTANCE = "roll"


@dataclass(frozen=True)
class Shown:
    """One entry of a presentation schedule.

    Attributes:
        object: a library object's name.
        pose: ``standing`` or ``lying``.
    """

    object: str
    pose: Pose = "standing"

    def __str__(self) -> str:
        return f"{self.object}:{self.pose}"


TOWEL_ROLL = (Shown("towel_roll", "standing"),)


def parse_schedule(text: str) -> tuple[Shown, ...]:
    """``OBJECT[:POSE],...`` as a schedule (a missing pose is ``standing``).

    Raises:
        UsageError: an unknown object or pose, or an empty list.

    >>> [str(s) for s in parse_schedule("towel_roll, butter_cracker_box:lying")]
    ['towel_roll:standing', 'butter_cracker_box:lying']
    """
    out = []
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        name, _, pose = part.partition(":")
        if name not in library():
            near = difflib.get_close_matches(name, library(), n=3)
            raise UsageError(f"present {part!r}: no library object {name!r}"
                             + (f"; did you mean {' or '.join(near)}?" if near else " (cbl/world/objects.py lists them)"))
        pose = pose or "standing"
        if pose not in POSES:
            raise UsageError(f"present {part!r}: pose {pose!r}; an object is shown {' or '.join(POSES)}")
        if get_object(name).shape == "sphere" and pose != "standing":
            raise UsageError(f"present {part!r}: a sphere has one pose, written standing")
        out.append(Shown(name, pose))  # type: ignore[arg-type]
    if not out:
        raise UsageError("present: name at least one object")
    return tuple(out)


def shown_in(schedule: tuple[Shown, ...], trial: int) -> Shown:
    """The entry trial ``trial`` (from 0) shows: the schedule in turn."""
    return schedule[trial % len(schedule)]


def jittered(seed: int, experiment: int, trial: int, centre=PLACE_XY) -> tuple[float, float]:
    """Where the object stands in a trial: ``centre`` [m] jittered uniformly within a disc of
    :data:`JITTER_M`, seeded from (seed, experiment, trial)."""
    rng = np.random.default_rng([seed, experiment, trial, 7])
    r, a = JITTER_M * math.sqrt(float(rng.uniform())), float(rng.uniform(0, 2 * math.pi))
    return centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)


def pose_rpy(shown: Shown) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] that turn the library object into ``shown.pose``."""
    spec = get_object(shown.object)
    if spec.shape == "sphere":
        return (0.0, 0.0, 0.0)
    # the body axis of the longest dimension: a cylinder's is its z (its length)
    if spec.shape == "cylinder":
        radius, length = spec.dims
        longest = 2 if length >= 2 * radius else 0
    else:
        longest = int(np.argmax(spec.dims))
    want = 2 if shown.pose == "standing" else 1  # world z, or world y
    turns = {(0, 2): (0.0, -math.pi / 2, 0.0), (1, 2): (math.pi / 2, 0.0, 0.0), (2, 2): (0.0, 0.0, 0.0),
             (0, 1): (0.0, 0.0, math.pi / 2), (1, 1): (0.0, 0.0, 0.0), (2, 1): (math.pi / 2, 0.0, 0.0)}
    return turns[(longest, want)]


def scene_of(shown: Shown, xy_m: tuple[float, float], table_top_z_m: float = 0.75) -> Scene:
    """Dexter in the ready pose with ``shown`` resting on the table at ``xy_m`` (1 mm above it)."""
    spec = get_object(shown.object)
    rpy = pose_rpy(shown)
    rotation = matrix_from_rpy(*rpy)
    z = table_top_z_m + spec.half_height(rotation) + 0.001
    x, y = xy_m
    return Scene.model_validate({
        "schema_version": 1,
        "description": f"{shown.object} {shown.pose} at ({x:.3f}, {y:.3f})",
        "objects": [{"name": shown.object, "id": INSTANCE, "position_m": [x, y, round(z, 6)],
                     "rpy_rad": list(rpy)}],
        "robot": {"pose": "ready"}})

