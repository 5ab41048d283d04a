"""Every step of the shipped grasp programs belongs to exactly one class of the
localize-reach-grasp schema (eq. 6.15: classes partition the controllers a schema uses)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cbl.compiler.api import check_file
from cbl.compiler.format import tokens

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = check_file(str(ROOT / "schemas/localize_reach_grasp.cbl"))


@pytest.mark.parametrize("program,expected", [
    ("localize_reach_grasp.cbl", ["track", "reach", "reach", "reach", "close", "grasp"]),
    ("towel_roll_grasp.cbl", ["reach", "reach", "close", "grasp"]),
    ("lift_towel_roll.cbl", ["reach", "reach", "close", "grasp", "hold", "hold", "transport", "transport"]),
])
def test_each_step_is_in_exactly_one_class(program, expected):
    result = check_file(str(ROOT / "programs" / program))
    assert result.ok
    got = []
    for step in result.steps:
        toks = tokens(step.expanded)
        names = [n for n, p in SCHEMA.classes.items() if p.match_tokens(toks)]
        assert len(names) == 1, (step.source.span.line, names)
        got += names
    assert got == expected
