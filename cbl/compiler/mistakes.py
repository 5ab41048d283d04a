"""Known syntax mistakes, told in the user's terms (Lark ``match_examples``, ``load_grammar.py``
GRAMMAR_ERRORS). Each entry pairs a message with example texts that make it; an error whose
parser state and unexpected token match an example's gets that message instead of a list of
expected tokens. ``tests/compiler/test_mistakes.py`` parses every example and checks that it is
told its own message, so the table doubles as a test.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from lark.exceptions import UnexpectedInput, UnexpectedToken


@dataclass(frozen=True)
class Mistake:
    code: str
    message: str
    hint: str


PARENS = Mistake("syntax", "a list of two or more resources is written in parentheses",
                 "write pi_sgx|(r1, r23), not pi_sgx|r1, r23")
SUBJECT_TO_TWICE = Mistake("syntax", "'<|' twice: a controller is missing between them",
                           "write subordinate <| superior, with one controller on each side of every '<|'")
CLAUSE_ORDER = Mistake("step", "the clauses of a run step are in the wrong order",
                       "write them in this order: run CONTROLLER until OBJECTIVE while OBJECTIVE "
                       "timeout SECONDS (or for SECONDS)")
EMPTY_LIST = Mistake("syntax", "an empty resource list",
                     "list the resources the transform or definition acts on, e.g. tau_p(r1)")
RUN_TWICE = Mistake("syntax", "'run' twice: a run step takes one controller",
                    "write run CONTROLLER (with --expr, the controller alone: --expr 'pi_gf|(left, right)')")

EXAMPLES: tuple[tuple[Mistake, tuple[str, ...]], ...] = (
    (PARENS, ("run pi_sgx|r1, r23", "run pi_gf|left, right", "run pi_sgx|r1^r2, r3",
              "run phi_p|tau_p(r1)^sigma_p(r1)([0, 0, 0]) <| pi_gf|left, right",
              "objective g = pi_gf|left, right", "def pi_x|T = pi_gf|left, right")),
    (SUBJECT_TO_TWICE, ("run pi_gf|(left, right) <| <| pi_gf|(left, right)",
                        "run phi_p|tau_p(r1)^sigma_p(r1)([0, 0, 0]) <| <| pi_gf|(left, right)")),
    (CLAUSE_ORDER, ("run pi_gf|(left, right) timeout 5 until g", "run pi_gf|(left, right) timeout 5 while g",
                    "run pi_gf|(left, right) for 5 while g", "run pi_gf|(left, right) for 5 until g",
                    "run pi_gf|(left, right) while g until h", "run pi_gf|(left, right) timeout 5 until converged",
                    "run pi_gf|(left, right) until g timeout 5 while h")),
    (EMPTY_LIST, ("run phi_p|tau_p()^sigma_p(r1)", "run phi_p|tau_p(r1)^sigma_p()", "run pi_gf|()",
                  "run phi_p^sigma_p()", "run phi_p|tau_p()^sigma_p()")),
    (RUN_TWICE, ("run run pi_gf|(r1, r23)", "run run phi_p|tau_p(r1)^sigma_p(r1)")),
)


def _key(exc: UnexpectedInput):
    """Where the parser was (its LALR state, or the lexer's) and what it could not take."""
    state = getattr(exc, "state", None)
    state = getattr(state, "position", state)
    token = exc.token.type if isinstance(exc, UnexpectedToken) else None
    try:
        hash(state)
    except TypeError:
        state = None
    return (type(exc).__name__, state, token)


@functools.lru_cache(maxsize=2)
def _table(parser) -> dict:
    """(parser state, unexpected token type) -> Mistake, from parsing every example once."""
    table: dict = {}
    for mistake, texts in EXAMPLES:
        for text in texts:
            try:
                parser.parse(text)
            except UnexpectedInput as exc:
                table.setdefault(_key(exc), mistake)
            else:
                raise AssertionError(f"known-mistake example parses: {text!r}")
    return table


def known_mistake(exc: UnexpectedInput, parser) -> Mistake | None:
    """The table's message for this error, when one of its examples fails the same way."""
    return _table(parser).get(_key(exc))
