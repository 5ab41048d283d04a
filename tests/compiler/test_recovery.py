"""Error recovery and input handling: one syntax error hides nothing else (issue 13)."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from lark.exceptions import UnexpectedInput

from cbl.cli.common import MAX_PROGRAM_BYTES
from cbl.compiler.api import check_source, decode_source
from cbl.compiler.depth import LIMIT, split_too_deep
from cbl.compiler.parse import parse_recovering, parser
from cbl.compiler.recover import LEXICAL_MIN_CHARS, lexical_too_deep

from tests.cli import cbl

FOUR = """use dexter
const a = 1 +
run phi_p|tau_p(r1)^sigma_p(r9)([0.5, 0.1, 0.2])
run phi_p|tau_p(r1)^sigma_p(r1)(a)
run pi_gf|(left right)
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1])
"""


def test_syntax_errors_do_not_hide_type_errors():
    """Two syntax errors and two type errors in one file give four diagnostics, one per line."""
    r = check_source(FOUR, "four.cbl")
    assert [(d.span.line, d.code) for d in r.diagnostics] == [
        (2, "syntax"), (3, "unknown-name"), (5, "syntax"), (6, "reference-mismatch")]
    assert not r.ok and r.module is None


def test_a_name_declared_by_a_broken_statement_is_not_reported_unknown():
    """`a` is declared by the broken line 2, so its use on line 4 adds no unknown-name error."""
    r = check_source(FOUR, "four.cbl")
    assert not any("'a'" in d.message for d in r.diagnostics)


def test_four_syntax_errors_are_four_diagnostics_at_their_lines():
    """Four broken statements give four located syntax diagnostics."""
    text = "use dexter\nconst a = 1 +\nconst b = [1, 2\nrun pi_gf|(left, right) <| <| pi_gf|(left, right)\nrun pi_gf|(left right)\n"
    r = check_source(text, "x.cbl")
    assert [d.span.line for d in r.diagnostics] == [2, 3, 4, 5]


def test_bom_is_accepted_and_crlf_keeps_columns():
    """A UTF-8 BOM is dropped; CRLF line ends keep their lines and columns."""
    text, bad = decode_source(b"\xef\xbb\xbfuse dexter\r\nrun phi_p|tau_p(r1)^sigma_f(r1)\r\n", "x.cbl")
    assert bad is None and text.startswith("use dexter\r\n")
    [d] = check_source(text, "x.cbl").diagnostics
    assert (d.span.line, d.span.column, d.code) == (2, 21, "sensor-mismatch")
    assert check_source("\ufeffuse dexter\nrun pi_gf|(left, right)\n").ok


def test_cli_crlf_excerpt_has_no_carriage_return(tmp_path):
    """The echoed source line of a CRLF file carries no '\\r'."""
    p = tmp_path / "crlf.cbl"
    p.write_bytes(b"use dexter\r\nrun phi_p|tau_p(r1)^sigma_f(r1)\r\n")
    r = cbl("check", str(p))
    assert r.returncode == 1
    assert "\r" not in r.stdout
    assert "   2 | run phi_p|tau_p(r1)^sigma_f(r1)\n" in r.stdout


def test_a_long_line_is_echoed_elided_around_the_span(tmp_path):
    """A 2,900-character line is echoed as a short window with '...' and a short caret."""
    p = tmp_path / "long.cbl"
    p.write_text("use dexter\nconst k = [" + ", ".join(["1"] * 966) + ", $]\n", encoding="utf-8")
    assert len(p.read_text().splitlines()[1]) > 2900
    r = cbl("check", str(p))
    assert r.returncode == 1
    lines = r.stdout.splitlines()
    assert max(len(x) for x in lines) < 200
    echo = next(x for x in lines if x.startswith("   2 | "))
    assert echo.startswith("   2 | ...") and echo.endswith("$]")
    assert lines.count(echo) == 1


def test_unreadable_file_does_not_stop_the_others(tmp_path):
    """A missing file is an io error on stderr (exit 2); the files after it are still checked."""
    ok = tmp_path / "ok.cbl"
    ok.write_text("use dexter\nrun pi_gf|(left, right)\n", encoding="utf-8")
    r = cbl("check", str(tmp_path / "missing.cbl"), str(ok))
    assert r.returncode == 2
    assert "error[io]" in r.stderr and f"{ok}: OK" in r.stdout


def test_stdin_directories_and_warnings_as_errors(tmp_path):
    """`-` reads stdin; a directory is checked recursively; --warnings-as-errors turns exit 0 into 1."""
    sub = tmp_path / "a" / "b"
    sub.mkdir(parents=True)
    (sub / "w.cbl").write_text("use dexter\ndef pi_x|T = pi_gf|(left, right)\nrun pi_gf|(left, right)\n",
                               encoding="utf-8")
    (tmp_path / "a" / "ok.cbl").write_text("use dexter\nrun pi_gf|(left, right)\n", encoding="utf-8")
    r = cbl("check", str(tmp_path / "a"))
    assert r.returncode == 0
    assert r.stdout.splitlines()[-2:] == [f"{sub / 'w.cbl'}: OK (1 warning)", f"{tmp_path / 'a' / 'ok.cbl'}: OK"]
    assert cbl("check", "--warnings-as-errors", str(tmp_path / "a")).returncode == 1
    p = cbl("check", "-", input="use dexter\nrun pi_gf|(left right)\n")
    assert p.returncode == 1 and "<stdin>:2:17: error[syntax]" in p.stdout


def test_a_program_over_the_size_limit_is_refused_before_it_is_parsed(tmp_path):
    """A file or standard input over MAX_PROGRAM_BYTES is an io error naming the limit (exit 2),
    and the other files are still checked."""
    line = "const c = [0.1, 0.2, 0.3]\n"
    big = tmp_path / "big.cbl"
    big.write_text("use dexter\n" + line * (MAX_PROGRAM_BYTES // len(line) + 1), encoding="utf-8")
    ok = tmp_path / "ok.cbl"
    ok.write_text("use dexter\nrun pi_gf|(left, right)\n", encoding="utf-8")
    r = cbl("check", str(big), str(ok))
    assert r.returncode == 2
    assert f"over the limit of {MAX_PROGRAM_BYTES}" in r.stderr and f"{ok}: OK" in r.stdout
    r = cbl("check", "-", input=big.read_text(encoding="utf-8"))
    assert r.returncode == 2 and f"over the limit of {MAX_PROGRAM_BYTES} bytes" in r.stderr


def test_json_for_usage_errors_and_dumps():
    """--format json reports a usage error as a diagnostic and carries --dump output."""
    r = cbl("check", "--format", "json")
    assert r.returncode == 2
    assert json.loads(r.stdout)["diagnostics"][0]["code"] == "usage"
    r = cbl("check", "--format", "json", "--dump", "types", "--expr", "pi_gf|(left, right)")
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["dumps"][0]["output"]["node"] == "TypedCall"


def test_explain_prints_the_registered_meaning():
    """--explain CODE prints the code's summary; an unknown code gets a did-you-mean and exit 2."""
    r = cbl("check", "--explain", "too-deep")
    assert r.returncode == 0 and r.stdout.startswith("too-deep: an expression nested deeper")
    r = cbl("check", "--explain", "sensor-mismatc")
    assert r.returncode == 2 and "did you mean 'sensor-mismatch'" in r.stderr


def test_a_statement_wrapped_before_a_keyword_line_is_joined_back():
    """A statement whose continuation line begins with `contact` (also a resource kind) is not
    cut there: the file parses into the same statements as a whole-file parse."""
    text = "use dexter\nsensor sigma_zz(\ncontact) -> Position\nrun pi_gf|(left, right)\n"
    module, diags, _ = parse_recovering(text, "w.cbl")
    assert diags == []
    assert [type(s).__name__ for s in module.statements] == ["Use", "SensorDecl", "RunStep"]
    assert module.statements[2].span.line == 4


@pytest.mark.parametrize("text, line", [
    ("use dexter\nobjective t = " + " + ".join(["phi_p"] * 50_000) + "^sigma_p(pan_tilt)\n", 2),
    ("use dexter\nconst k = " + "[" * 20_000 + "1" + "]" * 20_000 + "\n", 2),
    ("use dexter\nrun pi_gf|(left, right)\ndef pi_c|T = " + " + ".join(["pi_x"] * 20_000) + "\n", 3),
    ("use dexter\nconst k = 1 * " + " * ".join(["-" * 150 + "2"] * 40) + "\n", 2),
])
def test_huge_nesting_is_refused_from_the_text_without_a_parse(text, line, monkeypatch):
    """A statement thousands of levels deep (the fuzzer's large mutants) is one located too-deep
    error found on the text: the parser never sees that statement, only the short ones."""
    real = parser().parse
    seen: list[int] = []
    monkeypatch.setattr(parser(), "parse", lambda chunk, *a, **k: seen.append(len(chunk)) or real(chunk, *a, **k))
    module, diags, _ = parse_recovering(text, "big.cbl")
    assert [(d.code, d.span.line) for d in diags] == [("too-deep", line)]
    assert f"limit {LIMIT}" in diags[0].message
    assert seen and max(seen) < LEXICAL_MIN_CHARS


def _nested(inner):
    sizes = st.integers(1, 130)
    return st.one_of(
        st.lists(inner, min_size=2, max_size=130).map(" + ".join),
        st.lists(inner, min_size=2, max_size=130).map(" * ".join),
        st.tuples(inner, sizes).map(lambda t: "-" * t[1] + t[0]),
        st.tuples(inner, sizes).map(lambda t: "(" * t[1] + t[0] + ")" * t[1]),
        st.lists(inner, min_size=1, max_size=3).map(lambda xs: "[" + ", ".join(xs) + "]"),
        st.tuples(inner, inner).map(lambda t: f"phi_p|tau_p(r1)^sigma_p(r1)({t[0]}) <| pi_gf|(left, right)({t[1]})"),
    )


_EXPRESSIONS = st.recursive(st.sampled_from(["1", "0.5", "x", "pi_gf|(left, right)"]), _nested, max_leaves=40)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_EXPRESSIONS, st.sampled_from(["const k = {}", "run {} until converged timeout 5", "objective o = {} & x"]))
def test_the_text_bound_never_refuses_what_the_tree_accepts(expr, form):
    """Soundness of the lexical bound: whenever it calls a statement too deep, the parse tree's
    measure (cbl.compiler.depth) does too, for mixed sums, products, minuses, brackets and
    references around the limit."""
    text = form.format(expr)
    try:
        tree = parser().parse(text)
    except UnexpectedInput:
        assume(False)
    kept, deep = split_too_deep(tree.children, "t.cbl")
    if lexical_too_deep(text, "t.cbl") is not None:
        assert deep, text
