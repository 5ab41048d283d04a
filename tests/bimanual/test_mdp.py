"""The bimanual MDP as a Gymnasium environment over a learned model, and the breadth-first search."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cbl.bimanual.mdp import ACTION_INDEX, ACTIONS, TABLE_5_7, BimanualEnv, Experience, ModelBackend, Outcome, action_mask
from cbl.bimanual.search import TABLE_5_7_STATES, known_model, shortest_sequence
from cbl.bimanual.state import START

INDEX = ACTION_INDEX


def gait_env(**kw) -> BimanualEnv:
    return BimanualEnv(ModelBackend(known_model(), seed=0), **kw)


def test_gymnasium_env_checker_passes():
    """Gymnasium's environment checker accepts the environment (spaces, reset, step, seeding)."""
    check_env(gait_env(), skip_render_check=True)


def test_table_5_7_gait_is_rewarded_once_per_cycle():
    """Running Table 5.7's four actions from the start returns to it with +90 deg and reward 1."""
    env = gait_env()
    obs, info = env.reset(seed=1)
    assert info["state"] == START and obs.tolist() == [1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 1]
    rewards = []
    for name in TABLE_5_7:
        obs, reward, terminated, truncated, info = env.step(INDEX[name])
        rewards.append(reward)
    assert rewards == [0.0, 0.0, 0.0, 1.0] and terminated and not truncated
    assert info["state"] == START and info["rotation_deg"] == pytest.approx(90.0)


def test_masked_action_is_a_failed_transition_without_reward():
    """An action whose superior does not hold is 0 in the mask and, taken anyway, changes nothing."""
    env = gait_env()
    _, info = env.reset(seed=0)
    bad = INDEX["rotate_left_on_right"]  # needs the right/gravity grasp, which the start lacks
    assert info["action_mask"][bad] == 0
    obs, reward, terminated, _, info = env.step(bad)
    assert info["masked"] and reward == 0.0 and not terminated and info["state"] == START
    assert not env.experience.counts  # nothing was run, nothing learned


def test_trials_are_truncated_after_15_controllers():
    """A trial that never reaches the goal is truncated at its 15th action."""
    env = gait_env()
    env.reset(seed=0)
    flags = [env.step(INDEX["rotate_left_on_right"])[3] for _ in range(15)]
    assert flags == [False] * 14 + [True]


def test_returning_without_rotation_earns_nothing():
    """Leaving and re-entering the start with no net rotation is not rewarded (section 5.5.3)."""
    exp = Experience()
    a, b = INDEX["rotate_right_on_hold"], INDEX["rotate_left_on_hold"]
    exp.add(START, a, Outcome("10000010111", np.eye(3)), 0.0)
    exp.add("10000010111", b, Outcome(START, np.eye(3)), 0.0)
    env = BimanualEnv(ModelBackend(exp))
    env.reset(seed=0)
    env.step(a)
    _, reward, terminated, _, info = env.step(b)
    assert info["state"] == START and reward == 0.0 and not terminated


def test_physics_faults_stay_out_of_experience():
    """A faulted action is recorded as a fault and never counted as a transition."""
    exp = Experience()
    exp.add(START, 0, Outcome("00000000000", np.eye(3), physics_fault=True), 0.0)
    exp.add(START, 0, Outcome("00001001011", np.eye(3)), 0.0)
    assert exp.faults == [(START, 0)]
    assert dict(exp.successors(START, 0)) == {"00001001011": 1}


def test_experience_round_trips_through_json():
    """to_json then from_json gives the same counts, rotations and faults."""
    exp = known_model()
    exp.faults.append((START, 1))
    back = Experience.from_json(json.loads(json.dumps(exp.to_json())))
    assert back.counts == exp.counts and back.rotations == exp.rotations and back.faults == exp.faults


def test_bfs_finds_the_four_action_gait_and_shorter_paths():
    """BFS returns Table 5.7's cycle from the start, a two-action path from its third state,
    and None where the model has no route."""
    assert [a for a, _ in shortest_sequence(known_model(), START, START)] == list(TABLE_5_7)
    assert [s for _, s in shortest_sequence(known_model(), TABLE_5_7_STATES[2], START)] == ["10000010111", START]
    assert shortest_sequence(known_model(), START, "01000000000") is None


def test_bfs_prefers_the_shorter_of_two_routes():
    """With a shortcut added to the model, BFS takes it."""
    exp = known_model()
    exp.add(TABLE_5_7_STATES[1], INDEX["grasp_left_macro"], Outcome(TABLE_5_7_STATES[3], np.eye(3)), 0.0)
    path = shortest_sequence(exp, START, START)
    assert [a for a, _ in path] == ["slide_right", "grasp_left_macro", "rotate_left_on_hold"]


def test_mask_follows_the_superiors():
    """Each action is allowed exactly when its force-closure superior's bit is set; the hold,
    controller 5 on its own, when both hands touch the ball."""
    for state in TABLE_5_7_STATES + ("00001001011", "00000000001"):
        mask = action_mask(state)
        bits = state[::-1]
        named = {"held": bits[10], "grasp_lg": bits[3], "grasp_rg": bits[4],
                 "contact_left": bits[0], "contact_right": bits[1]}
        assert mask.tolist() == [int(all(named[b] == "1" for b in a.needs)) for a in ACTIONS]
    assert action_mask("00001001011")[INDEX["hold"]] == 1 and action_mask("00000000001")[INDEX["hold"]] == 0


@pytest.mark.slow
def test_cli_path_prints_the_gait_and_refuses_bad_states(tmp_path):
    """cbl bimanual path prints the four steps; a ten-bit state is a usage error (exit 2)."""
    ok = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "path"], capture_output=True, text=True)
    assert ok.returncode == 0 and ok.stdout.startswith("4 action(s) from 10000001111")
    assert all(name in ok.stdout for name in TABLE_5_7)
    bad = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "path", "--from", "1000001111"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "11 bits" in bad.stderr and "Traceback" not in bad.stderr
    junk = tmp_path / "x.json"
    junk.write_text("{}")
    r = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "path", "--experience", str(junk)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "not a bimanual experience file" in r.stderr
