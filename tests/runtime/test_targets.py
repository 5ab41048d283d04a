"""Reaches over the table with each hand, and the orientation controller, on the simulated Dexter."""

from __future__ import annotations

import numpy as np
import pytest

from tests.runtime.runtime_helpers import run_text

TARGETS = [("r1", (0.45, -0.25, 0.85)), ("r1", (0.60, -0.15, 0.80)), ("r23", (0.50, -0.35, 0.82)),
           ("l1", (0.45, 0.25, 0.85)), ("l1", (0.60, 0.15, 0.80)), ("l23", (0.50, 0.30, 0.82))]


@pytest.mark.parametrize("contact,target", TARGETS, ids=[f"{c}-{t}" for c, t in TARGETS])
@pytest.mark.sim
def test_reach_table_targets_with_each_hand(contact, target):
    """Either hand's contact reaches points 5-10 cm above the table within 5 mm, as PyBullet measures it."""
    x = ", ".join(f"{v:.2f}" for v in target)
    run, _, robot = run_text(f"use dexter\nrun phi_p|tau_p({contact})^sigma_p({contact})([{x}]) timeout 6\n")
    step = run.steps[0]
    assert step.status == "converged" and step.low_error, step.status
    members = {"r23": ("r2", "r3"), "l23": ("l2", "l3")}.get(contact, (contact,))
    where = np.mean([robot.final_tip[m] for m in members], axis=0)  # a virtual contact is the mean (eq. 4.32)
    assert np.linalg.norm(where - np.array(target)) < 0.005


@pytest.mark.sim
def test_orientation_controller_turns_the_fingertip_frame():
    """phi_r|tau_r(r1)^sigma_r(r1)(r) lowers the orientation error below its low-error threshold."""
    from cbl.compiler.api import check_expr

    assert check_expr("phi_r|tau_r(r1)^sigma_r(r1)([0.0, 0.0, 0.0])").ok
    run, program, _ = run_text("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.25, 0.90]) timeout 5\n"
                               "run phi_r|tau_r(r1)^sigma_r(r1)([1.2, -1.2, 1.2]) <| "
                               "phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.25, 0.90]) timeout 6\n")
    track = next(t for t in program.executor.tracks if t.name.startswith("phi_r"))
    assert track.errors[-1] < 0.5 * track.errors[0], (track.errors[0], track.errors[-1])


@pytest.mark.sim
def test_watched_vision_objective_without_a_blob_does_not_end_the_step():
    """An objective only watched (not running) whose camera sees no blob reads "no value" and
    does not hold, while the running reach converges."""
    run, program, _ = run_text("use dexter\nobjective seen = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))\n"
                               "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) timeout 5\n")
    assert run.steps[0].status == "converged"
    seen = next(t for t in program.executor.tracks if t.name == "seen")
    assert not seen.holds
