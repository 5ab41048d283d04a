"""Held vision's frame rate (cbl.vision.held): a frame every period_s, every occluded_period_s
while the object is occluded and the last clean frame is held, and at the usual rate again as
soon as the head moves or a fresh frame is clean."""

from __future__ import annotations

from types import SimpleNamespace

import pytest


@pytest.mark.sim
def test_frames_come_slower_while_the_clean_frame_is_held():
    from cbl.sim.world import World
    from cbl.vision.held import HeldStereoVision

    with World() as world:
        vision = HeldStereoVision(world, period_s=0.1, occluded_period_s=0.5)
        hand_over_object = {"now": False}
        taken = []

        def measure():  # a fresh frame at this instant (no rendering: the rate is under test)
            taken.append(round(world.time_s, 3))
            view = SimpleNamespace(blob="blob", mask=None)
            return {"cam_l": view, "cam_r": view}

        vision._measure = measure
        vision.occluded = lambda fresh: hand_over_object["now"]

        def at(t):
            world.time_s = t
            return vision.views()

        clean = at(0.0)
        hand_over_object["now"] = True
        for t in (0.1, 0.2, 0.3, 0.45, 0.55):
            assert at(t) is clean  # occluded at 0.1: the clean frame is held
        assert taken == [0.0, 0.1]  # and no frame until 0.1 + 0.5
        assert at(0.6) is clean and taken[-1] == 0.6
        assert vision.occluded_frames == 2

        world.set_joint_positions({"head_pan": 0.2})  # the head moves while the frame is held
        at(0.65)
        assert taken[-1] == 0.6
        at(0.7)  # a frame at the usual rate: the held frame's image positions are another pose's
        assert taken[-1] == 0.7

        hand_over_object["now"] = False  # the hand has left
        fresh = at(0.8)
        assert taken[-1] == 0.8 and fresh is not clean
        at(0.9)
        assert taken[-1] == 0.9  # clean frames at the usual rate
