"""f(s) of eq. 6.22 computed by the runtime every cycle (cbl.runtime.abstract_state, cbl run --schema)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cbl.cli.main import main
from cbl.compiler.api import check_file, check_source
from cbl.runtime.abstract_state import SchemaOfRun
from cbl.runtime.preflight import preflight
from cbl.runtime.program import Program

ROOT = Path(__file__).resolve().parents[2]
SCHEMAS = check_file(ROOT / "schemas" / "localize_reach_grasp.cbl")
PROGRAM = ROOT / "programs" / "localize_reach_grasp.cbl"


class FakeTrack:
    """A track whose ``holds`` the test sets."""

    def __init__(self):
        self.holds = False


@pytest.fixture(scope="module")
def program():
    check = check_file(PROGRAM)
    pre = preflight(check, str(PROGRAM), None, default_robot="dexter")
    return Program(check, None, pre.scene, schema=SchemaOfRun(SCHEMAS.schemas["S_lrg2"], SCHEMAS.classes))


def test_each_step_is_given_its_class(program):
    """The two-contact program's steps fall in S_lrg2's classes by the compiler's pattern test:
    the track, three reaches (lift, over, lower), the close in none of them, the slide a grasp."""
    assert program.abstract.step_classes == ["track", "reach", "reach", "reach", None, "grasp"]
    assert [len(m) for m in program.abstract.members] == [1, 3, 1]


def test_the_bits_follow_the_members_objectives(program):
    """A class's bit is set while every objective of one of its members holds (eq. 6.18), and a
    change is recorded only when f(s) changes."""
    f = program.abstract
    tracks = {i: FakeTrack() for ms in f.members for m in ms for i in m}
    f.bind(tracks)
    assert f.bits(f.update(0.0, 1)) == "000"
    for i in f.members[0][0]:
        tracks[i].holds = True
    assert f.bits(f.update(0.1, 1)) == "001"
    f.update(0.2, 1)
    lower = f.members[1][2]
    for i in lower[:-1]:
        tracks[i].holds = True
    assert f.bits(f.update(0.3, 4)) == "001"           # one objective of the reach still off
    tracks[lower[-1]].holds = True
    assert f.bits(f.update(0.4, 4)) == "011"
    for i in f.members[2][0]:
        tracks[i].holds = True
    tracks[f.members[0][0][0]].holds = False           # the track lost: its bit clears
    assert f.bits(f.update(0.5, 6)) == "110"
    assert [(c.time_s, c.step, c.bits) for c in f.changes] == \
        [(0.0, 1, "000"), (0.1, 1, "001"), (0.4, 4, "011"), (0.5, 6, "110")]


def test_a_program_without_a_member_never_sets_the_bit():
    """A program whose steps are in no class of the schema gives 000 however its objectives hold."""
    check = check_source("use dexter\nrun phi_k|tau_k(right_hand)^sigma_k(right_hand)([0, 0.7, 0.7, 0.7])\n")
    prog = Program(check, schema=SchemaOfRun(SCHEMAS.schemas["S_lrg"], SCHEMAS.classes))
    assert prog.abstract.step_classes == [None] and prog.abstract.members == [[], [], []]


@pytest.mark.parametrize("spec, needle", [
    ("S_nope", "the program declares no schema S_nope (its schemas: none)"),
    ("schemas/localize_reach_grasp.cbl:S_nope", "declares no schema S_nope (its schemas: S_lrg, S_lrg2, S_lrg23, S_lrgecc, S_lrght, S_lrght2, S_lrght2g)"),
    ("nowhere.cbl:S_lrg", "no file nowhere.cbl"),
])
def test_a_bad_schema_option_is_a_usage_error(spec, needle, tmp_path, capsys):
    """`cbl run --schema` naming no schema, or a missing file, exits 2 with a message naming it."""
    code = main(["run", str(PROGRAM), "--schema", spec, "--out", str(tmp_path / "run")])
    assert code == 2 and needle in capsys.readouterr().err


@pytest.mark.sim
def test_cbl_run_shows_and_stores_the_abstract_state(tmp_path, capsys):
    """`cbl run --schema` on a track-only program prints the abstract state per step and stores
    f(s) in result.json: 000 at the start, 001 once the head has the roll centred."""
    prog = tmp_path / "track.cbl"
    prog.write_text(f'use dexter\nscene "{ROOT / "scenes" / "towel_roll.json"}"\n'
                    "objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))\n"
                    "run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5\n")
    out = tmp_path / "run"
    code = main(["run", str(prog), "--schema", f"{ROOT / 'schemas' / 'localize_reach_grasp.cbl'}:S_lrg",
                 "--out", str(out)])
    assert code == 0
    assert "abstract state 001 (a track action)" in capsys.readouterr().out
    data = json.loads((out / "result.json").read_text())
    assert data["action_schema"] == "S_lrg" and data["classes"] == ["track", "reach", "grasp"]
    assert data["abstract_state"] == "001" and data["steps"][0]["action_class"] == "track"
    assert [c["bits"] for c in data["abstract_states"]] == ["000", "001"]
