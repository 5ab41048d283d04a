"""Table 5.5's controllers on the simulated Dexter, judged on what happens to the beach ball."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.bimanual.contact_rotation import contact_rotation_deg
from cbl.bimanual.mdp import rotation_about_x_deg
from cbl.bimanual.session import ROOT, run_session
from cbl.bimanual.sim_backend import BALL_RADIUS_M
from cbl.bimanual.state import START

PROGRAMS = ROOT / "programs"


@pytest.fixture(scope="module")
def hold():
    """The held start followed by the 2 s hold (bimanual_hold.cbl)."""
    return run_session(PROGRAMS / "bimanual_hold.cbl")


@pytest.fixture(scope="module")
def slide():
    """Controller 7 under controller 1 from the held start (bimanual_slide.cbl)."""
    return run_session(PROGRAMS / "bimanual_slide.cbl")


@pytest.fixture(scope="module")
def rotate():
    """Controller 2 under controller 5 from the right hand beside the ball (bimanual_rotate.cbl)."""
    return run_session(PROGRAMS / "bimanual_rotate.cbl")


@pytest.mark.sim
def test_held_start_is_the_thesis_start_state(hold):
    """The right hand's guarded move and the grasp force controller reach 10000001111."""
    assert hold.step("held").state == START


@pytest.mark.sim
def test_hold_keeps_the_ball_lifted_and_still_for_2_s(hold):
    """Controller 5 keeps the ball within 1 cm of where it was, far above the table, for 2 s."""
    squeeze = hold.step("held").index
    held = np.array([p for p, i in zip(hold.ball_trace_m, hold.trace_steps) if i > squeeze])
    assert len(held) >= 300  # 2 s at the 5 ms control period
    start = np.array(hold.step("held").ball_m)
    assert np.max(np.linalg.norm(held - start, axis=1)) < 0.01
    assert held[:, 2].min() > 0.75 + 0.18 + 0.05  # the ball's bottom 5 cm above the table top
    assert hold.step("pi_gf").state == START and hold.ok


@pytest.mark.sim
def test_guarded_move_stops_at_kappa_gm():
    """Controller 12 pressed on the ball for 1.5 s, with its terms' gains slowed (the settings
    file says which), presses with kappa_gm = 0.5 N, never much more, over its last 0.25 s and
    leaves the ball where it was."""
    s = run_session(PROGRAMS / "bimanual_guarded.cbl", trace_forces=True,
                    settings_path=PROGRAMS / "bimanual_guarded.settings.json")
    step = s.step("pi_gm")
    last = np.array([f for f, i in zip(s.force_trace_n, s.trace_steps) if i == step.index][-50:])
    assert len(last) == 50 and abs(last[:, 1].mean() - 0.5) < 0.15 and last[:, 1].max() < 0.6
    assert np.linalg.norm(np.array(step.ball_m) - np.array(s.start_ball_m)) < 0.01
    assert step.state[-2:] == "11"  # both contact bits


@pytest.mark.sim
def test_object_reach_moves_the_held_ball_to_its_target():
    """Controller 10 (the reach of gamma_obj = {left, right} under pi_gf) brings the ball's true
    centre within 2 cm of x_obj, 10 cm to the left of where it started."""
    s = run_session(PROGRAMS / "bimanual_reach.cbl")
    step = s.step("at_obj")
    assert step.status == "objective-holds"
    assert np.linalg.norm(np.array(step.ball_m) - np.array([0.50, 0.10, 1.25])) < 0.02
    assert np.linalg.norm(np.array(s.step("held").ball_m) - np.array(step.ball_m)) > 0.08


@pytest.mark.sim
def test_right_reach_leaves_the_ball_on_the_left_hand():
    """Controller 8 under controller 1 brings the right hand's tips to x_r above the ball while
    the left hand keeps holding it against gravity (the ball moves under 1 cm)."""
    s = run_session(PROGRAMS / "bimanual_reach_right.cbl")
    step = s.step("at_right")
    assert step.status == "objective-holds"
    assert np.linalg.norm(np.array(step.right_m) - np.array([0.50, -0.15, 1.53])) < 0.01
    assert np.linalg.norm(np.array(step.ball_m) - np.array(s.step("held").ball_m)) < 0.01
    assert step.state == "00100001001"  # at_right, grasp_lg, contact_left; the right hand off the ball


@pytest.mark.sim
def test_slide_to_position_takes_the_right_hand_to_the_side_of_the_ball(slide):
    """Controller 7 (eq. 5.14) under controller 1 slides the right hand from the top of the ball
    until its contact normal is perpendicular to gravity, while the left hand holds the ball:
    Table 5.7's second state, 00001001011."""
    s = slide
    before, after = s.step("held"), s.step("perp_right")
    assert after.status == "objective-holds" and after.state == "00001001011"
    assert before.hand_angle_deg("right") > 170 and after.hand_angle_deg("right") < 120
    assert np.linalg.norm(np.array(after.ball_m) - np.array(before.ball_m)) < 0.02


@pytest.mark.sim
def test_rotation_grasp_carries_the_ball_until_the_right_hand_is_under_it(rotate):
    """Controller 2 under controller 5 (eq. 5.11): from the right hand beside the ball, the rotation
    grasp turns both hands about the ball's centre (tau_rc, section 4.4.2), so the ball turns with
    them: the right hand ends under the ball, the left beside it, the ball still held."""
    s = rotate
    before, after = s.step("held"), s.step("grasp_rg")
    assert abs(before.hand_angle_deg("right") - 90) < 10 and abs(before.hand_angle_deg("left")) < 10
    assert abs(after.hand_angle_deg("right")) < 15 and abs(after.hand_angle_deg("left") + 90) < 20
    turned = np.array(after.ball_rotation) @ np.array(before.ball_rotation).T
    assert abs(np.degrees(np.arctan2(turned[2, 1], turned[1, 1])) - 90) < 20  # about world x
    assert after.force_left_n > 0.5 and after.force_right_n > 0.5  # both hands still on it
    assert np.linalg.norm(np.array(after.ball_m) - np.array(before.ball_m)) < 0.05


@pytest.mark.sim
def test_contacts_measure_the_carried_rotation_and_the_slide(rotate, slide):
    """The rotation measured from the held hands' contacts (section 5.5.3) agrees with the ball's
    true pose: the carried rotation within 15 degrees, the slide (the ball kept still) within 2;
    the ball's centre from the contacts within 5 mm."""
    for s, end, held, tolerance in ((rotate, "grasp_rg", ("left", "right"), 15), (slide, "perp_right", ("left",), 2)):
        a, b = s.step("held"), s.step(end)
        true = rotation_about_x_deg(np.array(a.ball_rotation), np.array(b.ball_rotation))
        measured = contact_rotation_deg(a.contacts, b.contacts, held, BALL_RADIUS_M)
        assert measured is not None and abs(measured - true) < tolerance, (end, measured, true)
        assert np.linalg.norm(b.contacts.centre_m(BALL_RADIUS_M) - np.array(b.ball_m)) < 0.005
