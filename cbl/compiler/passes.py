"""The checker's passes in their one order, and ``check_module`` that runs them.

Each pass is a plain function ``(module, ctx, result)``. The class and schema passes sit above the
typing core (``check``): deciding whether two classes overlap generates and types controllers
with that core (``overlap``), and a schema's instantiations are checked as steps are
(``schema_check``).
"""

from __future__ import annotations

from cbl.compiler import ast
from cbl.compiler.check import (CheckResult, Ctx, check_constants, check_definitions, check_numbers,
                                check_objectives, check_steps)
from cbl.compiler.definitions import check_definition_bodies
from cbl.compiler.diagnostics import Diagnostic, sort_key
from cbl.compiler.names import Scope, declare
from cbl.compiler.overlap import check_class_overlaps
from cbl.compiler.patterns import compile_class
from cbl.compiler.schema_check import check_schemas


def check_classes(module, ctx: Ctx, result: CheckResult):
    """Controller classes (section 6.5): each compiles to a pattern, and no two overlap."""
    compiled = {}
    for st in module.statements:
        if isinstance(st, ast.ClassDecl) and ctx.scope.classes.get(st.name) is st:
            pattern = compile_class(st, ctx)
            if pattern is not None:
                compiled[st.name] = pattern
    result.classes = compiled
    if compiled and ctx.diags_ok():
        check_class_overlaps(compiled, ctx)


PASSES = (check_numbers, check_constants, check_definitions, check_definition_bodies, check_objectives,
          check_steps, check_classes, check_schemas)


def check_module(module: ast.Module, vocab: Scope, user_files: set[str] | None = None,
                 diags: list[Diagnostic] | None = None) -> CheckResult:
    """Declare a module's names on top of ``vocab`` and run every pass over it."""
    diags = [] if diags is None else diags
    scope = vocab.child()
    declare(module, scope, diags)
    ctx = Ctx(scope, diags, user_files or {module.path})
    result = CheckResult(module, scope, diags)
    for p in PASSES:
        p(module, ctx, result)
    result.diagnostics = sorted(diags, key=sort_key)
    return result
