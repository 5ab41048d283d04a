"""The rotation-gait learners (section 5.5.3) on Table 5.7's known transitions."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from cbl.bimanual.gait import run_experiment, summarise
from cbl.bimanual.learn import Learner, greedy_rollout
from cbl.bimanual.mdp import TABLE_5_7, Backend, BimanualEnv, ModelBackend, Outcome, action_mask
from cbl.bimanual.search import known_model
from cbl.bimanual.state import START


def test_dyna_learns_the_table_5_7_gait():
    """After 20 trials Dyna-Q's greedy policy runs Table 5.7's four actions in every one of 5 experiments."""
    for seed in range(5):
        run = run_experiment(known_model(), "dyna", 20, seed)
        assert [a for _, a in run.policy] == list(TABLE_5_7)
        assert run.greedy_shortest[-1]


@pytest.mark.slow
def test_dyna_finds_the_gait_sooner_than_model_free_sarsa():
    """Over 18 experiments the median first trial of the greedy shortest gait is earlier with
    planning than without."""
    dyna = summarise([run_experiment(known_model(), "dyna", 40, s) for s in range(18)])
    sarsa = summarise([run_experiment(known_model(), "sarsa", 40, s) for s in range(18)])
    assert dyna["median_first_shortest"] < sarsa["median_first_shortest"]
    assert dyna["shortest_after_trial_20"] >= 15  # the acceptance: 15 of 18


def test_same_seed_same_learning():
    """Two runs with one seed give the same trials and policy."""
    a, b = run_experiment(known_model(), "q", 10, 3), run_experiment(known_model(), "q", 10, 3)
    assert a == b


def test_learners_never_take_masked_actions():
    """Epsilon-greedy choices are always among the unmasked actions."""
    env = BimanualEnv(ModelBackend(known_model()))
    learner = Learner("sarsa", epsilon=1.0, seed=1)
    for _ in range(5):
        learner.trial(env)
    assert env.experience.counts  # something was learned from
    taken = {(s, a) for s, a in env.experience.counts}
    assert all(action_mask(s)[a] for s, a in taken)


class _Faulting(Backend):
    """A world whose every action blows up the simulation."""

    def reset(self, seed):
        return Outcome(START, np.eye(3))

    def act(self, action):
        return Outcome("00000000000", np.eye(3), physics_fault=True)


def test_physics_fault_ends_the_trial_and_teaches_nothing():
    """A faulted action ends the trial truncated; neither Q nor the model changes."""
    env = BimanualEnv(_Faulting())
    learner = Learner("dyna", seed=0)
    history = learner.trial(env)
    assert len(history) == 1 and not learner.model and not any(v.any() for v in learner.q.values())
    assert env.experience.faults and not env.experience.counts


def test_unknown_algorithm_is_refused():
    """A misspelt algorithm is a ValueError naming the choices."""
    with pytest.raises(ValueError, match="dyna, sarsa, q"):
        Learner("sarsa_lambda")


def test_greedy_rollout_of_an_untrained_learner_is_not_the_gait():
    """With all Q at zero the greedy policy does not happen to run the gait."""
    names, rewarded = greedy_rollout(Learner("dyna"), BimanualEnv(ModelBackend(known_model())))
    assert not rewarded and len(names) == 15


@pytest.mark.slow
def test_cli_gait_writes_results(tmp_path):
    """cbl bimanual gait prints each algorithm's summary and the policy, and writes JSON and PNG."""
    r = subprocess.run([sys.executable, "-m", "cbl", "bimanual", "gait", "--experiments", "2", "--trials", "25",
                        "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "dyna:" in r.stdout and "sarsa:" in r.stdout and "q:" in r.stdout
    assert "10000001111  pi_sp|(right)(f_r) <| pi_gf|(left, right)" in r.stdout
    assert (tmp_path / "gait.json").stat().st_size > 0 and (tmp_path / "fig_5_6.png").read_bytes()[:4] == b"\x89PNG"
