"""`cbl check --explain CODE`: every registered code has a full explanation whose example makes
that code and whose fix does not."""

from __future__ import annotations

import json

import pytest

from cbl.compiler.api import check_source
from cbl.compiler.bind import BindError, bind
from cbl.compiler.diagnostics import CODES
from cbl.compiler.explanations import EXPLANATIONS
from cbl.runtime.preflight import preflight
from tests.cli import cbl

PROGRAMS = sorted(c for c, e in EXPLANATIONS.items() if e.example_kind == "program")


def test_every_registered_code_has_an_explanation():
    """The explanations cover exactly the registered codes, each with a meaning, a fix, and an
    example unless the code is a bug in cbl itself."""
    assert set(EXPLANATIONS) == set(CODES)
    for code, e in EXPLANATIONS.items():
        assert len(e.meaning) > 60 and e.fix, code
        assert e.example_kind in ("program", "command", "python", "none"), code
        assert bool(e.example) == (e.example_kind != "none"), code
        assert e.example_kind != "none" or code == "internal"


def _codes(text: str, tmp_path) -> list[str]:
    """The codes `cbl check` gives a program (front end and preflight), as a file in tmp_path."""
    path = tmp_path / "example.cbl"
    path.write_text(text)  # on disk: a program may use "example.cbl", itself
    path = str(path)
    result = check_source(text, path)
    return [d.code for d in result.diagnostics + preflight(result, path).diagnostics]


@pytest.mark.parametrize("code", PROGRAMS)
def test_each_example_makes_its_code_and_its_fix_does_not(code, tmp_path):
    """The example program gives the code it explains; the fixed program does not."""
    e = EXPLANATIONS[code]
    assert code in _codes(e.example, tmp_path), e.example
    assert e.fixed and code not in _codes(e.fixed, tmp_path), e.fixed


def test_the_command_and_python_examples_make_their_codes(tmp_path):
    """io, usage and encoding come from the command line as diagnostics; bind from the Python call."""
    r = cbl("check", "--format", "json", tmp_path / "missing.cbl")
    assert [d["code"] for d in json.loads(r.stdout)["diagnostics"]] == ["io"]
    r = cbl("check", "--format", "json")
    assert [d["code"] for d in json.loads(r.stdout)["diagnostics"]] == ["usage"]
    latin1 = tmp_path / "latin1.cbl"
    latin1.write_bytes(b"use dexter\n# caf\xe9\n")
    r = cbl("check", "--format", "json", latin1)
    assert [d["code"] for d in json.loads(r.stdout)["diagnostics"]] == ["encoding"]
    with pytest.raises(BindError, match=r"error\[bind\]"):
        bind(check_source("use dexter\nconst x = [0.5, -0.2, 0.1]\n"), {"y": 1.0})


def test_explain_prints_meaning_example_and_fix():
    """The text has the summary line, the meaning, the example as written and the fix; JSON
    carries the same fields."""
    r = cbl("check", "--explain", "sensor-mismatch")
    assert r.returncode == 0
    assert r.stdout.startswith(f"sensor-mismatch: {CODES['sensor-mismatch']}\n\n")
    assert "For example, this program:" in r.stdout
    assert "    run phi_p|tau_p(r1)^sigma_f(r1)([0.5, 0.1, 0.2])" in r.stdout
    assert "How to fix it:" in r.stdout and "    run phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])" in r.stdout
    doc = json.loads(cbl("check", "--explain", "sensor-mismatch", "--format", "json").stdout)
    assert doc["example"] == EXPLANATIONS["sensor-mismatch"].example and doc["fix"]
