"""The TextMate grammar: built from the language's own sources, and it scopes every token of
every shipped ``.cbl`` file, in Python's engine and in Oniguruma (the editors' engine) alike."""

from __future__ import annotations

import json
from pathlib import Path

import onigurumacffi
import pytest

from cbl.compiler.format import UNICODE, fmt_module
from cbl.compiler.parse import parse
from cbl.editor.keywords import grammar_keywords
from cbl.editor.textmate import GRAMMAR_PATH, build_grammar, resource_names, tokenize

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted([*ROOT.glob("programs/*.cbl"), *ROOT.glob("schemas/*.cbl"), *ROOT.glob("cbl/vocab/*.cbl")])
CATEGORY = {"phi_": "entity.name.function.potential.cbl", "φ_": "entity.name.function.potential.cbl",
            "sigma_": "support.function.sensor.cbl", "σ_": "support.function.sensor.cbl",
            "tau_": "support.function.effector.cbl", "τ_": "support.function.effector.cbl",
            "pi_": "entity.name.type.controller.cbl", "π_": "entity.name.type.controller.cbl"}
OPERATORS = {"<|": "keyword.operator.subject-to.cbl", "◁": "keyword.operator.subject-to.cbl",
             "+-": "keyword.operator.plus-minus.cbl", "±": "keyword.operator.plus-minus.cbl",
             "&": "keyword.operator.and.cbl", "∧": "keyword.operator.and.cbl",
             "->": "keyword.operator.arrow.cbl", "→": "keyword.operator.arrow.cbl",
             "<-": "keyword.operator.arrow.cbl", "←": "keyword.operator.arrow.cbl",
             "∈": "keyword.operator.membership.cbl"}


def test_shipped_grammar_is_the_one_built_from_the_sources():
    """The committed tmLanguage file equals what the grammar's keywords and the vocabularies build
    (regenerate with `python -m cbl.editor.textmate`)."""
    assert json.loads(GRAMMAR_PATH.read_text(encoding="utf-8")) == build_grammar()


def test_every_keyword_of_the_lark_grammar_is_scoped_as_a_keyword():
    """Each reserved word of grammar.lark gets a keyword scope on its own, and not inside a name."""
    g = build_grammar()
    assert {"run", "until", "while", "for", "timeout", "converged", "def", "class", "objective"} <= set(grammar_keywords())
    for kw in grammar_keywords():
        [(_, _, tok, scope)] = tokenize(g, kw)
        assert tok == kw and scope.split(".")[0] in ("keyword", "storage"), (kw, scope)
        assert tokenize(g, kw + "x")[0][3] == "variable.other.cbl"


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: str(p.relative_to(ROOT)))
@pytest.mark.parametrize("spelling", ["ascii", "unicode"])
def test_shipped_file_is_fully_scoped(path: Path, spelling: str):
    """No token of a shipped file (as written, and in the Greek spelling) is left unscoped;
    keywords, category prefixes, resources and operators get their scopes; Oniguruma agrees."""
    text = path.read_text(encoding="utf-8")
    if spelling == "unicode":
        text = fmt_module(parse(text, str(path)), UNICODE)
    g = build_grammar()
    toks = tokenize(g, text)
    assert toks
    assert [t for t in toks if not t[3]] == []
    keywords = set(grammar_keywords())
    resources = set(resource_names())
    for _, _, tok, scope in toks:
        if scope.startswith(("comment", "string")):
            continue
        if tok in keywords:
            assert scope.startswith(("keyword", "storage")), tok
        for prefix, want in CATEGORY.items():
            if tok.startswith(prefix):
                assert scope == want, tok
        if tok in OPERATORS:
            assert scope == OPERATORS[tok], tok
        if tok in resources:
            assert scope == "variable.language.resource.cbl", tok
    assert tokenize(g, text, compile=onigurumacffi.compile) == toks
