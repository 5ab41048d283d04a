"""Syntax errors as located diagnostics: expected tokens in the user's words, a table of
common mistakes (a sensor where an effector goes, ``<`` for ``<|``), unbalanced brackets and
stray characters. Lark exceptions never reach the user raw.
"""

from __future__ import annotations

import difflib
import re

from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.compiler.mistakes import known_mistake
from cbl.compiler.spelling import normalize_name
from cbl.compiler.tables import parser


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
    "PATTERN_TEXT": "a pattern", "CONVERGED": "'converged'", "_LARROW": "'<-'", "$END": "the end of the file",
}
_CATEGORY_OF = {"POTENTIAL": "potential", "SENSOR": "sensor transform",
                "EFFECTOR": "effector transform", "DEFINED": "defined controller"}


def _describe(tok_type: str) -> str:
    if tok_type in _TOKEN_WORDS:
        return _TOKEN_WORDS[tok_type]
    if tok_type.isupper():  # a keyword: _UNTIL is 'until'
        return f"'{tok_type.lstrip('_').lower()}'"
    return tok_type


_STATEMENT_TOKENS = {"_USE", "_CONST", "_CONTACT", "_DEF", "_CLASS", "_OBJECTIVE", "_RUN", "_SCHEMA", "_SCENE", "_KIND",
                     "_SPACE", "_RESOURCE", "_SET", "_POTENTIAL", "_SENSOR", "_EFFECTOR", "$END"}
_CLAUSE_TOKENS = ("_UNTIL", "_WHILE", "_TIMEOUT", "_FOR")
_OPERATOR_TOKENS = ("SUBJECT_TO", "AND", "PLUS", "MINUS", "MUL_OP", "PLUS_MINUS")
_FIRST = ("RPAR", "RSQB", "RBRACE", "COMMA", "EQUAL", "VBAR", "CIRCUMFLEX", "LPAR", "LSQB", "LBRACE",
          "POTENTIAL", "SENSOR", "EFFECTOR", "DEFINED", "NAME", "NUMBER", "INT", "STRING", "CONVERGED")
# Every keyword a user may mistype, for "did you mean" on an unexpected word.
KEYWORDS = ("use", "const", "contact", "def", "class", "objective", "run", "schema", "scene", "kind", "space",
            "resource", "set", "potential", "sensor", "effector", "until", "while", "timeout", "for",
            "converged", "each")


def _expected_words(expected) -> list[str]:
    """What may come next, in the user's words and in a fixed order: brackets and values first,
    then operators, step clauses, and "a new statement" when the statement may end here. Never
    cut, never the parser's internal token names."""
    expected = set(expected)
    words = [_describe(t) for t in _FIRST if t in expected]
    ops = [t for t in _OPERATOR_TOKENS if t in expected]
    if len(ops) > 2:
        words.append("an operator (" + " ".join(_TOKEN_WORDS[t].strip("'") for t in ops) + ")")
    else:
        words += [_describe(t) for t in ops]
    clauses = [t[1:].lower() for t in _CLAUSE_TOKENS if t in expected]
    if clauses:
        words.append(f"'{clauses[0]}'" if len(clauses) == 1 else f"a clause ({', '.join(clauses)})")
    if expected & _STATEMENT_TOKENS:
        words.append("a new statement")
    known = set(_FIRST) | set(_OPERATOR_TOKENS) | set(_CLAUSE_TOKENS) | _STATEMENT_TOKENS
    words += sorted({_describe(t) for t in expected - known if not t.startswith("__")})
    return words


def _expected_of(exc) -> set:
    """The tokens the parser really accepts here (``accepts``, exact) rather than ``expected``
    (which LALR default reductions widen with tokens that cannot follow)."""
    accepts = getattr(exc, "accepts", None)
    return set(accepts) if accepts else set(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())


def _did_you_mean_keyword(word: str) -> str | None:
    if not word.isidentifier():
        return None
    lower = word.lower()
    if lower in KEYWORDS and lower != word:
        return f"did you mean '{lower}'? keywords are lower case"
    match = difflib.get_close_matches(lower, KEYWORDS, n=1, cutoff=0.75)
    return f"did you mean '{match[0]}'?" if match else None


def _syntax_diagnostic(exc: UnexpectedInput, text: str, path: str) -> Diagnostic:
    mistake = known_mistake(exc, parser())
    if mistake is not None:
        span = _mistake_span(exc, text, path)
        return error(mistake.code, mistake.message, span, mistake.hint)
    unbalanced = _unbalanced(text, path)
    expected_types = _expected_of(exc)
    if isinstance(exc, UnexpectedCharacters):
        return _char_diagnostic(text, exc.pos_in_stream, path, expected_types, unbalanced)
    if isinstance(exc, UnexpectedEOF) or (isinstance(exc, UnexpectedToken) and exc.token.type == "$END"):
        if unbalanced is not None:
            return unbalanced
        expected = _expected_words(expected_types - {"$END"})
        span = _point(path, text, len(re.sub(r"#[^\n]*", "", text).rstrip()))
        return error("syntax", "unexpected end of input" + (f"; expected {_or(expected)}" if expected else ""),
                     span, "the statement is incomplete")
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    if tok.type == "PATTERN_TEXT":  # the fallback lexer took the rest of the line: report its first character
        return _char_diagnostic(text, tok.start_pos, path, expected_types, unbalanced)
    span = _tok_span(path, tok)
    if unbalanced is not None and str(tok) in ")]}":
        return unbalanced
    found = str(tok)
    if found.lower() in _RESERVED and "NAME" in expected_types:
        return error("syntax", f"'{found}' is a reserved word and cannot be used as a name", span,
                     f"choose another name, e.g. {found}_1")
    found_desc = _CATEGORY_OF.get(tok.type)
    wanted = [t for t in ("POTENTIAL", "SENSOR", "EFFECTOR", "DEFINED") if t in expected_types]
    if found_desc and wanted and tok.type not in expected_types:
        want = " or ".join(_describe(t) for t in wanted)
        return error("wrong-category", f"found {found_desc} {normalize_name(found)} where {want} was expected",
                     span, _category_hint(tok.type, wanted))
    if unbalanced is not None:
        return unbalanced
    expected = _expected_words(expected_types)
    msg = f"unexpected {found!r}" + (f"; expected {_or(expected)}" if expected else "")
    hint = _did_you_mean_keyword(found) if tok.type == "NAME" or found.isidentifier() else None
    return error("syntax", msg, span, hint or _hint_for(tok, expected_types))


def _mistake_span(exc, text: str, path: str) -> ast.Span:
    """The unexpected token; for the lexer's rest-of-line fallback, its first word only."""
    if isinstance(exc, UnexpectedToken) and exc.token.type not in ("$END", "PATTERN_TEXT"):
        return _tok_span(path, exc.token)
    pos = exc.token.start_pos if isinstance(exc, UnexpectedToken) else exc.pos_in_stream
    pos = pos or 0
    m = re.compile(r"\w+|<\||\S").match(text, pos)
    span = _point(path, text, pos)
    if m:
        span = ast.Span(path, span.line, span.column, span.line, span.column + len(m.group(0)), pos, m.end())
    return span


# Characters a word processor or a PDF substitutes for the language's ASCII ones.
LOOK_ALIKES = {
    "\u2212": ("-", "the minus sign"), "\u2013": ("-", "an en dash"), "\u2014": ("-", "an em dash"),
    "\uff08": ("(", "a fullwidth '('"), "\uff09": (")", "a fullwidth ')'"), "\uff3b": ("[", "a fullwidth '['"),
    "\uff3d": ("]", "a fullwidth ']'"), "\uff5b": ("{", "a fullwidth '{'"), "\uff5d": ("}", "a fullwidth '}'"),
    "\uff0c": (",", "a fullwidth comma"), "\uff1d": ("=", "a fullwidth '='"), "\uff5c": ("|", "a fullwidth '|'"),
    "\u201c": ('"', "a left smart quote"), "\u201d": ('"', "a right smart quote"),
    "\u2018": ("'", "a left smart quote"), "\u2019": ("'", "a right smart quote"),
    "\u00a0": (" ", "a no-break space"), "\u2217": ("*", "the asterisk operator"), "\u00d7": ("*", "a times sign"),
}

_RESERVED = {"use", "const", "def", "class", "objective", "run", "schema", "scene", "kind", "space", "resource", "set",
             "potential", "sensor", "effector", "until", "while", "timeout", "for", "converged"}


def _char_diagnostic(text: str, pos: int, path: str, allowed, unbalanced) -> Diagnostic:
    ch = text[pos] if pos < len(text) else ""
    span = _point(path, text, pos)
    word = re.compile(r"[A-Za-z_]\w*").match(text, pos)
    if word and word.group(0) in _RESERVED and "NAME" in set(allowed):
        w = word.group(0)
        return error("syntax", f"'{w}' is a reserved word and cannot be used as a name",
                     ast.Span(path, span.line, span.column, span.line, span.column + len(w), pos, word.end()),
                     f"choose another name, e.g. {w}_1")
    if unbalanced is not None and ch in ")]}":
        return unbalanced
    if ch in ")]}":
        return error("unbalanced", f"'{ch}' closes a bracket that was never opened", span,
                     "remove it, or add the matching opening bracket")
    if unbalanced is not None and ch in "<|,":  # `(left, right <| ...`: the bracket is the mistake
        return unbalanced
    if ch == "<" and text.startswith("<|", pos):
        return error("syntax", "unexpected '<|': a controller is missing before it", span,
                     "write subordinate <| superior, with one controller on each side of every '<|'")
    if ch == "<":
        return error("syntax", "unexpected '<'", span, "the subject-to operator is written '<|' (or '◁')")
    if ch in LOOK_ALIKES:
        fix, name = LOOK_ALIKES[ch]
        return error("look-alike", f"{name} (U+{ord(ch):04X}) looks like '{fix}' but is not part of the language",
                     span, f"replace it with '{fix}' (text pasted from a word processor often has these)")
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
    if "SUBJECT_TO" in expected and tok is not None and tok.type in ("POTENTIAL", "DEFINED") \
            and tok.column > 1:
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
