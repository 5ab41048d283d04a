"""Empty-scene images per head pose, the reference of background subtraction (as on Dexter).

Dexter took its background images with nothing on the table. The simulator does the same by
hiding the scene's objects (alpha 0, which TinyRenderer skips), rendering both cameras, and
restoring every object's colour, with no change to the physics state. Images are cached per
head pose (pan, tilt and the two vergences, to 1e-6 rad).

Limitation (default, ``self_filter=False``): the robot's own links are part of the background
as they were when it was taken. If an arm moves into view later, its changed pixels are
foreground like an object; the blob is the largest component, so an arm that is smaller in the
image than the object, or apart from it, does not move the measurement, but an arm touching or
occluding the object does. Take a new background (:meth:`BackgroundCache.clear`) with the arms
out of view or in the pose they will hold while measuring.

With ``self_filter=True`` (what the runtime's sensors use) the background is keyed on every
joint of the robot, not only the head: the robot renders its own body at its measured joint
angles with the objects hidden, so a moving arm is background wherever it is (a self-filter
from proprioception, as robots filter their own bodies out of depth images). Where the hand
is in front of the object, those pixels are the hand's in both images and drop out of the
blob; the blob is then the visible part of the object only. The last ``max_images``
backgrounds are kept.
"""

from __future__ import annotations

import dataclasses

from cbl.robot import names
from cbl.sim.camera import paste_window


def _head_key(world) -> tuple[float, ...]:
    q = world.joint_positions()
    return tuple(round(q[j], 6) for j in names.HEAD_JOINTS)


def _robot_key(world) -> tuple[float, ...]:
    q = world.joint_positions()
    return tuple(round(q[j], 5) for j in world.movable_joints)


class BackgroundCache:
    """Empty-scene images of both cameras, per head pose.

    Args:
        head: a :class:`cbl.sim.camera.StereoHead`.
        self_filter: key on every robot joint (the arms are background wherever they are),
            not only on the head's.
        max_images: backgrounds kept (oldest forgotten first).
    """

    def __init__(self, head, *, self_filter: bool = False, max_images: int = 64):
        self.head = head
        self.self_filter = self_filter
        self.max_images = max_images
        self._images: dict[tuple[float, ...], dict[str, object]] = {}
        self.renders = 0  # background renders taken (for tests and benchmarks)

    def clear(self) -> None:
        """Forget every background (take new ones on next use)."""
        self._images.clear()

    def image(self, camera: str, region: tuple[int, int, int, int] | None = None):
        """The empty-scene :class:`~cbl.sim.camera.CameraImage` of ``camera`` at the current
        head pose (robot pose, if ``self_filter``); only ``region`` of it if given (see
        :func:`cbl.sim.camera.render_view`)."""
        key = (_robot_key if self.self_filter else _head_key)(self.head.world)
        if region is not None:
            return self._cached((key, camera, region), lambda: self._render_empty(camera, region))
        if key not in self._images:
            while len(self._images) >= self.max_images:
                self._images.pop(next(iter(self._images)))
            self._images[key] = self._render_empty_stereo()
        return self._images[key][camera]

    def robot_free(self, camera: str, region: tuple[int, int, int, int] | None = None):
        """``camera``'s image of the table alone (objects and the robot's own links hidden) at
        the current head pose: where the self-filtered background differs from it, the image
        shows the robot (:func:`robot_mask`). With ``region``, the whole image's window (the
        pixels outside it as a window render leaves them), taken once per head pose."""
        key = ("robot-free",) + _head_key(self.head.world)
        if key not in self._images:
            self._images[key] = self._render_empty_stereo(hide_robot=True)
        full = self._images[key][camera]
        return full if region is None else self._cached((key, camera, region), lambda: window(full, region))

    def _cached(self, key, render):
        # One camera's window per entry; a window's entries count as a stereo pair's half.
        if key not in self._images:
            while len(self._images) >= 2 * self.max_images:
                self._images.pop(next(iter(self._images)))
            self._images[key] = render()
        return self._images[key]

    def _render_empty(self, camera: str, region, hide_robot: bool = False):
        return self._hidden(lambda: self.head.render(camera, region), hide_robot, 1)

    def _render_empty_stereo(self, hide_robot: bool = False) -> dict[str, object]:
        left, right = self._hidden(self.head.render_stereo, hide_robot, 2)
        return {"cam_l": left, "cam_r": right}

    def _hidden(self, render, hide_robot: bool, images: int):
        world = self.head.world
        pb, cid = world.pb, world.cid
        bodies = [h.body_id for h in world.objects.values()] + ([world.robot_id] if hide_robot else [])
        saved = []
        for body_id in bodies:
            for shape in pb.getVisualShapeData(body_id, physicsClientId=cid):
                body, link, rgba = shape[0], shape[1], shape[7]
                saved.append((body, link, rgba))
                pb.changeVisualShape(body, link, rgbaColor=[rgba[0], rgba[1], rgba[2], 0.0],
                                     physicsClientId=cid)
        try:
            out = render()
        finally:
            for body, link, rgba in saved:
                pb.changeVisualShape(body, link, rgbaColor=list(rgba), physicsClientId=cid)
        self.renders += images
        return out


def window(image, region: tuple[int, int, int, int]):
    """``image`` as a render of only ``region`` would give it (see
    :func:`cbl.sim.camera.render_view`)."""
    u0, v0, w, h = region
    cut = (slice(v0, v0 + h), slice(u0, u0 + w))
    shape = image.rgb.shape[:2]
    return dataclasses.replace(
        image, rgb=paste_window(image.rgb[cut], 0, shape, u0, v0),
        depth_m=paste_window(image.depth_m[cut], image.far_m, shape, u0, v0),
        segmentation=paste_window(image.segmentation[cut], -1, shape, u0, v0), region=region)
