"""The exact overlap decision of two classes (eq. 6.15): witnesses, relations and help text."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from cbl.compiler import overlap
from cbl.compiler.api import check_expr, check_source
from cbl.compiler.generate import candidate_controllers
from cbl.compiler.patterns import class_of

ROOT = Path(__file__).resolve().parents[2]


def classes(*decls: str):
    """Check a file of class declarations; return its result."""
    return check_source("use dexter\n" + "".join(f"class {d}\n" for d in decls), "c.cbl")


def warnings(result, code):
    return [d for d in result.diagnostics if d.code == code]


def in_both(controller: str, result, a: str, b: str) -> bool:
    r = check_expr(controller)
    assert r.ok, (controller, r.diagnostics)
    found = class_of(r.expanded, result.classes)
    return a in found and b in found


def test_a_class_inside_another_is_reported_with_a_fitting_help():
    """The issue's case: pi_gf|(r1, r23) lies inside pi_gf|A*; the warning says so, its witness
    is a well-typed member of both, and the help names a member of the larger class only."""
    r = classes("hold = pi_gf|A*", "hold2 = pi_gf|(r1, r23)")
    [w] = warnings(r, "class-overlap")
    assert w.severity == "warning"
    assert w.message.startswith("class hold2 lies inside class hold: every member of hold2, e.g. "
                                "phi_f|tau_gf(r1, r23)^sigma_f(r1, r23)(sigma_c(r1, r23))")
    d = overlap.decide(r.classes["hold"], r.classes["hold2"], r.scope)
    assert d.relation == "superset" and d.proven
    assert in_both(d.shared, r, "hold", "hold2")
    assert d.a_only is not None and not in_both(d.a_only, r, "hold", "hold2")
    assert d.a_only in w.hint


def test_partial_and_equal_overlaps_get_their_own_help():
    """Two classes that share pi_gf but each hold more are a partial overlap; two identical
    patterns are reported as having the same members."""
    r = classes("x = pi_gf|A* | pi_trans|A*(_)", "y = pi_gf|A* | pi_gm|A*(_)", "z = pi_gm|A*(_) | pi_gf|A*")
    d = overlap.decide(r.classes["x"], r.classes["y"], r.scope)
    assert d.relation == "partial"
    assert in_both(d.shared, r, "x", "y")
    by_pair = {tuple(sorted((w.message.split()[1], w.message.split()[3]))): w for w in warnings(r, "class-overlap")}
    assert "overlap: both contain" in by_pair[("x", "y")].message
    assert "is in x only" in by_pair[("x", "y")].hint
    assert overlap.decide(r.classes["y"], r.classes["z"], r.scope).relation == "equal"
    assert any("have the same members" in w.message for w in warnings(r, "class-overlap"))


@pytest.mark.slow
def test_classes_sharing_only_ill_typed_token_strings_do_not_overlap():
    """phi_p|tau_f(r1)^sigma_p(r1) is in both token languages but is not well-typed (tau_f's rows
    are forces, sigma_p's range positions), so no overlap is reported."""
    r = classes("a = phi_p|Xi*", "b = Xi* tau_f(A*)^sigma_p(A*) Xi*")
    assert overlap._token_search(r.classes["a"], r.classes["b"], "both") is not None
    assert overlap.decide(r.classes["a"], r.classes["b"], r.scope).shared is None
    assert not warnings(r, "class-overlap")


def test_a_class_no_well_typed_controller_matches_is_a_warning():
    """A pattern whose effector and sensor can never agree matches nothing: a located warning."""
    r = classes("never = phi_p|tau_f(A*)^sigma_p(A*)(_)", "hold = pi_gf|A*")
    [w] = warnings(r, "class-empty")
    assert w.message == "class never matches no well-typed controller" and w.span.line == 2
    assert not warnings(r, "class-overlap")


def test_the_shipped_schema_classes_are_disjoint_and_inhabited():
    """The localize-reach-grasp classes (eq. 7.14-7.18) are pairwise disjoint, and each has a
    well-typed member, found without warnings."""
    r = check_source((ROOT / "schemas/localize_reach_grasp.cbl").read_text(), "s.cbl")
    assert r.ok and not r.diagnostics
    for name, p in r.classes.items():
        member = overlap.members(p, r.scope)
        assert member is not None and name in class_of(check_expr(member).expanded, r.classes)


POOL = ["pi_gf|A*", "pi_gf|(r1, r23)", "pi_trans|A*(_)", "Xi* ( pi_g|A*^Xi* | pi_sgx|A*^Xi* ) Xi*",
        "phi_f|tau_gf(A*)^sigma_f(A*)(Xi*)", "phi_p|tau_p(C*)^sigma_p(C*)(_)", "phi_p|Xi*"]


@pytest.mark.slow
def test_the_decision_finds_every_overlap_the_generated_controllers_show():
    """Against brute force over the generator's well-typed controllers: every pair of the pool
    that some generated controller puts in both classes is decided as overlapping, and every
    reported witness is a well-typed member of both."""
    r = classes(*(f"c{i} = {p}" for i, p in enumerate(POOL)))
    generated = [class_of(x, r.classes) for _, x in candidate_controllers(r.scope, 800)]
    for a, b in itertools.combinations(r.classes, 2):
        d = overlap.decide(r.classes[a], r.classes[b], r.scope)
        brute = any(a in found and b in found for found in generated)
        if brute:
            assert d.shared is not None, (POOL[int(a[1:])], POOL[int(b[1:])])
        if d.shared is not None:
            assert in_both(d.shared, r, a, b)


@pytest.mark.parametrize("a, b", [("pi_gf|A*", "pi_gf|(r1, r23)"), ("pi_trans|A*(_)", "pi_gf|A*")])
def test_overlap_api_gives_a_witness_or_none(a, b):
    """`overlap(a, b)` returns a Witness in both classes, or None for disjoint classes."""
    r = classes(f"a = {a}", f"b = {b}")
    w = overlap.overlap(r.classes["a"], r.classes["b"], r.scope)
    if a.startswith("pi_trans"):
        assert w is None
    else:
        assert w is not None and in_both(w.controller, r, "a", "b")
