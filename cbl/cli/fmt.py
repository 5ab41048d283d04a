"""``cbl fmt FILE...``: rewrite .cbl files in canonical form.

Lines are wrapped at 100 columns (``cbl.compiler.layout.WIDTH``) and every comment stays next to
the token it follows. ``--check`` only reports files that would change, ``--diff`` prints the
change as a unified diff; both write nothing and exit 1 when a file would change (as black and
ruff do). ``--unicode`` writes the Greek spelling, ``--latex`` prints the thesis's notation of
each definition, objective, class and run step (or of ``--expr``) without writing.

The file keeps its line ends (those of its first line: CRLF stays CRLF) and its byte-order mark.
A file that cannot be read or parsed is reported with its location and skipped; the other files
are still formatted, and the exit status is 1. A symbolic link is written through: the file it
points to is replaced (atomically), the link stays.
"""

from __future__ import annotations

import argparse
import difflib
import os
import sys

from cbl.cli.common import MAX_PROGRAM_BYTES, print_diagnostics, write_atomic
from cbl.compiler.api import decode_source
from cbl.compiler.format import ASCII, LATEX, UNICODE, fmt, fmt_latex_statement, fmt_module
from cbl.compiler.parse import ParseFailed, parse, parse_expr
from cbl.errors import UsageError
from cbl.fileio import FileReadError, read_user_bytes


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="*", metavar="FILE")
    p.add_argument("--expr", metavar="CONTROLLER", help="print the canonical form of one controller")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="report files that would change; write nothing")
    mode.add_argument("--diff", action="store_true", help="print a unified diff of the changes; write nothing")
    style = p.add_mutually_exclusive_group()
    style.add_argument("--unicode", action="store_true", help="use the Greek spelling (φ_p, ◁, ±)")
    style.add_argument("--latex", action="store_true", help="print LaTeX in the thesis's notation")


def run(args) -> int:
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
        status = max(status, _format_file(path, style, args))
    return status


def _format_file(path: str, style: str, args) -> int:
    """Format one file; 1 if it is unreadable, broken, or (with --check/--diff) would change."""
    read = _read(path)
    if read is None:
        return 1
    text, eol, bom = read
    try:
        module = parse(text, path)
    except ParseFailed as exc:
        print_diagnostics(exc.diagnostics, {path: text})
        return 1
    if style == LATEX:
        for st in module.statements:
            line = fmt_latex_statement(st)
            if line is not None:
                print(line)
        return 0
    # The formatter writes "\n"; the file keeps the line end and byte-order mark it had.
    new = bom + fmt_module(module, style).replace("\n", eol)
    text = bom + text
    if new == text:
        return 0
    if args.check:
        print(f"would reformat {path}")
        return 1
    if args.diff:
        sys.stdout.writelines(difflib.unified_diff(text.splitlines(keepends=True), new.splitlines(keepends=True),
                                                   f"{path}", f"{path} (formatted)"))
        return 1
    write_atomic(os.path.realpath(path), new)  # through a symbolic link, never over it
    print(f"reformatted {path}")
    return 0


def _read(path: str) -> tuple[str, str, str] | None:
    """(text, line end, byte-order mark) of the file, the text with a leading BOM dropped and
    its line ends as written; or None after printing a located error (missing, unreadable, not
    UTF-8)."""
    try:
        data = read_user_bytes(path, MAX_PROGRAM_BYTES)
    except FileReadError as exc:
        print(f"{path}: error: {exc.reason}", file=sys.stdout)
        return None
    text, bad = decode_source(data, path)
    if bad is not None:
        print_diagnostics([bad], {path: data.decode("utf-8", errors="replace")})
        return None
    return text, line_end(text), BOM if data.startswith(BOM.encode("utf-8")) else ""


BOM = "\ufeff"


def line_end(text: str) -> str:
    """The file's line end: that of its first line ("\\r\\n" or "\\n"), as black decides."""
    i = text.find("\n")
    return "\r\n" if i > 0 and text[i - 1] == "\r" else "\n"
