"""``for`` and ``while`` steps on the simulated Dexter: a fixed-time step that succeeds when its
time is up, and a step that fails the moment an objective it must keep leaves its low error."""

from __future__ import annotations

import pytest

from cbl.runtime.settings import Override, Settings
from tests.runtime.runtime_helpers import run_text

HERE = "[0.50, -0.30, 0.90]"
REACH = f"phi_p|tau_p(r1)^sigma_p(r1)({HERE})"
PROGRAM = f"use dexter\nobjective here = phi_p^sigma_p(r1)({HERE})\nrun {REACH} until converged timeout 5\n"


@pytest.mark.sim
def test_for_runs_its_whole_time_and_succeeds():
    """A converged controller under ``for 1`` keeps running 1 s, then the step is completed."""
    run, program, _ = run_text(PROGRAM + f"run {REACH} while here for 1\n")
    reach, hold = run.steps
    assert reach.status == "converged"
    assert hold.status == "completed" and hold.converged and run.ok
    assert hold.simulated_s == pytest.approx(1.0, abs=0.006)
    assert hold.holding == "here" and hold.duration_s == 1.0
    assert run.state_bits.endswith("1")


@pytest.mark.sim
def test_while_drops_the_step_when_its_objective_stops_holding():
    """Moving the fingertip away from where ``here`` holds ends the step ``dropped`` early."""
    run, _, _ = run_text(PROGRAM + "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.80]) while here timeout 5\n")
    away = run.steps[1]
    assert away.status == "dropped" and not away.converged and not run.ok
    assert "here" in away.message and "not low for 0.25 s" in away.message
    assert away.simulated_s < 1.0  # well before the reach away would converge (about 1.7 s)


@pytest.mark.parametrize("away_m,status", [(0.015, "completed"), (0.04, "dropped")])
@pytest.mark.sim
def test_while_allows_an_excursion_shorter_than_the_settling_window(away_m, status):
    """Starting 1.5 cm from ``here`` (threshold 1 cm by a settings override) the reach back is
    under the threshold within the 0.25 s window and the step completes; from 4 cm it takes
    longer and the step is dropped."""
    x = 0.50 + away_m
    settings = Settings(overrides={"here": Override(low_error=0.01)})
    run, program, _ = run_text("use dexter\n"
                               f"objective here = phi_p^sigma_p(r1)({HERE})\n"
                               f"run phi_p|tau_p(r1)^sigma_p(r1)([{x:.3f}, -0.30, 0.90]) timeout 5\n"
                               f"run {REACH} while here for 1\n", settings=settings)
    assert run.steps[0].status == "converged"
    here = next(t for t in program.executor.tracks if t.name == "here")
    assert here.low_error == 0.01  # the override reached the objective
    assert run.steps[1].status == status
