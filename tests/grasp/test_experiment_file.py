"""grasp.json: small without traces, and a trial whose residuals have no value reads back; start poses:
the side approach tilts the contact line in the vertical plane across the approach, and the right arm
reaches the sampled poses; every experiment object has a scene."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.experiments.grasp import SCENES, GraspExperiment, half_width_m, sample_poses
from cbl.experiments.grasp_trial import TrialOutcome, clear_of_table, open_for_tilt
from cbl.experiments.opposition import contact_line_orientation
from cbl.experiments.start_pose import StartPose, grasp_params, solve_start
from cbl.robot.resources import contact_frame
from cbl.world.scene import load_scene


def _outcome(**kw) -> TrialOutcome:
    base = dict(index=0, tilt_rad=0.1, azimuth_rad=0.0, orientation_before_rad=1.4,
                orientation_after_rad=1.57, reached=True, touched=False, converged=False,
                status="timeout", force_residual=None, moment_residual_nm=None, contacts_touching=0,
                object_moved_m=0.0, wall_s=1.0, simulated_s=1.0, force_residual_trace=[0.1] * 1000)
    base.update(kw)
    return TrialOutcome(**base)


def test_grasp_json_without_traces_round_trips_with_no_value_residuals():
    """Dumped without traces (the default of the command), a no-value trial reads back as None."""
    exp = GraspExperiment(object="towel_roll", contacts=2, trials=1, seed=0, max_tilt_rad=1.0, converged=0,
                          good=0, good_band_rad=0.35, mean_wall_s=1.0, outcomes=[_outcome()])
    exclude = {"outcomes": {"__all__": {"force_residual_trace", "moment_residual_trace", "force_error_trace_n"}}}
    text = exp.model_dump_json(indent=2, exclude=exclude)
    assert len(text) < 2000
    back = GraspExperiment.model_validate_json(text)
    assert back.outcomes[0].force_residual is None and back.outcomes[0].force_residual_trace == []


AXIS = np.array([0.5, -0.15, 0.851])  # the towel roll's centre in scenes/towel_roll.json


@pytest.fixture(scope="module")
def kin_params():
    pytest.importorskip("pinocchio")
    from cbl.robot.kinematics import Kinematics

    p = grasp_params()
    return Kinematics(p), p


def _tips(kin, q):
    return [kin.frame_pose(q, contact_frame(c)).position for c in ("r1", "r2", "r3")]


@pytest.mark.parametrize("tilt_deg", [-50, -25, 0, 25, 50])
def test_side_start_orientation_is_right_angle_minus_tilt(kin_params, tilt_deg):
    """A side start tilted by t puts the virtual fingers' line at pi/2 - |t| from the vertical,
    palm z horizontal, and every tip centre outside the roll horizontally and above the table."""
    kin, p = kin_params
    pose = StartPose(math.radians(tilt_deg), 0.2, (0.0, 0.0), AXIS[2], approach="side")
    assert abs(pose.palm_rotation()[2, 2]) < 1e-12  # the palm faces horizontally
    pose = clear_of_table(kin, p, open_for_tilt(kin, p, pose))
    q, err = solve_start(kin, p, pose, AXIS)
    assert err < 1e-3
    tips = _tips(kin, q)
    orientation = contact_line_orientation(tips, 2)
    assert abs(orientation - (math.pi / 2 - abs(math.radians(tilt_deg)))) < 0.02
    for t in tips:
        assert math.hypot(t[0] - AXIS[0], t[1] - AXIS[1]) > 0.06
        assert t[2] > p.layout.table_top_z_m + p.hand.tip_radius_m


def test_sampled_side_starts_are_reachable(kin_params):
    """The first ten sampled side starts of seed 0 (tilts up to 60 deg) solve with the arm."""
    kin, p = kin_params
    for pose in sample_poses(10, 0, math.radians(60), AXIS[2], "side"):
        if abs(pose.tilt_rad) > math.radians(52):  # the span no longer fits the 20 cm roll
            continue
        pose = clear_of_table(kin, p, open_for_tilt(kin, p, pose))
        _, err = solve_start(kin, p, pose, AXIS, back_m=0.10)
        assert err < 1e-3


@pytest.mark.parametrize("name", sorted(SCENES))
def test_experiment_scenes_load_with_their_object(name):
    """Every experiment object has a scene holding it and a half width for the guarded move."""
    path, oid = SCENES[name]
    scene = load_scene(path)
    assert [o.id for o in scene.objects] == [oid]
    assert 0.02 < half_width_m(name) < 0.06


def test_good_orientation_is_perpendicular_for_two_fingers_and_along_the_axis_for_three():
    """Two virtual fingers grasp well with their line across the axis (Fig. 4.4), three with
    their plane's normal along it (Fig. 4.8)."""
    from cbl.experiments.grasp import good_orientation

    assert good_orientation(2) == pytest.approx(math.pi / 2)
    assert good_orientation(3) == 0.0


def test_orientation_uses_the_touching_members_of_r23():
    """r1 and r2 level across the object, r3 4 cm higher and off it: the virtual contacts' line
    is horizontal (pi/2), not tilted by the member in the air."""
    r1, r2, r3 = np.array([0.05, 0, 0.0]), np.array([-0.05, 0, 0.0]), np.array([-0.05, 0.01, 0.04])
    assert abs(contact_line_orientation([r1, r2, r3], 2, [True, True, False]) - math.pi / 2) < 1e-9
    assert contact_line_orientation([r1, r2, r3], 2, [True, True, True]) < math.pi / 2 - 0.1
    # nothing touching on r23's side: both members, as before contact
    assert contact_line_orientation([r1, r2, r3], 2, [True, False, False]) == contact_line_orientation([r1, r2, r3], 2)
