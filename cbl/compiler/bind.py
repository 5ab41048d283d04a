"""Binding values from Python to a checked program's constants: the one way experiments and
learners set a program's parameters (never by assembling program text).

A program is written as an ordinary ``.cbl`` file whose parameters are named ``const``
declarations with example values, and named ``set`` declarations for lists of resources
(``set fingers = {r1, r23}``, used as ``sigma_fr(fingers)``), so ``cbl check`` checks it on its
own. :func:`bind` replaces the values of named constants and the members of named sets in the
parsed module, leaves out the steps named in ``without`` (a step's name is its ``until``
objective's, else its defined controller's), and checks the result again: the bound program is
typed exactly like a written one, and a value of the wrong shape is a located diagnostic at the
declaration it was bound to.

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
    cbl.compiler.bind.BindError: reach.cbl: error[bind]: the program declares no constant y (or set of that name) to bind (it declares x)
    >>> grasp = check_source("use dexter\\nset fingers = {r1, r23}\\nobjective g = phi_fr^sigma_fr(fingers)\\n"
    ...                      "run pi_gf|fingers until g timeout 2\\n", "grasp.cbl")
    >>> [r.name for r in bind(grasp, {"fingers": ("r1", "r2", "r3")}).objectives["g"].sensor.resources]
    ['r1', 'r2', 'r3']
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

from cbl.compiler import ast
from cbl.compiler.api import check_file, check_parsed
from cbl.compiler.check import CheckResult, step_name
from cbl.compiler.diagnostics import error
from cbl.errors import CompileError

Value = float | Sequence[float] | Sequence[str]  # a number, a vector, or a set's resource names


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


def bind(template: CheckResult, values: Mapping[str, Value], without: Sequence[str] = ()) -> CheckResult:
    """The program ``template`` with the constants and sets named in ``values`` set to them and
    the steps named in ``without`` left out, checked.

    Args:
        template: a checked program (``ok``).
        values: constant name -> a number, or a sequence of numbers for a vector constant; set
            name -> a sequence of resource names. A constant's value must have the shape of its
            declared value (a number for a number, a vector of as many numbers for a vector).
        without: names of steps to leave out (each must name a step of the template).

    Raises:
        BindError: with a located diagnostic, for an undeclared name, a value of another shape,
            a non-finite number, a step name the template does not have, or a bound program that
            does not check (an unknown resource in a set is reported at the set).
    """
    module = template.module
    decls = {st.name: st for st in module.statements if isinstance(st, (ast.ConstDecl, ast.SetDecl))}
    diags = []
    replaced: dict[int, ast.ConstDecl | ast.SetDecl] = {}
    for name, value in values.items():
        decl = decls.get(name)
        if decl is None:
            declared = ", ".join(decls) or "no constants"
            diags.append(error("bind", f"the program declares no constant {name} (or set of that name) to bind "
                               f"(it declares {declared})", ast.Span.none(module.path)))
            continue
        if isinstance(decl, ast.SetDecl):
            node, problem = _members(value, decl)
            span, shape = decl.span, "a set of resource names"
        else:
            node, problem = _literal(value, decl)
            span, shape = decl.value.span, _shape_text(template, name)
        if problem is not None:
            diags.append(error("bind", f"cannot bind {name}: {problem}", span, f"{name} is declared as {shape}"))
            continue
        field = "members" if isinstance(decl, ast.SetDecl) else "value"
        replaced[id(decl)] = dataclasses.replace(decl, **{field: node})
    dropped = _steps_named(template, without, diags)
    if diags:
        raise BindError(diags)
    statements = tuple(replaced.get(id(st), st) for st in module.statements if id(st) not in dropped)
    result = check_parsed(dataclasses.replace(module, statements=statements))
    if not result.ok:
        raise BindError(result.errors)
    return result


def _steps_named(template: CheckResult, names: Sequence[str], diags: list) -> set[int]:
    """The ids of the run statements of the steps named ``names``; an unknown name is a diagnostic."""
    by_name: dict[str, list[int]] = {}
    for step in template.steps:
        by_name.setdefault(step_name(step) or "", []).append(id(step.source))
    out: set[int] = set()
    for name in names:
        if name not in by_name or not name:
            known = ", ".join(n for n in by_name if n) or "no named steps"
            diags.append(error("bind", f"the program has no step named {name} to leave out (it has {known})",
                               ast.Span.none(template.module.path)))
            continue
        out.update(by_name[name])
    return out


def _members(value: Value, decl: ast.SetDecl) -> tuple[tuple | None, str | None]:
    """The set's members as resource names at the declaration's span, or why ``value`` is not a
    list of names."""
    if isinstance(value, str) or not all(isinstance(v, str) for v in value) or not value:
        return None, f"{value!r} is not a non-empty list of resource names"
    return tuple(ast.ResourceName(v, decl.span) for v in value), None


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
    if isinstance(value, str) or any(isinstance(v, str) for v in value):
        return None, f"resource names {value!r} where a {'vector' if isinstance(declared, ast.Vector) else 'number'} is declared"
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
