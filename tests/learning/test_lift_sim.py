"""S_lrght2's lift on the simulated Dexter (section 7.4.2): the box standing is lifted wherever
the grasp holds it; lying, a grasp 4 cm from its centre of gravity drops it in the lift."""

from __future__ import annotations

import json

import pytest

from cbl.cli.main import main


def _sweep_trial(tmp_path, shown: str, theta: float, kappa: float) -> dict:
    out = tmp_path / shown.replace(":", "_")
    assert main(["experiment", "lrg-learning", "--schema-name", "S_lrght2", "--contacts", "2",
                 "--present", shown, "--sweep", "--at", str(theta), str(kappa), "--per-cell", "1",
                 "--seed", "1", "--workers", "1", "--out", str(out)]) == 0
    (rec,) = json.loads((out / "lrg_learning.json").read_text())["records"]
    return rec


@pytest.mark.sim
def test_the_standing_box_is_lifted_and_the_lying_box_held_off_its_centre_drops(tmp_path):
    """The lift translates the contacts: carried by their centroid, the pair turned, the standing
    box tilted in the grasp and the hold objective dropped with the box in the hand."""
    standing = _sweep_trial(tmp_path, "butter_cracker_box:standing", 1.5707, 0.7)
    assert standing["states"][-1] == "11111" and standing["success"] == 1.0
    assert standing["steps"][-1] == "pi_lift completed"
    lying = _sweep_trial(tmp_path, "butter_cracker_box:lying", 1.5707, 0.3)
    assert lying["states"][-1] == "01111", "the grasp held"
    assert lying["steps"][-1] == "lifted dropped" and lying["success"] == 0.0
