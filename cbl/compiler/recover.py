"""Statement-level error recovery: one syntax error must not hide the rest of the file.

When the whole file does not parse, it is cut at every line that begins with a statement
keyword and each piece is parsed on its own. Pieces that parse keep their statements (and go on
to be checked); each piece that does not gives one syntax diagnostic. Positions are shifted back
by the piece's offset, so the cost stays linear in the file's size.
"""

from __future__ import annotations

import dataclasses
import re

from lark import Token, Tree
from lark.exceptions import UnexpectedInput

from cbl.compiler import ast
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


def recover(text: str, path: str, parser, describe) -> tuple[list, list[Diagnostic], set[str]]:
    """Parse piece by piece: (statement trees, syntax diagnostics, names the broken pieces declare).

    ``describe(exc, chunk, path)`` turns a Lark error inside one piece into a diagnostic.
    """
    statements: list = []
    diags: list[Diagnostic] = []
    broken: set[str] = set()
    for offset, lines, chunk in pieces(text):
        try:
            tree = parser.parse(chunk)
        except UnexpectedInput as exc:
            diags.append(shift_diagnostic(describe(exc, chunk, path), lines, offset))
            m = DECLARED.match(chunk)
            if m:
                broken.add(m.group(1))
            continue
        shift_tree(tree, lines, offset)
        statements.extend(tree.children)
    return statements, diags, broken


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
