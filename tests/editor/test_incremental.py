"""Incremental checking gives what a full check gives: random edits (a character, a line, a
statement inserted or deleted) to the shipped programs and to the 2,000-line file, each checked
incrementally and in full, must give the same diagnostics, codes, ranges and messages."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cbl.compiler.api import check_source
from cbl.compiler.incremental import IncrementalChecker
from cbl.compiler.recover import pieces

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted([*ROOT.glob("programs/*.cbl"), *ROOT.glob("schemas/*.cbl"),
                  *ROOT.glob("cbl/experiments/programs/*.cbl")])
LARGE = ROOT / "tests" / "editor" / "data" / "large.cbl"
UNUSED = "def pi_unused|T(x) = phi_p|tau_p(T)^sigma_p(T)([0.4, 0.1, 0.2])\n"
CHARS = "abcdefgprstu_0123456789 ()[]{}|^<,.=#-\n"


def _same(incremental, full) -> None:
    """The two results agree on everything the editor shows or asks about."""
    assert incremental.diagnostics == full.diagnostics
    assert [d.labels for d in incremental.diagnostics] == [d.labels for d in full.diagnostics]
    assert (incremental.module is None) == (full.module is None)
    if full.module is not None:
        assert incremental.module.statements == full.module.statements
        assert [s.span for s in incremental.module.statements] == [s.span for s in full.module.statements]
        assert [s.source.span for s in incremental.steps] == [s.source.span for s in full.steps]
        assert [s.controller for s in incremental.steps] == [s.controller for s in full.steps]
        assert list(incremental.objectives) == list(full.objectives)
        assert incremental.constants == full.constants
        assert list(incremental.classes) == list(full.classes)


@st.composite
def edits(draw, text: str, most: int = 4):
    """Up to ``most`` edits: (kind, where in the text from 0 to 1, a character)."""
    out = []
    for _ in range(draw(st.integers(1, most))):
        kind = draw(st.sampled_from(["insert-char", "delete-char", "change-digit", "insert-line",
                                     "delete-line", "copy-statement", "delete-statement", "add-warning"]))
        where = draw(st.floats(0, 1))
        char = draw(st.sampled_from(CHARS))
        out.append((kind, where, char))
    return out


def _apply(text: str, edit) -> str:
    kind, where, char = edit
    if kind in ("insert-char", "delete-char"):
        i = int(where * len(text))
        return text[:i] + char + text[i:] if kind == "insert-char" else text[:i] + text[i + 1:]
    if kind == "change-digit":  # keeps the text parsing, so the incremental path is taken
        digits = [i for i, c in enumerate(text) if c.isdigit()]
        if not digits:
            return text
        i = digits[int(where * len(digits)) % len(digits)]
        return text[:i] + str((int(text[i]) + 1) % 10) + text[i + 1:]
    if kind in ("insert-line", "delete-line"):
        lines = text.split("\n")
        i = min(int(where * len(lines)), len(lines) - 1)
        if kind == "insert-line":
            return "\n".join(lines[:i] + [lines[(i * 7) % len(lines)]] + lines[i:])
        return "\n".join(lines[:i] + lines[i + 1:])
    parts = pieces(text)
    if not parts:
        return text
    offset, _, chunk = parts[min(int(where * len(parts)), len(parts) - 1)]
    if kind == "add-warning":  # a definition whose parameter is unused: a warning that moves
        return text[:offset] + UNUSED + text[offset:]
    if kind == "copy-statement":
        return text[:offset] + chunk + text[offset:]
    return text[:offset] + text[offset + len(chunk):]


def _run_edits(path: Path, text: str, steps, every: bool = True) -> None:
    """Check ``text`` and each edited version incrementally; compare with a full check after
    every edit (or, for the large file, whose full check is slow, after the last)."""
    checker = IncrementalChecker(str(path))
    first = checker.check(text)
    if every:
        _same(first, check_source(text, str(path)))
    for k, edit in enumerate(steps):
        text = _apply(text, edit)
        result = checker.check(text)
        if every or k == len(steps) - 1:
            _same(result, check_source(text, str(path)))


@pytest.mark.slow
@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
@settings(max_examples=5, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_incremental_matches_full_check_on_shipped_programs(path, data):
    """After random edits to a shipped program, the incremental check equals the full check."""
    text = path.read_text(encoding="utf-8")
    _run_edits(path, text, data.draw(edits(text)))


@pytest.mark.slow
@settings(max_examples=2, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_incremental_matches_full_check_on_the_large_file(data):
    """After random edits to the 2,000-line file, the incremental check equals the full check."""
    text = LARGE.read_text(encoding="utf-8")
    _run_edits(LARGE, text, data.draw(edits(text, most=2)), every=False)


@pytest.mark.slow
def test_a_one_character_edit_reuses_every_other_statement():
    """Changing one digit of a constant re-checks that constant and its users only."""
    text = LARGE.read_text(encoding="utf-8")
    checker = IncrementalChecker(str(LARGE))
    checker.check(text)
    edited = text.replace("0.40,", "0.41,", 1)
    result = checker.check(edited)  # that it equals the full check, the random edits test
    assert result.ok and len(result.steps) == text.count("\nrun ")
    stats = checker.stats
    assert stats["full"] == 0
    # p0 is used by objective near1 and one run step; the rest is reused where it stands
    assert stats["reused"] >= stats["statements"] - 8, stats


PROGRAM = """use dexter
def pi_m|T(x) = phi_p|tau_p(T)^sigma_p(T)(x)
const goal = [0.4, 0.1, 0.2]
objective near = phi_p^sigma_p(r1)(goal)
run pi_m|r1(goal) until near timeout 2
run pi_m|r2(goal) timeout 2
run phi_p|tau_p(r1)^sigma_p(r1)(goal) timeout 2
"""


def test_editing_a_definition_rechecks_its_users():
    """A definition changed to one that fails at its calls: both calls report it, as in full."""
    checker = IncrementalChecker("<input>")
    assert checker.check(PROGRAM).ok
    broken = PROGRAM.replace("^sigma_p(T)(x)", "^sigma_f(T)(x)")
    incremental, full = checker.check(broken), check_source(broken)
    _same(incremental, full)
    assert not full.ok
    fixed = checker.check(PROGRAM)
    _same(fixed, check_source(PROGRAM))
    assert fixed.ok


def test_statements_below_an_inserted_line_keep_their_diagnostics_moved():
    """Warnings of statements that move down a line (one kept, one found again) move with them."""
    text = "use dexter\n" + UNUSED + "run phi_p|tau_p(r1)^sigma_p(r2)([0.4, 0.1, 0.2]) timeout 2\n"
    checker = IncrementalChecker("<input>")
    first = checker.check(text)
    assert [d.code for d in first.diagnostics] == ["unused-param", "resource-mismatch"]
    moved = "use dexter\n# a comment\n" + text.removeprefix("use dexter\n")
    again = checker.check(moved)
    _same(again, check_source(moved))
    assert [d.span.line for d in again.diagnostics] == [d.span.line + 1 for d in first.diagnostics]
    assert checker.stats["full"] == 0
