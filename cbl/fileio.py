"""Files cbl writes and the files users name: the bottom layer, importing nothing of cbl but errors.

* :func:`write_atomic` stores a file so that a crash, a kill or a power cut leaves either the old
  content or the new, never a mix: write a temporary file in the same folder, fsync it, rename it
  over the target, fsync the folder (the rename itself is only durable once the folder is).
* :func:`read_user_text` reads a file a program or a command line names (a scene, a settings
  file): only a regular file, at most ``max_bytes``, decoded as UTF-8 (a BOM is allowed), with a
  located error. A device (``/dev/zero`` never ends, ``/dev/stdin`` blocks), a FIFO or a folder
  is refused before a byte is read.
* :func:`read_user_json` adds a JSON parse with a nesting limit (the standard parser recurses
  and a file 100,000 brackets deep overflows it); its errors give the line and column, never
  the file's content: a file named by mistake (``/etc/passwd``, a key file) is not echoed.
"""

from __future__ import annotations

import json
import math
import os
import re
import stat
import tempfile
from pathlib import Path

from cbl.errors import CblError

# Scene and settings files are a few kilobytes; 1 MiB leaves room and bounds memory and time.
MAX_USER_FILE_BYTES = 1 << 20
# Deeper than any scene or settings file needs (they nest 4 levels), far under Python's limit.
MAX_JSON_DEPTH = 64
ENCODING = "utf-8"


class FileReadError(CblError):
    """A file cbl was asked to read is unusable: missing, not a regular file, too large, not
    UTF-8 or not JSON. The message names the file and, where one is known, the line and column
    (1-based), but not the file's content.

    Attributes:
        path: the file as named.
        reason: what is wrong, without the path.
        line, column: where in the file, 0 when the fault is the file as a whole.
    """

    def __init__(self, path: str | Path, reason: str, line: int = 0, column: int = 0):
        self.path = str(path)
        self.reason = reason
        self.line = line
        self.column = column
        where = f":{line}:{column}" if line > 0 else ""
        super().__init__(f"{self.path}{where}: {reason}")


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Replace ``path`` with ``data`` (text is written as UTF-8) atomically and durably: temp
    file in the same folder, fsync, rename, fsync the folder."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    payload = data.encode(ENCODING) if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file private (0600); give it the mode a plain open() would, or keep
        # the mode of the file it replaces.
        os.chmod(tmp, path.stat().st_mode & 0o7777 if path.exists() else 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    fsync_folder(folder)


def fsync_folder(folder: str | Path) -> None:
    """Make renames and removals in ``folder`` durable (a no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def read_user_bytes(path: str | Path, max_bytes: int = MAX_USER_FILE_BYTES) -> bytes:
    """The bytes of a regular file of at most ``max_bytes``; :class:`FileReadError` otherwise.

    The file is opened non-blocking (a FIFO would block the open) and checked with fstat on the
    open descriptor, so what is checked is what is read."""
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise FileReadError(path, "no such file") from None
    except IsADirectoryError:
        raise FileReadError(path, "is a folder, not a file") from None
    except OSError as exc:
        raise FileReadError(path, f"cannot open: {exc.strerror}") from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise FileReadError(path, "is a folder, not a file")
        if not stat.S_ISREG(st.st_mode):
            raise FileReadError(path, f"is not a regular file (a {_kind(st.st_mode)}); "
                                      "name a file on disk")
        if st.st_size > max_bytes:
            raise FileReadError(path, f"is {st.st_size} bytes, over the limit of {max_bytes}")
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, min(1 << 16, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > max_bytes:  # it grew while being read
                raise FileReadError(path, f"is over the limit of {max_bytes} bytes")
        return b"".join(chunks)
    except OSError as exc:
        raise FileReadError(path, f"cannot read: {exc.strerror}") from None
    finally:
        os.close(fd)


def read_stream_bytes(stream, name: str, max_bytes: int) -> bytes:
    """At most ``max_bytes`` from a binary stream (standard input), read up to one byte past
    the limit; :class:`FileReadError` if there is more or the read fails."""
    try:
        data = stream.read(max_bytes + 1)
    except OSError as exc:
        raise FileReadError(name, f"cannot read: {exc.strerror or exc}") from None
    if len(data) > max_bytes:
        raise FileReadError(name, f"is over the limit of {max_bytes} bytes")
    return data


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISCHR, "character device"), (stat.S_ISBLK, "block device"),
                       (stat.S_ISFIFO, "pipe"), (stat.S_ISSOCK, "socket")):
        if test(mode):
            return name
    return "special file"


def read_user_text(path: str | Path, max_bytes: int = MAX_USER_FILE_BYTES) -> str:
    """A regular file decoded as UTF-8 (a leading BOM is dropped); a byte that is not UTF-8 is a
    :class:`FileReadError` at its line and column."""
    data = read_user_bytes(path, max_bytes)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line, column = _line_col_bytes(data, exc.start)
        raise FileReadError(path, f"not UTF-8 text (byte 0x{data[exc.start]:02x}: {exc.reason})",
                            line, column) from None


def _line_col_bytes(data: bytes, offset: int) -> tuple[int, int]:
    line = data.count(b"\n", 0, offset) + 1
    start = data.rfind(b"\n", 0, offset) + 1
    return line, len(data[start:offset].decode("utf-8", errors="replace")) + 1


def _line_col(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


# A JSON string (escapes included) or one bracket: strings are skipped so brackets inside them
# do not count.
_JSON_TOKENS = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]', re.S)


def json_depth_error(text: str, max_depth: int = MAX_JSON_DEPTH) -> tuple[int, int] | None:
    """(line, column) of the first bracket nested deeper than ``max_depth``, or None."""
    depth = 0
    for m in _JSON_TOKENS.finditer(text):
        ch = m.group()
        if ch in "[{":
            depth += 1
            if depth > max_depth:
                return _line_col(text, m.start())
        elif ch in "]}":
            depth -= 1
    return None


def _refuse_constant(name: str):
    raise ValueError(f"{name} is not a JSON number")


def finite_json(value):
    """``value`` with every non-finite float replaced by None, so that it dumps as JSON (NaN and
    Infinity are not JSON, and :func:`parse_user_json` refuses them)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_json(v) for v in value]
    return value


def parse_user_json(text: str, path: str | Path, max_depth: int = MAX_JSON_DEPTH):
    """Parse JSON text read from ``path``: located errors without the content, a nesting limit,
    and NaN / Infinity refused (they are not JSON)."""
    deep = json_depth_error(text, max_depth)
    if deep is not None:
        raise FileReadError(path, f"nested more than {max_depth} brackets deep", *deep)
    try:
        return json.loads(text, parse_constant=_refuse_constant)
    except json.JSONDecodeError as exc:
        raise FileReadError(path, f"invalid JSON: {exc.msg}", exc.lineno, exc.colno) from None
    except ValueError as exc:  # NaN, Infinity
        raise FileReadError(path, f"invalid JSON: {exc}") from None


def read_user_json(path: str | Path, max_bytes: int = MAX_USER_FILE_BYTES, max_depth: int = MAX_JSON_DEPTH):
    """A regular UTF-8 JSON file parsed (see :func:`read_user_text`, :func:`parse_user_json`)."""
    return parse_user_json(read_user_text(path, max_bytes), path, max_depth)


def describe_value(value) -> str:
    """A value from a user's file named by its JSON type and size, not its content (for
    messages: the file may hold anything)."""
    if isinstance(value, bool):
        return "a boolean"
    if value is None:
        return "null"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return f"a string of {len(value)} character{'s' if len(value) != 1 else ''}"
    if isinstance(value, (list, tuple)):
        return f"an array of {len(value)} item{'s' if len(value) != 1 else ''}"
    if isinstance(value, dict):
        return f"an object of {len(value)} field{'s' if len(value) != 1 else ''}"
    return "a value"


def field_errors(errors: list[dict]) -> list[tuple[str, str]]:
    """(dotted field path, message) for each of pydantic's ``ValidationError.errors()``, naming a
    bad value by its type where the type is what is wrong, never by its content."""
    out = []
    for err in errors:
        loc = ""
        for part in err["loc"]:
            if isinstance(part, str) and part.startswith("function"):
                continue
            loc += f"[{part}]" if isinstance(part, int) else ("." if loc else "") + str(part)
        msg = err["msg"].removeprefix("Value error, ")
        kind = err["type"]
        if kind == "extra_forbidden":
            msg = "unknown field"
        elif "input" in err and (kind.endswith(("_type", "_parsing")) or kind in ("literal_error", "enum")):
            msg += f" (got {describe_value(err['input'])})"
        out.append((loc or "(top level)", msg))
    return out
