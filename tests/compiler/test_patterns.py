"""Patterns: regular expressions over the expanded token sequence (sections 3.4.1, 6.5)."""

from __future__ import annotations

import re

import pytest

from cbl.compiler.api import check_source, classes_of, expanded_tokens
from cbl.compiler.patterns import PatternError
from cbl.errors import CblError, CompileError


def _classes(src: str):
    r = check_source("use dexter\n" + src, "p.cbl")
    return r


@pytest.mark.slow
def test_xi_star_in_reference_swallows_subject_to():
    """`Xi* phi_p|...(Xi*)` also matches a transport, as the issue warns; `_` does not."""
    r = _classes("class loose = Xi* phi_p|tau_p(A*)^sigma_p(A*)(Xi*)\n"
                 "class tight = Xi* phi_p|tau_p(A*)^sigma_p(A*)(_)\n")
    transport = "pi_trans|(r1, r23)([0.5, -0.2, 0.1], [0.5, -0.1, 0.1])"
    assert classes_of(transport, r.classes) == ["loose"]
    assert set(classes_of("phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.2, 0.1])", r.classes)) == {"loose", "tight"}


def test_overlap_is_reported_with_a_witness_that_is_in_both():
    """Two overlapping classes give a class-overlap warning whose witness matches both (here every
    transport is a reach: the help says which contains which)."""
    r = _classes("class reach = Xi* phi_p|tau_p(A*)^sigma_p(A*)(Xi*)\n"
                 "class transport = phi_p|tau_p(A*)^sigma_p(A*)(_) <| pi_gf|A*\n")
    assert r.ok
    [w] = [d for d in r.diagnostics if d.code == "class-overlap"]
    assert w.severity == "warning" and w.span.line == 3
    assert w.message.startswith("class transport lies inside class reach")
    witness = re.search(r"e\.g\. (.+), is also in reach$", w.message).group(1)
    assert sorted(classes_of(witness, r.classes)) == ["reach", "transport"]


def test_disjoint_classes_give_no_warning():
    """Hold and track share no controller, so no overlap is reported."""
    r = _classes("class hold = pi_gf|A*\nclass track = phi_p|tau_p(C*)^sigma_p(C*)(_)\n")
    assert r.ok and not r.diagnostics


def test_resource_class_accepts_inline_virtual_contacts():
    """A* matches a list of members of A and inline virtual contacts of them, nothing else."""
    r = _classes("class pos = phi_p|tau_p(A*)^sigma_p(A*)(_)\n")
    assert classes_of("phi_p|tau_p({r1, r2})^sigma_p({r1, r2})([0.5, 0.0, 0.1])", r.classes) == ["pos"]
    assert classes_of("phi_p|tau_p(pan_tilt)^sigma_p(pan_tilt)(sigma_cent2(cam_l))", r.classes) == []


def test_alternation_grouping_and_quantifiers():
    """` | ` alternates, a spaced `(` groups, attached `?` and `+` quantify."""
    r = _classes("class g = ( pi_gf|A* | pi_g|A*^Xi* )\n"
                 "class many = (phi_p|tau_p(A*)^sigma_p(A*)(_) <| )+ pi_gf|A*\n")
    assert classes_of("pi_gf|(r1, r23)", r.classes) == ["g"]
    assert classes_of("pi_g|(r1, r23)", r.classes) == ["g"]
    two = "phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.0, 0.1]) <| phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.0, 0.2]) <| pi_gf|(r1)"
    assert classes_of(two, r.classes) == ["many"]
    assert classes_of("pi_gf|(r1)", r.classes) == ["g"]  # `+` needs at least one position term


def test_defined_controllers_in_patterns_stand_for_their_expansion():
    """`pi_sgx|A*` in a pattern matches the expansion, and so the written-out controller."""
    r = _classes("class sg = pi_sgx|A*\n")
    assert classes_of("pi_sgx|(r1, r23)", r.classes) == ["sg"]
    assert classes_of("pi_s|(r1, r23)(pi_gx|(r1, r23))", r.classes) == ["sg"]


def test_tokens_are_the_expanded_canonical_form():
    """The token sequence replaces definitions by their bodies."""
    toks = expanded_tokens("pi_gf|(r1, r23)")
    assert toks[:3] == ["phi_f", "|", "tau_gf"] and "pi_gf" not in toks


@pytest.mark.parametrize("pattern,fragment", [
    ("phi_p|tau_p(A*^sigma_p(A*)", "never closed"),
    ("pi_nope|A*", "unknown defined controller"),
    ("( pi_gf|A*", "never closed"),
    ("", "empty pattern"),
])
def test_bad_patterns_are_located(pattern, fragment):
    """A malformed pattern gets a pattern diagnostic on the class line."""
    r = check_source(f"use dexter\nclass c = {pattern}\nrun pi_gf|(r1, r23)\n", "p.cbl")
    bad = [d for d in r.diagnostics if d.code in ("pattern", "syntax")]
    assert bad and bad[0].span.line == 2 and (fragment in bad[0].message or bad[0].code == "syntax")


@pytest.mark.parametrize("pattern, message, column, hint", [
    ("pi_gf|a*", "unknown set 'a' in pattern", 17, "did you mean 'A'?"),
    ("pi_gf|(r1, r99)", "unknown resource 'r99' in pattern", 22, "declared resources: r1, r2, r23"),
    ("xi*", "unknown set 'xi' in pattern", 11, "did you mean 'Xi'?"),
    ("Q*", "unknown set 'Q' in pattern", 11, "sets in scope: A, C, H"),
    ("Xi* phi_q|tau_p(A*)^sigma_p(A*)(_)", "unknown name 'phi_q' in pattern", 15, "did you mean 'phi_"),  # the potentials one letter away
])
def test_pattern_names_are_resolved_with_a_located_did_you_mean(pattern, message, column, hint):
    """A misspelt set, resource, Xi or potential in a pattern is a located error with help from
    the names in scope, not a class that silently matches nothing."""
    r = _classes(f"class c = {pattern}\n")
    [d] = r.diagnostics
    assert d.code == "pattern" and d.is_error and d.message == f"class c: {message}"
    assert (d.span.line, d.span.column) == (2, column) and hint in d.hint


def test_the_thesis_notation_of_eq_7_14_means_what_the_thesis_means():
    """`phi_p|C*^C*` (eq. 7.14) is the position controller with phi_p's own transforms over
    camera resources, with or without a reference, as cbl's `phi_p|tau_p(C*)^sigma_p(C*)`."""
    r = _classes("class track = phi_p|C*^C*\nclass hold = pi_gf|A*^A*\n")
    assert r.ok and not r.diagnostics
    assert classes_of("pi_t|pan_tilt(sigma_cent2(cam_l))", r) == ["track"]
    assert classes_of("phi_p|tau_p(pan_tilt)^sigma_p(pan_tilt)", r) == ["track"]
    assert classes_of("phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.0, 0.1])", r) == []
    assert classes_of("pi_gf|(r1, r23)", r) == ["hold"]


def test_an_unspaced_product_in_a_pattern_multiplies():
    """`kappa_f*sigma_n(A*)` means `kappa_f * sigma_n(A*)` (the sliding controller's force
    reference), not kappa_f repeated."""
    r = _classes("class slide = Xi* phi_f|tau_f(A*)^sigma_f(A*)(kappa_f*sigma_n(A*)) Xi*\n")
    assert r.ok and not r.diagnostics
    assert classes_of("pi_s|(r1)([0.5, 0.1, 0.1])", r) == ["slide"]


def test_classes_of_sees_the_files_definitions_and_refuses_ill_typed_controllers():
    """Given a CheckResult, classes_of checks in that file's scope; an ill-typed controller is
    a CompileError with the checker's diagnostic, not a class."""
    r = _classes("def pi_mine|G = pi_gf|G\nclass hold = pi_gf|A*\n")
    assert classes_of("pi_mine|(r1, r23)", r) == ["hold"]
    with pytest.raises(CompileError) as exc:
        classes_of("phi_f|tau_f(r1)^sigma_p(r1)", r)
    assert exc.value.diagnostics[0].code == "sensor-mismatch"
    with pytest.raises(CompileError):
        classes_of("pi_gf|(r1, r99)", r.classes)


def test_pattern_error_is_a_cbl_error():
    """PatternError is one of cbl's typed errors, under CblError."""
    assert issubclass(PatternError, CblError)
