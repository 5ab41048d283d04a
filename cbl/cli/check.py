"""``cbl check FILE... | --expr CONTROLLER``: type-check controllers and report diagnostics.

Exit status: 0 no errors (warnings allowed), 1 errors found, 2 bad usage or internal error.
"""

from __future__ import annotations

import argparse
import json

from cbl.cli.common import print_diagnostics, read_text
from cbl.errors import UsageError

DUMPS = ("ast", "expanded", "tokens", "types", "plan")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="*", metavar="FILE", help=".cbl files to check")
    p.add_argument("--expr", action="append", default=[], metavar="CONTROLLER",
                   help="check one controller expression (dexter vocabulary and prelude in scope)")
    p.add_argument("--format", choices=("text", "json"), default="text", help="output format")
    p.add_argument("--dump", choices=DUMPS, help="print a stage's output for --expr or each run step")


def run(args) -> int:
    from cbl.compiler.api import check_expr, check_source
    from cbl.compiler.diagnostics import sort_key
    from cbl.runtime.preflight import preflight

    if not args.files and not args.expr:
        raise UsageError("give one or more FILEs or --expr CONTROLLER")
    from cbl.compiler.vocabulary import available, vocab_path, vocab_source

    # Notes may point into the vocabulary files ("in the definition of pi_s"): show those lines too.
    sources: dict[str, str] = {vocab_path(n): vocab_source(n) for n in ["prelude", *available()]}
    diagnostics = []
    dumps: list[str] = []
    oks: list[tuple[str, list]] = []
    for path in args.files:
        text = read_text(path)
        sources[path] = text
        result = check_source(text, path)
        # what run would refuse at start-up: the scene file, resources the robot lacks
        result.diagnostics += preflight(result, path).diagnostics
        diagnostics += result.diagnostics
        oks.append((path, result.diagnostics, ""))
        if args.dump and result.ok:
            for step in result.steps:
                dumps.append(_dump(args.dump, step.source.controller, step.expanded, step.controller))
    for i, expr in enumerate(args.expr):
        name = "<expr>" if len(args.expr) == 1 else f"<expr{i + 1}>"
        sources[name] = expr
        r = check_expr(expr, path=name)
        diagnostics += r.diagnostics
        oks.append((name, r.diagnostics, _output_note(r)))
        if args.dump and r.ok:
            dumps.append(_dump(args.dump, r.expr, r.expanded, r.typed))
    if args.format == "json":
        from cbl.compiler.diagnostics import to_json

        print(to_json(sorted(diagnostics, key=sort_key)))
    else:
        for name, diags, note in oks:
            errors = [d for d in diags if d.is_error]
            print_diagnostics(diags, sources)
            if not errors:
                n = len(diags)
                print(f"{name}: OK" + (f" ({n} warning{'s' if n > 1 else ''})" if n else "") + note)
        for text in dumps:
            print(text)
    return 1 if any(d.is_error for d in diagnostics) else 0


def _output_note(r) -> str:
    """Say what a checked expression outputs, and whether it can run on its own."""
    from cbl.compiler.vocabulary import load_scope

    out = getattr(r.typed, "output", None) if r.ok else None
    if r.typed is None or not r.ok:
        return ""
    if out is None:
        return " (an objective: usable after 'until' and as a state bit)"
    spaces = load_scope(("dexter",)).spaces
    if spaces[out.kind].actuator:
        return f" (outputs {out.kind}: joint commands)"
    over = f" over ({', '.join(out.resources)})" if out.resources else ""
    return f" (outputs {out.describe()}{over}: not executable on its own; use it as a reference)"


def _dump(kind: str, expr, expanded, typed) -> str:
    from cbl.compiler.format import expanded_text, tokens

    if kind == "ast":
        return repr(expr)
    if kind == "expanded":
        return expanded_text(expanded)
    if kind == "tokens":
        return " ".join(tokens(expanded))
    if kind == "plan":
        from cbl.runtime.plan import dump_plan

        return dump_plan(typed)
    return json.dumps(_typed_json(typed), indent=2)


def _typed_json(node):
    """The checked tree as JSON: each controller with its output, each objective's domain."""
    from dataclasses import fields, is_dataclass

    from cbl.compiler.types import ValueType

    if isinstance(node, ValueType):
        return node.describe() + (f" over ({', '.join(node.resources)})" if node.resources else "")
    if is_dataclass(node):
        out = {"node": type(node).__name__}
        for f in fields(node):
            if f.name == "span":
                continue
            v = getattr(node, f.name)
            if v is None or v == ():
                continue
            out[f.name] = _typed_json(v)
        if hasattr(node, "output") and "output" not in out and node.output is not None:
            out["output"] = _typed_json(node.output)
        return out
    if isinstance(node, tuple):
        return [_typed_json(x) for x in node]
    return node
