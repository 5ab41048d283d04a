"""Rendering only a window of a head camera's image (what held vision renders around a blob)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cbl.vision.held import blob_region, reaches_region_edge

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.sim
def test_a_window_render_has_the_whole_images_pixels():
    """A window rendered through the off-axis projection matches the whole image's pixels there."""
    from cbl.sim.camera import StereoHead
    from cbl.sim.scene_world import SceneWorld
    from cbl.world.scene import load_scene

    sw = SceneWorld(load_scene(ROOT / "scenes/towel_roll.json"))
    try:
        head = StereoHead(sw.world)
        full = head.render("cam_l")
        region = (100, 80, 96, 64)
        part = head.render("cam_l", region)
        u0, v0, w, h = region
        inside = np.abs(part.rgb[v0:v0 + h, u0:u0 + w].astype(int) - full.rgb[v0:v0 + h, u0:u0 + w].astype(int))
        assert (inside.max(axis=2) > 0).mean() < 1e-3 and inside.max() <= 1
        outside = part.rgb.copy()
        outside[v0:v0 + h, u0:u0 + w] = 0
        assert not outside.any() and part.region == region
        np.testing.assert_array_equal(part.intrinsics, full.intrinsics)
    finally:
        sw.close()


def test_blob_region_grows_the_masks_box_and_stays_in_the_image():
    """The window is the masks' bounding box plus the margin, clipped to the image."""
    m = np.zeros((240, 320), bool)
    m[10:20, 300:310] = True
    assert blob_region([m], 24) == (276, 0, 44, 44)
    assert blob_region([np.zeros((240, 320), bool)], 24) is None


def test_a_blob_at_the_windows_edge_may_go_on_outside_it():
    """A blob touching an inner edge of its window asks for a whole render; one inside does not."""
    region = (100, 80, 50, 40)
    inside = np.zeros((240, 320), bool)
    inside[90:100, 110:120] = True
    cut = inside.copy()
    cut[90:100, 100] = True
    assert not reaches_region_edge(inside, region)
    assert reaches_region_edge(cut, region)
    assert reaches_region_edge(None, region)
