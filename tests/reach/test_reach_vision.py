"""Reach controllers of eq. 7.8-7.13 driven by vision alone, judged against the true pose of
the towel roll (tests only): the opposition ends perpendicular to the major axis, and the
pre-grasp leaves the fingertips around the roll without touching it."""

from __future__ import annotations

import pytest
from pathlib import Path

import numpy as np

from cbl.experiments.vision_trials import (fingertips, object_truth, opposition_angle_deg, run_program,
                               towel_roll_scene)

ROOT = Path(__file__).resolve().parents[2]
ROLL_RADIUS_M = 0.05
TIP_RADIUS_M = 0.012

TRACK = """use dexter
def pi_above|G(kappa) = phi_p|tau_p(G)^sigma_p(G)(sigma_cent3(cam_l, cam_r) + kappa * sigma_maj3(cam_l, cam_r))
objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
"""


def judge(robot):
    """True roll centre and axis, fingertips, and the largest load-cell force [N] at the end."""
    w = robot.world
    centre, axis = object_truth(w, "roll")
    cells = robot.cells.read_all()
    force = max(float(np.linalg.norm(cells[c].force_n)) for c in ("r1", "r2", "r3"))
    return centre, axis, fingertips(w, ("r1", "r2", "r3")), force


@pytest.mark.sim
def test_rmaj3_at_right_angle_makes_the_fingertip_plane_normal_perpendicular_to_the_axis():
    """pi_rmaj3|(r1, r2, r3)(pi / 2) from vision turns the hand until the normal of the
    fingertips' plane is within 10 degrees of perpendicular to the roll's true axis (the ready
    pose starts it parallel, 0 degrees)."""
    text = TRACK + "run pi_rmaj3|(r1, r2, r3)(pi / 2) until converged timeout 8\n"
    trial = run_program(text, "t.cbl", towel_roll_scene(0.55, 0.0), inspect=judge)
    assert trial.failure is None, trial.failure
    centre, axis, tips, _ = trial.measured
    assert all(s.converged for s in trial.result.steps), [s.message for s in trial.result.steps]
    assert abs(opposition_angle_deg(tips, axis) - 90.0) < 10.0
    assert np.linalg.norm(centre[:2] - [0.55, 0.0]) < 0.005  # nothing was knocked


def pregrasp_text() -> str:
    """The shipped localize-reach-grasp program up to and including its descent (track, lift,
    above the roll, lower around it), without the close and the grasp."""
    lines = (ROOT / "programs" / "localize_reach_grasp.cbl").read_text().splitlines()
    runs = [i for i, line in enumerate(lines) if line.startswith("run ")]
    return "\n".join(lines[:runs[3] + 1]) + "\n"


@pytest.mark.sim
def test_pregrasp_reach_straddles_the_roll_perpendicular_without_touching():
    """The reach steps of programs/localize_reach_grasp.cbl (lift with the fingers held open,
    pi_rmaj2|(r1, r23)(pi / 2) over the roll, then lowered around it), on Dexter with Barrett's
    open finger rest, end with the r1-r23 line within 10 degrees of perpendicular to the true
    axis, the {r1, r23} centroid within 2 cm of the true axis, the fingertips short of the
    roll's surface, no load on the load cells and the roll where it stood."""
    from cbl.experiments.start_pose import grasp_params as barrett_params

    trial = run_program(pregrasp_text(), "t.cbl", towel_roll_scene(0.53, -0.06), inspect=judge,
                        params=barrett_params())
    assert trial.failure is None, trial.failure
    assert trial.result.ok, [s.message for s in trial.result.steps]
    assert len(trial.result.steps) == 4
    centre, axis, tips, force = trial.measured
    line = np.array([tips[0], tips[1:].mean(axis=0)])
    assert abs(opposition_angle_deg(line, axis) - 90.0) < 10.0
    mid = line.mean(axis=0)
    off_axis = np.linalg.norm(np.cross(mid - centre, axis))
    assert off_axis < 0.02
    radial = [np.linalg.norm(np.cross(t - centre, axis)) for t in tips]
    assert min(radial) > ROLL_RADIUS_M + TIP_RADIUS_M  # short of the surface
    assert force < 0.1
    assert np.linalg.norm(centre[:2] - [0.53, -0.06]) < 0.005


def test_localize_reach_grasp_program_checks_and_uses_no_true_pose():
    """The shipped program type-checks and every sensor it reads is a vision or
    proprioceptive transform (no object pose enters a controller)."""
    from cbl.compiler.api import check_source
    from cbl.runtime.execute import plan_primitives
    from cbl.runtime.program import Program

    path = ROOT / "programs" / "localize_reach_grasp.cbl"
    check = check_source(path.read_text(), str(path))
    assert check.ok
    program = Program(check)
    sensors = {p.sensor.name for s in program.steps for p in plan_primitives(s.plan)}
    assert sensors <= {"sigma_p", "sigma_f", "sigma_fr", "sigma_mr", "sigma_n", "sigma_cent2", "sigma_k"}
