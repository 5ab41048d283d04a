"""Line layout for ``cbl fmt``: every comment of a statement kept next to the token it follows,
and statements wrapped at ``WIDTH`` columns.

The printer (``cbl.compiler.format``) gives each statement's canonical text on one line. This
module lexes the statement's source and that text, aligns the two token sequences, attaches each
source comment to the canonical token it follows (the nearest earlier token that survives
formatting), and lays the canonical tokens out in lines:

- a statement that fits in ``WIDTH`` columns and holds no comment before its last token is one
  line;
- otherwise it is split at the gaps of lowest rank (outermost brackets first; within one depth
  clause keywords, then after ``=``, commas, ``&``, ``<|``, ``+-``, ``+ -``, ``* /``, other
  spaces), recursively, until each line fits or cannot be split further; clauses, list items
  and names fill a line greedily, operators start a line each; continuation lines are
  indented ``INDENT`` spaces;
- a comment forces a line break after its token: the comment that shared its token's source
  line trails it (two spaces before ``#``), the others follow on lines of their own.

The layout is a function of the canonical tokens and the comments' attachments only, so
formatting formatted text changes nothing.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass

from cbl.compiler.spelling import normalize_name

WIDTH = 100
INDENT = 4

_LEX = re.compile(r"""(?P<comment>\#[^\n]*)
                    | (?P<string>"[^"\n]*")
                    | (?P<op><\||\+-|->|<-)
                    | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
                    | (?P<name>[A-Za-z_φϕστπθκΞγ][A-Za-z0-9_φϕστπθκΞγ]*)
                    | (?P<space>\s+)
                    | (?P<other>.)""", re.X)
_OPS = {"◁": "<|", "±": "+-", "∧": "&", "·": "*", "→": "->", "←": "<-", "∈": "in"}


@dataclass(frozen=True)
class Tok:
    """A token of a statement: ``text`` as written, ``start``/``end`` offsets in its text."""

    text: str
    start: int
    end: int


@dataclass(frozen=True)
class Comment:
    """A comment and how it sat in the source: on its token's line (``trailing``) or its own."""

    text: str
    trailing: bool
    gap: int  # spaces between the token and a trailing comment in the source


def lex(text: str, start: int, end: int, atomic: tuple[int, int] | None = None):
    """Tokens and comments of ``text[start:end]``: a list of Tok and a list of comments as
    (index of the token it follows, offset, text). ``atomic`` is an offset range lexed as one
    token (a class's pattern text)."""
    toks: list[Tok] = []
    comments: list[tuple[int, int, str]] = []
    pos = start
    while pos < end:
        if atomic is not None and pos == atomic[0]:
            toks.append(Tok(text[atomic[0]:atomic[1]], atomic[0], atomic[1]))
            pos = atomic[1]
            continue
        m = _LEX.match(text, pos, end)
        kind, s = m.lastgroup, m.group(0)
        if kind == "comment":
            comments.append((len(toks) - 1, m.start(), s.rstrip()))
        elif kind != "space":
            toks.append(Tok(s, m.start(), m.end()))
        pos = m.end()
    return toks, comments


def _key(t: str) -> str:
    """What a token means, whatever its spelling: Greek and ASCII, ``1.`` and ``1.0``."""
    t = _OPS.get(t, t)
    if t[0].isdigit() or t[0] == ".":
        try:
            return repr(float(t))
        except ValueError:
            return t
    if t[0].isalpha() or t[0] == "_":
        return normalize_name(t)
    return t


def attach(text: str, source: list[Tok], comments, canonical: list[Tok]) -> dict[int, list[Comment]]:
    """Map each comment to the index of the canonical token it follows.

    A comment after a source token that formatting removed (a redundant bracket) goes to the
    nearest earlier source token that survives, so no comment is ever dropped; it trails that
    token if it shared the token's source line.
    """
    if not comments:
        return {}
    matcher = difflib.SequenceMatcher(None, [_key(t.text) for t in source],
                                      [_key(t.text) for t in canonical], autojunk=False)
    to_canon: dict[int, int] = {}
    for a, b, n in matcher.get_matching_blocks():
        for k in range(n):
            to_canon[a + k] = b + k
    out: dict[int, list[Comment]] = {}
    for i, offset, body in comments:
        j = i
        while j >= 0 and j not in to_canon:
            j -= 1
        if j < 0:  # before every surviving token: keep it with the statement's first token
            out.setdefault(0, []).append(Comment(body, False, 0))
            continue
        between = text[source[j].end:offset]
        trailing = "\n" not in between
        out.setdefault(to_canon[j], []).append(Comment(body, trailing, len(between) if trailing else 0))
    return out


# ---- layout ---------------------------------------------------------------------------------

_CLAUSES = {"until", "while", "timeout", "for", "then", "with"}  # then, with: schema instantiations
_OPEN, _CLOSE = set("([{"), set(")]}")
_OPERATORS = {"<|", "+-", "&", "*", "/", "+", "-", "="}
_NEVER = 10**9
_FILL = (0, 2, 8)  # ranks filled greedily (clauses, list items); the others one piece a line


def _gap_ranks(toks: list[Tok]) -> list[int]:
    """Rank of the gap before each token (index 0 unused): lower breaks first, outer brackets
    before inner ones; ``_NEVER`` after the statement's keyword, where no space is written
    (``phi_p|tau_p(``), or where an operator would be parted from its right operand."""
    ranks = [_NEVER]
    depth = 0
    short = _short_groups(toks)
    for prev, t in zip(toks, toks[1:]):
        depth += prev.text in _OPEN
        depth -= prev.text in _CLOSE
        k, p = _key(t.text), _key(prev.text)
        if t.start == prev.end or p in _OPERATORS and p != "=" or len(ranks) == 1:
            ranks.append(_NEVER)
            continue
        if k in _CLAUSES and depth == 0:
            rank = 0
        elif p == "=":
            rank = 1
        elif p == ",":
            rank = 2
        elif k == "&":
            rank = 3
        elif k == "<|":
            rank = 4
        elif k == "+-":
            rank = 5
        elif k in ("+", "-"):
            rank = 6
        elif k in ("*", "/"):
            rank = 7
        else:
            rank = 8
        ranks.append(depth * 10 + rank + (_SHORT if short[len(ranks)] else 0))
    return ranks


_SHORT_GROUP, _SHORT = 40, 1000


def _short_groups(toks: list[Tok]) -> list[bool]:
    """For each token, whether the innermost bracket group around the gap before it is short
    (``tau_p(r1, r2, r3)``): such a group is split only when nothing else is left to split."""
    out = [False] * len(toks)
    stack: list[int] = []
    for i, t in enumerate(toks):
        if t.text in _CLOSE and stack:
            a = stack.pop()
            if t.end - toks[a].start <= _SHORT_GROUP:
                for k in range(a + 1, i + 1):
                    out[k] = True
        if t.text in _OPEN:
            stack.append(i)
    return out


def _split(toks: list[Tok], ranks: list[int], lo: int, hi: int, first_indent: int,
           base: int = 0) -> list[tuple[int, int]]:
    """Token index ranges covering [lo, hi), one a line, that fit ``WIDTH`` where they can;
    ``base`` columns precede every line (a schema's entries)."""

    def fits(a, b, indent):
        return base + indent + toks[b - 1].end - toks[a].start <= WIDTH

    if hi - lo <= 1 or fits(lo, hi, first_indent):
        return [(lo, hi)]
    best = min(ranks[lo + 1:hi])
    if best >= _NEVER:
        return [(lo, hi)]
    cuts = [i for i in range(lo + 1, hi) if ranks[i] == best]
    pieces = list(zip([lo] + cuts, cuts + [hi]))
    merged: list[tuple[int, int]] = [pieces[0]]
    for a, b in pieces[1:]:
        indent = first_indent if len(merged) == 1 else INDENT
        if best % _SHORT % 10 in _FILL and fits(merged[-1][0], b, indent):
            merged[-1] = (merged[-1][0], b)
        else:
            merged.append((a, b))
    lines: list[tuple[int, int]] = []
    for a, b in merged:
        lines += _split(toks, ranks, a, b, first_indent if not lines else INDENT, base)
    return lines


def layout(text: str, toks: list[Tok], comments: dict[int, list[Comment]], wrap: bool = True,
           keep_gap: bool = True, base: int = 0) -> list[str]:
    """The lines of one statement: canonical ``text`` lexed into ``toks``, with ``comments`` by
    the index of the token they follow. Own-line comments after the last token come out at
    column 0, where the next statement's leading comments are. The last token's trailing
    comment keeps its source gap (at least two spaces) when the statement is one line and
    ``keep_gap`` is set, so aligned comment columns (the prelude's) stay aligned. ``wrap=False``
    keeps the statement on one line except where a comment forces a break (a class pattern)."""
    if not toks:
        return []
    ranks = _gap_ranks(toks) if wrap else [_NEVER] * len(toks)
    last = len(toks) - 1
    forced = sorted(i for i in comments if 0 <= i < last)
    segments, start = [], 0
    for i in forced + [last]:
        segments.append((start, i + 1))
        start = i + 1
    lines: list[str] = []
    for a, b in segments:
        for la, lb in _split(toks, ranks, a, b, 0 if not lines else INDENT, base):
            lines.append(("" if not lines else " " * INDENT) + text[toks[la].start:toks[lb - 1].end])
        own, trailed = [], False
        for c in comments.get(b - 1, []):
            if c.trailing and not trailed:
                gap = max(2, c.gap) if (b - 1 == last and len(lines) == 1 and keep_gap) else 2
                lines[-1] += " " * gap + c.text
                trailed = True
            else:
                own.append(c.text)
        lines += [("" if b - 1 == last else " " * INDENT) + c for c in own]
    return lines
