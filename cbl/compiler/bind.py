"""Binding values from Python to a checked program's constants: the one way experiments and
learners set a program's parameters (never by assembling program text).

A program is written as an ordinary ``.cbl`` file whose parameters are named ``const``
declarations with example values, so ``cbl check`` checks it on its own. :func:`bind` replaces
the values of named constants in the parsed module and checks the result again: the bound
program is typed exactly like a written one, and a value of the wrong shape is a located
diagnostic at the constant it was bound to.

Example:
    >>> from cbl.compiler.api import check_source
    >>> template = check_source("use dexter\\nconst x = [0.5, -0.2, 0.1]\\n"
    ...                         "run phi_p|tau_p(r1)^sigma_p(r1)(x) timeout 2\\n", "reach.cbl")
    >>> bound = bind(template, {"x": (0.55, -0.25, 0.12)})
    >>> bound.constants["x"][0]
    (0.55, -0.25, 0.12)
    >>> bind(template, {"y": 1.0})
    Traceback (most recent call last):
    ...
    cbl.compiler.bind.BindError: reach.cbl: error[bind]: the program declares no constant y to bind (it declares x)
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

from cbl.compiler import ast
from cbl.compiler.api import check_file, check_parsed
from cbl.compiler.check import CheckResult
from cbl.compiler.diagnostics import error
from cbl.errors import CompileError

Value = float | Sequence[float]


class BindError(CompileError):
    """A template could not be bound: an unknown constant, a value of the wrong shape, or a
    bound program that does not check (``diagnostics`` holds the located findings)."""

    def __str__(self) -> str:
        d = self.diagnostics[0]
        where = d.span.file if d.span.line <= 0 else f"{d.span.file}:{d.span.line}:{d.span.column}"
        return f"{where}: error[{d.code}]: {d.message}"


def load_template(path: str | Path) -> CheckResult:
    """Check a template file; raises :class:`CompileError` if it does not check as written."""
    result = check_file(path)
    if not result.ok:
        raise CompileError(result.errors)
    return result


def bind(template: CheckResult, values: Mapping[str, Value]) -> CheckResult:
    """The program ``template`` with the constants named in ``values`` set to them, checked.

    Args:
        template: a checked program (``ok``).
        values: constant name -> a number, or a sequence of numbers for a vector constant. A
            value must have the shape of the constant's declared value (a number for a number,
            a vector of as many numbers for a vector).

    Raises:
        BindError: with a located diagnostic, for an undeclared name, a value of another shape,
            a non-finite number, or a bound program that does not check.
    """
    module = template.module
    decls = {st.name: st for st in module.statements if isinstance(st, ast.ConstDecl)}
    diags = []
    replaced: dict[int, ast.ConstDecl] = {}
    for name, value in values.items():
        decl = decls.get(name)
        if decl is None:
            declared = ", ".join(decls) or "no constants"
            diags.append(error("bind", f"the program declares no constant {name} to bind (it declares {declared})",
                               ast.Span.none(module.path)))
            continue
        node, problem = _literal(value, decl)
        if problem is not None:
            diags.append(error("bind", f"cannot bind {name}: {problem}", decl.value.span,
                               f"{name} is declared as {_shape_text(template, name)}"))
            continue
        replaced[id(decl)] = dataclasses.replace(decl, value=node)
    if diags:
        raise BindError(diags)
    statements = tuple(replaced.get(id(st), st) for st in module.statements)
    result = check_parsed(dataclasses.replace(module, statements=statements))
    if not result.ok:
        raise BindError(result.errors)
    return result


def _literal(value: Value, decl: ast.ConstDecl) -> tuple[ast.Expr | None, str | None]:
    """The AST literal of ``value`` at the declaration's span, or why it does not fit."""
    span = decl.value.span
    declared = decl.value
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if isinstance(declared, ast.Vector):
            return None, f"a number where a vector of {len(declared.items)} is declared"
        if not math.isfinite(value):
            return None, f"{value} is not a finite number"
        return ast.Number(float(value), span), None
    items = [float(v) for v in value]
    if not isinstance(declared, ast.Vector):
        return None, f"a vector of {len(items)} where a number is declared"
    if len(items) != len(declared.items):
        return None, f"a vector of {len(items)} where a vector of {len(declared.items)} is declared"
    if not all(math.isfinite(v) for v in items):
        return None, f"{items} has a non-finite item"
    return ast.Vector(tuple(ast.Number(v, span) for v in items), span), None


def _shape_text(template: CheckResult, name: str) -> str:
    value, _ = template.constants.get(name, ((), None))
    return "a number" if len(value) == 1 else f"a vector of {len(value)}"
