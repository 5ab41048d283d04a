"""Round trips of the canonical form: parse(format(x)) == x and formatting is idempotent."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings

from cbl.compiler.api import check_source
from cbl.compiler.format import ASCII, UNICODE, fmt, fmt_module
from cbl.compiler.parse import parse, parse_expr
from tests.compiler.strategies import top_level

SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.mark.slow
@SETTINGS
@given(top_level())
def test_format_round_trips_in_both_spellings_and_is_idempotent(tree):
    """Parsing the canonical ASCII text of a tree gives the same tree back; the Greek spelling
    (φ_p, ◁, ±, ∧) is the same language; formatting the formatted text changes nothing.
    (One generated tree serves the three properties: generating it is most of the cost.)"""
    text = fmt(tree, ASCII)
    back = parse_expr(text)
    assert back == tree, text
    assert parse_expr(fmt(tree, UNICODE)) == tree
    assert fmt(back) == fmt(tree)


def test_module_format_keeps_comments_and_is_idempotent():
    """cbl fmt on a messy file keeps its comments and reaches a fixed point in one pass."""
    messy = "# head\n\n\nuse   dexter\nconst k=2   # gain\n\n# the step\nrun  pi_sgx | (r1,r23) ^ (r1,r23)  until converged timeout 20\n"
    once = fmt_module(parse(messy))
    assert once == ("# head\n\nuse dexter\nconst k = 2   # gain\n\n# the step\n"
                    "run pi_sgx|(r1, r23) until converged timeout 20\n")
    assert fmt_module(parse(once)) == once
    assert parse(once).statements == parse(messy).statements


def test_grouping_is_preserved():
    """(A <| B) <| C and A <| B <| C are different controllers and print differently."""
    a = parse_expr("(pi_g|(r1, r23) <| pi_gf|(r1, r23)) <| pi_gf|(left, right)")
    b = parse_expr("pi_g|(r1, r23) <| pi_gf|(r1, r23) <| pi_gf|(left, right)")
    assert a != b
    assert fmt(a).startswith("(") and not fmt(b).startswith("(")
    assert len(b.terms) == 3 and len(a.terms) == 2


@pytest.mark.parametrize("step", ["run pi_gf|(r1, r23) while held for 2",
                                  "run pi_trans|(r1, r23)([0.5, -0.2, 0.95], [0.5, -0.1, 0.95]) until lifted while held timeout 10",
                                  "run pi_gf|(r1, r23) until held timeout 5"])
def test_step_clauses_round_trip(step):
    """until / while / timeout / for print in canonical order and parse back to the same step."""
    text = "use dexter\nobjective held = phi_f^sigma_f(r1, r23)(sigma_c(r1, r23))\n" \
           "objective lifted = phi_p^sigma_p(r1, r23)([0.5, -0.2, 0.95], [0.5, -0.1, 0.95])\n" + step + "\n"
    once = fmt_module(parse(text))
    assert once == text
    assert parse(once).statements == parse(text).statements
    assert check_source(text, "s.cbl").ok


def test_a_sensor_over_sensors_round_trips_in_every_spelling():
    """Eq. 7.2 written in cbl prints and parses back in ASCII and Unicode, and prints as the
    thesis writes it in LaTeX."""
    from cbl.compiler.format import LATEX

    text = "phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)))"
    tree = parse_expr(text)
    assert fmt(tree, ASCII) == text
    assert fmt(tree, UNICODE) == "φ_p|τ_p(r1)^σ_p(r1)(σ_tri(σ_cent2(cam_l), σ_cent2(cam_r)))"
    assert parse_expr(fmt(tree, UNICODE)) == tree
    assert fmt(tree, LATEX).endswith(r"(\sigma_{tri}(\sigma_{cent2}(\gamma_{cam\_l}), \sigma_{cent2}(\gamma_{cam\_r})))")
    inner = tree.references[0]
    assert inner.resources == () and [t.name for t in inner.inputs] == ["sigma_cent2", "sigma_cent2"]
