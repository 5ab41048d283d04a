"""Table 5.6's state bits as the bimanual programs declare them."""

from __future__ import annotations

import pytest

from cbl.bimanual.session import ROOT
from cbl.bimanual.state import NAMES, START, bits_of, holding_of
from cbl.compiler.api import check_file

PROGRAMS = sorted((ROOT / "programs").glob("bimanual_*.cbl"))


def test_bits_round_trip():
    """Every set of objectives survives bits_of then holding_of, and the start is 11 bits."""
    for k in range(2 ** len(NAMES)):
        names = {n for i, n in enumerate(NAMES) if k >> i & 1}
        assert holding_of(bits_of(names)) == names
    assert len(START) == 11 and holding_of(START) == {"contact_left", "contact_right", "grasp_lr", "grasp_lg",
                                                      "held"}


def test_bad_state_text_is_refused():
    """A state that is not eleven 0/1 characters is a ValueError naming the rule."""
    with pytest.raises(ValueError, match="11 bits"):
        holding_of("1000000111")  # Table 5.7's first state as printed: ten bits


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: p.name)
def test_programs_declare_the_eleven_objectives_first(path):
    """Each bimanual program checks clean and declares Table 5.6's objectives in bit order."""
    check = check_file(path)
    assert check.ok, check.diagnostics
    assert list(check.objectives)[:len(NAMES)] == list(NAMES)
