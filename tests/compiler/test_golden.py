"""Golden .cbl cases: the expected diagnostics are written next to the lines that cause them
(mypy's ``# E:`` style): ``# E: CODE text`` for an error, ``# W: CODE text`` for a warning, where
``text`` must occur in the message. Regenerate with ``CBL_UPDATE_GOLDEN=1 pytest tests/compiler``.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from cbl.compiler.api import check_source

GOLDEN = Path(__file__).parent / "golden"
_EXPECT = re.compile(r"#\s*([EW]):\s*(\S+)\s*(.*)$")


def _expected(text: str) -> list[tuple[int, str, str, str]]:
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        m = _EXPECT.search(line)
        if m:
            out.append((n, {"E": "error", "W": "warning"}[m.group(1)], m.group(2), m.group(3).strip()))
    return out


def _update(path: Path, text: str, diagnostics) -> None:
    lines = [re.sub(r"\s*#\s*[EW]:.*$", "", line) for line in text.splitlines()]
    for d in diagnostics:
        i = d.span.line - 1
        tag = "E" if d.is_error else "W"
        lines[i] += f"  # {tag}: {d.code} {d.message}"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


@pytest.mark.parametrize("path", sorted(GOLDEN.glob("*.cbl")), ids=lambda p: p.name)
def test_golden(path: Path):
    """Each golden file yields exactly the diagnostics annotated on its lines."""
    text = path.read_text(encoding="utf-8")
    result = check_source(text, str(path))  # the path: a use "file" is relative to its folder
    own = [d for d in result.diagnostics if d.span.file == str(path)]  # not a used file's own
    if os.environ.get("CBL_UPDATE_GOLDEN"):
        _update(path, text, own)
        pytest.skip("golden file updated")
    got = [(d.span.line, d.severity, d.code, d.message) for d in own]
    expected = _expected(text)
    assert sorted((l, s, c) for l, s, c, _ in got) == sorted((l, s, c) for l, s, c, _ in expected), \
        "\n".join(f"{l}: {s}[{c}] {m}" for l, s, c, m in got)
    for line, severity, code, fragment in expected:
        messages = [m for l, s, c, m in got if (l, s, c) == (line, severity, code)]
        assert any(fragment in m for m in messages), f"line {line}: {fragment!r} not in {messages}"
