"""How deeply an expression nests, measured without recursion, and the limit the front end keeps.

The passes after parsing (building the AST, expanding definitions, typing, formatting, planning)
recurse over the tree, and Python's stack allows about 1,000 frames. Rather than let a
RecursionError escape, every statement is measured on the parse tree, iteratively, and one that
nests deeper than ``LIMIT`` is a located error. A level is one bracket, one unary minus, one
controller or transform inside another, or one operand of a chain of ``+ - * /`` (the AST keeps
``a + b + c`` as ``(a + b) + c``, so a sum of n terms nests n deep). Real programs nest under 20.
"""

from __future__ import annotations

from lark import Token, Tree

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error

LIMIT = 100
_CHAINS = ("sum", "product")


def split_too_deep(statements: list, path: str) -> tuple[list, list[Diagnostic]]:
    """The statements within ``LIMIT``, and one "nested too deeply" error per other one."""
    kept, errors = [], []
    for statement in statements:
        too_deep = _first_too_deep(statement) if isinstance(statement, Tree) else None
        if too_deep is None:
            kept.append(statement)
        else:
            errors.append(too_deep_diagnostic(statement, too_deep, path))
    return kept, errors


def _first_too_deep(root: Tree) -> Tree | Token | None:
    """The first node (in source order) that sits deeper than ``LIMIT``, or None."""
    stack: list[tuple[Tree | Token, int]] = [(root, 0)]
    while stack:
        node, level = stack.pop()
        if level > LIMIT:
            return node
        if not isinstance(node, Tree):
            continue
        kids = [c for c in node.children if c is not None]
        if node.data in _CHAINS:
            operands = [c for c in kids if not isinstance(c, Token) or c.type not in ("PLUS", "MINUS", "MUL_OP")]
            n = len(operands)
            # Left-deep BinOps: the first operand sits n-1 levels below the top, the last one level.
            pairs = [(c, level + max(1, n - i)) for i, c in enumerate(operands)]
        else:
            pairs = [(c, level + 1) for c in kids]
        stack.extend(reversed(pairs))
    return None


def too_deep_diagnostic(statement: Tree | Token, node: Tree | Token, path: str) -> Diagnostic:
    """The error at ``node`` (the first too-deep node, or a token), noting its statement."""
    span = _span(node, path)
    start = _span(statement, path)
    labels = (Label(start, "in this statement"),) if start.line and start.line != span.line else ()
    return error("too-deep", f"this expression is nested too deeply (limit {LIMIT} levels)", span,
                 "name the inner parts: a 'const' for numbers, a 'def' for controllers; brackets, unary "
                 "minuses, nested controllers and the terms of one sum each count as a level",
                 labels=labels)


def _span(node, path: str) -> ast.Span:
    while isinstance(node, Tree):
        meta = node.meta
        if not getattr(meta, "empty", True):
            return ast.Span(path, meta.line, meta.column, meta.line, meta.column + 1, meta.start_pos,
                            meta.start_pos + 1)
        kids = [c for c in node.children if c is not None]
        if not kids:
            return ast.Span.none(path)
        node = kids[0]
    if isinstance(node, Token):
        return ast.Span(path, node.line, node.column, node.line, node.column + 1, node.start_pos,
                        node.start_pos + 1)
    return ast.Span.none(path)
