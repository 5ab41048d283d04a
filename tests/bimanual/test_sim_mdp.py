"""The bimanual MDP on the simulated Dexter: reset, actions through the checked programs, and
the exploration record that cbl graph --run draws as Fig. 5.4."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from cbl.bimanual.mdp import ACTION_INDEX, BimanualEnv, Experience
from cbl.bimanual.session import ROOT
from cbl.bimanual.sim_backend import SimBackend
from cbl.bimanual.state import START
from cbl.graph.transitions import transition_graph
from cbl.runtime.result import RunResult

INDEX = ACTION_INDEX


@pytest.mark.sim
def test_reset_is_exact_and_actions_run_on_the_robot():
    """The start state is 10000001111; after a reset the same action ends in the same state with
    the ball in the same place."""
    backend = SimBackend(seed=0)
    env = BimanualEnv(backend)
    try:
        _, info = env.reset(seed=0)
        assert info["state"] == START
        a = INDEX["rotate_left_on_hold"]
        runs = []
        for _ in range(2):
            env.reset(seed=0)
            _, _, _, _, info = env.step(a)
            runs.append((info["state"], backend.sessions[-1].steps[-1].ball_m))
        assert runs[0][0] == runs[1][0]
        assert np.allclose(runs[0][1], runs[1][1], atol=1e-9)
        assert env.experience.successors(START, a)[runs[0][0]] == 2
    finally:
        backend.close()


@pytest.mark.sim
def test_explore_writes_results_that_draw_as_fig_5_4(tmp_path):
    """cbl bimanual explore writes an experience file and one result per trial over Table 5.6's
    eleven objectives, which cbl graph --run turns into a picture from the run's folder."""
    out = tmp_path / "explore"
    r = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "explore", "--trials", "1", "--max-steps", "2",
                        "--workers", "1", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    exp = Experience.from_json(json.loads((out / "experience.json").read_text()))
    assert sum(sum(c.values()) for c in exp.counts.values()) + len(exp.faults) >= 1
    run = RunResult.model_validate_json((out / "trial_001" / "result.json").read_text())
    assert len(run.objectives) == 11 and all(len(s.state_bits) == 11 for s in run.steps)
    assert any(s.state_bits == START for s in run.steps)
    graph = transition_graph([run])
    assert any(n.label.startswith(START) for n in graph.nodes) and graph.edges
    png = tmp_path / "fig.png"
    g = subprocess.run([sys.executable, "-m", "cbl", "graph", "--run", str(out), "--out", str(png),
                        "--layout", "matplotlib"], capture_output=True, text=True)
    assert g.returncode == 0, g.stderr
    assert png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.sim
def test_cli_run_prints_the_eleven_bits_after_every_step():
    """cbl bimanual run prints each step's Table 5.6 state; the hold program ends in the start state."""
    program = str(ROOT / "programs" / "bimanual_hold.cbl")
    r = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "run", program], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = [line for line in r.stdout.splitlines() if line.startswith("step ")]
    assert len(lines) == 3 and f"completed: {START} " in lines[-1]


@pytest.mark.sim
def test_the_hold_sets_held_after_the_slide_under_controller_1():
    """The slide under the left hand's grasp against gravity leaves 00001001011, where no HOLD
    bit is set and the rotation grasps under pi_gf are masked; the hold (controller 5 on its
    own) sets HOLD and unmasks them. Measured: 00001001011, then 10000001011."""
    backend = SimBackend(seed=0)
    env = BimanualEnv(backend)
    try:
        env.reset(seed=0)
        _, _, _, _, info = env.step(INDEX["slide_right_on_left"])
        assert info["state"] == "00001001011"
        assert info["action_mask"][INDEX["rotate_right_on_hold"]] == 0 and info["action_mask"][INDEX["hold"]] == 1
        _, _, _, _, info = env.step(INDEX["hold"])
        assert info["state"][0] == "1" and info["action_mask"][INDEX["rotate_right_on_hold"]] == 1
    finally:
        backend.close()
