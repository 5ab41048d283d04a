"""One real learning trial end to end through `cbl learn` on the simulated Dexter."""

from __future__ import annotations

import json

import pytest

from cbl.cli.main import main
from cbl.learning.experience import EXPERIENCE_FILE


@pytest.mark.sim
def test_cbl_learn_runs_a_trial_on_the_robot_and_records_it(tmp_path, capsys):
    """`cbl learn` appends one record with the schema version, the track's converged bit, the six
    context numbers read after it, the reach's bound theta and kappa, and states that follow T'."""
    out = tmp_path / "run"
    assert main(["learn", "schemas/localize_reach_grasp.cbl", "--trials", "1", "--seed", "0", "--out", str(out)]) == 0
    (line,) = (out / EXPERIENCE_FILE).read_text().splitlines()
    rec = json.loads(line)
    assert rec["schema_version"] == 1 and rec["trial"] == 0
    assert rec["states"][:2] == ["000", "001"], "the track converges from the ready pose"
    assert len(rec["context"]) == 6 and 0.7 < rec["context"][2] < 1.1, "sigma_cent3's height is the roll's"
    reach = rec["actions"][1]
    assert reach["cls"] == "reach" and set(reach["parameters"]) == {"theta", "kappa"}
    for a, before, after in zip(rec["actions"], rec["states"], rec["states"][1:]):
        assert a["state_before"] == before and a["state_after"] == after
        assert (after == a["expected"]) == (a["outcome"] > 0)
    assert rec["reached_absorbing"] == (rec["states"][-1] == "111")
    assert rec["physics_fault"] is None or not rec["reached_absorbing"]
    assert "S_lrg: 1 trials" in capsys.readouterr().out
