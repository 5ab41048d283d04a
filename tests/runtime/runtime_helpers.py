"""Running small programs on the simulated Dexter from test code."""

from __future__ import annotations

from pathlib import Path

from cbl.compiler.api import check_source
from cbl.runtime.program import Program
from cbl.runtime.settings import Settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import Scene, load_scene

ROOT = Path(__file__).resolve().parents[2]


def empty_scene() -> Scene:
    """Dexter at an empty table."""
    return Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}})


def upright_fingers_scene(flexion_rad: float = 1.4) -> Scene:
    """Dexter at an empty table with the right hand's fingers near upright. Barrett's open
    fingers lie nearly in the palm plane (``proximal_rest_rad``): their tips span 28 cm and
    touch the table when the arm moves low, and no arm motion alone brings them onto one plane."""
    joints = {f"right_f{i}": flexion_rad for i in (1, 2, 3)}
    return Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready", "joints_rad": joints}})


def check(text: str, path: str = "test.cbl"):
    """Check a program's text; fail the test with the diagnostics if it has errors."""
    result = check_source(text, path)
    assert result.ok, [d.message for d in result.diagnostics]
    return result


def run_text(text: str, *, scene: Scene | None = None, settings: Settings | None = None, seed: int = 0,
             plot_dir=None, on_world=None):
    """Check, lower and run a program; returns (RunResult, Program, Robot) with the world closed."""
    result = check(text)
    scene = scene or (load_scene(ROOT / result.scene) if result.scene else empty_scene())
    program = Program(result, settings, scene)
    world = SceneWorld(scene, seed=seed)
    try:
        robot = Robot(world, settings)
        if on_world is not None:
            on_world(robot)
        run = program.run(robot, plot_dir=plot_dir)
        robot.final = robot.sense()
        for contact in robot.final.readings:  # read now: the world closes before the test looks
            robot.final.readings[contact]
        from cbl.robot.resources import CONTACTS, contact_frame

        robot.final_tip = {c: robot.world.link_pose(contact_frame(c))[0] for c in CONTACTS}
        return run, program, robot
    finally:
        world.close()
