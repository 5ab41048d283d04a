"""Held vision keeps the robot out of the blob: the background is the empty table with the
image's own pixels wherever it shows the robot (cbl.vision.held)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cbl.vision.held import self_filtered


@dataclasses.dataclass
class Image:  # the part of a CameraImage self_filtered reads
    rgb: np.ndarray


def test_the_background_is_the_table_except_where_the_image_shows_the_robot():
    """At the robot's pixels the background is the image itself (never foreground), elsewhere
    the table; the table image is left as it was."""
    table = Image(np.full((4, 5, 3), 10, np.uint8))
    image = Image(np.arange(60, dtype=np.uint8).reshape(4, 5, 3))
    robot = np.zeros((4, 5), bool)
    robot[1:3, 2:4] = True
    bg = self_filtered(image, table, robot)
    assert np.array_equal(bg.rgb[robot], image.rgb[robot])
    assert (bg.rgb[~robot] == 10).all() and (table.rgb == 10).all()


@pytest.mark.sim
def test_a_moving_arm_in_view_is_never_part_of_the_blob():
    """With the right arm lifting in both images (its pixels change from frame to frame)
    every fresh frame's blob is the object's visible pixels (the simulator's labels, ground
    truth for the test only), and the robot's pixels are none of it."""
    from cbl.vision.held import HeldStereoVision, robot_pixels
    from cbl.vision.placement import place_object

    world, servo, _ = place_object("towel_roll", (0.5, -0.15))
    try:
        vision = HeldStereoVision(world, window_margin_px=None)
        body = world.objects["object"].body_id
        seen, robot_counts = 0, set()
        for _ in range(8):
            held = vision.occluded_frames
            views = vision.views()
            if vision.occluded_frames == held:  # a fresh frame
                for view in views.values():
                    truth = view.image.segmentation == body
                    robot = robot_pixels(world, view.image)
                    assert robot.sum() > 1000
                    assert not (view.mask & robot).any()
                    assert (view.mask ^ truth).sum() <= 0.01 * truth.sum()
                    robot_counts.add(int(robot.sum()))
                seen += 1
            servo.command({"right_j2": servo.target["right_j2"] - 0.03})  # the arm lifts in view
            world.step(150)
        assert seen >= 4 and len(robot_counts) >= 4  # the arm moved between fresh frames
    finally:
        world.close()
