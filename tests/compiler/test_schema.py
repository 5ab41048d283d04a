"""The schema declaration: parsing, `cbl fmt` round trips (ASCII, Unicode, LaTeX), located syntax
errors, the shipped schemas, and what the check hands on (TypedSchema)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from cbl.compiler import ast
from cbl.compiler.api import check_file, check_source
from cbl.compiler.format import ASCII, UNICODE, fmt_latex_statement, fmt_module
from cbl.compiler.parse import ParseFailed, parse

ROOT = Path(__file__).resolve().parents[2]
SCHEMAS = sorted((ROOT / "schemas").glob("*.cbl"))
GOLDEN = Path(__file__).parent / "golden" / "schemas.cbl"
FILES = SCHEMAS + [GOLDEN]

MESSY = """use dexter
class track = phi_p|tau_p(C*)^sigma_p(C*)(_)
class reach = phi_p|tau_p(A*)^sigma_p(A*)(_) <| phi_p|tau_p(A*)^sigma_p(A*)(_)
schema   S {   # the head
  classes track,reach   # bit order
  # between entries

  policy 00->track ,01 -> reach absorbing 11
  track<-pi_t|pan_tilt(sigma_cent2(cam_l))   # tracking
  reach <- r: pi_rmaj2|(r1,r23)(theta) <| pi_pmaj|({r1,r23})(kappa)  # the reach
     with theta in [0,pi/2],   # orientation
          kappa ∈ [0, 1]
  # before the brace
}   # after the brace
"""


def _comments(text: str) -> list[str]:
    return re.findall(r"#[^\n]*", text)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
@pytest.mark.parametrize("style", [ASCII, UNICODE])
def test_format_of_a_schema_file_parses_to_the_same_tree_and_is_idempotent(path, style):
    """parse(fmt(x)) == x for every schema file in ASCII and Unicode, and formatting twice changes nothing."""
    module = parse(path.read_text(encoding="utf-8"), path.name)
    once = fmt_module(module, style)
    assert parse(once, path.name) == module
    assert fmt_module(parse(once, path.name), style) == once
    assert _comments(once) == _comments(module.source)


def test_format_keeps_every_comment_of_a_messy_schema_in_order():
    """Comments on the head, between entries, inside a wrapped entry and after the brace all survive."""
    once = fmt_module(parse(MESSY))
    assert _comments(once) == _comments(MESSY)
    assert "    policy 00 -> track, 01 -> reach\n    absorbing 11\n" in once
    assert "schema S {  # the head\n" in once and once.rstrip().endswith("}  # after the brace")
    assert parse(once) == parse(MESSY) and fmt_module(parse(once)) == once


def test_unicode_spelling_of_a_schema_uses_the_thesis_arrows():
    """--unicode writes → ← ∈ and Greek names, and reads back to the same tree."""
    m = parse(MESSY)
    text = fmt_module(m, UNICODE)
    assert "00 → track" in text and "reach ← r: π_rmaj2" in text and "θ ∈ [0, pi / 2]" in text
    assert parse(text) == m


def test_latex_prints_the_schema_in_the_thesis_notation():
    """--latex prints the tuple, the bit vector of eq. 7.21, pi' of eq. 7.22 and g^-1 members."""
    m = parse((ROOT / "schemas" / "localize_reach_grasp.cbl").read_text(encoding="utf-8"))
    lrg = next(s for s in m.statements if isinstance(s, ast.SchemaDecl) and s.name == "S_lrg")
    text = fmt_latex_statement(lrg)
    assert text.splitlines()[0] == r"\mathcal{S}_{lrg} = \langle S', A', \pi', T' \rangle"
    assert r"b'(s') = p'(R_{grasp}) p'(R_{reach}) p'(R_{track})" in text
    assert r"\pi'(001) = R_{reach}" in text and r"\text{absorbing: } 111" in text
    assert r"\in g^{-1}(R_{reach}), \quad \theta \in [0, \pi / 2], \kappa \in [0, 1]" in text


@pytest.mark.parametrize("text, line, column, fragment", [
    ("schema S {\n  classes a b\n  policy 0 -> a\n}\n", 3, 3, "'<-'"),
    ("schema S { reach <- pi_sgx|(r1, r23) with theta [0, 1] }\n", 1, 49, "'in'"),
    ("schema S { policy 00 => a }\n", 1, 22, "unexpected"),
    ("schema S { classes a\n", 1, 10, "never closed"),
])
def test_syntax_errors_in_a_schema_are_located_diagnostics(text, line, column, fragment):
    """A broken schema gives a syntax diagnostic at the offending token, never a Lark exception."""
    with pytest.raises(ParseFailed) as info:
        parse(text, "s.cbl")
    d = info.value.diagnostics[0]
    assert d.code in ("syntax", "unbalanced") and (d.span.line, d.span.column) == (line, column)
    assert fragment in d.message
    assert not check_source(text, "s.cbl").ok


def test_schema_words_stay_names_outside_a_schema():
    """`policy`, `context`, `classes` are keywords only inside the braces."""
    result = check_source("const policy = 2\nconst context = 1\nconst classes = 3\n")
    assert result.ok, result.diagnostics


@pytest.mark.parametrize("path", SCHEMAS, ids=lambda p: p.name)
def test_shipped_schema_files_check_clean(path):
    """Every file in schemas/ checks without a diagnostic."""
    result = check_file(path)
    assert result.diagnostics == []


def test_shipped_schemas_reach_the_typed_record():
    """S_lrg and S_lrght check into TypedSchema records with the thesis's policies (eq. 7.22, 7.23)."""
    result = check_file(ROOT / "schemas" / "localize_reach_grasp.cbl")
    lrg, lrght = result.schemas["S_lrg"], result.schemas["S_lrght"]
    assert lrg.classes == ("track", "reach", "grasp") and lrg.chain == ("000", "001", "011", "111")
    assert lrght.policy == {"00000": "track", "00001": "reach", "00011": "grasp", "00111": "hold",
                            "01111": "transport"}
    assert lrght.absorbing == ("11111",)
    (reach,) = lrg.instantiations["reach"]
    assert [(p.name, p.low, p.high) for p in reach.parameters] == [("theta", 0.0, pytest.approx(1.5707963)),
                                                                   ("kappa", 0.0, 1.0)]
    (grasp,) = lrg.instantiations["grasp"]
    assert grasp.key == "close_slide" and len(grasp.steps) == 2 and grasp.steps[1].startswith("pi_sgx|(r1, r2, r3)")


def test_the_section_6_6_1_example_has_sixteen_policy_instantiations():
    """4 reach x 4 grasp instantiations (and one localize): 16 instantiations of the abstract policy."""
    result = check_file(ROOT / "schemas" / "localize_reach_grasp_6_6_1.cbl")
    s = result.schemas["S_lrg_example"]
    counts = [len(s.instantiations[s.policy[state]]) for state in s.chain[:-1]]
    assert counts == [1, 4, 4]
    assert counts[0] * counts[1] * counts[2] == 16


def test_a_schema_with_errors_gives_no_typed_record():
    """The check hands on a schema without errors, and none for the same schema with one error."""
    assert "S" in check_source(MESSY).schemas
    broken = check_source(MESSY.replace("track<-pi_t|pan_tilt(sigma_cent2(cam_l))", "track<-pi_sgx|(r1, r23)"))
    assert [d.code for d in broken.errors] == ["schema-instance"] and broken.schemas == {}


def test_cbl_check_on_the_schemas_folder_exits_zero():
    """`cbl check schemas/*.cbl` prints OK for each file and exits 0."""
    proc = subprocess.run([sys.executable, "-m", "cbl", "check", *map(str, SCHEMAS)], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count(": OK") == len(SCHEMAS)


def test_cbl_check_reports_an_instantiation_in_the_wrong_class_with_both_sides():
    """The eq. 6.17 error names the class it is in and the class it is listed under, and exits 1."""
    proc = subprocess.run([sys.executable, "-m", "cbl", "check", str(GOLDEN)], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)
    assert proc.returncode == 1
    assert "schemas.cbl:17:14: error[schema-instance]: pi_gf|(r1, r23) is in class hold, but is listed as an " \
           "instantiation of reach" in proc.stdout
