"""Run steps: every `run` line of a clean program becomes a checked step; none is dropped."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cbl.compiler.api import check_file, check_source

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("path", sorted((ROOT / "programs").glob("*.cbl")), ids=lambda p: p.name)
def test_every_run_line_is_a_step(path):
    """A program that checks clean has one typed step per `run` line, in order."""
    result = check_file(path)
    assert result.ok
    lines = [n for n, line in enumerate(path.read_text().splitlines(), 1) if re.match(r"\s*run\b", line)]
    assert [s.source.span.line for s in result.steps] == lines


def test_vocabulary_constants_are_visible_in_programs():
    """Definitions that use prelude constants (kappa_f in pi_s) check inside a user's file."""
    r = check_source("use dexter\nrun pi_sgx|(r1, r23)\nrun pi_gm|(right)([0.5, -0.2, 0.1])\n", "p.cbl")
    assert r.ok and len(r.steps) == 2
    (kappa_f,), _ = r.constants["kappa_f"]
    assert kappa_f > 0
