"""The abstract schema: validation of each rule, the default T' (eq. 7.24), abstract states (eq. 6.18-6.22)."""

from __future__ import annotations

import math

import pytest
from pydantic import ValidationError

from cbl.learning.errors import SchemaError
from cbl.learning.instantiation import Instantiation, ParameterRange
from cbl.learning.schema import AbstractSchema
from cbl.learning.state import parse_bit_string
from cbl.runtime.abstract_state import bit_string

CLASSES = ("track", "reach", "grasp", "hold", "transport")  # R_lrg in bit order (eq. 7.19, 7.21)


def _insts(*classes):
    return {c: (Instantiation(key=f"pi_{c}"),) for c in classes}


def s_lrg(**kw) -> AbstractSchema:
    """S_lrg of eq. 7.22 and 7.25."""
    base = dict(name="S_lrg", classes=CLASSES, policy={"00000": "track", "00001": "reach", "00011": "grasp"},
                absorbing=("00111",), instantiations=_insts(*CLASSES))
    return AbstractSchema(**(base | kw))


def test_lrg_and_lrght_chains_follow_eq_7_24():
    """pi' and the default T' visit eq. 7.24's states in order, ending in each schema's absorbing state."""
    lrg = s_lrg()
    assert [lrg.bits(s) for s in lrg.chain()] == ["00000", "00001", "00011", "00111"]
    lrght = s_lrg(name="S_lrght", policy={"00000": "track", "00001": "reach", "00011": "grasp",
                                          "00111": "hold", "01111": "transport"}, absorbing=("11111",))
    assert [lrght.bits(s) for s in lrght.chain()] == ["00000", "00001", "00011", "00111", "01111", "11111"]
    assert lrght.transition(0b00111, "hold") == 0b01111
    # T' keeps every earlier converged bit: eq. 6.23, a' in T'(s', a')
    assert all(lrght.transition(s, c) & (1 << i) for s in range(32) for i, c in enumerate(CLASSES))
    assert lrght.transition(0b10001, "reach") == 0b10011


def test_every_broken_rule_is_reported_together():
    """A schema with several faults reports each of them, not only the first."""
    with pytest.raises(SchemaError) as err:
        AbstractSchema(name="bad", classes=("track", "reach", "track"), policy={"00": "reach", "001": "grip"},
                       absorbing=(), instantiations={"lift": (Instantiation(key="pi_l"),)}, graded={"grasp": -1.0})
    text = "\n".join(err.value.problems)
    assert "class track is listed twice" in text
    assert "policy state '00' is not a state of 3 bits" in text
    assert "'grip'" in text and "at least one absorbing state" in text
    assert "'lift'" in text and "graded class 'grasp' is not a class" in text and "e0 must be finite and positive" in text


def test_a_reachable_state_without_policy_entry_is_an_error_and_an_unreached_entry_a_warning():
    """The walk from the start finds a missing entry; an entry never reached is listed as unreachable."""
    with pytest.raises(SchemaError, match="state 011 is reached from the start by pi' and T' but has no policy entry"):
        AbstractSchema(name="S", classes=("track", "reach", "grasp"), policy={"000": "track", "001": "reach"},
                       absorbing=("111",), instantiations=_insts("track", "reach", "grasp"))
    lrg = s_lrg(policy={"00000": "track", "00001": "reach", "00011": "grasp", "00101": "reach"})
    assert lrg.unreachable_entries() == ["00101"]


def test_a_policy_that_takes_a_converged_class_again_never_ends():
    """An entry whose class bit is already set would loop forever under T': an error."""
    with pytest.raises(SchemaError, match="already set"):
        AbstractSchema(name="S", classes=("track", "reach"), policy={"00": "track", "01": "track"},
                       absorbing=("11",), instantiations=_insts("track", "reach"))


def test_a_class_the_policy_uses_needs_an_instantiation():
    """Every class the policy takes has at least one instantiation."""
    with pytest.raises(SchemaError, match="the policy uses class reach, which has no instantiation"):
        s_lrg(instantiations=_insts("track", "grasp"))


def test_parameter_ranges_must_be_finite_and_non_empty():
    """An infinite or inverted range is refused where the instantiation is written."""
    with pytest.raises(ValidationError, match="not finite"):
        ParameterRange(name="theta", low=0.0, high=math.inf)
    with pytest.raises(ValidationError, match="is empty"):
        ParameterRange(name="kappa", low=1.0, high=0.0)
    with pytest.raises(ValidationError, match="declared twice"):
        Instantiation(key="r", parameters=(ParameterRange(name="k", low=0, high=1),) * 2)
    assert ParameterRange(name="kappa", low=0.5, high=0.5).width == 0.0


def test_instantiation_keys_are_unique_and_macros_count_their_steps():
    """Two templates may not share a key; a macro action lists several steps."""
    with pytest.raises(SchemaError, match="key pi_x is used twice"):
        s_lrg(instantiations=_insts(*CLASSES) | {"grasp": (Instantiation(key="pi_x"),), "hold": (Instantiation(key="pi_x"),)})
    macro = Instantiation(key="close_then_slide", steps=("pi_close", "pi_slide"))
    assert macro.is_macro and macro.step_names == ("pi_close", "pi_slide")
    assert not Instantiation(key="pi_slide").is_macro


def test_bit_strings_print_the_last_class_first():
    """Eq. 6.21 prints R_|R| first; parsing refuses strings of the wrong width or alphabet."""
    assert bit_string(0b00011, 5) == "00011" and parse_bit_string("00011", 5) == 3
    for bad in ("0011", "00021"):
        with pytest.raises(ValueError):
            parse_bit_string(bad, 5)
