"""Syntax errors as located diagnostics: expected tokens in the user's words, a table of
common mistakes (a sensor where an effector goes, ``<`` for ``<|``), unbalanced brackets and
stray characters. Lark exceptions never reach the user raw.
"""

from __future__ import annotations

import re

from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error


def _parser():
    from cbl.compiler.parse import parser

    return parser()


def _normalize(name):
    from cbl.compiler.parse import normalize_name

    return normalize_name(name)


def _tok_span(path, tok) -> ast.Span:
    return ast.Span(path, tok.line, tok.column, tok.end_line, tok.end_column, tok.start_pos, tok.end_pos)


_TOKEN_WORDS = {
    "POTENTIAL": "a potential (phi_*)", "SENSOR": "a sensor transform (sigma_*)",
    "EFFECTOR": "an effector transform (tau_*)", "DEFINED": "a defined controller (pi_*)",
    "NAME": "a name", "NUMBER": "a number", "INT": "an integer", "STRING": "a quoted string",
    "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "LBRACE": "'{'", "RBRACE": "'}'",
    "COMMA": "','", "EQUAL": "'='", "VBAR": "'|'", "CIRCUMFLEX": "'^'", "COLON": "':'",
    "SUBJECT_TO": "'<|'", "PLUS_MINUS": "'+-'", "AND": "'&'", "PLUS": "'+'", "MINUS": "'-'",
    "MUL_OP": "'*'", "ARROW": "'->'", "QUANT": "a quantifier (+ * ?)", "EACH": "'each'",
    "PATTERN_TEXT": "a pattern", "CONVERGED": "'converged'", "$END": "the end of the file",
}
_CATEGORY_OF = {"POTENTIAL": "potential", "SENSOR": "sensor transform",
                "EFFECTOR": "effector transform", "DEFINED": "defined controller"}


def _describe(tok_type: str) -> str:
    if tok_type in _TOKEN_WORDS:
        return _TOKEN_WORDS[tok_type]
    if tok_type.isupper():
        return f"'{tok_type.lower()}'"
    return tok_type


def _expected_words(expected) -> list[str]:
    words = sorted({_describe(t) for t in expected if not t.startswith("__")})
    return words[:8]


def _collect_errors(text: str, path: str) -> list[Diagnostic]:
    """The diagnostic of parsing ``text`` whole (when its pieces parse apart but not together)."""
    try:
        _parser().parse(text)
    except UnexpectedInput as exc:
        return [_syntax_diagnostic(exc, text, path)]
    return []


def _syntax_diagnostic(exc: UnexpectedInput, text: str, path: str) -> Diagnostic:
    unbalanced = _unbalanced(text, path)
    if isinstance(exc, UnexpectedCharacters):
        return _char_diagnostic(text, exc.pos_in_stream, path, exc.allowed or (), unbalanced)
    if isinstance(exc, UnexpectedEOF) or (isinstance(exc, UnexpectedToken) and exc.token.type == "$END"):
        if unbalanced is not None:
            return unbalanced
        expected = _expected_words(getattr(exc, "expected", None) or [])
        span = _point(path, text, len(re.sub(r"#[^\n]*", "", text).rstrip()))
        return error("syntax", "unexpected end of input" + (f"; expected {_or(expected)}" if expected else ""),
                     span, "the statement is incomplete")
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    if tok.type == "PATTERN_TEXT":  # the fallback lexer took the rest of the line: report its first character
        return _char_diagnostic(text, tok.start_pos, path, exc.expected or (), unbalanced)
    span = _tok_span(path, tok)
    if unbalanced is not None and str(tok) in ")]}":
        return unbalanced
    found = str(tok)
    found_desc = _CATEGORY_OF.get(tok.type)
    expected_types = set(exc.expected or ())
    wanted = [t for t in ("POTENTIAL", "SENSOR", "EFFECTOR", "DEFINED") if t in expected_types]
    if found_desc and wanted and tok.type not in expected_types:
        want = " or ".join(_describe(t) for t in wanted)
        return error("wrong-category", f"found {found_desc} {_normalize(found)} where {want} was expected",
                     span, _category_hint(tok.type, wanted))
    expected = _expected_words(expected_types)
    msg = f"unexpected {found!r}" + (f"; expected {_or(expected)}" if expected else "")
    if unbalanced is not None:
        return unbalanced
    return error("syntax", msg, span, _hint_for(tok, expected_types))


def _char_diagnostic(text: str, pos: int, path: str, allowed, unbalanced) -> Diagnostic:
    ch = text[pos] if pos < len(text) else ""
    span = _point(path, text, pos)
    if unbalanced is not None and ch in ")]}":
        return unbalanced
    if ch in ")]}":
        return error("unbalanced", f"'{ch}' closes a bracket that was never opened", span,
                     "remove it, or add the matching opening bracket")
    if ch == "<":
        return error("syntax", "unexpected '<'", span, "the subject-to operator is written '<|' (or '◁')")
    if not (ch.isalnum() or ch in "_()[]{},|^<+-*/=&:.\"#" or ch.isspace()):
        return error("stray-char", f"unexpected character {ch!r}", span,
                     "cbl controllers use letters, digits, _ ( ) [ ] { } , | ^ <| +- * / & and =")
    expected = _expected_words(allowed)
    return error("syntax", f"unexpected {ch!r}" + (f"; expected {_or(expected)}" if expected else ""),
                 span, _hint_for(None, allowed))


def _category_hint(found: str, wanted: list[str]) -> str:
    if "EFFECTOR" in wanted and found == "SENSOR":
        return "a primitive controller is potential|effector^sensor(reference): the effector (tau_*) follows '|'"
    if "SENSOR" in wanted and found == "EFFECTOR":
        return "the sensor transform (sigma_*) follows '^'"
    return "the prefix of a name decides its category: phi_ potential, sigma_ sensor, tau_ effector, pi_ definition"


def _hint_for(tok, expected) -> str | None:
    expected = set(expected)
    if tok is not None and str(tok) == "<" :
        return "the subject-to operator is written '<|' (or '◁')"
    if "SUBJECT_TO" in expected and tok is not None and tok.type in ("POTENTIAL", "DEFINED"):
        return "join two controllers with '<|' (subordinate <| superior)"
    if "RPAR" in expected or "RSQB" in expected or "RBRACE" in expected:
        return "check the brackets and commas around this point"
    return None


def _or(words: list[str]) -> str:
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def _point(path: str, text: str, pos: int) -> ast.Span:
    pos = max(0, min(pos, len(text)))
    line = text.count("\n", 0, pos) + 1
    col = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return ast.Span(path, line, col, line, col + 1, pos, pos + 1)


_PAIRS = {"(": ")", "[": "]", "{": "}"}


def _unbalanced(text: str, path: str) -> Diagnostic | None:
    """The first bracket that is never closed or closed by the wrong bracket, ignoring comments."""
    stack: list[tuple[str, int]] = []
    i = 0
    while i < len(text):
        ch = text[i]
        if ch == "#":
            nl = text.find("\n", i)
            i = len(text) if nl < 0 else nl
            continue
        if ch == '"':
            nl = text.find('"', i + 1)
            i = len(text) if nl < 0 else nl + 1
            continue
        if ch in _PAIRS:
            stack.append((ch, i))
        elif ch in ")]}":
            if not stack:
                return error("unbalanced", f"'{ch}' closes a bracket that was never opened",
                             _point(path, text, i), "remove it, or add the matching opening bracket")
            opener, at = stack.pop()
            if _PAIRS[opener] != ch:
                return error("unbalanced", f"'{opener}' is closed by '{ch}'", _point(path, text, i),
                             f"close it with '{_PAIRS[opener]}'",
                             labels=(_label(path, text, at, f"'{opener}' opened here"),))
        i += 1
    if stack:
        opener, at = stack[-1]
        return error("unbalanced", f"'{opener}' is never closed", _point(path, text, at),
                     f"add '{_PAIRS[opener]}' where the bracketed part ends")
    return None


def _label(path, text, pos, message):
    return Label(_point(path, text, pos), message)
