"""Tabular SARSA(lambda) and Q-learning backups by hand, the flat learner of section 6.1, and the
comparison: on the synthetic process the schema learner reaches the threshold in fewer trials than
random instantiations and the flat learner."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.learning.compare import grasp_outcomes, trials_to_threshold
from cbl.learning.instantiation import Instantiation
from cbl.learning.flat import FlatConfig, FlatSarsaLearner, FlatSnapshot
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.process import ActionResult, TrialStart
from cbl.learning.synthetic import SyntheticProcess, synthetic_schema
from cbl.learning.tabular import QTable, Traces, q_learning_backup, sarsa_lambda_backup


def test_sarsa_lambda_backup_updates_every_traced_pair_by_hand():
    """Two steps, alpha 0.5, gamma 1, lambda 0.5: the second step's delta reaches the first pair at half weight."""
    q, e = QTable(0.0), Traces()
    q[("s1", "b")] = 1.0
    d1 = sarsa_lambda_backup(q, e, "s0", "a", 0.0, "s1", "b", alpha=0.5, gamma=1.0, lam=0.5, terminal=False)
    assert d1 == 1.0 and q[("s0", "a")] == 0.5 and e.e[("s0", "a")] == 0.5
    d2 = sarsa_lambda_backup(q, e, "s1", "b", 2.0, None, None, alpha=0.5, gamma=1.0, lam=0.5, terminal=True)
    assert d2 == 1.0                                  # 2 - Q(s1, b)
    assert q[("s1", "b")] == 1.5 and q[("s0", "a")] == 0.75
    assert e.e == {}


def test_q_learning_backup_uses_the_best_next_value():
    """delta = r + gamma max Q(s', .) - Q(s, a), for the one pair."""
    q = QTable(0.0)
    q[("t", "x")], q[("t", "y")] = 0.2, 0.8
    assert q_learning_backup(q, "s", "a", 0.1, "t", ["x", "y"], alpha=0.5, gamma=0.5, terminal=False) == pytest.approx(0.5)
    assert q[("s", "a")] == pytest.approx(0.25) and q[("t", "x")] == 0.2


class Chain:
    """Deterministic: action 'go' sets the next bit, grasp pays 1 only after two goes."""

    def start(self, experiment, trial):
        self.state = 0
        return TrialStart(0)

    def execute(self, action):
        if action.cls == "grasp":
            return ActionResult(self.state | 0b100, error=0.0 if self.state == 0b011 else 1e9)
        if action.cls == "track":
            self.state |= 0b001
        elif self.state & 0b001:          # a reach needs the track first
            self.state |= 0b010
        return ActionResult(self.state)


def test_flat_learner_learns_the_order_on_a_deterministic_process():
    """With only the three finite classes, SARSA(lambda) learns track, reach, grasp and then mostly runs it."""
    schema = synthetic_schema().model_copy(update={"instantiations": {
        "track": (Instantiation(key="pi_track"),), "reach": (Instantiation(key="pi_reach"),),
        "grasp": (Instantiation(key="pi_grasp"),)}})
    learner = FlatSarsaLearner(schema, FlatConfig(seed=0, epsilon=0.1, alpha=0.5))
    episodes = learner.run(Chain(), 300)
    assert np.mean([e.outcome for e in episodes[-50:]]) > 0.8
    assert all(len(e.actions) <= 6 for e in episodes)


class Slipping(Chain):
    """As :class:`Chain`, but the grasp never converges (its bit stays unset) however low its error."""

    def execute(self, action):
        if action.cls == "grasp":
            return ActionResult(self.state, error=0.0)
        return super().execute(action)


def test_a_grasp_that_does_not_converge_earns_the_flat_learner_nothing():
    """The flat learner scores a grasp as the schema learner does (eq. 6.9): one whose bit is not
    set failed, and its error of 0, worth 1 to a converged grasp, is worth 0."""
    schema = synthetic_schema().model_copy(update={"instantiations": {
        "track": (Instantiation(key="pi_track"),), "reach": (Instantiation(key="pi_reach"),),
        "grasp": (Instantiation(key="pi_grasp"),)}})
    slipping = FlatSarsaLearner(schema, FlatConfig(seed=0, epsilon=0.1, alpha=0.5)).run(Slipping(), 60)
    assert any(a.cls == "grasp" for e in slipping for a in e.actions)
    assert all(e.outcome == 0.0 for e in slipping)
    held = FlatSarsaLearner(schema, FlatConfig(seed=0, epsilon=0.1, alpha=0.5)).run(Chain(), 60)
    assert max(e.outcome for e in held) == 1.0


@pytest.mark.slow
def test_schema_learner_beats_random_and_flat_sarsa_in_trials_to_threshold():
    """Over 4 seeds and 60 trials, the schema learner's median trials to a 0.5 mean outcome (window 5) is
    below random instantiations' and flat SARSA(lambda)'s, each of which misses the threshold on most seeds."""
    schema, budget = synthetic_schema(), 60
    t = {"schema": [], "random": [], "flat": []}
    for seed in range(4):
        for name, explore in (("schema", "greedy"), ("random", "random")):
            recs = SchemaLearner(schema, LearnerConfig(seed=seed, explore=explore)).run(SyntheticProcess(seed), budget)
            t[name].append(trials_to_threshold(grasp_outcomes(recs)))
        eps = FlatSarsaLearner(schema, FlatConfig(seed=seed)).run(SyntheticProcess(seed), budget)
        t["flat"].append(trials_to_threshold([e.outcome for e in eps]))
    med = {k: float(np.median([budget + 1 if x is None else x for x in v])) for k, v in t.items()}
    assert all(x is not None for x in t["schema"]) and med["schema"] <= 40
    assert med["schema"] < med["random"] and med["schema"] < med["flat"]
    assert sum(x is None for x in t["random"]) >= 3 and sum(x is None for x in t["flat"]) >= 3


def test_flat_actions_are_the_schema_learners_first_sample():
    """The flat learner's actions are exactly the schema learner's first D of every class, for the same seed."""
    schema = synthetic_schema()
    flat = FlatSarsaLearner(schema, FlatConfig(seed=6))
    d = SchemaLearner(schema, LearnerConfig(seed=6)).samples
    assert flat.actions == tuple(a for cls in schema.classes for a in d[cls])
    assert len(flat.actions) == 1 + 24 + 1


def test_a_resumed_flat_learner_runs_the_episodes_of_one_never_stopped():
    """Stopped after 7 episodes, its snapshot through JSON, resumed: episodes 8-20 and the final
    table equal those of a learner that ran all 20 in one go."""
    schema = synthetic_schema()
    config = FlatConfig(seed=3, epsilon=0.3)
    whole = FlatSarsaLearner(schema, config)
    whole.run(SyntheticProcess(3), 20)
    first = FlatSarsaLearner(schema, config)
    first.run(SyntheticProcess(3), 7)
    snap = FlatSnapshot.model_validate_json(first.snapshot().model_dump_json())
    assert snap.episodes == 7 and snap.q
    second = FlatSarsaLearner.resume(schema, config, snap)
    assert second.run(SyntheticProcess(3), 20) == whole.episodes[7:]
    assert second.q.values == whole.q.values and second.done == 20
