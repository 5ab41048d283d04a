"""`cbl fmt` keeps every comment, wraps at its stated width, and writes safely."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cbl.cli.common import read_text
from cbl.compiler import ast, layout
from cbl.compiler.format import ASCII, UNICODE, fmt, fmt_module
from cbl.compiler.parse import parse
from cbl.errors import UsageError
from tests.cli import cbl
from tests.compiler.strategies import top_level

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted(p for d in ("programs", "schemas", "cbl/vocab") for p in (ROOT / d).rglob("*.cbl"))
SETTINGS = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def comments(text: str) -> list[str]:
    """The comment texts of a file, in order (strings and class patterns hold none)."""
    return [body for _, _, body in layout.lex(text, 0, len(text))[1]]


def boundaries(text: str) -> list[int]:
    """Offsets after each token where a comment may go: everywhere but between a class's '='
    and its pattern (the pattern is the rest of that line)."""
    module = parse(text)
    before_pattern = {st.pattern_span.start for st in module.statements if isinstance(st, ast.ClassDecl)}
    out = []
    for st in module.statements:
        atomic = (st.pattern_span.start, st.pattern_span.end) if isinstance(st, ast.ClassDecl) else None
        toks, _ = layout.lex(text, st.span.start, st.span.end, atomic)
        for a, b in zip(toks, toks[1:] + [None]):
            if b is None or b.start not in before_pattern:
                out.append(a.end)
    return out


def with_comments(text: str, picks: list[int]) -> str:
    """``text`` with a comment ``# cN`` inserted after the chosen token boundaries."""
    spots = boundaries(text)
    chosen = sorted({spots[p % len(spots)] for p in picks})
    out, last = [], 0
    for n, pos in enumerate(chosen):
        out += [text[last:pos], f"  # c{n} (after {text[max(0, pos - 6):pos]!r})\n"]
        last = pos
    return "".join(out) + text[last:]


def assert_formats_safely(text: str, style: str = ASCII) -> str:
    once = fmt_module(parse(text), style)
    assert comments(once) == comments(text), once
    assert parse(once).statements == parse(text).statements, once
    assert fmt_module(parse(once), style) == once
    return once


def test_every_comment_of_a_multi_line_statement_survives():
    """The issue's case: comments inside a split vector, def and run are all kept, in order, and
    the trailing one loses its old deep indent."""
    text = ("use dexter\n"
            "def pi_two|G(x) = phi_p|tau_p(G)^sigma_p(G)(x)   # a reach\n"
            "    <| pi_open|right_hand      # keep the hand open\n"
            "objective up = phi_p^sigma_p(r1)(  # where\n"
            "    [0.5, -0.2,   # x, y\n"
            "     1.0])        # z\n"
            "run pi_two|(r1)(  # target\n"
            "      [0.5,  # x\n"
            "       -0.2,  # y\n"
            "       # the height\n"
            "       1.0])\n"
            "                     until up timeout 5  # limit\n")
    assert text.count("#") == 10
    once = assert_formats_safely(text)
    assert once.count("#") == 10
    assert "                     " not in once
    assert "    # the height\n" in once


@pytest.mark.slow
@SETTINGS
@given(st.sampled_from(SHIPPED), st.lists(st.integers(0, 10**6), min_size=1, max_size=12))
def test_comments_at_random_boundaries_of_shipped_files_survive(path, picks):
    """Comments inserted at random token boundaries of the shipped files all survive formatting,
    in order; the result parses to the same statements and formats to itself."""
    text = with_comments(path.read_text(encoding="utf-8"), picks)
    assert_formats_safely(text)


@SETTINGS
@given(st.lists(top_level(), min_size=1, max_size=3), st.lists(st.integers(0, 10**6), min_size=1, max_size=10),
       st.sampled_from([ASCII, UNICODE]))
@pytest.mark.slow
def test_comments_at_random_boundaries_of_generated_programs_survive(trees, picks, style):
    """The same for generated controllers (in both spellings): comments survive, round trip holds,
    formatting is idempotent."""
    text = "".join(f"run {fmt(t, style)}\n" for t in trees)
    assert_formats_safely(with_comments(text, picks), style)


@pytest.mark.slow
@SETTINGS
@given(st.lists(top_level(), min_size=1, max_size=2))
def test_long_statements_wrap_at_the_stated_width(trees):
    """Lines are at most WIDTH columns unless they hold a long unbreakable run of tokens, and
    continuation lines are indented by exactly INDENT."""
    text = "".join(f"run {fmt(t)} until converged timeout 5\n" for t in trees)
    once = assert_formats_safely(text)
    for line in once.splitlines():
        assert len(line) <= layout.WIDTH or max(len(w) for w in line.split()) > 30, line
        assert line.startswith(("run ", " " * layout.INDENT)) and not line.startswith(" " * (layout.INDENT + 1))


def test_shipped_files_fit_the_width():
    """Every line of the shipped programs, schemas and vocabulary is at most WIDTH columns after
    formatting, not counting comments (kept as written) and class patterns (a pattern is one
    line by the grammar)."""
    for path in SHIPPED:
        for line in fmt_module(parse(path.read_text(encoding="utf-8"))).splitlines():
            code = line.split("  #")[0] if not line.lstrip().startswith("#") else ""
            assert len(code) <= layout.WIDTH or line.startswith("class "), (path, line)


def test_unicode_maps_only_whole_tokens():
    """--unicode writes κ_f and π_gθ, but a name that merely contains 'theta' stays as written."""
    text = "use dexter\nconst epitheta = 2\nconst kappa_x = theta\nrun pi_gtheta|(r1, r23)(epitheta)\n"
    once = fmt_module(parse(text), UNICODE)
    assert "epitheta" in once and "epiθ" not in once
    assert "κ_x = θ" in once and "π_gθ|(r1, r23)" in once
    assert parse(once).statements == parse(text).statements


def test_fmt_diff_prints_a_unified_diff_and_writes_nothing(tmp_path):
    """--diff prints ---/+++/@@ hunks, exits 1 when the file would change and 0 when it would not."""
    p = tmp_path / "a.cbl"
    p.write_text("use dexter\nrun   pi_sgx|(r1,r23)\n", encoding="utf-8")
    r = cbl("fmt", "--diff", str(p))
    assert r.returncode == 1
    assert f"--- {p}" in r.stdout and "@@" in r.stdout
    assert "-run   pi_sgx|(r1,r23)" in r.stdout and "+run pi_sgx|(r1, r23)" in r.stdout
    assert p.read_text() == "use dexter\nrun   pi_sgx|(r1,r23)\n"
    p.write_text("use dexter\nrun pi_sgx|(r1, r23)\n", encoding="utf-8")
    r = cbl("fmt", "--diff", str(p))
    assert r.returncode == 0 and r.stdout == ""


def test_fmt_writes_through_a_symlink(tmp_path):
    """Formatting a symbolic link rewrites its target and keeps the link."""
    target = tmp_path / "real.cbl"
    target.write_text("use dexter\nrun   pi_sgx|(r1,r23)\n", encoding="utf-8")
    link = tmp_path / "link.cbl"
    link.symlink_to(target)
    assert cbl("fmt", str(link)).returncode == 0
    assert link.is_symlink()
    assert target.read_text() == "use dexter\nrun pi_sgx|(r1, r23)\n"


def test_one_bad_file_does_not_stop_the_others(tmp_path):
    """`cbl fmt ok1 latin1 ok2` formats both good files, reports the Latin-1 one with its line and
    column, and exits 1."""
    ok1, bad, ok2 = tmp_path / "ok1.cbl", tmp_path / "latin1.cbl", tmp_path / "ok2.cbl"
    for p in (ok1, ok2):
        p.write_text("use dexter\nrun   pi_gf|(r1,r23)\n", encoding="utf-8")
    bad.write_bytes("use dexter\n# caf\u00e9\nrun pi_gf|(r1, r23)\n".encode("latin-1"))
    r = cbl("fmt", str(ok1), str(bad), str(tmp_path / "missing.cbl"), str(ok2))
    assert r.returncode == 1
    assert f"{bad}:2:6: error[encoding]: the file is not UTF-8 text (byte 0xe9)" in r.stdout
    assert "missing.cbl: error: no such file" in r.stdout
    assert ok1.read_text() == ok2.read_text() == "use dexter\nrun pi_gf|(r1, r23)\n"
    assert "Traceback" not in r.stdout + r.stderr


def test_fmt_latex_keeps_definition_names_and_prints_classes(tmp_path):
    """--latex prints each definition with its name and parameters, and a schema file's classes."""
    p = tmp_path / "d.cbl"
    p.write_text("use dexter\ndef pi_x|G(kappa) = phi_p|tau_p(G)^sigma_p(G)(kappa * sigma_p(G))\n"
                 "run pi_x|(r1)(0.5)\n", encoding="utf-8")
    lines = cbl("fmt", "--latex", str(p)).stdout.splitlines()
    assert lines[0].startswith(r"\pi_x|_{\gamma_{G}}(\kappa) = \phi_p|")
    assert lines[1].startswith(r"\pi_x|_{\gamma_{r1}}")
    r = cbl("fmt", "--latex", "schemas/localize_reach_grasp.cbl")
    assert r.returncode == 0
    classes = [line for line in r.stdout.splitlines() if line.startswith(r"\mathrm{class}")]
    assert len(classes) == 6
    assert classes[-2] == r"\mathrm{class}\ \mathit{hold} = \texttt{pi\_gf\textbar{}A*}"


def test_comments_between_schema_and_its_brace_are_kept():
    """Comments after ``schema`` and after the schema's name (found by the random-boundary test)
    survive formatting, follow the brace, and format to themselves."""
    text = (ROOT / "schemas" / "localize_reach_grasp.cbl").read_text(encoding="utf-8")
    text = text.replace("schema S_lrg {", "schema  # after the keyword\nS_lrg  # after the name\n{", 1)
    once = assert_formats_safely(text)
    assert "schema S_lrg {  # after the keyword\n    # after the name\n" in once


def test_fmt_keeps_crlf_line_ends_and_a_byte_order_mark(tmp_path):
    """A CRLF file is formatted with CRLF on every line (and is canonical afterwards); a file with
    a byte-order mark keeps it; an LF file stays LF."""
    crlf = tmp_path / "crlf.cbl"
    crlf.write_bytes(b"use dexter\r\n# a comment\r\nrun   pi_gf|(r1,r23)  # c\r\n")
    assert cbl("fmt", crlf).returncode == 0
    assert crlf.read_bytes() == b"use dexter\r\n# a comment\r\nrun pi_gf|(r1, r23)  # c\r\n"
    assert cbl("fmt", "--check", crlf).returncode == 0
    bom = tmp_path / "bom.cbl"
    bom.write_bytes(b"\xef\xbb\xbfuse dexter\nrun   pi_gf|(r1,r23)\n")
    assert cbl("fmt", bom).returncode == 0
    assert bom.read_bytes() == b"\xef\xbb\xbfuse dexter\nrun pi_gf|(r1, r23)\n"
    lf = tmp_path / "lf.cbl"
    lf.write_bytes(b"use dexter\nrun   pi_gf|(r1,r23)\n")
    assert cbl("fmt", lf).returncode == 0 and b"\r" not in lf.read_bytes()


def test_run_reads_a_program_as_check_does(tmp_path):
    """cbl.cli.common.read_text (cbl run, cbl graph) keeps CRLF as written and drops a byte-order
    mark, as check does; a non-UTF-8 program is a usage error with its line and column."""
    p = tmp_path / "p.cbl"
    p.write_bytes(b"\xef\xbb\xbfuse dexter\r\nrun pi_gf|(r1, r23)\r\n")
    assert read_text(str(p)) == "use dexter\r\nrun pi_gf|(r1, r23)\r\n"
    p.write_bytes(b"use dexter\n# caf\xe9\n")
    with pytest.raises(UsageError, match=r"p.cbl:2:6: the file is not UTF-8 text \(byte 0xe9\)"):
        read_text(str(p))
