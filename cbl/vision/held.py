"""Vision for a running controller: frames at a fixed rate, and the robot's own hand kept out.

:class:`HeldStereoVision` is the :class:`~cbl.vision.sensors.StereoVision` the runtime's
sensors read (:mod:`cbl.runtime.sensors.vision`):

* **Frame rate.** A stereo frame is taken at most every ``period_s`` of simulated time (10 Hz
  by default) and held in between, since rendering and segmenting both cameras costs far more
  wall time than a 5 ms control cycle. A frame is re-taken when simulated time goes back (a
  reset).
* **Self-filter.** The background is the table alone at the head's pose (objects and robot
  hidden, :meth:`~cbl.vision.background.BackgroundCache.robot_free`) with the image's own
  pixels wherever the image shows the robot, so a moving arm is never foreground. Which pixels
  show the robot is known from its self-model (:func:`robot_pixels`: the render's labels for
  the robot's body, the pixels where the robot at its measured joint angles is the nearest
  surface; a real robot gets them from a render of its self-model and its depth), so no
  second render of the robot is needed. No object's label is read.
* **Self-occlusion.** Where the hand is in front of the object its pixels drop out of the blob,
  and the blob's outline there is the hand's, not the object's: centroid and axes from such a
  frame are wrong (a reach would chase its own hand). When, in either camera, the robot's
  pixels come within ``margin_px`` of the fresh blob or of the last clean frame's blob, the
  frame is *occluded*: the sensors keep reporting the last clean frame (an earlier real
  measurement, not a prediction) and :attr:`HeldStereoVision.occluded_frames` counts it. A
  clean frame is held only at the head pose it was taken at (its image positions mean nothing
  at another). An object knocked over while the hand occludes it is therefore not seen to move
  until the hand leaves; a first frame that is already occluded is used as it is (there is
  nothing cleaner to hold). A hand wholly hidden behind the object leaves the blob whole and
  does not occlude it.
* **Frame rate while occluded.** While the last clean frame is held, a fresh frame only tells
  whether the hand still overlaps the object, so one is taken every ``occluded_period_s``
  (0.5 s) instead of every ``period_s``, unless the head has moved: the sensors report the
  same held frame either way, and the end of an occlusion is seen at most that late. A grasp
  occludes the object from its approach to its end (measured in a localize-reach-grasp trial:
  55 of its 81 frames).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from cbl.vision.background import BackgroundCache, _head_key
from cbl.sim.camera import StereoHead
from cbl.vision.sensors import NoBlob, StereoVision, measure_view

FRAME_PERIOD_S = 0.1
OCCLUDED_PERIOD_S = 0.5  # simulated time between frames while the last clean one is held [s]
MARGIN_PX = 3
REGION_MARGIN_PX = 24  # window around the last blobs rendered for the next frame [px]


def robot_pixels(world, image) -> np.ndarray:
    """(H, W) bool: the pixels where ``image`` shows the robot's own links (outside a window
    render's region, none)."""
    return image.segmentation == world.robot_id


def self_filtered(image, table, robot: np.ndarray):
    """The background of ``image``: the ``table`` alone (objects and robot hidden, the same
    window), with the image's own colours where it shows the ``robot``."""
    rgb = table.rgb.copy()
    rgb[robot] = image.rgb[robot]
    return dataclasses.replace(table, rgb=rgb)


def blob_region(masks: list[np.ndarray], margin_px: int) -> tuple[int, int, int, int] | None:
    """(u0, v0, width, height) [px]: the bounding box of the masks' pixels grown by
    ``margin_px`` and kept inside the image; None if no mask has a pixel."""
    if not masks:
        return None
    m = np.logical_or.reduce(masks)
    rows, cols = np.flatnonzero(m.any(axis=1)), np.flatnonzero(m.any(axis=0))
    if rows.size == 0:
        return None
    h, w = m.shape
    v0, v1 = max(0, int(rows[0]) - margin_px), min(h, int(rows[-1]) + 1 + margin_px)
    u0, u1 = max(0, int(cols[0]) - margin_px), min(w, int(cols[-1]) + 1 + margin_px)
    return u0, v0, u1 - u0, v1 - v0


def reaches_region_edge(mask: np.ndarray | None, region: tuple[int, int, int, int]) -> bool:
    """Whether a blob found in ``region`` may go on outside it: it is missing, or it touches
    an edge of the region that is not the image's border."""
    if mask is None:
        return True
    u0, v0, w, h = region
    hh, ww = mask.shape
    return bool((v0 > 0 and mask[v0].any()) or (v0 + h < hh and mask[v0 + h - 1].any())
                or (u0 > 0 and mask[:, u0].any()) or (u0 + w < ww and mask[:, u0 + w - 1].any()))


def dilate(mask: np.ndarray, px: int) -> np.ndarray:
    """``mask`` grown by ``px`` pixels (a square neighbourhood)."""
    out = mask.copy()
    for _ in range(px):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


class HeldStereoVision(StereoVision):
    """Stereo vision at a fixed frame rate that holds its last clean frame while the robot's
    own body overlaps the object in an image (see the module docstring).

    Args:
        world: the simulated world.
        period_s: simulated time between frames [s].
        occluded_period_s: simulated time between frames while the object is occluded and the
            last clean frame is held [s].
        margin_px: robot pixels this near a blob make the frame occluded [px].
        window_margin_px: margin of the window around the last blobs that a frame renders
            [px]; None renders the whole images every frame.
    """

    def __init__(self, world, period_s: float = FRAME_PERIOD_S, margin_px: int = MARGIN_PX,
                 window_margin_px: int | None = REGION_MARGIN_PX,
                 occluded_period_s: float = OCCLUDED_PERIOD_S):
        head = StereoHead(world)
        super().__init__(world, head, BackgroundCache(head, max_images=8))
        self.period_s = period_s
        self.occluded_period_s = max(occluded_period_s, period_s)
        self.margin_px = margin_px
        self.window_margin_px = window_margin_px
        self.taken_s: float | None = None
        self.frames = 0           # stereo frames taken
        self.occluded_frames = 0  # of which the last clean frame was kept instead
        self._clean: dict | None = None
        self._clean_head: tuple | None = None
        self._holding = False  # the last fresh frame was occluded: the clean one is held
        self._head_at: tuple | None = None  # (time, head key) of the last _head_now

    def _state_key(self):
        t = self.world.time_s
        taken = self.taken_s
        due = taken is None or t < taken - 1e-12 or t >= taken + self.period_s - 1e-9
        if due and self._holding and taken - 1e-12 <= t < taken + self.occluded_period_s - 1e-9 \
                and self._head_now() == self._clean_head:
            due = False  # the clean frame is held: a frame only at the occluded rate
        if due:
            if taken is not None and t < taken - 1e-12:
                self._clean, self._views = None, {}  # a reset: the old frames describe another world state
                self._holding = False
            self.taken_s = t
        return self.taken_s

    def _head_now(self) -> tuple:
        """The head's pose key now (read once per simulated instant)."""
        t = self.world.time_s
        if self._head_at is None or self._head_at[0] != t:
            self._head_at = (t, _head_key(self.world))
        return self._head_at[1]

    def occluded(self, views: dict) -> bool:
        """Whether the robot's pixels come near the blob (fresh or last clean) in any camera."""
        for cam, view in views.items():
            near = dilate(robot_pixels(self.world, view.image), self.margin_px)
            if view.mask is not None and (near & view.mask).any():
                return True
            clean = self._clean[cam].mask if self._clean is not None else None
            if clean is not None and (near & clean).any():
                return True
        return False

    def views(self):
        """Both cameras' views of the current frame: fresh, or the last clean one if the fresh
        one is occluded by the robot."""
        key = self._state_key()
        if key != self._key:
            fresh = self._measure()
            self.frames += 1
            head = self._head_now()
            if self._clean is not None and self._clean_head != head:
                self._clean = None  # image positions of another head pose: nothing to hold
            self._holding = self._clean is not None and self.occluded(fresh)
            if self._holding:
                self.occluded_frames += 1
                self._views = self._clean
            else:
                self._views = fresh
                if not any(isinstance(v.blob, NoBlob) for v in fresh.values()):
                    self._clean, self._clean_head = fresh, head
            self._key = key
        return self._views

    def _measure(self) -> dict:
        """Both cameras' fresh views. Where the last frames had a blob, only a window around
        it (and the last clean one) is rendered: the blob, the robot pixels near it and the
        border test are all the frame needs, at a tenth of the cost (the table's background
        too: :meth:`~cbl.vision.background.BackgroundCache.robot_free`). A blob missing from
        its window or reaching the window's edge may lie outside it: that camera is rendered
        whole."""
        out = {}
        for cam in ("cam_l", "cam_r"):
            masks = [v[cam].mask for v in (self._views, self._clean)
                     if v and v[cam].mask is not None and not isinstance(v[cam].blob, NoBlob)]
            region = blob_region(masks, self.window_margin_px) if self.window_margin_px is not None else None
            view = None
            if region is not None:
                view = self._view(cam, region)
                if reaches_region_edge(view.mask, region):
                    view = None
            if view is None:
                view = self._view(cam, None)
            out[cam] = view
        return out

    def _view(self, cam: str, region):
        """One camera's fresh view (only ``region`` of it, if given)."""
        image = self.head.render(cam, region)
        table = self.background.robot_free(cam, region)
        background = self_filtered(image, table, robot_pixels(self.world, image))
        return measure_view(cam, image, background, axis_scale=self.axis_scale)

    def features(self, left: str = "cam_l", right: str = "cam_r"):
        """As :meth:`StereoVision.features`, computed once per frame actually used (a held
        clean frame is used for several frame times). Each entry keeps its frame's views
        alive: keyed by ``id()`` alone, a frame freed when the next replaced it lent its
        address to a later one, which then read the older frame's features."""
        views = self.views()
        cache = self.__dict__.setdefault("_by_views", {})
        key = (id(views), left, right)
        hit = cache.get(key)
        if hit is None or hit[0] is not views:
            if len(cache) > 8:
                cache.clear()
            hit = cache[key] = (views, super().features(left, right))
        return hit[1]
