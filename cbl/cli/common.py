"""Helpers shared by subcommands: reading a program as ``cbl check`` reads it, printing
diagnostics (atomic writes are :func:`cbl.fileio.write_atomic`, re-exported here for the
subcommands)."""

from __future__ import annotations

import sys

from cbl.compiler.api import decode_source
from cbl.compiler.diagnostics import render
from cbl.errors import UsageError
from cbl.fileio import FileReadError, read_user_bytes, write_atomic

__all__ = ["MAX_PROGRAM_BYTES", "print_diagnostics", "read_text", "write_atomic"]

# The largest program cbl reads [bytes]; a larger one is refused before it is parsed. Checking
# costs about 36 s and 90 bytes of memory per byte of program (measured on 2 MB of consts,
# definitions and objectives: 72 s, 184 MB RSS), so 2 MiB bounds one check at about 75 s and
# 200 MB; a 50 MB file (once 507 s and 9.8 GB) is refused at once. The largest shipped program
# is 7 KB. A device (/dev/zero never ends) or a FIFO is refused before a byte is read, as for
# the files a program names (cbl.fileio.read_user_bytes); standard input is read up to the limit.
MAX_PROGRAM_BYTES = 2 << 20


def read_text(path: str) -> str:
    """A program's text as ``cbl check`` reads it: a regular file of at most
    ``MAX_PROGRAM_BYTES``, UTF-8, a leading byte-order mark dropped, line ends kept as written
    (CRLF stays CRLF, so diagnostics point at the columns the user sees).

    Raises:
        UsageError: the file is missing, not a regular file, too large or not UTF-8 (located).
    """
    try:
        data = read_user_bytes(path, MAX_PROGRAM_BYTES)
    except FileReadError as exc:
        raise UsageError(f"{path}: {exc.reason}") from None
    text, bad = decode_source(data, path)
    if bad is not None:
        s = bad.span
        raise UsageError(f"{path}:{s.line}:{s.column}: {bad.message}")
    return text


def print_diagnostics(diagnostics, sources: dict[str, str], stream=None) -> None:
    stream = stream or sys.stdout
    for d in diagnostics:
        print(render(d, sources), file=stream)
