"""Held vision's features are those of the frame it holds, never of an earlier one (no
simulation: the frames are stand-ins)."""

from __future__ import annotations

from cbl.vision.held import HeldStereoVision
from cbl.vision.sensors import StereoVision


class Frames(HeldStereoVision):
    """Held vision over stand-in frames: ``views`` is whatever frame was set last."""

    def __init__(self):  # no world: only the features cache is exercised
        self.current: dict | None = None

    def views(self):
        return self.current


def test_a_new_frame_never_gets_a_freed_frame_s_features(monkeypatch):
    """Each frame's views are a new dict and the last one is freed when the next replaces it,
    so CPython gives the new one the freed one's address; a cache keyed on id() alone returned
    the older frame's features (a vision trial then differed from run to run)."""
    monkeypatch.setattr(StereoVision, "features", lambda self, left="cam_l", right="cam_r":
                        ("features of frame", self.views()["frame"], left, right))
    vision = Frames()
    for frame in range(200):
        vision.current = {"frame": frame}
        assert vision.features() == ("features of frame", frame, "cam_l", "cam_r")
        assert vision.features("cam_r", "cam_l")[1] == frame
    held = vision.current
    vision.current = held   # the same frame held again is read from the cache
    assert vision.features() is vision.features()
