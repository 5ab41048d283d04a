"""Lowering a checked schema declaration into the learner's AbstractSchema (cbl.learning.from_cbl)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from cbl.learning.from_cbl import SchemaSourceError, load_schema, load_schemas
from cbl.learning.instantiation import Instantiation, ParameterRange
from cbl.learning.schema import AbstractSchema, ContextFeature

ROOT = Path(__file__).resolve().parents[2]
LRG = ROOT / "schemas" / "localize_reach_grasp.cbl"
EXAMPLE = ROOT / "schemas" / "localize_reach_grasp_6_6_1.cbl"


def test_lowered_s_lrg_equals_the_schema_built_by_hand():
    """S_lrg from the .cbl file is the AbstractSchema of eq. 7.22/7.25 with the file's steps and ranges."""
    reach = ("pi_rmaj3|(r1, r2, r3)(theta) <| pi_pmaj|({r1, r2, r3})(kappa) <| pi_open|right_hand "
             "until converged timeout 10")
    track = "pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5"
    lowered = load_schema(LRG, "S_lrg")
    grasp = lowered.template("grasp", "close_slide")
    expected = AbstractSchema(
        name="S_lrg", classes=("track", "reach", "grasp"),
        policy={"000": "track", "001": "reach", "011": "grasp"}, absorbing=("111",),
        context=(ContextFeature(name="centroid", sensor="sigma_cent3(cam_l, cam_r)", size=3, scale=0.05),
                 ContextFeature(name="major", sensor="sigma_maj3(cam_l, cam_r)", size=3, scale=0.05)),
        instantiations={
            "track": (Instantiation(key=track, steps=(track,)),),
            "reach": (Instantiation(key="rmaj3_pmaj", steps=(reach,), parameters=(
                ParameterRange(name="theta", low=0.0, high=math.pi / 2), ParameterRange(name="kappa", low=0.0, high=1.0))),),
            "grasp": (Instantiation(key="close_slide", steps=grasp.steps),)},
        graded={"grasp": 0.002})
    assert lowered == expected
    assert grasp.is_macro and grasp.steps[1] == "pi_sgx|(r1, r2, r3) until grasped3 timeout 20"


def test_lowered_s_lrght_walks_the_five_classes():
    """S_lrght's chain is the five steps of eq. 7.23-7.24 and its transport has the height parameter."""
    s = load_schema(LRG, "S_lrght")
    assert [s.bits(x) for x in s.chain()] == ["00000", "00001", "00011", "00111", "01111", "11111"]
    (lift,) = s.instantiations["transport"]
    assert [(p.name, p.low, p.high) for p in lift.parameters] == [("h", 1.1, 1.3)]
    assert s.unreachable_entries() == []


def test_lowered_example_has_four_reaches_and_four_grasps():
    """The section 6.6.1 example lowers with 4 reach and 4 grasp templates, none with parameters."""
    s = load_schema(EXAMPLE)
    assert [t.key for t in s.instantiations["reach"]] == ["left_side", "right_side", "left_top", "right_top"]
    assert len(s.instantiations["grasp"]) == 4
    assert all(not t.parameters for ts in s.instantiations.values() for t in ts)


def test_a_file_with_errors_raises_with_its_diagnostics(tmp_path):
    """A schema file that does not check raises SchemaSourceError carrying located diagnostics."""
    bad = tmp_path / "bad.cbl"
    bad.write_text(LRG.read_text(encoding="utf-8").replace("absorbing 111\n", "absorbing 1111\n", 1), encoding="utf-8")
    with pytest.raises(SchemaSourceError) as info:
        load_schemas(bad)
    # the bad state, and the walk that now reaches 111 with no entry and nothing absorbing
    assert sorted(d.code for d in info.value.diagnostics) == ["schema-policy", "schema-state"]
    assert "bad.cbl:" in str(info.value) and "absorbing state 1111 has 4 bits" in str(info.value)


def test_asking_for_a_missing_schema_names_the_ones_there():
    """load_schema with an unknown name, or without a name in a file of seven, says which exist."""
    with pytest.raises(SchemaSourceError, match="declares no schema S_x .it declares S_lrg, S_lrg2, S_lrg23, S_lrght, S_lrght2, S_lrgecc, S_lrght2g"):
        load_schema(LRG, "S_x")
    with pytest.raises(SchemaSourceError, match="declares 7 schemas"):
        load_schema(LRG)
