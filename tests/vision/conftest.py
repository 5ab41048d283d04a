"""Shared set-ups for the vision tests: a placed object and its stereo measurement."""

from __future__ import annotations

import pytest


@pytest.fixture
def placed():
    """Factory: (world, vision, truth) for a library object on the table, head looking at it;
    the worlds are closed after the test."""
    from cbl.vision.placement import place_object
    from cbl.vision.sensors import StereoVision

    worlds = []

    def make(kind: str, xy_m, yaw_rad: float = 0.0, **kwargs):
        world, servo, truth = place_object(kind, xy_m, yaw_rad)
        worlds.append(world)
        return world, StereoVision(world, **kwargs), truth

    yield make
    for w in worlds:
        w.close()
