"""Table 6.2 on the synthetic process: it finds the known maximum, trials end as the table says,
the same seed gives the same run, and each exploration strategy chooses as it is defined."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.learning.errors import LearningError
from cbl.learning.exploration import Choice, Curiosity, Greedy, make_explorer
from cbl.learning.instantiation import Action
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.outcome import graded_outcome
from cbl.learning.pstar import PStar
from cbl.learning.samples import SampleConfig, initial_samples, redraw
from cbl.learning.state import UnderlyingState
from cbl.learning.synthetic import (E0, E_FLOOR, KAPPA_STAR, TWO_BASINS, SyntheticProcess, expected_outcome,
                                    synthetic_schema, theta_star)

SCHEMA = synthetic_schema()
OPTIMUM = 0.95 * graded_outcome(E_FLOOR, E0)   # a converged reach at (theta*(c), kappa*), then the grasp
AFTER_TRACK = UnderlyingState(0b001, (Action("track", "pi_track"),))


def chosen_reach_value(record) -> float:
    """The noiseless value of the reach a trial chose, in that trial's context."""
    a = record.actions[1]
    return expected_outcome(Action("reach", a.key, tuple(a.parameters.values())), record.context[0])


# Seed 0 of the default strategy stays in the fast lane; the other seeds, and the thesis's greedy
# choice, are learning runs of seconds each and run in the default run.
@pytest.mark.parametrize("seed, explore", [(0, "optimistic"), *(pytest.param(s, e, marks=pytest.mark.slow) for s, e in
                                           [(1, "optimistic"), (2, "optimistic"), (3, "optimistic"), (4, "optimistic"),
                                            (0, "greedy"), (4, "greedy")])])
def test_the_learner_finds_the_known_maximum_within_60_trials(seed, explore):
    """Trials 41-60 choose reaches worth at least 0.7 of the optimum, and what was learned, run
    greedily in 20 fresh contexts, at least 0.6 of it; random instantiations stay under half of
    that. Measured on seeds 0-4: trials 41-60 0.74-0.90 (optimistic) and 0.76-0.85 (greedy, the
    thesis's choice); what was learned 0.66-0.89 and 0.76-0.86."""
    learner = SchemaLearner(SCHEMA, LearnerConfig(seed=seed, explore=explore))
    records = learner.run(SyntheticProcess(seed), 60)
    late = np.mean([chosen_reach_value(r) for r in records[40:]])
    assert late >= 0.7 * OPTIMUM
    process = SyntheticProcess(seed)
    learned = np.mean([chosen_reach_value(learner.run_greedy(process, 100 + t)) for t in range(20)])
    assert learned >= 0.6 * OPTIMUM
    random = SchemaLearner(SCHEMA, LearnerConfig(seed=seed, explore="random")).run(SyntheticProcess(seed), 60)
    assert np.mean([chosen_reach_value(r) for r in random[40:]]) < 0.5 * late


@pytest.mark.slow
def test_optimistic_estimates_leave_the_second_basin_that_holds_the_greedy_learner():
    """On TWO_BASINS (the robot's two-contact landscape: a narrow optimum at the range's end and
    a shallower basin away from it), 8 experiments of 26 trials as section 7.3 runs them: with
    optimistic estimates the median theta of trials 17-26 is within 0.2 rad of pi/2 in at least
    6 experiments, more than with the thesis's greedy choice. Measured on seed 0: 6 and 4 (on
    seeds 1 and 2: 6 and 7, against 4 and 6)."""
    def found(explore):
        hits = 0
        for experiment in range(8):
            config = LearnerConfig(seed=0, experiment=experiment, explore=explore)
            records = SchemaLearner(SCHEMA, config).run(SyntheticProcess(0, noise=0.5, landscape=TWO_BASINS), 26)
            thetas = [r.actions[1].parameters["theta"] for r in records[16:] if len(r.actions) > 1]
            hits += abs(np.median(thetas) - np.pi / 2) <= 0.2
        return hits
    optimistic = found("optimistic")
    assert optimistic >= 6 and optimistic > found("greedy")


def test_same_seed_same_run_and_another_seed_another():
    """Two runs with one seed make identical records (wall time aside); another seed differs."""
    def run(seed):
        recs = SchemaLearner(SCHEMA, LearnerConfig(seed=seed, explore="curiosity")).run(SyntheticProcess(seed), 15)
        return [r.model_dump(exclude={"wall_s"}) for r in recs]
    assert run(4) == run(4)
    assert run(4) != run(5)


def test_a_trial_ends_at_the_first_failed_action():
    """With reaches that never converge every trial is track then the failed reach, outcome 0, not absorbing."""
    records = SchemaLearner(SCHEMA, LearnerConfig(seed=0)).run(SyntheticProcess(0, p_reach=0.0), 4)
    for r in records:
        assert [a.cls for a in r.actions] == ["track", "reach"]
        assert r.actions[1].outcome == 0.0 and r.actions[1].state_after == "001" and r.actions[1].expected == "011"
        assert r.states == ["000", "001", "001"] and not r.reached_absorbing


def test_a_successful_trial_runs_the_policy_to_the_absorbing_state_with_a_graded_grasp():
    """A trial that succeeds visits 000, 001, 011, 111 and its grasp outcome is 1/(1 + e/e0) of the reported error."""
    records = SchemaLearner(SCHEMA, LearnerConfig(seed=0)).run(SyntheticProcess(0, p_reach=1.0), 3)
    for r in records:
        assert r.states == ["000", "001", "011", "111"] and r.reached_absorbing
        assert r.actions[2].outcome == pytest.approx(graded_outcome(r.actions[2].error, E0))
        assert r.context is not None and r.actions[0].context is None and r.actions[1].context == r.context


def test_the_sample_set_is_redrawn_toward_the_maximum():
    """After 40 trials most of D lies near the optimum; the first, uniform D does not."""
    def near(samples):
        return np.mean([abs(a.values[0] - theta_star(0.0)) < 0.3 and abs(a.values[1] - KAPPA_STAR) < 0.25
                        for a in samples])
    learner = SchemaLearner(SCHEMA, LearnerConfig(seed=1))
    first = near(learner.samples["reach"])
    learner.run(SyntheticProcess(1), 40)
    assert near(learner.samples["reach"]) >= 0.5 > first + 0.2


def test_redraw_keeps_the_best_and_stays_in_range():
    """Re-drawing keeps the top half by P* unchanged and every new action inside its ranges."""
    rng = np.random.default_rng(0)
    cfg = SampleConfig(size=10, keep=0.5)
    d = initial_samples(SCHEMA, cfg, rng)["reach"]
    values = [a.values[0] for a in d]          # rank by theta
    new = redraw(SCHEMA, "reach", d, values, cfg, rng)
    best = sorted(d, key=lambda a: -a.values[0])[:5]
    assert list(new[:5]) == best and len(new) == 10
    assert all(0 <= a.values[0] <= np.pi / 2 and 0 <= a.values[1] <= 1 for a in new)
    assert initial_samples(SCHEMA, cfg, rng)["grasp"] == (Action("grasp", "pi_grasp"),)


def _fixed_pstar(values: dict) -> PStar:
    return PStar(lambda s, a: values[a], lambda s: tuple(values), lambda s, a: 1, lambda s: s == 1)


def test_greedy_takes_the_largest_p_star_and_curiosity_the_largest_rise():
    """Eq. 6.11 picks the best estimate; eq. 8.1 picks the largest P* - P*_k, not the best estimate."""
    a, b, c = (Action("reach", "pi_reach_rt", (v, 0.5)) for v in (0.1, 0.2, 0.3))
    now = _fixed_pstar({a: 0.9, b: 0.6, c: 0.2})
    past = _fixed_pstar({a: 0.85, b: 0.1, c: 0.2})
    choice = Choice("reach", 0, (a, b, c), SCHEMA.instantiations["reach"], now, past)
    rng = np.random.default_rng(0)
    assert Greedy().choose(choice, rng) == a
    assert Curiosity(k=2).choose(choice, rng) == b
    assert make_explorer("curiosity", 5).lookback_trials == 5 and make_explorer("greedy").lookback_trials == 0
    with pytest.raises(ValueError, match="no exploration strategy 'boltzmann'"):
        make_explorer("boltzmann")


def test_greedy_ties_are_uniform_and_random_draws_over_all_instantiations():
    """With every estimate equal greedy spreads its picks over D; random draws outside D across the ranges."""
    d = tuple(Action("reach", "pi_reach_rt", (0.1 * i, 0.5)) for i in range(4))
    flat = _fixed_pstar({a: 0.5 for a in d})
    rng = np.random.default_rng(0)
    picks = [Greedy().choose(Choice("reach", 0, d, SCHEMA.instantiations["reach"], flat), rng) for _ in range(400)]
    counts = np.array([picks.count(a) for a in d])
    assert counts.min() > 70
    draws = [make_explorer("random").choose(Choice("reach", 0, d, SCHEMA.instantiations["reach"], flat), rng)
             for _ in range(200)]
    thetas = np.array([x.values[0] for x in draws])
    assert not set(draws) & set(d) and thetas.min() < 0.1 and thetas.max() > 1.45


def test_running_what_was_learned_changes_nothing(tmp_path):
    """run_greedy executes the greedy choice for each trial's context and leaves file, records, D, estimator and generator alone."""
    learner = SchemaLearner(SCHEMA, LearnerConfig(seed=2), tmp_path / "run")
    learner.run(SyntheticProcess(2), 40)
    path = tmp_path / "run" / "experience.jsonl"
    before = (path.read_bytes(), len(learner.records), dict(learner.samples), learner.estimator.count,
              learner.rng.bit_generator.state)
    runs = [learner.run_greedy(SyntheticProcess(2, p_reach=1.0), 100 + i) for i in range(8)]
    for r in runs:      # the chosen reach has the largest P* over D in its context (k-NN estimates can tie)
        _, best = learner.greedy_action(AFTER_TRACK, tuple(r.context))
        chosen = Action("reach", r.actions[1].key, tuple(r.actions[1].parameters.values()))
        assert learner.pstar(tuple(r.context)).value(AFTER_TRACK, chosen) == pytest.approx(best, abs=1e-12)
        assert chosen in learner.samples["reach"] and r.reached_absorbing
    assert np.mean([chosen_reach_value(r) for r in runs]) >= 0.6 * OPTIMUM
    assert (path.read_bytes(), len(learner.records), dict(learner.samples), learner.estimator.count,
            learner.rng.bit_generator.state) == before


def test_a_state_outside_the_schema_is_a_readable_error():
    """A process reporting bits the schema does not have stops the run with a LearningError naming the action."""
    class Wide(SyntheticProcess):
        def execute(self, action):
            return super().execute(action)._replace(state=0b1001)
    with pytest.raises(LearningError, match="reported state 9 after pi_track, which is not a state of the 3 classes"):
        SchemaLearner(SCHEMA, LearnerConfig(seed=0)).run(Wide(0), 1)
