"""programs/sliding_grasp.cbl, the README's main job: from a start tilted 0.39 rad the sliding
grasp turns the contact line to perpendicular to the roll's axis and ends grasped, by sliding:
the contacts move over the roll's surface while the roll stays put."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet")

from cbl.compiler.api import check_file  # noqa: E402
from cbl.experiments.opposition import contact_line_orientation  # noqa: E402
from cbl.robot.resources import contact_frame  # noqa: E402
from cbl.robot.transforms import matrix_from_quat  # noqa: E402
from cbl.runtime.program import Program  # noqa: E402
from cbl.runtime.settings import load_settings  # noqa: E402
from cbl.runtime.state import Robot  # noqa: E402
from cbl.sim.scene_world import SceneWorld  # noqa: E402
from cbl.world.scene import load_scene  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.sim
def test_sliding_grasp_program_ends_grasped_perpendicular_to_the_roll():
    check = check_file(str(ROOT / "programs/sliding_grasp.cbl"))
    settings = load_settings(ROOT / "programs/sliding_grasp.settings.json")
    scene = load_scene(ROOT / "scenes/towel_roll.json")
    program = Program(check, settings, scene)
    sw = SceneWorld(scene)
    try:
        robot = Robot(sw, settings)
        names = ("r1", "r2", "r3")
        before = []

        def tips():
            # world tip points, the same in the roll's frame, the roll's position, the sensing
            c = robot.sense()
            points = [c.frame_position(contact_frame(n)) for n in names]
            pos, quat = sw.world.object_pose("roll")
            return points, [matrix_from_quat(quat).T @ (p - pos) for p in points], pos, c

        result = program.run(robot, progress=lambda line: before.append(tips()) if line.startswith("step 4/") else None)
        points, end_local, roll_end, c = tips()
        start_points, start_local, roll_start, _ = before[0]
        assert result.ok and result.steps[-1].status == "objective-holds"
        assert all(c.readings[n].in_contact for n in ("r1",)) and any(c.readings[n].in_contact for n in ("r2", "r3"))
        start = contact_line_orientation(start_points, 2)
        end = contact_line_orientation(points, 2)
        assert start < 1.35  # the slide starts tilted
        assert abs(end - math.pi / 2) < 0.13  # and ends in the thesis's peak
        # Sliding, not pushing (measured: r2 and r3 each moved 6.1-6.8 cm down the roll's side,
        # the roll 0.12 cm): r23's members travel over the surface and the roll stays.
        r23_travel = np.linalg.norm((end_local[1] + end_local[2]) / 2 - (start_local[1] + start_local[2]) / 2)
        assert r23_travel > 0.03
        assert np.linalg.norm(roll_end - roll_start) < 0.01
    finally:
        sw.close()
