"""Deep nesting is a located "nested too deeply" error, never a RecursionError (issue 13)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from cbl.compiler import depth
from cbl.compiler.api import _check_source, check_expr
from cbl.compiler.expand import tree_depth
from cbl.compiler.format import fmt_module
from cbl.compiler.parse import parse
from tests.cli import cbl

PRIM = "phi_p|tau_p(r1)^sigma_p(r1)"


def _sum(n):
    return f"use dexter\nrun {PRIM}([" + " + ".join(["0.1"] * n) + ", 0, 0])"


def _parens(n):
    return f"use dexter\nrun {PRIM}([" + "(" * n + "1" + ")" * n + ", 0, 0])"


def _negs(n):
    return f"use dexter\nrun {PRIM}([" + "-" * n + "1, 0, 0])"


def _nested_refs(n):
    return "use dexter\nrun " + f"{PRIM}(" * n + "[0, 0, 0]" + ")" * n


def _controller_parens(n):
    return "use dexter\nrun " + "(" * n + "pi_gf|(left, right)" + ")" * n


# The sizes the issue reports (496-term sum, 491 brackets or minuses, 165 nested references), x10.
CASES = [(_sum, 4960), (_parens, 4910), (_negs, 4910), (_nested_refs, 1650), (_controller_parens, 4910)]


def _frames() -> int:
    f, n = sys._getframe(), 0
    while f is not None:
        f, n = f.f_back, n + 1
    return n


@pytest.mark.parametrize("make,n", CASES, ids=lambda x: getattr(x, "__name__", str(x)))
def test_ten_times_the_reported_sizes_give_a_located_error(make, n):
    """Each shape at ten times the reported size is one too-deep error on line 2, not an exception."""
    result = _check_source(make(n), "deep.cbl")  # the inner function: no exception may escape it either
    assert [(d.code, d.span.line) for d in result.diagnostics] == [("too-deep", 2)]
    assert f"limit {depth.LIMIT}" in result.diagnostics[0].message
    assert result.diagnostics[0].span.column > 4


@pytest.mark.parametrize("make", [_sum, _parens, _negs, _controller_parens], ids=lambda f: f.__name__)
def test_just_under_the_limit_checks_and_formats_with_stack_to_spare(make):
    """The deepest accepted program of each shape checks and formats in 400 frames of stack."""
    n = next(k for k in range(depth.LIMIT, 0, -1)
             if not any(d.code == "too-deep" for d in _check_source(make(k), "x").diagnostics))
    assert n > depth.LIMIT // 2
    text = make(n)
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(_frames() + 400)
    try:
        result = _check_source(text, "x")
        formatted = fmt_module(parse(text))
    finally:
        sys.setrecursionlimit(old)
    assert result.ok, [d.message for d in result.diagnostics]
    assert formatted.startswith("use dexter")


def test_definitions_nested_through_references_are_measured_after_expansion():
    """Thirty definitions, each inside the next one's reference, exceed the limit at the run."""
    lines = ["use dexter", f"def pi_c0 = {PRIM}([0, 0, 0])"]
    for i in range(1, 30):
        lines.append(f"def pi_c{i} = {PRIM}(" + "-" * 20 + f"[0, 0, 0] + 0 * norm(pi_c{i - 1}))")
    lines.append("run pi_c29")
    result = _check_source("\n".join(lines), "x")
    assert [(d.code, d.span.line) for d in result.diagnostics] == [("too-deep", 32)]


def test_check_expr_never_raises_on_deep_input():
    """--expr input at ten times the reported depth is a too-deep diagnostic."""
    r = check_expr("(" * 4910 + "pi_gf|(left, right)" + ")" * 4910)
    assert [d.code for d in r.diagnostics] == ["too-deep"]


def test_cli_reports_deep_input_with_exit_1(tmp_path):
    """cbl check on a 4,960-term sum exits 1 with a too-deep error and no traceback."""
    f = tmp_path / "deep.cbl"
    f.write_text(_sum(4960), encoding="utf-8")
    p = cbl("check", f)
    assert p.returncode == 1, p.stderr
    assert "error[too-deep]" in p.stdout
    assert "Traceback" not in p.stdout + p.stderr


def test_measuring_shared_expansions_once_gives_the_plain_depth():
    """tree_depth with definitions and bodies looked up by identity equals the plain walk for
    every expanded run step of the shipped programs (whose definitions the memo shares)."""
    files = sorted((Path(__file__).resolve().parents[2] / "programs").glob("*.cbl"))
    steps = [st for f in files for st in (_check_source(f.read_text(encoding="utf-8"), str(f)).steps or [])
             if st.expanded is not None]
    assert len(steps) > 20
    assert all(tree_depth(st.expanded) == tree_depth(st.expanded, _shared=False) for st in steps)
