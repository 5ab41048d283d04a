"""P* by eq. 6.14 equals the maximum over every policy instantiation (eq. 6.10-6.11), and is memoised."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from cbl.learning.instantiation import Action, Instantiation
from cbl.learning.knn import Experience, KnnConfig, KnnEstimator
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.pstar import PStar
from cbl.learning.schema import AbstractSchema
from cbl.learning.state import UnderlyingState

DEPTH = 3


def tree(seed: int):
    """A tree of depth 3 whose states are action paths: 2 or 3 actions at the root, 2 below, random P(success)."""
    rng = np.random.default_rng(seed)
    width = {}

    def choices(s):
        if len(s) >= DEPTH:
            return ()
        if s not in width:
            width[s] = int(rng.integers(2, 4)) if not s else 2
        return tuple(f"a{i}" for i in range(width[s]))

    p = {}

    def p_success(s, a):
        if (s, a) not in p:
            p[(s, a)] = float(rng.uniform(0.05, 1.0))
        return p[(s, a)]

    states = [()]
    for s in states:       # breadth first: every state of the tree, and fix the probabilities in that order
        for a in choices(s):
            p_success(s, a)
            if len(s) + 1 < DEPTH:
                states.append(s + (a,))
    return states, choices, p_success


def brute_force(states, choices, p_success, root_action):
    """Eq. 6.10: max over every policy instantiation pi of P^pi(a | root), by enumeration."""
    best = 0.0
    for picks in itertools.product(*(choices(s) for s in states)):
        pi = dict(zip(states, picks))
        s, a, value = (), root_action, 1.0
        while True:
            value *= p_success(s, a)
            s = s + (a,)
            if len(s) >= DEPTH:
                break
            a = pi[s]
        best = max(best, value)
    return best


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_eq_6_14_equals_enumeration_of_every_policy_instantiation(seed):
    """For each root action, the recursion of eq. 6.14 gives the enumerated maximum of eq. 6.10, and eq. 6.11 picks it."""
    states, choices, p_success = tree(seed)
    ps = PStar(p_success, choices, lambda s, a: s + (a,), lambda s: len(s) >= DEPTH)
    enumerated = {a: brute_force(states, choices, p_success, a) for a in choices(())}
    for a, v in enumerated.items():
        assert ps.value((), a) == pytest.approx(v, rel=1e-12)
    best_action, best_value = ps.best(())
    assert best_value == pytest.approx(max(enumerated.values()))
    assert enumerated[best_action] == pytest.approx(max(enumerated.values()))


def test_memo_evaluates_each_state_action_pair_once():
    """A second query costs no evaluation; the first costs exactly the tree's state-action pairs."""
    states, choices, p_success = tree(5)
    pairs = sum(len(choices(s)) for s in states)
    ps = PStar(p_success, choices, lambda s, a: s + (a,), lambda s: len(s) >= DEPTH)
    ps.best(())
    assert ps.evaluations == pairs
    ps.best(())
    ps.value((), "a0")
    assert ps.evaluations == pairs


def test_a_batched_model_is_asked_once_per_level_for_the_same_values():
    """With ``p_many`` the tree is estimated a level at a time (DEPTH batches for the whole tree),
    every pair once, and P* is what the one-pair-at-a-time recursion gives."""
    states, choices, p_success = tree(6)
    batches = []

    def p_many(pairs):
        batches.append(list(pairs))
        return [p_success(s, a) for s, a in pairs]

    one = PStar(p_success, choices, lambda s, a: s + (a,), lambda s: len(s) >= DEPTH)
    many = PStar(p_success, choices, lambda s, a: s + (a,), lambda s: len(s) >= DEPTH, p_many=p_many)
    assert many.best(()) == one.best(())
    assert [many.value((), a) for a in choices(())] == [one.value((), a) for a in choices(())]
    assert [len({s for s, _ in b}) for b in batches] == [sum(len(s) == d for s in states) for d in range(DEPTH)]
    assert many.evaluations == one.evaluations == sum(len(choices(s)) for s in states)


def test_absorbing_state_is_worth_one_and_a_state_without_choices_zero():
    """The recursion stops at 1 on an absorbing state and at 0 where B(s) is empty."""
    ps = PStar(lambda s, a: 0.5, lambda s: ("x",) if s == 0 else (), lambda s, a: s + 1, lambda s: s == 1)
    assert ps.value(0, "x") == 0.5
    dead = PStar(lambda s, a: 0.5, lambda s: ("x",) if s == 0 else (), lambda s, a: s + 1, lambda s: s == 5)
    assert dead.value(0, "x") == 0.0


def test_the_learners_p_star_on_the_section_6_6_1_example_equals_its_sixteen_instantiations():
    """Localize-reach-grasp with 4 reaches and 4 grasps: P* of each reach is the best of its 4 continuations."""
    reaches = [f"pi_pr_{hand}_{offset}" for hand in ("l", "r") for offset in ("side", "top")]
    grasps = [f"pi_sgx_{hand}_{n}" for hand in ("l", "r") for n in ("2", "3")]
    schema = AbstractSchema(
        name="S_lrg_6.6.1", classes=("localize", "reach", "grasp"),
        policy={"000": "localize", "001": "reach", "011": "grasp"}, absorbing=("111",),
        instantiations={"localize": (Instantiation(key="pi_l"),),
                        "reach": tuple(Instantiation(key=k) for k in reaches),
                        "grasp": tuple(Instantiation(key=k) for k in grasps)})
    learner = SchemaLearner(schema, LearnerConfig(seed=0))
    rng = np.random.default_rng(7)
    p_reach = {k: float(rng.uniform(0.3, 1)) for k in reaches}
    p_grasp = {(r, g): float(rng.uniform(0, 1)) for r in reaches for g in grasps}
    # teach the estimator these probabilities exactly: one experience per action, k = 1 finds it
    est = KnnEstimator(schema, KnnConfig(k=1))
    loc = Action("localize", "pi_l")
    est.add(Experience(UnderlyingState(0), None, loc, 1.0))
    for r in reaches:
        ra = Action("reach", r)
        est.add(Experience(UnderlyingState(0b001, (loc,)), None, ra, p_reach[r]))
        for g in grasps:
            est.add(Experience(UnderlyingState(0b011, (loc, ra)), None, Action("grasp", g), p_grasp[(r, g)]))
    ps = learner.pstar(None, est)
    sixteen = {(r, g): p_reach[r] * p_grasp[(r, g)] for r in reaches for g in grasps}
    assert len(sixteen) == 16
    for r in reaches:
        assert ps.value(UnderlyingState(0b001, (loc,)), Action("reach", r)) == pytest.approx(
            max(v for (rr, _), v in sixteen.items() if rr == r))
    assert ps.value(UnderlyingState(0), loc) == pytest.approx(max(sixteen.values()))
