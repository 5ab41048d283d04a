"""Errors inside a definition name the call and note the definition (issue 13)."""

from __future__ import annotations

from cbl.compiler.api import check_source

TEXT = """use dexter
def pi_near|T = phi_p|tau_p(T)^sigma_p(T)([0.5, 0.1, 0.2])
run pi_near|(r1, r2)
run pi_near|(r2, r3)
"""


def test_two_calls_are_two_errors_at_the_calls_each_noting_the_definition():
    """Each failing call is its own error at the call, with a label inside the definition's body."""
    errors = check_source(TEXT, "x.cbl").errors
    assert [(d.span.line, d.span.column) for d in errors] == [(3, 5), (4, 5)]
    for d in errors:
        [label] = d.labels
        assert (label.span.line, label.span.column) == (2, 43)
        assert label.message == "in the definition of pi_near"
    assert errors[0].message != errors[1].message  # sigma_p(r1, r2) vs sigma_p(r2, r3)


def test_unused_definition_that_never_types_is_an_error_at_the_def():
    """`def pi_mix|T = pi_gx|T <| pi_gf|T` is an error at its own line though nothing calls it."""
    [d] = check_source("use dexter\ndef pi_mix|T = pi_gx|T <| pi_gf|T\n", "x.cbl").errors
    assert (d.span.line, d.span.column, d.code) == (2, 1, "output-mismatch")
    assert d.labels[0].span.column == 16
    assert any(n.startswith("tried T = (") for n in d.notes)


def test_every_shipped_definition_types_for_some_argument():
    """The prelude and dexter vocabularies load, so each of their definitions passed the def-site check."""
    from cbl.compiler.vocabulary import load_scope

    assert "pi_open" in load_scope(("dexter",)).defs
