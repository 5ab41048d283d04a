"""A reference beyond the joint limits fails the same way for a posture as for a position: the
step ends stalled and names the limits that block it, instead of "converged (error not low)"."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.runtime.runtime_helpers import run_text

ROOT = Path(__file__).resolve().parents[2]
BEYOND = "run phi_k|tau_k(right_arm)^sigma_k(right_arm)([5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0]) timeout 10\n"


@pytest.mark.sim
def test_posture_beyond_every_limit_is_stalled_naming_the_limits():
    """A posture reference beyond every right-arm joint's upper limit ends stalled (not
    converged), the run is not ok, and the message names the arm's limits it pushes against."""
    run, _, robot = run_text("use dexter\n" + BEYOND)
    step = run.steps[0]
    assert step.status == "stalled" and not step.converged and not run.ok
    assert step.message.startswith("blocked by joint limits: right_j1 at its upper limit 2.6 rad")
    upper = dict(zip(robot.dofs, robot.upper))
    assert f"right_j2 at its upper limit {upper['right_j2']:.3g} rad" in step.message


# the ready pose with the wrist turned (no link comes near the table)
WRIST = "run phi_k|tau_k(right_arm)^sigma_k(right_arm)([1.73, 1.07, -0.704, 2.876, 0.992, -1.28, {}]) timeout 10\n"


@pytest.mark.sim
def test_one_blocked_joint_is_named_and_a_reachable_posture_still_converges():
    """A posture with only the wrist beyond its limit names that joint alone; the same posture
    with the wrist inside its limits converges with low error."""
    run, _, _ = run_text("use dexter\n" + WRIST.format("5.0"))
    assert run.steps[0].status == "stalled", run.steps[0]
    assert run.steps[0].message == ("blocked by joint limits: right_j7 at its upper limit 3 rad; "
                                    "the reference is beyond them")
    run, _, _ = run_text("use dexter\n" + WRIST.format("0.8"))
    assert run.steps[0].status == "converged" and run.steps[0].low_error, run.steps[0]


@pytest.mark.sim
def test_cli_exits_1_for_an_unreachable_posture(tmp_path):
    """cbl run of the unreachable posture exits 1 and prints the blocking limits."""
    prog = tmp_path / "p.cbl"
    prog.write_text("use dexter\n" + BEYOND)
    r = subprocess.run([sys.executable, "-m", "cbl", "run", str(prog), "--out", str(tmp_path / "o")], cwd=ROOT,
                       capture_output=True, text=True, timeout=180)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "stalled (error not low)" in r.stdout and "blocked by joint limits: right_j1" in r.stdout
