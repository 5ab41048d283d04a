"""Helpers shared by subcommands: reading inputs, printing diagnostics (atomic writes are
:func:`cbl.fileio.write_atomic`, re-exported here for the subcommands)."""

from __future__ import annotations

import sys
from pathlib import Path

from cbl.compiler.diagnostics import render
from cbl.errors import UsageError
from cbl.fileio import write_atomic

__all__ = ["print_diagnostics", "read_text", "write_atomic"]


def read_text(path: str) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UsageError(f"{path}: is a directory") from None
    except UnicodeDecodeError as exc:
        raise UsageError(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise UsageError(f"{path}: {exc.strerror}") from None


def print_diagnostics(diagnostics, sources: dict[str, str], stream=None) -> None:
    stream = stream or sys.stdout
    for d in diagnostics:
        print(render(d, sources), file=stream)
