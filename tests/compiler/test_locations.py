"""Locations and counts of name errors, and did-you-mean ranking (issue 13)."""

from __future__ import annotations

from cbl.compiler.api import check_source
from cbl.compiler.names import did_you_mean


def _errors(line: str):
    return [(d.span.column, d.message, d.hint) for d in check_source("use dexter\n" + line, "x").diagnostics]


def test_every_unknown_resource_of_a_primitive_is_reported_in_order():
    """phi_p|tau_p(r9, r8)^sigma_p(r7) reports r9, r8 and r7, each at its own column."""
    got = _errors("run phi_p|tau_p(r9, r8)^sigma_p(r7)")
    assert [(c, m) for c, m, _ in got] == [(17, "unknown resource 'r9'"), (21, "unknown resource 'r8'"),
                                           (33, "unknown resource 'r7'")]


def test_the_caret_is_on_the_first_occurrence():
    """tau_p(r9)^sigma_p(r9) is one error, on the first r9."""
    assert [(c, m) for c, m, _ in _errors("run phi_p|tau_p(r9)^sigma_p(r9)")] == [(17, "unknown resource 'r9'")]


def test_repeated_diagnostics_are_printed_once():
    """The three repeated cases of the issue each give exactly one diagnostic."""
    assert len(_errors("run pi_sgx|(r1, r32)")) == 1
    assert len(_errors("run pi_rgtheta|(left)^(left, gravity)")) == 1
    assert len(_errors("objective q = [1, 2, 3]\nrun pi_gf|(left, right) until q")) == 1


def test_did_you_mean_prefers_the_transposition_and_ignores_case():
    """r32 suggests r23 first; LEFT suggests left; gravity suggests grav."""
    [(_, _, hint)] = _errors("run pi_sgx|(r1, r32)")
    assert hint.startswith("did you mean 'r23'")
    assert did_you_mean("LEFT", ["left", "right"]) == "did you mean 'left'?"
    assert did_you_mean("gravity", ["grav", "r1"]) == "did you mean 'grav'?"
    assert did_you_mean("zzzz", ["r1", "left"]) is None
