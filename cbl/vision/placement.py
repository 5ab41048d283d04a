"""Put one library object on the table in a fresh simulated world (tests and measurements)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from cbl.sim.servo import JointServo
from cbl.sim.world import World
from cbl.vision.head import look_at
from cbl.world.objects import get_object


@dataclass(frozen=True)
class Truth:
    """What the vision layer should measure for a placed object.

    Attributes:
        centre_m: the object's centre (base frame) [m].
        major_axis: unit direction of its longest dimension.
        length_m: its longest dimension [m].
        eccentricity: longest / second-longest dimension.
        elevation_rad: elevation of ``major_axis`` [rad].
    """

    centre_m: np.ndarray
    major_axis: np.ndarray
    length_m: float
    eccentricity: float
    elevation_rad: float


def truth_of(spec, position_m, rotation: np.ndarray) -> Truth:
    """The geometric truth of a library object (:class:`~cbl.world.objects.ObjectSpec`)."""
    r = np.asarray(rotation, float)
    if spec.shape == "box":
        dims, axes = list(spec.dims), [r[:, 0], r[:, 1], r[:, 2]]
    elif spec.shape == "cylinder":
        radius, length = spec.dims
        dims, axes = [length, 2 * radius, 2 * radius], [r[:, 2], r[:, 0], r[:, 1]]
    else:
        dims, axes = [2 * spec.dims[0]] * 3, [np.array([1.0, 0, 0])] * 3
    order = np.argsort(dims)[::-1]
    major = axes[order[0]]
    major = -major if major[2] < 0 else major
    return Truth(np.asarray(position_m, float), major, float(dims[order[0]]),
                 float(dims[order[0]] / dims[order[1]]),
                 math.atan2(abs(major[2]), math.hypot(major[0], major[1])))


def place_object(kind: str, xy_m, yaw_rad: float = 0.0, *, look: bool = True,
                 settle_s: float = 0.3):
    """A world with a servo and ``kind`` resting on the table at ``xy_m``, turned by
    ``yaw_rad`` about the vertical; the head looks at it if ``look``.

    Returns:
        (world, servo, truth) -- the caller closes the world.
    """
    world = World()
    try:
        servo = JointServo(world)
        spec = get_object(kind)
        quat = world.pb.getQuaternionFromEuler([0.0, 0.0, yaw_rad])
        rot = np.array(world.pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
        z = world.params.layout.table_top_z_m + spec.half_height(rot) + 0.001
        world.add_object("object", kind, (float(xy_m[0]), float(xy_m[1]), z), quat)
        world.settle(settle_s)
        pos, quat = world.object_pose("object")
        rot = np.array(world.pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
        if look:
            look_at(world, pos, servo)
    except BaseException:
        world.close()   # the object could not rest (a physics fault): nothing is left open
        raise
    return world, servo, truth_of(spec, pos, rot)
