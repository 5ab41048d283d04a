"""f(s) of eq. 6.22 on the checked shipped schemas (cbl.learning.abstract_state)."""

from __future__ import annotations

from pathlib import Path

from cbl.compiler.api import check_file, check_source
from cbl.learning.abstract_state import StateFunction, action_succeeded, converged_pairs
from cbl.learning.from_cbl import lower

ROOT = Path(__file__).resolve().parents[2]
LRG = check_file(ROOT / "schemas" / "localize_reach_grasp.cbl").schemas

TRACK = ("phi_p", "sigma_p(pan_tilt)")
REACH = {("phi_k", "sigma_k(right_hand)"), ("phi_p", "sigma_p(r1, r2, r3)"), ("phi_p", "sigma_p({r1, r2, r3})")}
GRASP = {("phi_f", "sigma_f(r1, r2, r3)"), ("phi_fr", "sigma_fr(r1, r2, r3)"), ("phi_mr", "sigma_mr(r1, r2, r3)"),
         ("phi_p", "sigma_p(r1, r2, r3)")}


def test_the_s_lrg_walk_of_converged_pairs_gives_the_thesis_states():
    """Tracking, then reaching, then grasping converge to 001, 011, 111 (eq. 7.22, 7.24)."""
    f = StateFunction(LRG["S_lrg"])
    assert f.bits(f(set())) == "000"
    assert f.bits(f({TRACK})) == "001"
    assert f.bits(f({TRACK} | REACH)) == "011"
    assert f.bits(f({TRACK} | REACH | GRASP)) == "111"


def test_a_class_needs_every_pair_of_one_member():
    """The reach without its hand posture converged is not converged (eq. 6.18: every pair)."""
    f = StateFunction(LRG["S_lrg"])
    partial = REACH - {("phi_k", "sigma_k(right_hand)")}
    assert not f.class_converged("reach", {TRACK} | partial)
    assert f.bits(f({TRACK} | partial)) == "001"


def test_each_step_of_the_lowered_chain_succeeds_by_eq_6_9():
    """Each state f gives after an action is T'(f(s), a) of the lowered schema (eq. 6.9, 7.24)."""
    f, schema = StateFunction(LRG["S_lrg"]), lower(LRG["S_lrg"])
    state = 0
    for cls, pairs in (("track", {TRACK}), ("reach", {TRACK} | REACH), ("grasp", {TRACK} | REACH | GRASP)):
        after = f(converged_pairs({p: True for p in pairs} | {("phi_x", "sigma_x(r9)"): False}))
        assert action_succeeded(schema.transition(state, cls), after)
        state = after
    assert schema.is_absorbing(state)


def test_a_reach_that_loses_the_track_fails():
    """If tracking un-converges during the reach, the state is 010, not T'(001, reach) = 011."""
    f, schema = StateFunction(LRG["S_lrg"]), lower(LRG["S_lrg"])
    after = f(REACH)
    assert f.bits(after) == "010" and not action_succeeded(schema.transition(0b001, "reach"), after)


def test_members_follow_the_instantiations_of_a_schema():
    """A class with two instantiations is converged when either one's pairs are (eq. 6.17, 6.18)."""
    text = ("use dexter\nclass grasp = pi_sgx|A*^Xi*\n"
            "schema S { classes grasp policy 0 -> grasp absorbing 1\n"
            "  grasp <- pi_sgx|(r1, r23)\n  grasp <- pi_sgx|(l1, l23) }\n")
    f = StateFunction(check_source(text).schemas["S"])
    left = {("phi_fr", "sigma_fr(l1, l23)"), ("phi_mr", "sigma_mr(l1, l23)"), ("phi_p", "sigma_p(l1, l23)"),
            ("phi_f", "sigma_f(l1, l23)")}
    assert set(f.members["grasp"][1].paired) == left
    assert f(left) == 1 and f(left - {("phi_mr", "sigma_mr(l1, l23)")}) == 0
