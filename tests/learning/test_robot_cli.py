"""`cbl learn` without the simulator: its usage errors, and the view of an experience folder."""

from __future__ import annotations

import json

import pytest

from cbl.cli.learn import _greedy
from cbl.cli.main import main
from cbl.experiments.lrg_process import RobotProcess
from cbl.learning.experience import EXPERIENCE_FILE
from cbl.learning.from_cbl import load_schema
from cbl.learning.learner import LearnerConfig, SchemaLearner
from tests.learning.test_robot_process import FakeRunner

SCHEMA = "schemas/localize_reach_grasp.cbl"


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    """A run folder of 6 trials learned on the fake runner."""
    out = tmp_path_factory.mktemp("run")
    schema = load_schema(SCHEMA, "S_lrg")
    SchemaLearner(schema, LearnerConfig(seed=0), out).run(RobotProcess(schema, FakeRunner()), 6)
    return out


@pytest.mark.parametrize("argv, needle", [
    (["learn", "missing.cbl", "--out", "x"], "missing.cbl: cannot read the schema file"),
    (["learn", SCHEMA, "--trials", "3"], "--out DIR is required"),
    (["learn", SCHEMA, "--out", "x", "--trials", "0"], "--trials must be at least 1"),
    (["learn", SCHEMA, "--name", "S_nope", "--out", "x"], "declares no schema S_nope"),
    (["learn", SCHEMA, "--out", "x", "--scene", "nope.json"], "nope.json: not a scene file"),
    (["learn", "view"], "the run folder is missing"),
])
def test_usage_errors_are_located_and_exit_2(argv, needle, capsys, tmp_path):
    """Each user error prints one message naming the problem, exit 2, no traceback."""
    argv = [str(tmp_path / "x") if a == "x" else a for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert needle in err and "Traceback" not in err


def test_resume_of_nothing_and_a_second_start_are_refused(tmp_path, learned, capsys):
    """--resume on an empty folder and a fresh start on a folder holding a run both exit 2."""
    assert main(["learn", SCHEMA, "--out", str(tmp_path / "empty"), "--resume"]) == 2
    assert "nothing to resume" in capsys.readouterr().err
    assert main(["learn", SCHEMA, "--out", str(learned)]) == 2
    assert "holds a run already" in capsys.readouterr().err


def test_view_writes_the_contour_and_the_table_and_leaves_the_run(learned, capsys):
    """`cbl learn view` prints the P* table over theta and kappa, writes the PNG, and the experience is unchanged."""
    before = (learned / EXPERIENCE_FILE).read_bytes()
    assert main(["learn", "view", str(learned), "--params", "theta", "kappa", "--grid", "7"]) == 0
    out = capsys.readouterr().out
    assert "theta" in out and "kappa" in out
    png = learned / "success_theta_kappa.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (learned / EXPERIENCE_FILE).read_bytes() == before
    assert len((learned / EXPERIENCE_FILE).read_text().splitlines()) == 6


def test_view_errors_name_the_bad_parameter_and_context(learned, capsys):
    """An unknown parameter and a context of the wrong width are usage errors naming what is allowed."""
    assert main(["learn", "view", str(learned), "--params", "theta", "zeta"]) == 2
    assert "no parameter 'zeta' (it has theta, kappa)" in capsys.readouterr().err
    assert main(["learn", "view", str(learned), "--params", "theta", "kappa", "--context", "1", "2"]) == 2
    assert "--context needs 6 numbers" in capsys.readouterr().err


def test_experience_records_carry_the_schema_state_bits(learned):
    """Every record the fake run wrote has a schema version, the S_lrg chain of states and the reach's parameters."""
    lines = [json.loads(x) for x in (learned / EXPERIENCE_FILE).read_text().splitlines()]
    assert all(r["schema_version"] == 1 and r["states"] == ["000", "001", "011", "111"] for r in lines)
    assert all(set(r["actions"][1]["parameters"]) == {"theta", "kappa"} for r in lines)


def test_greedy_only_runs_what_was_learned_and_leaves_the_folder(learned, capsys):
    """The greedy run of a saved experience prints its trials and changes no file of the run."""
    schema = load_schema(SCHEMA, "S_lrg")
    files = {p.name: p.read_bytes() for p in learned.iterdir()}
    assert _greedy(learned, schema, RobotProcess(schema, FakeRunner()), 2) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [ln.split(":")[0] for ln in lines] == ["trial 7", "trial 8"] and all("absorbing True" in ln for ln in lines)
    assert {p.name: p.read_bytes() for p in learned.iterdir()} == files
    assert main(["learn", SCHEMA, "--out", str(learned.parent / "none"), "--greedy-only", "1"]) == 2
    assert "nothing learned to run" in capsys.readouterr().err
