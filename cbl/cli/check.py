"""``cbl check FILE... | --expr CONTROLLER``: type-check controllers and report diagnostics.

FILE may be ``-`` (standard input) or a directory (every ``*.cbl`` below it, recursively).
Every file is checked even when another cannot be read. Exit status: 0 no errors (warnings
allowed, unless ``--warnings-as-errors``), 1 errors found, 2 bad usage, an unreadable file, or
an internal error. ``--format json`` reports usage and I/O errors as diagnostics too (codes
``usage`` and ``io``), and carries ``--dump`` output under ``"dumps"``.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import fields, is_dataclass
from pathlib import Path

from cbl.cli.common import MAX_PROGRAM_BYTES, print_diagnostics
from cbl.compiler import ast
from cbl.compiler.api import check_expr, check_source, decode_source
from cbl.compiler.diagnostics import CODES, error, sort_key
from cbl.compiler.explanations import EXPLANATIONS, render as explanation_text
from cbl.compiler.format import expanded_text, tokens
from cbl.compiler.names import did_you_mean
from cbl.compiler.types import ValueType
from cbl.compiler.vocab_files import available, vocab_path, vocab_source
from cbl.compiler.vocabulary import load_scope
from cbl.fileio import FileReadError, read_stream_bytes, read_user_bytes
from cbl.runtime.preflight import preflight

DUMPS = ("ast", "expanded", "tokens", "types", "plan")
STDIN = "-"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="*", metavar="FILE",
                   help=".cbl files, directories (checked recursively) or - for standard input")
    p.add_argument("--expr", action="append", default=[], metavar="CONTROLLER",
                   help="check one controller expression (dexter vocabulary and prelude in scope)")
    p.add_argument("--format", choices=("text", "json"), default="text", help="output format")
    p.add_argument("--dump", choices=DUMPS, help="print a stage's output for --expr or each run step")
    p.add_argument("--explain", metavar="CODE", help="say what a diagnostic code means, and exit")
    p.add_argument("--warnings-as-errors", action="store_true",
                   help="count warnings as errors for the exit status")


def run(args) -> int:
    if args.explain:
        return _explain(args.explain, args.format)
    if not args.files and not args.expr:
        return _usage("give one or more FILEs or --expr CONTROLLER", args.format)
    # Notes may point into the vocabulary files ("in the definition of pi_s"): show those lines too.
    sources: dict[str, str] = {vocab_path(n): vocab_source(n) for n in ["prelude", *available()]}
    diagnostics = []
    dumps: list[dict] = []
    oks: list[tuple[str, list, str]] = []
    unreadable = False
    for arg in _expand_paths(args.files):
        path = "<stdin>" if arg == STDIN else arg
        data, problem = _read(arg)
        if problem is not None:
            unreadable = True
            diagnostics.append(problem)
            oks.append((path, [problem], ""))
            continue
        text, bad = decode_source(data, path)
        if bad is not None:
            diagnostics.append(bad)
            oks.append((path, [bad], ""))
            continue
        sources[path] = text
        result = check_source(text, path)
        # what run would refuse at start-up: the scene file, resources the robot lacks
        result.diagnostics += preflight(result, path).diagnostics
        sources.update(result.sources)  # the files it uses, for their diagnostics' excerpts
        diagnostics += result.diagnostics
        oks.append((path, result.diagnostics, ""))
        if args.dump and result.ok:
            for i, step in enumerate(result.steps):
                dumps.append({"file": path, "step": i + 1, "kind": args.dump,
                              "output": _dump(args.dump, step.source.controller, step.expanded, step.controller)})
    for i, expr in enumerate(args.expr):
        name = "<expr>" if len(args.expr) == 1 else f"<expr{i + 1}>"
        sources[name] = expr
        r = check_expr(expr, path=name)
        diagnostics += r.diagnostics
        oks.append((name, r.diagnostics, _output_note(r)))
        if args.dump and r.ok:
            dumps.append({"file": name, "step": None, "kind": args.dump,
                          "output": _dump(args.dump, r.expr, r.expanded, r.typed)})
    failed = any(d.is_error or (args.warnings_as_errors and d.severity == "warning") for d in diagnostics)
    if args.format == "json":
        doc = {"ok": not failed, "diagnostics": [d.to_json() for d in sorted(diagnostics, key=sort_key)]}
        if args.dump:
            doc["dumps"] = [{**d, "output": json.loads(d["output"]) if d["kind"] == "types" else d["output"]}
                            for d in dumps]
        print(json.dumps(doc, indent=2))
    else:
        for name, diags, note in oks:
            errors = [d for d in diags if d.is_error]
            io = [d for d in diags if d.code == "io"]  # the file is not there: say so on stderr
            print_diagnostics(io, sources, stream=sys.stderr)
            print_diagnostics([d for d in diags if d.code != "io"], sources)
            if not errors:
                n = len(diags)
                print(f"{name}: OK" + (f" ({n} warning{'s' if n > 1 else ''})" if n else "") + note)
        for d in dumps:
            print(d["output"])
    if unreadable:
        return 2
    return 1 if failed else 0


def _expand_paths(paths: list[str]) -> list[str]:
    """Directories become every ``*.cbl`` file below them, in sorted order."""
    out = []
    for p in paths:
        if p != STDIN and Path(p).is_dir():
            out += sorted(str(f) for f in Path(p).rglob("*.cbl") if f.is_file())
        else:
            out.append(p)
    return out


def _read(path: str) -> tuple[bytes | None, object]:
    """A file's bytes, or an ``io`` diagnostic saying why it cannot be read."""
    try:
        if path == STDIN:
            return read_stream_bytes(sys.stdin.buffer, path, MAX_PROGRAM_BYTES), None
        return read_user_bytes(path, MAX_PROGRAM_BYTES), None
    except FileReadError as exc:
        return None, error("io", f"cannot read {path}: {exc.reason}", ast.Span.none(path))


def _usage(message: str, fmt: str) -> int:
    if fmt == "json":
        d = error("usage", message, ast.Span.none("<command line>"), "see cbl check --help")
        print(json.dumps({"ok": False, "diagnostics": [d.to_json()]}, indent=2))
    else:
        print(f"cbl check: error: {message}", file=sys.stderr)
    return 2


def _explain(code: str, fmt: str) -> int:
    if code not in CODES:
        hint = did_you_mean(code, CODES) or f"the codes are: {', '.join(sorted(CODES))}"
        return _usage(f"unknown diagnostic code '{code}'; {hint}", fmt)
    if fmt == "json":
        e = EXPLANATIONS[code]
        print(json.dumps({"code": code, "summary": CODES[code], "meaning": e.meaning, "example": e.example,
                          "example_kind": e.example_kind, "fix": e.fix, "fixed": e.fixed}, indent=2))
    else:
        print(explanation_text(code, CODES[code]))
    return 0


def _output_note(r) -> str:
    """Say what a checked expression outputs, and whether it can run on its own."""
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
    if kind == "ast":
        return repr(expr)
    if kind == "expanded":
        return expanded_text(expanded)
    if kind == "tokens":
        return " ".join(tokens(expanded))
    if kind == "plan":
        from cbl.runtime.plan import dump_plan  # the runtime and numpy: only `--dump plan` needs them

        return dump_plan(typed)
    return json.dumps(_typed_json(typed), indent=2)


def _typed_json(node):
    """The checked tree as JSON: each controller with its output, each objective's domain."""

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
