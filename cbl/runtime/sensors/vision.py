"""Vision sensors of section 7.1.1 (eq. 7.2-7.7) over the simulated stereo head, via
:mod:`cbl.vision`: background subtraction, blob moments, stereo outline triangulation.

Nothing here reads an object's segmentation labels or true pose: each measurement renders both
cameras, subtracts the empty table at the head's pose with the robot's own pixels taken as
background (:mod:`cbl.vision.held`: the render's labels for the robot's body, where it is the
nearest surface, which a real robot knows from its self-model at its measured joint angles and
its depth; so the moving arms are background) and measures the largest blob.

Frame rate. Rendering and segmenting both cameras costs ~0.1-0.2 s of wall time, while the
runtime's control cycle is 5 ms. One measurement is therefore *held* for ``FRAME_PERIOD_S``
(0.1 s of simulated time, 10 Hz, about Dexter's vision rate): every sensor of a robot reads
the same frame until it is that old, or until simulated time goes back (a reset). The
controllers see a zero-order-hold signal; with the default gain 4/s a position controller on
it is still well damped (pole 1 - 4 * 0.1 = 0.6 per frame).

Self-occlusion. While the robot's own hand overlaps the object in an image, the frame is not
used and the last clean one is held (:class:`cbl.vision.held.HeldStereoVision`): a reach
would otherwise chase the outline of its own fingers. While it is held a frame is taken only
every 0.5 s, to see whether the hand has left.

No blob. When a camera sees no foreground blob (empty scene, object out of view, a blob cut
by the image border) the sensor raises :class:`cbl.errors.SensorUnavailable` (code ``no-blob``)
naming the camera: the step ends as a fault, not converged, and nothing downstream runs on a
made-up position.
"""

from __future__ import annotations

import weakref
from typing import ClassVar

import numpy as np

from cbl.errors import RuntimeFailure, SensorUnavailable
from cbl.runtime.implements import implements
from cbl.runtime.sensors.base import Sensor, SensorOfSensors
from cbl.vision.errors import NoBlobError, VisionError
from cbl.vision.held import HeldStereoVision
from cbl.vision.triangulate import triangulate

FRAME_PERIOD_S = 0.1  # simulated time one stereo measurement is held [s]
CAMERAS = ("cam_l", "cam_r")

_VISION: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def vision_of(robot, period_s: float = FRAME_PERIOD_S):
    """The held stereo vision of a :class:`cbl.runtime.state.Robot` (one per robot)."""
    v = _VISION.get(robot)
    if v is None:
        v = _VISION[robot] = HeldStereoVision(robot.world, period_s)
    return v


def frames_taken(robot) -> int:
    """Stereo frames the robot's held vision has taken so far (0 before it is first used)."""
    v = _VISION.get(robot) if robot is not None else None
    return v.frames if v is not None else 0


def _failure(text: str, exc: VisionError) -> RuntimeFailure:
    if isinstance(exc, NoBlobError):
        return SensorUnavailable(f"{text}: no blob in {exc.camera}: {exc.reason}", code="no-blob",
                              hint=f"the object is not (wholly) in view of {exc.camera}, or the scene "
                              "is empty; point the head at it first (pi_t|pan_tilt(sigma_cent2(cam_l))) "
                              "or move it into view")
    return SensorUnavailable(f"{text}: {exc}", code="vision")


class VisionSensor(Sensor):
    """A sensor transform answered by :class:`cbl.vision.sensors.StereoVision`.

    ``method`` names the StereoVision method; ``cameras`` is how many camera arguments it takes
    (1: one image, 2: a stereo pair).
    """

    kinds = frozenset({"camera"})
    method: ClassVar[str]
    cameras: ClassVar[int]

    def check(self, resources, context) -> None:
        names = [r.name for r in resources]
        if len(names) != self.cameras or any(n not in CAMERAS for n in names):
            raise RuntimeFailure(f"{self.name} takes {self.cameras} of the cameras {', '.join(CAMERAS)}, "
                                 f"not ({', '.join(names)})", code="vision")
        if self.cameras == 2 and names[0] == names[1]:
            raise RuntimeFailure(f"{self.name}({names[0]}, {names[1]}) needs two different cameras to "
                                 "triangulate", code="vision", hint="write sigma_cent3(cam_l, cam_r)")

    def read(self, cycle, resources):
        names = [r.name for r in resources]
        try:
            value = getattr(vision_of(cycle.robot), self.method)(*names)
        except VisionError as exc:
            raise _failure(f"{self.name}({', '.join(names)})", exc) from None
        return np.atleast_1d(np.asarray(value, float)).copy()


@implements("sigma_cent2")
class BlobCentroid2(VisionSensor):
    """sigma_cent2(camera): blob centroid in one image [px] (section 7.1.1)."""

    method, cameras = "sigma_cent2", 1


@implements("sigma_maj2")
class BlobMajor2(VisionSensor):
    """sigma_maj2(camera): blob major half-axis in one image [px] (section 7.1.1)."""

    method, cameras = "sigma_maj2", 1


@implements("sigma_min2")
class BlobMinor2(VisionSensor):
    """sigma_min2(camera): blob minor half-axis in one image [px] (section 7.1.1)."""

    method, cameras = "sigma_min2", 1


@implements("sigma_cent3", "7.2")
class BlobCentroid3(VisionSensor):
    """sigma_cent3(camera, camera): triangulated blob centroid, base frame [m]."""

    method, cameras = "sigma_cent3", 2


@implements("sigma_maj3", "7.3")
class BlobMajor3(VisionSensor):
    """sigma_maj3(camera, camera): major half-axis, base frame [m]."""

    method, cameras = "sigma_maj3", 2


@implements("sigma_min3", "7.4")
class BlobMinor3(VisionSensor):
    """sigma_min3(camera, camera): minor half-axis, base frame [m]."""

    method, cameras = "sigma_min3", 2


@implements("sigma_ecc", "7.5")
class BlobEccentricity(VisionSensor):
    """sigma_ecc(camera, camera): eccentricity |maj3| / |min3|."""

    method, cameras = "sigma_ecc", 2


@implements("sigma_phi", "7.6")
class BlobElevation(VisionSensor):
    """sigma_phi(camera, camera): elevation of the major axis [rad]."""

    method, cameras = "sigma_phi", 2


@implements("sigma_len", "7.7")
class BlobLength(VisionSensor):
    """sigma_len(camera, camera): length 2 |maj3| [m]."""

    method, cameras = "sigma_len", 2


@implements("sigma_tri", "7.2")
class Triangulation(SensorOfSensors):
    """sigma_tri(ImagePosition, ImagePosition): the point [m], base frame, seen at one image
    position in each camera of the stereo pair (section 7.1.1). Eq. 7.2 writes the centroid with
    it, ``sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))``: the image centroids triangulated,
    where ``sigma_cent3`` triangulates the blob's outline (:class:`cbl.vision.sensors.StereoVision`).

    Each argument senses one camera; the pixels are triangulated with the calibration of the
    frame they were measured in (:func:`cbl.vision.triangulate.triangulate`)."""

    kinds = frozenset({"ImagePosition"})

    def check(self, resources, context) -> None:
        names = [r.name for r in resources]
        if len(names) != 2 or any(n not in CAMERAS for n in names) or names[0] == names[1]:
            raise RuntimeFailure(f"sigma_tri triangulates image positions of two different cameras "
                                 f"({', '.join(CAMERAS)}), not of ({', '.join(names)})", code="vision",
                                 hint="write sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))")

    def combine(self, cycle, inputs):
        left, right = (x.read(cycle) for x in inputs)
        views = vision_of(cycle.robot).views()
        cams = [views[x.resources[0].name].camera for x in inputs]
        try:
            return triangulate(cams[0], left, cams[1], right)
        except VisionError as exc:
            raise _failure(f"sigma_tri({', '.join(x.text for x in inputs)})", exc) from None
