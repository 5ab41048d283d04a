"""Appending one record line durably (whole files are written by :func:`cbl.fileio.write_atomic`)."""

from __future__ import annotations

import os
from pathlib import Path


def append_line(path: Path, line: str) -> None:
    """Append one line (a newline is added) and fsync, so a record once returned is on disk."""
    with open(path, "a", encoding="utf-8") as f:
        f.write(line + "\n")
        f.flush()
        os.fsync(f.fileno())
