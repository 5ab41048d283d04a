"""The vision sensors in the runtime: no made-up positions without a blob, the 10 Hz frame hold,
and the tracking controller of eq. 7.1 centring the blob (judged by the simulator's
segmentation, ground truth in tests only)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cbl.experiments.vision_trials import run_program, towel_roll_scene

ROOT = Path(__file__).resolve().parents[2]

TRACK = (ROOT / "programs" / "track.cbl").read_text()
TRACK_THEN_REACH = """use dexter
objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 3
run pi_pmaj|({r1, r2, r3})(0.0) until converged timeout 3
"""


def empty_scene():
    from cbl.world.scene import Scene

    return Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}})


def true_centroids_px(world, instance: str = "roll") -> dict[str, np.ndarray]:
    """Centroid [px] of the object's pixels in each camera, from the simulator's segmentation."""
    from cbl.sim.camera import StereoHead

    head = StereoHead(world)
    body = world.objects[instance].body_id
    out = {}
    for cam in ("cam_l", "cam_r"):
        seg = head.render(cam).segmentation
        rows, cols = np.nonzero((seg & ((1 << 24) - 1)) == body)
        out[cam] = np.array([cols.mean() + 0.5, rows.mean() + 0.5])
    return out


@pytest.mark.sim
def test_empty_scene_ends_tracking_not_converged_naming_the_camera():
    """With nothing on the table the tracking step faults with no-blob naming cam_l, and the
    reach after it never runs."""
    trial = run_program(TRACK_THEN_REACH, "t.cbl", empty_scene())
    assert trial.failure is not None and trial.failure.code == "no-blob"
    assert "no blob in cam_l" in str(trial.failure)
    steps = trial.result.steps
    assert len(steps) == 1 and steps[0].status == "fault" and not steps[0].converged
    assert "cam_l" in steps[0].message and not trial.result.ok


@pytest.mark.sim
def test_object_out_of_view_ends_tracking_naming_the_camera():
    """With the head turned away from the roll (pan 1.2 rad) no camera sees it: the tracking
    step ends not converged, naming cam_l, and nothing downstream runs."""
    scene = towel_roll_scene(0.5, -0.15, joints_rad={"head_pan": 1.2})
    trial = run_program(TRACK_THEN_REACH, "t.cbl", scene)
    assert trial.failure is not None and "no blob in cam_l" in str(trial.failure)
    assert [s.status for s in trial.result.steps] == ["fault"]


@pytest.mark.sim
def test_stereo_sensor_names_the_camera_that_lost_the_blob():
    """A roll seen by cam_l only (head panned so that it leaves cam_r's view): a reach that
    needs sigma_cent3 faults naming cam_r, and the fingertips have not moved."""
    from cbl.experiments.vision_trials import fingertips

    start = {}
    text = "use dexter\nrun pi_pmaj|({r1, r2, r3})(0.0) until converged timeout 3\n"
    scene = towel_roll_scene(0.5, -0.15, joints_rad={"head_pan": -0.9})
    trial = run_program(text, "t.cbl", scene,
                        on_start=lambda r: start.setdefault("tips", fingertips(r.world, ("r1", "r2", "r3"))),
                        inspect=lambda r: fingertips(r.world, ("r1", "r2", "r3")))
    assert trial.failure is not None and "no blob in cam_r" in str(trial.failure)
    assert np.abs(trial.measured - start["tips"]).max() < 1e-3


@pytest.mark.sim
def test_frames_are_held_for_a_tenth_of_a_second():
    """The stereo pair is measured at 10 Hz of simulated time, not every 5 ms cycle."""
    from cbl.runtime.sensors.vision import vision_of

    trial = run_program(TRACK, "track.cbl", towel_roll_scene(0.5, -0.15),
                        inspect=lambda r: (vision_of(r).frames, r.time_s))
    frames, time_s = trial.measured
    assert trial.result.ok
    assert abs(frames - time_s / 0.1) <= 2


@pytest.mark.sim
def test_tracking_centres_the_blob_in_the_left_image():
    """eq. 7.1 converges and leaves the roll's true blob centroid within 5 px of cam_l's
    image centre."""
    trial = run_program(TRACK, "track.cbl", towel_roll_scene(0.55, -0.05),
                        inspect=lambda r: true_centroids_px(r.world))
    assert trial.result.ok, trial.result.steps[-1].message
    assert np.linalg.norm(trial.measured["cam_l"] - [160, 120]) < 5.0


@pytest.mark.sim
def test_tracking_with_vergence_centres_the_blob_in_both_images():
    """Pan-tilt on cam_l with cam_r's vergence subject to it (programs/track_stereo.cbl)
    centres the true blob centroid within 5 px in both images."""
    text = (ROOT / "programs" / "track_stereo.cbl").read_text()
    trial = run_program(text, "track_stereo.cbl", towel_roll_scene(0.5, 0.05),
                        inspect=lambda r: true_centroids_px(r.world))
    assert trial.result.ok, trial.result.steps[-1].message
    for cam in ("cam_l", "cam_r"):
        assert np.linalg.norm(trial.measured[cam] - [160, 120]) < 5.0, cam


@pytest.mark.parametrize("bad", ["sigma_cent3(cam_l, cam_l)"])
def test_stereo_sensor_with_one_camera_twice_is_refused_at_plan_time(bad):
    """A stereo transform needs two different cameras: refused before any simulation."""
    from cbl.compiler.api import check_source
    from cbl.errors import RuntimeFailure
    from cbl.runtime.program import Program

    check = check_source(f"use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)({bad}) timeout 1\n", "t.cbl")
    with pytest.raises(RuntimeFailure, match="two different cameras"):
        Program(check)


def test_unknown_head_resource_is_refused_at_plan_time():
    """A head resource the runtime has no camera and joints for is refused, listing the known
    ones."""
    from cbl.compiler.api import check_source
    from cbl.errors import RuntimeFailure
    from cbl.runtime.program import Program

    check = check_source("use dexter\nresource head nod(1)\n"
                         "run pi_t|nod(sigma_cent2(cam_l)) timeout 1\n", "t.cbl")
    assert check.ok
    with pytest.raises(RuntimeFailure, match="head resource nod") as info:
        Program(check)
    assert "verge_r" in info.value.hint
