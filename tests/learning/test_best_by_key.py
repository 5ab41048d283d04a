"""The estimated success of the best policy instantiation per grasp instantiation (chapter 8's
Fig. 8.3, 8.4): P* over the start state with the grasp's sample restricted to one key, checked
against enumerating every policy instantiation (eq. 6.10-6.11) by hand."""

from __future__ import annotations

import pytest

from cbl.learning.instantiation import Instantiation
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.state import UnderlyingState
from cbl.learning.synthetic import SyntheticProcess, synthetic_schema


def two_grasp_schema():
    s = synthetic_schema()
    return s.model_copy(update={"instantiations": {**s.instantiations, "grasp": (
        Instantiation(key="pi_grasp_2"), Instantiation(key="pi_grasp_3"))}})


def test_best_by_key_is_the_best_policy_instantiation_with_that_grasp():
    schema = two_grasp_schema()
    learner = SchemaLearner(schema, LearnerConfig(seed=2, explore="random"))
    learner.run(SyntheticProcess(2), 12)
    context = tuple(learner.records[-1].context)
    got = learner.best_by_key(context, "grasp")
    assert set(got) == {"pi_grasp_2", "pi_grasp_3"}
    est = learner.estimator

    def p(state, action):
        return est.estimates(context, [(state, action)])[0]

    start = UnderlyingState(schema.start_state)
    for key in got:
        best = 0.0
        for track in learner.samples["track"]:
            s1 = UnderlyingState(schema.transition(start.abstract, "track"), (track,))
            for reach in learner.samples["reach"]:
                s2 = UnderlyingState(schema.transition(s1.abstract, "reach"), s1.path + (reach,))
                for grasp in (g for g in learner.samples["grasp"] if g.key == key):
                    best = max(best, p(start, track) * p(s1, reach) * p(s2, grasp))
        assert got[key] == pytest.approx(best, abs=1e-12)
    assert got["pi_grasp_2"] != got["pi_grasp_3"]
