"""Parsing statement by statement: one syntax error must not hide the rest of the file, and it
must not cost a second parse of the whole file.

The file is cut at every line that begins with a statement keyword and each piece is parsed on
its own. Pieces that parse keep their statements (and go on to be checked); each piece that does
not gives one syntax diagnostic. A piece that ends in the middle of a statement (a wrapped line
that begins with ``contact``, which is also a resource kind) is joined to the pieces after it
until the statement ends. Positions are shifted back by the piece's offset, so the cost stays
linear in the file's size.

A large piece is first measured without the parser (:func:`lexical_too_deep`): a statement with
thousands of nested brackets or of terms in one sum is a located ``too-deep`` error at once,
instead of a parse tree of a million nodes that the depth check would refuse anyway.
"""

from __future__ import annotations

import dataclasses
import re

from lark import Token, Tree
from lark.exceptions import UnexpectedEOF, UnexpectedInput

from cbl.compiler import ast
from cbl.compiler.depth import LIMIT, too_deep_diagnostic
from cbl.compiler.diagnostics import Diagnostic, Label

STATEMENT_KEYWORDS = ("use", "const", "contact", "def", "class", "objective", "run", "schema", "scene",
                      "kind", "space", "resource", "set", "potential", "sensor", "effector")
_STATEMENT_START = re.compile(r"^[ \t]*(%s)\b" % "|".join(STATEMENT_KEYWORDS), re.M)
# The name a declaration introduces, so that uses of it are not also reported as unknown.
DECLARED = re.compile(r"^[ \t]*(?:const|contact|def|class|objective|set|kind|space|resource|potential"
                       r"|sensor|effector)[ \t]+([^\s=|^(:]+)")


def pieces(text: str) -> list[tuple[int, int, str]]:
    """(offset, line offset, text) of each piece that starts at a statement keyword."""
    starts = [0] + [m.start() for m in _STATEMENT_START.finditer(text) if m.start() > 0] + [len(text)]
    out, line = [], 0
    for a, b in zip(starts, starts[1:]):
        chunk = text[a:b]
        if chunk.strip():
            out.append((a, line, chunk))
        line += chunk.count("\n")
    return out


# At most this many pieces are joined to finish one statement.
MAX_JOIN = 64


def recover(text: str, path: str, parser, describe, build) -> tuple[list, list[Diagnostic], set[str]]:
    """Parse piece by piece: (statements, syntax diagnostics, names the broken pieces declare).

    ``describe(exc, chunk, path)`` turns a Lark error inside one piece into a diagnostic;
    ``build(tree)`` turns the parse tree of one piece (positions already those of the file) into
    its statements, so that the tree can go as soon as its piece is done.
    """
    statements: list = []
    diags: list[Diagnostic] = []
    broken: set[str] = set()
    items = pieces(text)
    i = 0
    while i < len(items):
        offset, lines, chunk = items[i]
        deep = lexical_too_deep(chunk, path) if len(chunk) >= LEXICAL_MIN_CHARS else None
        if deep is not None:
            diags.append(shift_diagnostic(deep, lines, offset))
            _note_declared(chunk, broken)
            i += 1
            continue
        try:
            tree, last = parser.parse(chunk), i
        except UnexpectedInput as exc:
            joined = _join(text, items, i, parser, exc)
            if joined is None:
                diags.append(shift_diagnostic(describe(exc, chunk, path), lines, offset))
                _note_declared(chunk, broken)
                i += 1
                continue
            tree, last = joined
        shift_tree(tree, lines, offset)
        statements.extend(build(tree))
        i = last + 1
    return statements, diags, broken


def _note_declared(chunk: str, broken: set[str]) -> None:
    m = DECLARED.match(chunk)
    if m:
        broken.add(m.group(1))


def _join(text: str, items, i: int, parser, exc: UnexpectedInput):
    """(tree, index of the last piece used) when piece ``i`` ends inside a statement that the
    pieces after it finish; None when the error is a real one."""
    start = items[i][0]
    for j in range(i + 1, min(len(items), i + 1 + MAX_JOIN)):
        if not _at_end(exc):
            return None
        end = items[j][0] + len(items[j][2])
        try:
            return parser.parse(text[start:end]), j
        except UnexpectedInput as more:
            exc = more
    return None


def _at_end(exc: UnexpectedInput) -> bool:
    """The parser ran out of input: the statement may continue in the next piece."""
    return isinstance(exc, UnexpectedEOF) or getattr(getattr(exc, "token", None), "type", None) == "$END"


# ---- nesting measured on the text ---------------------------------------------------------------

# Pieces shorter than this are only measured on the parse tree (cbl.compiler.depth): the
# lexical bound is for inputs whose parse alone would take seconds.
LEXICAL_MIN_CHARS = 4096
_LEX = re.compile(r"(?P<skip>#[^\n]*|\s+)|(?P<operand>\"[^\"\n]*\"|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|\w+)"
                  r"|(?P<open>[(\[{])|(?P<close>[)\]}])|(?P<sep><\||\+-|->|<-|[,&∧◁±=:|^])"
                  r"|(?P<add>[+\-])|(?P<mul>[*/])|(?P<other>.)", re.S)


def lexical_too_deep(chunk: str, path: str) -> Diagnostic | None:
    """A ``too-deep`` error when the text of one piece certainly nests deeper than ``LIMIT``.

    The measure is a lower bound of the parse tree's depth (:mod:`cbl.compiler.depth`), taken
    token by token: every bracket adds a level; within one bracket, between separators (``,``
    ``&`` ``<|`` ``+-`` ``=`` ``|`` ``^``, or two operands in a row such as ``until g``), n
    binary ``+``/``-`` make a sum of n + 1 terms whose first term sits n levels down, as do n
    ``*``/``/`` in a row and n unary minuses in a row. Class patterns have their own syntax and
    are not measured here. None when the bound stays within the limit (the parse tree decides).
    """
    if chunk.lstrip().startswith("class"):
        return None
    frames = [[0, 0, 0]]  # per open bracket: binary +/- so far, * / in a row, unary minuses in a row
    operand = False  # the previous token ends an operand
    for m in _LEX.finditer(chunk):
        kind = m.lastgroup
        if kind == "skip":
            continue
        depth = len(frames) - 1
        frame = frames[-1]
        if kind == "open":
            frames.append([0, 0, 0])
            operand = False
            if depth + 1 > LIMIT:
                return _lexical_error(chunk, m.start(), path)
            continue
        if kind == "close":
            if len(frames) == 1:
                return None  # unbalanced: the parser reports it
            frames.pop()
            operand = True
            continue
        if kind == "add" and operand:
            frame[0] += 1
            frame[1] = frame[2] = 0
        elif kind == "add" and m.group() != "+":
            frame[2] += 1
        elif kind == "mul" and operand:
            frame[1] += 1
            frame[2] = 0
        elif kind == "operand":
            if operand:  # two operands in a row: a new expression begins (until, timeout, ...)
                frame[:] = [0, 0, 0]
            operand = True
            continue
        else:
            frame[:] = [0, 0, 0]
        operand = False
        if depth + max(frame) > LIMIT:
            return _lexical_error(chunk, m.start(), path)
    return None


def _lexical_error(chunk: str, pos: int, path: str) -> Diagnostic:
    first = len(chunk) - len(chunk.lstrip())
    return too_deep_diagnostic(_token(chunk, first), _token(chunk, pos), path)


def _token(chunk: str, pos: int) -> Token:
    line = chunk.count("\n", 0, pos) + 1
    column = pos - (chunk.rfind("\n", 0, pos) + 1) + 1
    return Token("TEXT", chunk[pos:pos + 1], start_pos=pos, line=line, column=column, end_line=line,
                 end_column=column + 1, end_pos=pos + 1)


def shift_tree(tree: Tree, lines: int, offset: int) -> None:
    """Move every position in a parse tree down ``lines`` lines and on ``offset`` characters."""
    if not lines and not offset:
        return
    stack: list = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, Token):
            node.line, node.end_line = _add(node.line, lines), _add(node.end_line, lines)
            node.start_pos, node.end_pos = _add(node.start_pos, offset), _add(node.end_pos, offset)
        elif isinstance(node, Tree):
            meta = node.meta
            if not getattr(meta, "empty", True):
                meta.line, meta.end_line = meta.line + lines, meta.end_line + lines
                meta.start_pos, meta.end_pos = meta.start_pos + offset, meta.end_pos + offset
            stack.extend(c for c in node.children if c is not None)


def _add(v, d):
    return None if v is None else v + d


def shift_span(s: ast.Span, lines: int, offset: int) -> ast.Span:
    if s.line == 0:
        return s
    return ast.Span(s.file, s.line + lines, s.column, s.end_line + lines, s.end_column, s.start + offset,
                    s.end + offset)


def shift_diagnostic(d: Diagnostic, lines: int, offset: int) -> Diagnostic:
    if not lines and not offset:
        return d
    labels = tuple(Label(shift_span(x.span, lines, offset), x.message) for x in d.labels)
    return dataclasses.replace(d, span=shift_span(d.span, lines, offset), labels=labels)
