"""The physics watchdog: blow-ups made on purpose end the running step as physics-fault, never
as a control outcome, in the world, the runtime and ``cbl run``."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from cbl.errors import PhysicsFault
from cbl.sim.watchdog import DEFAULT_BOUNDS, WatchdogBounds
from cbl.world.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "scenes" / "towel_roll.json"
# Holds the right hand open for 1 s: a step that completes if nothing breaks.
PROGRAM = ("use dexter\n"
           f"scene \"{SCENE}\"\n"
           "# hold the hand open\n"
           "run phi_k|tau_k(right_hand)^sigma_k(right_hand)([0, 0.9, 0.9, 0.9]) for 1\n")

pytestmark = pytest.mark.sim


def kick(world, after_s: float, velocity) -> None:
    """From ``after_s`` simulated seconds on, give the roll ``velocity`` [m/s] once, before a
    physics step (a pre-step hook, as the servo is)."""
    start = world.time_s
    done = []

    def hook():
        if not done and world.time_s - start >= after_s:
            done.append(True)
            world.pb.resetBaseVelocity(world.objects["roll"].body_id, linearVelocity=list(velocity),
                                       physicsClientId=world.cid)

    world.add_pre_step(hook)


@pytest.fixture
def towel_world():
    """The towel-roll scene, built and settled."""
    from cbl.sim.scene_world import SceneWorld

    sw = SceneWorld(load_scene(SCENE))
    yield sw
    sw.close()


def test_an_impossible_velocity_is_a_speed_fault_that_latches_until_reset(towel_world):
    """A roll given 100 m/s raises PhysicsFault naming it, every later step raises it again, and a
    reset clears it."""
    world = towel_world.world
    kick(world, 0.0, (0.0, 0.0, 100.0))
    with pytest.raises(PhysicsFault) as first:
        world.step(1)
    fault = first.value
    assert (fault.body, fault.quantity) == ("roll", "speed")
    assert fault.value > DEFAULT_BOUNDS.speed_m_s and fault.bound == DEFAULT_BOUNDS.speed_m_s
    assert fault.sim_time_s == pytest.approx(world.time_s)
    with pytest.raises(PhysicsFault) as again:
        world.step(1)
    assert again.value is fault
    towel_world.reset()
    world.step(5)
    assert world.watchdog.fault is None


def test_a_non_finite_state_is_a_fault(towel_world):
    """A NaN velocity given to the roll is reported as a non-finite state of the roll."""
    world = towel_world.world
    kick(world, 0.0, (math.nan, 0.0, 0.0))
    with pytest.raises(PhysicsFault) as info:
        world.step(2)
    assert (info.value.body, info.value.quantity) == ("roll", "non-finite")


def test_a_deep_penetration_is_a_fault(towel_world):
    """The roll pushed 3 cm into the table is a penetration fault naming the pair."""
    world = towel_world.world
    world.watchdog.bounds = WatchdogBounds(speed_m_s=math.inf, joint_speed_rad_s=math.inf,
                                           penetration_m=DEFAULT_BOUNDS.penetration_m)
    body = world.objects["roll"].body_id
    pos, orn = world.object_pose("roll")
    world.pb.resetBasePositionAndOrientation(body, [pos[0], pos[1], pos[2] - 0.03], orn,
                                             physicsClientId=world.cid)
    with pytest.raises(PhysicsFault) as info:
        world.step(1)
    assert info.value.quantity == "penetration"
    assert "roll" in info.value.body and "table" in info.value.body
    assert info.value.value > DEFAULT_BOUNDS.penetration_m


def test_a_thrown_joint_is_a_joint_speed_fault(towel_world):
    """A wrist joint set turning at 500 rad/s is a joint-speed fault naming a joint of that arm
    (the fastest one after the step: the light finger joints it swings can overtake it)."""
    world = towel_world.world
    j = world.joint_index["right_j7"]
    q = world.joint_positions()["right_j7"]
    world.pb.resetJointState(world.robot_id, j, q, 500.0, physicsClientId=world.cid)
    with pytest.raises(PhysicsFault) as info:
        world.step(1)
    assert info.value.quantity == "joint-speed" and info.value.body.startswith("right_")
    assert info.value.value > DEFAULT_BOUNDS.joint_speed_rad_s


def test_normal_stepping_records_peaks_under_the_bounds(towel_world):
    """Half a second of the servo holding the robot still raises nothing and keeps peaks that are
    finite and under every bound."""
    world = towel_world.world
    world.step(500)
    peaks = world.watchdog.peak_values()
    assert peaks["speed_m_s"] < DEFAULT_BOUNDS.speed_m_s
    assert peaks["joint_speed_rad_s"] < DEFAULT_BOUNDS.joint_speed_rad_s
    assert 0 <= peaks["penetration_m"] < DEFAULT_BOUNDS.penetration_m


def _program():
    from cbl.compiler.api import check_source
    from cbl.runtime.program import Program
    from cbl.runtime.settings import Settings

    check = check_source(PROGRAM, "hold_open.cbl")
    assert check.ok
    return Program(check, Settings(), load_scene(SCENE))


def test_a_fault_during_a_step_ends_it_as_physics_fault_not_an_outcome(towel_world):
    """A roll kicked at 100 m/s 0.1 s into a step ends that step physics-fault (not timeout,
    stalled or converged) and the run is not ok; the same step without the kick completes."""
    from cbl.runtime.state import Robot

    program = _program()
    robot = Robot(towel_world, program.settings)
    clean = program.run(robot)
    assert clean.ok and clean.steps[0].status == "completed"
    towel_world.reset()
    robot.servo.hold_current()
    kick(towel_world.world, 0.1, (0.0, 100.0, 0.0))
    result = program.run(robot)
    step = result.steps[0]
    assert step.status == "physics-fault" and not step.converged and not result.ok
    assert "roll speed" in step.message and step.line == 4


def test_cbl_run_reports_a_physics_fault_at_the_step_line(tmp_path, monkeypatch, capsys):
    """``cbl run`` prints error[physics-fault] at the running step's .cbl line, exits 1 and
    stores the step's status as physics-fault in result.json."""
    import cbl.cli.run as cli_run
    from cbl.cli.main import main

    built = cli_run.SceneWorld

    class KickedSceneWorld(built):
        """The scene world with the roll kicked 0.1 s into the run."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            kick(self.world, 0.1, (0.0, 100.0, 0.0))

    monkeypatch.setattr(cli_run, "SceneWorld", KickedSceneWorld)  # the world `cbl run` builds
    prog = tmp_path / "hold_open.cbl"
    prog.write_text(PROGRAM)
    out = tmp_path / "out"
    code = main(["run", str(prog), "--out", str(out)])
    text = capsys.readouterr().out
    assert code == 1
    assert f"{prog}:4:" in text and "error[physics-fault]" in text and "roll speed" in text
    result = json.loads((out / "result.json").read_text())
    assert [s["status"] for s in result["steps"]] == ["physics-fault"] and not result["ok"]


def test_a_roll_knocked_onto_its_side_stops_rolling():
    """A towel roll lying on the floor, set rolling at 0.3 m/s, comes to rest within 3 s and
    0.5 m (rolling friction; without it the roll still rolled at 0.26 m/s after 3 s)."""
    from cbl.sim.scene_world import SceneWorld

    sw = SceneWorld(load_scene(ROOT / "scenes" / "empty.json"))  # the servo holds the robot
    try:
        world = sw.world
        world.add_object("roll", "towel_roll", (2.0, 0.0, 0.05), (0.7071068, 0.0, 0.0, 0.7071068))
        world.settle(0.2)
        body = world.objects["roll"].body_id
        start, _ = world.object_pose("roll")
        # axis along y after the roll about x: rolling along x turns it about +y
        world.pb.resetBaseVelocity(body, linearVelocity=[0.3, 0.0, 0.0],
                                   angularVelocity=[0.0, 0.3 / 0.05, 0.0], physicsClientId=world.cid)
        world.settle(3.0)
        end, _ = world.object_pose("roll")
        v, _ = world.pb.getBaseVelocity(body, physicsClientId=world.cid)
        assert float(np.linalg.norm(v)) < 0.01
        assert 0.02 < float(np.linalg.norm(end[:2] - start[:2])) < 0.5
    finally:
        sw.close()
