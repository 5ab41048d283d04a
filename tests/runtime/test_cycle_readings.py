"""A cycle's load-cell readings, worked out on first use, describe the instant it was sensed."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.sim
def test_readings_used_late_are_those_of_the_cycles_instant():
    """Readings first used after the arm has moved equal an eager read at sense time."""
    from cbl.runtime.state import Robot
    from cbl.sim.scene_world import SceneWorld
    from cbl.world.scene import Scene

    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    try:
        robot = Robot(sw)
        cycle = robot.sense()
        eager = robot.cells.read_all()
        sw.servo.command({"right_j2": sw.servo.target["right_j2"] + 0.3})
        robot.step(0.2)
        now = robot.cells.read_all()
        assert set(cycle.readings) == set(eager)
        for name, r in eager.items():
            late = cycle.readings[name]
            np.testing.assert_array_equal(late.force_n, r.force_n)
            np.testing.assert_array_equal(late.centre_world, r.centre_world)
        assert np.linalg.norm(now["r1"].centre_world - eager["r1"].centre_world) > 1e-3
    finally:
        sw.close()
