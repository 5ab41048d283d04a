"""``cbl fmt FILE...``: rewrite .cbl files in canonical form (``--check`` only reports).

``--unicode`` writes the Greek spelling, ``--latex`` prints the thesis's notation of each
controller (``--expr`` or every definition and run step of the files) without writing.
"""

from __future__ import annotations

import argparse

from cbl.cli.common import print_diagnostics, read_text, write_atomic
from cbl.errors import UsageError


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="*", metavar="FILE")
    p.add_argument("--expr", metavar="CONTROLLER", help="print the canonical form of one controller")
    p.add_argument("--check", action="store_true", help="report files that would change; write nothing")
    style = p.add_mutually_exclusive_group()
    style.add_argument("--unicode", action="store_true", help="use the Greek spelling (φ_p, ◁, ±)")
    style.add_argument("--latex", action="store_true", help="print LaTeX in the thesis's notation")


def run(args) -> int:
    from cbl.compiler import ast
    from cbl.compiler.format import ASCII, LATEX, UNICODE, fmt, fmt_module
    from cbl.compiler.parse import ParseFailed, parse, parse_expr

    style = LATEX if args.latex else UNICODE if args.unicode else ASCII
    if args.expr is None and not args.files:
        raise UsageError("give one or more FILEs or --expr CONTROLLER")
    status = 0
    if args.expr is not None:
        try:
            print(fmt(parse_expr(args.expr), style))
        except ParseFailed as exc:
            print_diagnostics(exc.diagnostics, {"<expr>": args.expr})
            status = 1
    for path in args.files:
        text = read_text(path)
        try:
            module = parse(text, path)
        except ParseFailed as exc:
            print_diagnostics(exc.diagnostics, {path: text})
            status = 1
            continue
        if style == LATEX:
            for st in module.statements:
                if isinstance(st, (ast.DefDecl, ast.RunStep)):
                    body = st.body if isinstance(st, ast.DefDecl) else st.controller
                    print(fmt(body, LATEX))
            continue
        new = fmt_module(module, style)
        if new == text:
            continue
        if args.check:
            print(f"would reformat {path}")
            status = 1
        else:
            write_atomic(path, new)
            print(f"reformatted {path}")
    return status
