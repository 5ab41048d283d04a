"""cbl.fileio: atomic, durable writes and the guarded reader for files users name."""

from __future__ import annotations

import os

import pytest

from cbl import fileio
from cbl.fileio import FileReadError, read_user_json, read_user_text, write_atomic


def test_write_atomic_fsyncs_the_file_before_the_rename_and_the_folder_after(tmp_path, monkeypatch):
    """write_atomic fsyncs the temporary file, renames it into place, then fsyncs the folder."""
    events = []
    real_fsync, real_replace = os.fsync, os.replace
    monkeypatch.setattr(fileio.os, "fsync", lambda fd: (events.append(("fsync", os.path.isdir(f"/proc/self/fd/{fd}"))), real_fsync(fd)))
    monkeypatch.setattr(fileio.os, "replace", lambda a, b: (events.append(("replace", None)), real_replace(a, b)))
    target = tmp_path / "result.json"
    target.write_text("old")
    write_atomic(target, "new\n")
    assert target.read_text() == "new\n"
    assert events == [("fsync", False), ("replace", None), ("fsync", True)]
    assert [p.name for p in tmp_path.iterdir()] == ["result.json"]


def test_write_atomic_leaves_the_old_file_when_writing_fails(tmp_path, monkeypatch):
    """A failure while writing keeps the old content and leaves no temporary file behind."""
    target = tmp_path / "a.json"
    target.write_text("old")

    def boom(fd):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(fileio.os, "fsync", boom)
    with pytest.raises(OSError):
        write_atomic(target, "new")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["a.json"]


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null", "/dev/stdin"])
def test_devices_are_refused_before_reading(path):
    """A device (endless, empty or blocking) is refused as not a regular file, at once."""
    if not os.path.exists(path):
        pytest.skip(f"{path} does not exist here")
    with pytest.raises(FileReadError, match="not a regular file|is a folder"):
        read_user_text(path)


def test_a_fifo_is_refused_without_blocking(tmp_path):
    """A named pipe with no writer is refused instead of blocking the open."""
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    with pytest.raises(FileReadError, match=r"not a regular file \(a pipe\)"):
        read_user_text(fifo)


def test_size_limit_and_folders(tmp_path):
    """A file over the size limit and a folder are refused with the reason."""
    big = tmp_path / "big.json"
    big.write_bytes(b" " * 2048)
    with pytest.raises(FileReadError, match="2048 bytes, over the limit of 1024"):
        read_user_text(big, max_bytes=1024)
    with pytest.raises(FileReadError, match="is a folder"):
        read_user_text(tmp_path)


def test_non_utf8_is_located_and_a_bom_is_accepted(tmp_path):
    """A byte that is not UTF-8 is reported at its line and column; a UTF-8 BOM is dropped."""
    f = tmp_path / "s.json"
    f.write_bytes(b'{\n  "description": "caf\xe9"\n}\n')
    with pytest.raises(FileReadError) as info:
        read_user_text(f)
    assert (info.value.line, info.value.column) == (2, 22) and "not UTF-8" in info.value.reason
    f.write_bytes(b'\xef\xbb\xbf{"a": 1}')
    assert read_user_json(f) == {"a": 1}


def test_deep_nesting_is_a_located_error_not_a_recursion_error(tmp_path):
    """A file nested 100,000 brackets deep is refused at the first bracket over the limit."""
    f = tmp_path / "deep.json"
    f.write_text('{"a": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(FileReadError) as info:
        read_user_json(f)
    assert "nested more than 64" in info.value.reason and info.value.line == 1
    # brackets inside strings do not count
    f.write_text('{"a": "' + "[" * 1000 + '"}')
    assert read_user_json(f) == {"a": "[" * 1000}


def test_errors_never_echo_the_files_content(tmp_path):
    """A file that is not JSON (a password line, a token) is reported without its content."""
    f = tmp_path / "passwd"
    f.write_text("root:x:0:0:root:/root:/bin/bash\nghp_SECRETTOKEN123\n")
    with pytest.raises(FileReadError) as info:
        read_user_json(f)
    message = str(info.value)
    assert "root:x" not in message and "SECRET" not in message
    assert message.startswith(f"{f}:1:1: invalid JSON")


def test_nan_is_not_json(tmp_path):
    """NaN and Infinity, which Python's json accepts, are refused."""
    f = tmp_path / "n.json"
    f.write_text('{"gain": NaN}')
    with pytest.raises(FileReadError, match="NaN is not a JSON number"):
        read_user_json(f)
