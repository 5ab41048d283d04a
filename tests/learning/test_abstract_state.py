"""f(s) of eq. 6.22 on the checked shipped schemas (cbl.learning.abstract_state)."""

from __future__ import annotations

from pathlib import Path

from cbl.compiler.api import check_file, check_source
from cbl.compiler.parse import parse
from cbl.learning.abstract_state import StateFunction, action_succeeded, converged_objectives
from cbl.learning.from_cbl import lower

ROOT = Path(__file__).resolve().parents[2]
LRG = check_file(ROOT / "schemas" / "localize_reach_grasp.cbl").schemas

TRACK = "phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))"
REACH = {"phi_k^sigma_k(right_hand)([0.0, 0.7, 0.7, 0.7])",
         "phi_p^sigma_p(r1, r2, r3)(plane(sigma_p({r1, r2, r3}), cone(unit(sigma_maj3(cam_l, cam_r)), theta)))",
         "phi_p^sigma_p({r1, r2, r3})(sigma_cent3(cam_l, cam_r) +- kappa * sigma_maj3(cam_l, cam_r))"}
SLIDE_FORCE = "phi_f^sigma_f(r1, r2, r3)(kappa_f * sigma_n(r1, r2, r3))"
GRASP = {SLIDE_FORCE, "phi_fr^sigma_fr(r1, r2, r3)", "phi_mr^sigma_mr(r1, r2, r3)",
         "phi_p^sigma_p(r1, r2, r3)(pi_gx|(r1, r2, r3))"}
HOLD = "phi_f^sigma_f(r1, r2, r3)(sigma_c(r1, r2, r3))"


def test_the_s_lrg_walk_of_converged_objectives_gives_the_thesis_states():
    """Tracking, then reaching, then grasping converge to 001, 011, 111 (eq. 7.22, 7.24)."""
    f = StateFunction(LRG["S_lrg"])
    assert f.objectives() == {TRACK} | REACH | GRASP
    assert [f.bits(f(s)) for s in (set(), {TRACK}, {TRACK} | REACH, {TRACK} | REACH | GRASP)] == \
        ["000", "001", "011", "111"]


def test_the_objectives_are_cbl_objectives():
    """Each objective f reads is an objective declaration the compiler accepts (names bound as constants)."""
    f = StateFunction(LRG["S_lrght"])
    text = "use dexter\nconst theta = 1.0\nconst kappa = 0.5\nconst h = 1.2\n" + "".join(
        f"objective o{i} = {o}\n" for i, o in enumerate(sorted(f.objectives())))
    result = check_source(text)
    assert result.ok, result.diagnostics
    assert len(result.objectives) == len(f.objectives()) == len(parse(text).statements) - 4


def test_a_class_needs_every_objective_of_one_member():
    """The reach without its hand posture converged is not converged (eq. 6.18: every pair)."""
    f = StateFunction(LRG["S_lrg"])
    partial = REACH - {"phi_k^sigma_k(right_hand)([0.0, 0.7, 0.7, 0.7])"}
    assert not f.class_converged("reach", {TRACK} | partial)
    assert f.bits(f({TRACK} | partial)) == "001"


def test_the_sliding_grasp_does_not_set_the_hold_bit():
    """S_lrght: the slide's force objective is not the grasp force controller's, so the grasp gives
    00111 and holding then gives 01111 (eq. 7.23-7.24)."""
    f = StateFunction(LRG["S_lrght"])
    assert f.bits(f({TRACK} | REACH | GRASP)) == "00111"
    assert f.bits(f({TRACK} | REACH | GRASP | {HOLD})) == "01111"


def test_each_step_of_the_lowered_chain_succeeds_by_eq_6_9():
    """Each state f gives after an action is T'(f(s), a) of the lowered schema (eq. 6.9, 7.24)."""
    f, schema = StateFunction(LRG["S_lrg"]), lower(LRG["S_lrg"])
    state = 0
    for cls, held in (("track", {TRACK}), ("reach", {TRACK} | REACH), ("grasp", {TRACK} | REACH | GRASP)):
        after = f(converged_objectives({o: True for o in held} | {HOLD: False}))
        assert action_succeeded(schema.transition(state, cls), after)
        state = after
    assert schema.is_absorbing(state)


def test_a_reach_that_loses_the_track_fails():
    """If tracking un-converges during the reach, the state is 010, not T'(001, reach) = 011."""
    f, schema = StateFunction(LRG["S_lrg"]), lower(LRG["S_lrg"])
    after = f(REACH)
    assert f.bits(after) == "010" and not action_succeeded(schema.transition(0b001, "reach"), after)


def test_a_class_with_two_instantiations_is_converged_by_either():
    """Either instantiation's objectives converged sets the class's bit (eq. 6.17, 6.18)."""
    text = ("use dexter\nclass grasp = pi_sgx|A*^Xi*\n"
            "schema S { classes grasp policy 0 -> grasp absorbing 1\n"
            "  grasp <- pi_sgx|(r1, r23)\n  grasp <- pi_sgx|(l1, l23) }\n")
    f = StateFunction(check_source(text).schemas["S"])
    left = f.members["grasp"][1]
    assert "phi_mr^sigma_mr(l1, l23)" in left and len(left) == 4
    assert f(left) == 1 and f(left - {"phi_mr^sigma_mr(l1, l23)"}) == 0
