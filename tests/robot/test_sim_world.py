"""Cameras, exact reset, determinism, scene files and the CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cbl.world.scene import load_scene
from tests.cli import cbl

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"


@pytest.fixture
def towel_world():
    """The shipped towel-roll scene, built and settled."""
    from cbl.sim.scene_world import SceneWorld

    sw = SceneWorld(load_scene(SCENES / "towel_roll.json"))
    yield sw
    sw.close()


@pytest.mark.sim
def test_head_cameras_see_the_towel_roll(towel_world):
    """Both head cameras show the towel roll in the segmentation mask where K projects it."""
    from cbl.sim.camera import StereoHead

    world = towel_world.world
    body = world.objects["roll"].body_id
    centre, _ = world.object_pose("roll")
    for image in StereoHead(world).render_stereo():
        mask = image.segmentation == body
        assert mask.sum() > 200
        u, v = image.project(centre)
        vs, us = np.nonzero(mask)
        assert us.min() <= u <= us.max() and vs.min() <= v <= vs.max()
        cam = np.linalg.inv(image.world_to_camera)[:3, 3]
        depth = image.depth_m[mask].min()
        assert 0.3 < depth < np.linalg.norm(centre - cam)
        assert image.rgb.shape == (240, 320, 3)


@pytest.mark.sim
def test_reset_is_bit_exact(towel_world):
    """After running and resetting, joint states and object poses equal the initial ones
    exactly, and replaying the same commands gives the same trajectory bit for bit."""
    world, servo = towel_world.world, towel_world.servo

    def run():
        servo.command({"right_j2": servo.target["right_j2"] + 0.1, "right_f1": 1.0})
        world.settle(0.3)
        return world.joint_state(), world.object_pose("roll")

    start = (world.joint_state(), world.object_pose("roll"))
    first = run()
    towel_world.reset()
    again = (world.joint_state(), world.object_pose("roll"))
    for a, b in zip(np.concatenate([*start[0], *start[1]]), np.concatenate([*again[0], *again[1]])):
        assert a == b
    second = run()
    assert np.array_equal(np.concatenate([*first[0], *first[1]]),
                          np.concatenate([*second[0], *second[1]]))


@pytest.mark.sim
def test_same_seed_same_noisy_readings():
    """Two worlds with the same seed give identical noisy load-cell readings."""
    from cbl.sim.loadcell import LoadCells
    from cbl.sim.servo import JointServo
    from cbl.sim.world import World

    out = []
    for _ in range(2):
        w = World(seed=7)
        JointServo(w)
        w.settle(0.05)
        out.append(LoadCells(w, noise_n=0.01).read("r1").force_n)
        w.close()
    assert np.array_equal(out[0], out[1]) and np.linalg.norm(out[0]) > 0


def test_shipped_scenes_are_valid():
    """Every scene in scenes/ validates."""
    files = sorted(SCENES.glob("*.json"))
    assert len(files) >= 3
    for f in files:
        load_scene(f)


BAD = [
    ({"objects": [{"name": "toaster", "position_m": [0.5, 0, 0.9]}]}, "objects[0].name",
     "unknown object"),
    ({"objects": [{"name": "towel_roll", "position_m": [0.5, 0, 0.9], "mass_kg": -1}]},
     "objects[0].mass_kg", "mass must be positive"),
    ({"objects": [{"name": "towel_roll", "position_m": [0.5, 0, 0.8]}]}, "objects[0].position_m",
     "inside the table"),
    ({"objects": [{"name": "towel_roll", "position_m": [3.0, 0, 0.85]}]},
     "objects[0].position_m", "out of reach"),
    ({"objects": [{"name": "towel_roll", "position_m": ["0.5x", 0, 0.85]}]},
     "objects[0].position_m[0]", "valid number"),
    ({"robot": {"joints_rad": {"right_j9": 0.1}}}, "robot.joints_rad.right_j9", "unknown joint"),
    ({"robot": {"joints_rad": {"right_j2": 2.5}}}, "robot.joints_rad.right_j2", "outside"),
    ({"objects": [], "colour": "red"}, "colour", "unknown field"),
]


@pytest.mark.parametrize("content, field, text", BAD)
def test_bad_scene_refused_with_field_and_file(tmp_path, content, field, text):
    """A bad scene is refused by load_scene with a message naming the file and the field."""
    from cbl.errors import SceneError

    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"schema_version": 1, **content}))
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert err.value.field == field
    assert str(path) in str(err.value) and field in str(err.value) and text in str(err.value)


def test_nan_and_bad_json_refused(tmp_path):
    """NaN and broken JSON are refused with the file named and a location."""
    from cbl.errors import SceneError

    for text, where in (('{"objects": [{"name": "towel_roll", "position_m": [NaN, 0, 1]}]}',
                         "NaN"), ('{"objects": [', "line 1")):
        path = tmp_path / "bad.json"
        path.write_text(text)
        with pytest.raises(SceneError, match=where) as err:
            load_scene(path)
        assert str(path) in str(err.value)


def _cbl(*args):
    return subprocess.run([sys.executable, "-m", "cbl", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def test_cli_scene_check_bad_file(tmp_path):
    """`cbl scene check` on a bad scene exits 1 and prints file and field."""
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"objects": [{"name": "towel_roll", "position_m": [0.5, 0, 0.9],
                                             "mass_kg": -0.5}]}))
    res = cbl("scene", "check", path)
    assert res.returncode == 1
    assert f"{path}: objects[0].mass_kg: mass must be positive" in res.stderr
    ok = cbl("scene", "check", SCENES / "empty.json")
    assert ok.returncode == 0 and "OK" in ok.stdout


@pytest.mark.sim
def test_cli_scene_render_writes_png(tmp_path):
    """`cbl scene render` writes a PNG image of the scene."""
    out = tmp_path / "towel.png"
    res = _cbl("scene", "render", str(SCENES / "towel_roll.json"), "--out", str(out),
               "--camera", "cam_r", "--width", "160", "--height", "120")
    assert res.returncode == 0, res.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bad = _cbl("scene", "render", str(tmp_path / "missing.json"), "--out", str(out))
    assert bad.returncode == 1 and "missing.json" in bad.stderr


def test_cli_robot_info_json_lists_resources():
    """`cbl robot info --json` parses and lists the resources the language needs."""
    res = cbl("robot", "info", "--json")
    assert res.returncode == 0
    info = json.loads(res.stdout)
    r = info["resources"]
    assert set(r["contacts"]) == {"l1", "l2", "l3", "r1", "r2", "r3"}
    assert r["contacts"]["r1"] == "right_f3_tip"
    assert r["virtual_contacts"] == {"l23": ["l2", "l3"], "r23": ["r2", "r3"],
                                     "left": ["l1", "l2", "l3"], "right": ["r1", "r2", "r3"]}
    assert r["gravity"] == "grav" and set(r["cameras"]) == {"cam_l", "cam_r"}
    assert "pan_tilt" in r["head"]
    assert set(r["joint_groups"]) == {"left_arm", "right_arm", "left_hand", "right_hand", "head"}
    assert len(info["joints"]) == 34 and len(info["actuated_dofs"]) == 26
    assert all(f in info["frames"] for f in r["contacts"].values())


def test_cli_modules_do_not_import_pybullet():
    """Importing the robot and scene CLI modules does not import pybullet or pinocchio."""
    code = ("import sys, cbl.cli.robot, cbl.cli.scene; "
            "print('pybullet' in sys.modules or 'pinocchio' in sys.modules)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.stdout.strip() == "False"


@pytest.mark.sim
def test_the_robot_and_the_objects_each_meet_their_floor():
    """Objects rest on the floor plane; the robot's links meet a slab of their own, whose top
    is the plane, and never the plane (whose unbounded box would pair every link with it every
    step). The cameras see the plane alone."""
    from cbl.sim.camera import overview_pose, render_view
    from cbl.sim.world import World

    with World() as world:
        pb, cid, rid = world.pb, world.cid, world.robot_id
        world.add_object("roll", "towel_roll", (0.6, 1.2, 0.4))  # beside the table
        world.settle(1.0)
        roll = world.objects["roll"].body_id
        assert world.object_pose("roll")[0][2] == pytest.approx(0.10, abs=0.005)  # standing, 20 cm
        assert pb.getContactPoints(roll, world.floor_id, physicsClientId=cid)
        assert not pb.getContactPoints(roll, world.robot_floor_id, physicsClientId=cid)
        image = render_view(world, overview_pose(), 160, 120, 45.0)
        assert (image.segmentation == world.floor_id).any()
        assert not (image.segmentation == world.robot_floor_id).any()

        # the robot sunk 40 cm into the floor, its right arm reaching down
        pb.resetBasePositionAndOrientation(rid, [0, 0, -0.4], [0, 0, 0, 1], physicsClientId=cid)
        world.set_joint_positions({"right_j2": 0.0, "right_j4": 0.0})
        pb.performCollisionDetection(physicsClientId=cid)
        assert pb.getContactPoints(rid, world.robot_floor_id, physicsClientId=cid)
        assert not pb.getContactPoints(rid, world.floor_id, physicsClientId=cid)
