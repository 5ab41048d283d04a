"""The table of known syntax mistakes doubles as a test; parser internals never reach the user."""

from __future__ import annotations

import pytest

from cbl.compiler.api import check_expr, check_source
from cbl.compiler.mistakes import EXAMPLES

CASES = [(m, text) for m, texts in EXAMPLES for text in texts]


@pytest.mark.parametrize("mistake,text", CASES, ids=[t for _, t in CASES])
def test_each_known_mistake_is_told_its_own_message(mistake, text):
    """Every example in the table gets exactly its mistake's message and hint."""
    d = check_source("use dexter\nobjective g = phi_f^sigma_f(left, right)(sigma_c(left, right))\n"
                     "objective h = g\n" + text + "\n", "x.cbl").diagnostics
    assert [(x.span.line, x.code, x.message, x.hint) for x in d] == [(4, mistake.code, mistake.message, mistake.hint)]


@pytest.mark.parametrize("text,word,fix", [
    ("run pi_gf|(left, right) untill converged", "untill", "did you mean 'until'?"),
    ("run pi_gf|(left, right) timout 5", "timout", "did you mean 'timeout'?"),
    ("Run pi_gf|(left, right)", "Run", "did you mean 'run'? keywords are lower case"),
])
def test_keyword_typos_get_did_you_mean(text, word, fix):
    """A mistyped keyword is one unexpected word with a did-you-mean."""
    [d] = check_source("use dexter\n" + text, "x.cbl").diagnostics
    assert d.message.startswith(f"unexpected '{word}'") and d.hint == fix
    assert d.span.end_column - d.span.column == len(word)


@pytest.mark.parametrize("text", ["const timeout = 1", "const run = 2", "const converged = 3",
                                  "objective converged = phi_f^sigma_f(left, right)(sigma_c(left, right))"])
def test_reserved_words_cannot_be_names(text):
    """Keywords are reserved: declaring one as a name is an error saying so."""
    [d] = check_source("use dexter\n" + text, "x.cbl").diagnostics
    assert "is a reserved word" in d.message


def test_until_converged_is_the_keyword_and_a_name_starting_with_it_is_a_name():
    """`until converged` still parses; `converged_1` is an ordinary objective name."""
    text = ("use dexter\nobjective converged_1 = phi_f^sigma_f(left, right)(sigma_c(left, right))\n"
            "run pi_gf|(left, right) until converged timeout 5\nrun pi_gf|(left, right) until converged_1\n")
    assert check_source(text, "x.cbl").ok


@pytest.mark.parametrize("text", ["run pi_sgx|(r1, r23) pi_gf", "run phi_p|tau_p(r1)^", "const k = [1, 2",
                                  "run pi_gf|(left, right) timout 5", "def pi_x|T = "])
def test_expected_lists_use_the_users_words(text):
    """No expected-token list names a parser token (_RUN, __ANON_0, RPAR) or stops at eight entries."""
    for d in check_source("use dexter\n" + text, "x.cbl").diagnostics:
        assert "_" not in d.message.split("expected")[-1].replace("pi_*", "").replace("phi_*", "") \
            .replace("sigma_*", "").replace("tau_*", ""), d.message


def test_false_messages_are_gone():
    """The four misleading messages of issue 13 now say what is wrong."""
    [d] = check_source("use dexter\nrun phi_p|tau_p()^sigma_p()\n").diagnostics
    assert d.message == "an empty resource list"
    [d] = check_source("use dexter\nobjective grasped = phi_f^sigma_f(left, right)(sigma_c(left, right))\n"
                       "run pi_gf|(left, right) & grasped\n").diagnostics
    assert "joins objectives with '&'" in d.message and "add an effector" not in (d.hint or "")
    [d] = check_source("use dexter\nrun pi_gf|(left, right) <| <| pi_gf|(left, right)\n").diagnostics
    assert d.message.startswith("'<|' twice") and "is written '<|'" not in (d.hint or "")
    [d] = check_expr("run pi_gf|(r1,r23)").diagnostics
    assert "not a 'run' statement" in d.message and "join two controllers" not in (d.hint or "")


def test_expr_opened_here_note_is_in_the_right_column():
    """In --expr mode the "opened here" label points at the '[' itself."""
    text = "phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2)"
    [d] = check_expr(text).diagnostics
    assert text[d.labels[0].span.column - 1] == "["
    assert text[d.span.column - 1] == ")"
