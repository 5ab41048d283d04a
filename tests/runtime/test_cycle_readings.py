"""A cycle's load-cell readings are fetched on first use and describe the instant it was sensed."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.sim
def test_readings_are_those_of_the_cycles_instant_and_refused_after_a_step():
    """Readings first used before the world steps equal an eager read at sense time; a first use
    after the world has stepped is refused rather than describing another instant."""
    from cbl.errors import SimulationError
    from cbl.runtime.state import Robot
    from cbl.sim.scene_world import SceneWorld
    from cbl.world.scene import Scene

    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    try:
        robot = Robot(sw)
        cycle = robot.sense()
        eager = robot.cells.read_all()
        assert set(cycle.readings) == set(eager)
        for name, r in eager.items():
            np.testing.assert_array_equal(cycle.readings[name].force_n, r.force_n)
            np.testing.assert_array_equal(cycle.readings[name].centre_world, r.centre_world)
        late = robot.sense()
        sw.servo.command({"right_j2": sw.servo.target["right_j2"] + 0.3})
        robot.step(0.2)
        with pytest.raises(SimulationError, match="read after the world stepped"):
            late.readings["r1"]
    finally:
        sw.close()
