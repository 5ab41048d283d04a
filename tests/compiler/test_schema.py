"""The schema declaration: parsing, `cbl fmt` round trips (ASCII, Unicode, LaTeX), located syntax
errors, the shipped schemas, and what the check hands on (TypedSchema)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cbl.compiler import ast
from cbl.compiler.api import check_file, check_source
from cbl.compiler.format import ASCII, UNICODE, fmt, fmt_latex_statement, fmt_module
from cbl.compiler.parse import ParseFailed, parse
from tests.cli import cbl
from tests.compiler.strategies import expressions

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
    proc = cbl("check", *SCHEMAS)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count(": OK") == len(SCHEMAS)


@pytest.mark.slow
def test_cbl_check_reports_an_instantiation_in_the_wrong_class_with_both_sides():
    """The eq. 6.17 error names the class it is in and the class it is listed under, and exits 1."""
    proc = cbl("check", GOLDEN)
    assert proc.returncode == 1
    assert "schemas.cbl:17:14: error[schema-instance]: pi_gf|(r1, r23) is in class hold, but is listed as an " \
           "instantiation of reach" in proc.stdout


# ---- generated schemas ---------------------------------------------------------------------------


_NAMES = st.sampled_from(["track", "reach", "grasp", "hold", "transport", "r_x", "c2"])
_BITS = st.text("01", min_size=1, max_size=5)
_NUM = st.floats(0, 10, allow_nan=False).map(lambda v: ast.Number(v))


def _step():
    until = st.one_of(st.none(), st.just(ast.Name("converged")), st.sampled_from(["tracked", "grasped"]).map(ast.Name))
    return st.builds(lambda c, u, t: ast.RunStep(c, u, t), expressions(6), until,
                     st.one_of(st.none(), st.floats(0.5, 30).map(lambda v: round(v, 2))))


_ENTRY = st.one_of(
    st.lists(_NAMES, min_size=1, max_size=4).map(lambda ns: ast.SchemaClasses(tuple(ast.SchemaName(n) for n in ns))),
    st.lists(st.tuples(_BITS, _NAMES), min_size=1, max_size=3).map(
        lambda rs: ast.SchemaPolicy(tuple(ast.PolicyRule(ast.BitState(b), ast.SchemaName(n)) for b, n in rs))),
    st.lists(_BITS, min_size=1, max_size=2).map(lambda bs: ast.SchemaAbsorbing(tuple(ast.BitState(b) for b in bs))),
    _BITS.map(lambda b: ast.SchemaStart(ast.BitState(b))),
    st.builds(lambda n, s, k: ast.SchemaContext((ast.ContextFeatureDecl(n, ast.Transform("sigma_cent3", (
        ast.ResourceName("cam_l"), ast.ResourceName("cam_r"))), k),)), st.sampled_from(["centroid", "axis"]),
        st.none(), st.one_of(st.none(), st.floats(0.01, 5).map(lambda v: round(v, 3)))),
    st.builds(lambda n, e: ast.SchemaGraded(ast.SchemaName(n), e), _NAMES, st.floats(1e-4, 1).map(lambda v: round(v, 5))),
    st.builds(lambda n, label, steps, ps: ast.SchemaInstance(ast.SchemaName(n), label, tuple(steps), tuple(
        ast.ParamRangeDecl(p, lo, hi) for p, lo, hi in ps)), _NAMES, st.one_of(st.none(), st.sampled_from(["m", "slide"])),
        st.lists(_step(), min_size=1, max_size=2),
        st.lists(st.tuples(st.sampled_from(["theta", "kappa"]), _NUM, _NUM), max_size=2, unique_by=lambda t: t[0])),
)
_SCHEMAS = st.builds(lambda name, entries: ast.SchemaDecl(name, tuple(entries)), st.sampled_from(["S", "S_lrg"]),
                     st.lists(_ENTRY, max_size=6))


@pytest.mark.slow
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_SCHEMAS, min_size=1, max_size=2), st.sampled_from([ASCII, UNICODE]))
def test_generated_schemas_round_trip_through_fmt(schemas, style):
    """parse(fmt(x)) == x for generated schema declarations, and fmt is idempotent, in both spellings."""
    text = "\n".join(fmt(s, style) for s in schemas) + "\n"
    assert parse(text).statements == tuple(schemas), text
    once = fmt_module(parse(text), style)
    assert parse(once).statements == tuple(schemas), once
    assert fmt_module(parse(once), style) == once


def test_cbl_fmt_prints_a_schema_in_latex_and_rewrites_it_in_unicode(tmp_path):
    """`cbl fmt --latex` prints pi' lines; `cbl fmt --unicode` rewrites the file, which still checks clean."""
    src = ROOT / "schemas" / "localize_reach_grasp_6_6_1.cbl"
    proc = cbl("fmt", "--latex", src)
    assert proc.returncode == 0 and r"\pi'(011) = R_{grasp}" in proc.stdout
    copy = tmp_path / "example.cbl"
    copy.write_text(src.read_text(encoding="utf-8"), encoding="utf-8")
    proc = cbl("fmt", "--unicode", copy)
    assert proc.returncode == 0 and "reach ← left_side: π_rmaj2" in copy.read_text(encoding="utf-8")
    assert check_file(copy).diagnostics == []
    assert parse(copy.read_text(encoding="utf-8")) == parse(src.read_text(encoding="utf-8"))
