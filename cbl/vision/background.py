"""Empty-scene images per head pose, the reference of background subtraction (as on Dexter).

Dexter took its background images with nothing on the table. The simulator does the same by
hiding the scene's objects (alpha 0, which TinyRenderer skips), rendering both cameras, and
restoring every object's colour, with no change to the physics state. Images are cached per
head pose (pan, tilt and the two vergences, to 1e-6 rad).

Limitation: the robot's own links are part of the background as they were when it was taken.
If an arm moves into view later, its changed pixels are foreground like an object; the blob is
the largest component, so an arm that is smaller in the image than the object, or apart from
it, does not move the measurement, but an arm touching or occluding the object does. Take a new
background (:meth:`BackgroundCache.clear`) with the arms out of view or in the pose they will
hold while measuring. The runtime's sensors do not have this limit: they filter the robot out
of every frame (:mod:`cbl.vision.held`), against :meth:`BackgroundCache.robot_free`.
"""

from __future__ import annotations

import dataclasses

from cbl.robot import names
from cbl.sim.camera import paste_window


def _head_key(world) -> tuple[float, ...]:
    q = world.joint_positions()
    return tuple(round(q[j], 6) for j in names.HEAD_JOINTS)


class BackgroundCache:
    """Empty-scene images of both cameras, per head pose.

    Args:
        head: a :class:`cbl.sim.camera.StereoHead`.
        max_images: backgrounds kept (oldest forgotten first).
    """

    def __init__(self, head, *, max_images: int = 64):
        self.head = head
        self.max_images = max_images
        self._images: dict[tuple[float, ...], dict[str, object]] = {}
        self._poses_seen: dict[tuple, None] = {}  # (head pose, camera) that robot_free was asked for
        self.renders = 0  # background renders taken (for tests and benchmarks)

    def clear(self) -> None:
        """Forget every background (take new ones on next use)."""
        self._images.clear()
        self._poses_seen.clear()

    def image(self, camera: str, region: tuple[int, int, int, int] | None = None):
        """The empty-scene :class:`~cbl.sim.camera.CameraImage` of ``camera`` at the current
        head pose; only ``region`` of it if given (see :func:`cbl.sim.camera.render_view`)."""
        key = _head_key(self.head.world)
        if region is not None:
            return self._cached((key, camera, region), lambda: self._render_empty(camera, region))
        if key not in self._images:
            _put(self._images, key, self._render_empty_stereo(), self.max_images)
        return self._images[key][camera]

    def robot_free(self, camera: str, region: tuple[int, int, int, int] | None = None):
        """``camera``'s image of the table alone (objects and the robot's own links hidden) at
        the current head pose, held vision's background (:mod:`cbl.vision.held`). With
        ``region``, that window of it (the pixels outside it as a window render leaves them):
        a camera at a head pose it has not been at renders the window alone (a moving head
        gives every frame a pose of its own); at a pose seen before both cameras render whole
        once, and windows are cut from those images."""
        head = _head_key(self.head.world)
        key = ("robot-free",) + head
        if key not in self._images:
            if region is not None and (head, camera) not in self._poses_seen:
                _put(self._poses_seen, (head, camera), None, 4 * self.max_images)
                return self._cached((key, camera, region), lambda: self._render_empty(camera, region, True))
            _put(self._images, key, self._render_empty_stereo(hide_robot=True), self.max_images)
        full = self._images[key][camera]
        return full if region is None else self._cached((key, camera, region), lambda: window(full, region))

    def _cached(self, key, render):
        # One camera's window per entry; a window's entries count as a stereo pair's half.
        if key not in self._images:
            _put(self._images, key, render(), 2 * self.max_images)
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


def _put(store: dict, key, value, limit: int) -> None:
    """store[key] = value, forgetting the oldest entries first to keep under ``limit``."""
    while len(store) >= limit:
        store.pop(next(iter(store)))
    store[key] = value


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
