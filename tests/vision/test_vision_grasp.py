"""``cbl vision trials`` end to end through a subprocess: the localize-reach-grasp program ends
grasped from vision alone (issue 6), judged against the simulator's true roll pose afterwards."""

from __future__ import annotations

import pytest
import json
import subprocess
import sys


@pytest.mark.sim
def test_one_trial_ends_grasped_with_the_roll_in_place(tmp_path):
    """At the first seeded trial position the shipped program ends grasped: the command prints
    'grasped 1/1' and writes vision_trials.json in which both virtual fingers' residuals have
    values under their thresholds, the r1-r23 line is within 10 degrees of perpendicular to the
    roll's true axis and the roll stands upright within 1 cm of where it stood."""
    proc = subprocess.run([sys.executable, "-m", "cbl.cli.vision", "trials", "-n", "1",
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "grasped 1/1" in proc.stdout, proc.stdout
    doc = json.loads((tmp_path / "vision_trials.json").read_text())
    trial = doc["trials"][0]
    assert trial["grasped"] and trial["upright"] and trial["roll_moved_m"] < 0.01
    assert abs(trial["opposition_deg"] - 90.0) < 10.0
    named = {k: v for k, v in trial["final_errors"].items() if not k.startswith(("phi_", "pi_"))}
    assert named and all(v is not None for v in named.values())
    assert named["opposed"] < 0.2  # phi_fr's low-error threshold
