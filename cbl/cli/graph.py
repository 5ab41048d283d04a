"""``cbl graph``: pictures of a controller's composition, a program's steps, an action schema's
abstract states and policy (Fig. 6.2), or the controller-state transitions of recorded runs
(the thesis's Fig. 5.4).

DOT text always (stdout, or ``--out F.dot``); ``--out F.png`` or ``F.svg`` also draws it (with
matplotlib, or Graphviz's ``dot`` where installed) and writes the DOT beside it as ``F.dot``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pydantic import ValidationError

from cbl.cli.common import print_diagnostics, read_text, write_atomic
from cbl.compiler.api import check_expr, check_source
from cbl.errors import UsageError
from cbl.graph.controller import controller_graph, program_graph
from cbl.graph.dot import to_dot
from cbl.graph.draw import draw
from cbl.graph.schema import schema_graph
from cbl.graph.transitions import transition_graph
from cbl.runtime.result import RunResult


def add_arguments(p: argparse.ArgumentParser) -> None:
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("program", nargs="?", metavar="PROGRAM", help="a .cbl program: each run step's controller tree")
    what.add_argument("--expr", metavar="CONTROLLER", help="one controller's composition tree")
    what.add_argument("--schema", nargs=2, metavar=("FILE", "NAME"), help="an action schema of a checked file: its "
                      "abstract states and policy (Fig. 6.2)")
    what.add_argument("--run", nargs="+", metavar="RESULT", help="result.json files of cbl run, their folders, "
                      "or a folder of such folders: the observed controller-state transitions, with counts")
    p.add_argument("--out", metavar="FILE", help=".dot, .png or .svg (default: DOT on stdout)")
    p.add_argument("--layout", choices=("auto", "matplotlib", "dot"), default="auto",
                   help="who lays out a PNG/SVG: Graphviz's dot when installed (auto), or matplotlib")


def run(args) -> int:
    if args.expr is not None:
        r = check_expr(args.expr)
        if not r.ok:
            print_diagnostics(r.diagnostics, {"<expr>": args.expr})
            return 1
        graph = controller_graph(r.typed, name=args.expr)
    elif args.schema:
        path, name = args.schema
        text = read_text(path)
        result = check_source(text, path)
        if not result.ok:
            print_diagnostics(result.diagnostics, {path: text})
            return 1
        if name not in result.schemas:
            raise UsageError(f"{path}: no schema named {name!r}; it has {', '.join(result.schemas) or 'none'}")
        graph = schema_graph(result.schemas[name])
    elif args.run:
        graph = transition_graph([r for p in args.run for r in _load_results(p)], name="controller-state transitions")
    else:
        text = read_text(args.program)
        result = check_source(text, args.program)
        if not result.ok:
            print_diagnostics(result.diagnostics, {args.program: text})
            return 1
        if not result.steps:
            raise UsageError(f"{args.program}: the program has no run steps to draw")
        graph = program_graph(result, Path(args.program).name)
    dot = to_dot(graph)
    if args.out is None:
        print(dot, end="")
        return 0
    out = Path(args.out)
    if out.exists() and out.is_dir():
        raise UsageError(f"{out}: is a directory; name a .dot, .png or .svg file")
    if out.suffix.lower() == ".dot":
        write_atomic(out, dot)
    else:
        draw(graph, out, args.layout)
        write_atomic(out.with_suffix(".dot"), dot)
    print(f"wrote {out}")
    return 0


def _load_results(path: str) -> list[RunResult]:
    """A result file; a folder's result.json; else the result.json of each of its subfolders (a
    run of many trials, as ``cbl bimanual explore`` writes them)."""
    p = Path(path)
    if not p.is_dir():
        return [_load_result(p)]
    if (p / "result.json").is_file():
        return [_load_result(p / "result.json")]
    found = sorted(p.glob("*/result.json"))
    if not found:
        raise UsageError(f"{p}: no result.json in it or in its subfolders")
    return [_load_result(f) for f in found]


def _load_result(p: Path) -> RunResult:
    try:
        return RunResult.model_validate_json(read_text(str(p)))
    except ValidationError as exc:
        fields = ", ".join(".".join(map(str, e["loc"])) for e in exc.errors()[:5])
        raise UsageError(f"{p}: not a cbl run result (fields: {fields})") from None
