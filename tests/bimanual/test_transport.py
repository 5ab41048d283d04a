"""Object transport (section 5.5.4): the success model, the greedy learner and the experiment's
bookkeeping, on a made-up world of known reach; and on the simulator, one transport that reaches
its goal and one that drops the ball."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.bimanual.transport import (GOAL_TOLERANCE_M, GRASP_NAMES, Attempt, SuccessModel, attempt, choose, goals,
                                    grasp, judge, learn, trial_seed)
from cbl.bimanual.transport_experiment import (Experiment, GraspSpan, evaluate, reachable_span, spans_of,
                                               survey_items)
from cbl.errors import CblError
from tests.cli import cbl

# A made-up line: the left hand alone reaches y >= 0, the right hand alone y <= 0, both hands
# between -0.3 and 0.3.
REACH = {"left_gravity": lambda y: y >= 0.0, "right_gravity": lambda y: y <= 0.0,
         "left_right": lambda y: abs(y) <= 0.3}
HELD = ["objective-holds"] * 3


def made_up(g: str, y: float, seed: int) -> Attempt:
    ok = REACH[g](y)
    return Attempt(grasp=g, goal_y_m=y, seed=seed, success=ok, reason="" if ok else "step 3 ended timeout",
                   statuses=HELD, states=["10000001111"] * 3, ball_m=[0.5, y, 1.25], reach_error_m=0.0, ball_error_m=0.0,
                   physics_fault=False, simulated_s=1.0, wall_s=0.0)


def test_the_estimate_is_the_distance_weighted_average_of_the_two_nearest():
    """Weights 1/d over the two nearest experiences of the grasp; a third, farther, is ignored;
    an experience at the goal decides; a grasp never tried estimates 1."""
    m = SuccessModel()
    m.add("left_gravity", 0.0, True)
    m.add("left_gravity", 1.0, False)
    m.add("left_gravity", 2.0, True)
    # at 0.25: (1/0.25 * 1 + 1/0.75 * 0) / (1/0.25 + 1/0.75)
    assert m.estimate("left_gravity", 0.25)[0] == pytest.approx(4 / (4 + 4 / 3))
    assert m.estimate("left_gravity", 1.0)[0] == pytest.approx(0.0, abs=1e-5)
    assert m.estimate("left_gravity", [1.5])[0] == pytest.approx(0.5)   # 1.0 and 2.0, equally near
    assert m.estimate("right_gravity", 0.3)[0] == 1.0


def test_choose_takes_the_best_and_breaks_ties_at_random_reproducibly():
    """Untried grasps tie at 1: the pick among them depends only on the generator's seed; a grasp
    estimated higher than the rest is chosen."""
    picks = {choose(SuccessModel(), 0.0, np.random.default_rng(s))[0] for s in range(20)}
    assert picks == set(GRASP_NAMES)
    assert choose(SuccessModel(), 0.0, np.random.default_rng(3)) == choose(SuccessModel(), 0.0, np.random.default_rng(3))
    m = SuccessModel()
    for g in ("left_gravity", "right_gravity"):
        m.add(g, 0.0, False)
    assert choose(m, 0.1, np.random.default_rng(0))[0] == "left_right"


@pytest.mark.parametrize("radius_m", [None, 0.2])
def test_the_learner_finds_each_grasps_region_on_a_made_up_line(radius_m):
    """Greedy on either estimate, over trials 21-30 of twelve experiments the chosen grasp
    reaches its goal at least 85% of the time and 25 points above a random grasp (each grasp's
    outcome on each goal is known here); the goals and seeds are the experiment's own."""
    span = (-0.6, 0.6)
    chosen, random = [], []
    for seed in range(12):
        trials = learn(seed=seed, trials=30, span=span, run=made_up, radius_m=radius_m)
        late = trials[20:]
        chosen += [t.attempt.success for t in late]
        random += [np.mean([REACH[g](t.goal_y_m) for g in GRASP_NAMES]) for t in late]
        assert [t.goal_y_m for t in trials] == goals(seed, 30, span)
        assert all(t.attempt.seed == trial_seed(seed, t.index) for t in trials)
    assert np.mean(chosen) >= 0.85 and np.mean(chosen) - np.mean(random) >= 0.25, (np.mean(chosen), np.mean(random))


def test_the_optimistic_estimate_forgets_a_failure_far_away():
    """One failure at y -0.5: the thesis's estimate is 0 everywhere, the optimistic one 0 at the
    failure, the prior 1 beyond the radius, and between as an experience at the radius weighs."""
    thesis, optimistic = SuccessModel(), SuccessModel(radius_m=0.2)
    for m in (thesis, optimistic):
        m.add("right_gravity", -0.5, False)
    assert thesis.estimate("right_gravity", 0.4)[0] == 0.0
    assert optimistic.estimate("right_gravity", [-0.5, 0.4])[0] == pytest.approx(0.0, abs=1e-5)
    assert optimistic.estimate("right_gravity", 0.4)[0] == 1.0
    # 0.1 from the failure: weights 1/0.1 (failure) and 1/0.2 (prior)
    assert optimistic.estimate("right_gravity", -0.4)[0] == pytest.approx(5 / 15)


def test_a_resumed_experiment_replays_its_trials_and_ends_the_same():
    """Trials already run are replayed into the model, not run again, and the rest are what an
    uninterrupted experiment runs; trials of another experiment are refused."""
    full = learn(seed=2, trials=12, span=(-0.6, 0.6), run=made_up)
    ran = []

    def counting(g, y, seed):
        ran.append((g, y))
        return made_up(g, y, seed)

    resumed = learn(seed=2, trials=12, span=(-0.6, 0.6), run=counting, done=full[:7])
    assert resumed == full and len(ran) == 5
    with pytest.raises(ValueError, match="trial 1 on disk"):
        learn(seed=3, trials=12, span=(-0.6, 0.6), run=made_up, done=full[:7])


def test_judge_names_the_first_reason_a_transport_failed():
    """A re-grasp step that did not reach its objective, a program that stopped before the reach,
    a reach that ended short of its goal (converged or out of time), a hand off the ball, a ball
    far from the goal; a reach out of time but within its threshold succeeds."""
    both = grasp("left_right")
    at = (0.01, 0.02)
    assert judge(both, HELD, "10000001111", at, 0.01) == ""
    assert judge(both, ["objective-holds", "objective-holds", "timeout"], "10000001111", at, 0.01) == ""
    assert judge(both, ["objective-holds", "timeout", "objective-holds"], "10000001111", at, 0.0) == \
        "step 2 (the re-grasp) ended timeout"
    assert "before the reach" in judge(both, ["objective-holds", "physics-fault"], "10000001111", None, 0.0)
    assert "short of its goal (3.0 cm off)" in judge(both, HELD, "10000001111", (0.03, 0.02), 0.0)
    assert "short of its goal (no value)" in judge(both, HELD, "10000001111", (None, 0.02), 0.0)
    assert "right hand" in judge(both, HELD, "00000000001", at, 0.0)            # CONTACT RIGHT clear
    assert judge(grasp("left_gravity"), HELD, "00000000001", at, 0.0) == ""     # the left hand alone carries
    assert "from the goal" in judge(both, HELD, "10000001111", at, GOAL_TOLERANCE_M + 0.01)


def test_survey_spans_and_the_random_baseline():
    """The survey tries every grasp at each goal with one seed per goal; the span runs from the
    least to the greatest goal any grasp reached; the random baseline is the mean of the three
    grasps' outcomes on each evaluated goal."""
    items = survey_items(seed=0, step=0.2)
    assert len(items) == 9 * 3 and {i.params.goal_y_m for i in items} == {round(-0.8 + 0.2 * k, 6) for k in range(9)}
    seeds = {}
    for i in items:
        seeds.setdefault(i.params.goal_y_m, set()).add(i.seed)
    assert all(len(s) == 1 for s in seeds.values()) and len({next(iter(s)) for s in seeds.values()}) == 9
    survey = [made_up(i.params.grasp, i.params.goal_y_m, i.seed) for i in items]
    spans = spans_of(survey)
    assert reachable_span(spans) == (-0.8, 0.8)
    assert spans[GRASP_NAMES.index("left_right")].reached_y_m == pytest.approx([-0.2, 0.0, 0.2])
    with pytest.raises(CblError, match="no grasp reached"):
        reachable_span([GraspSpan(grasp=g, reached_y_m=[], failed_y_m=[0.0]) for g in GRASP_NAMES])

    trials = learn(seed=1, trials=6, span=(-0.6, 0.6), run=made_up)
    e = Experiment(seed=1, trials=trials)
    base = {(1, t.index, g): made_up(g, t.goal_y_m, 0) for t in trials for g in GRASP_NAMES if g != t.chosen}
    ev = evaluate(e, base, 3, 6)
    window = trials[2:]
    assert ev.chosen_success == pytest.approx(np.mean([t.attempt.success for t in window]))
    assert ev.random_success == pytest.approx(np.mean([np.mean([REACH[g](t.goal_y_m) for g in GRASP_NAMES])
                                                      for t in window]))


@pytest.mark.sim
def test_the_left_hand_carries_the_ball_and_both_hands_lose_it_far_to_the_left():
    """On the simulator: the left hand alone, after the right hand leaves the ball to it, carries
    the ball 40 cm to the left within 5 cm (and it still rests on that hand: carried by its
    centroid alone, the palm tilted and the ball ended 5.4 cm off); both hands holding it cannot
    take it 50 cm to the left: the right hand comes off the ball; they take it 10 cm."""
    left = attempt("left_gravity", 0.4, seed=0)
    assert left.success, left.reason
    assert left.states[2][-1] == "1" and left.states[2][-4] == "1"   # the re-grasp: CONTACT LEFT, GRASP LEFT/GRAV
    assert abs(left.ball_m[1] - 0.4) < 0.05 and left.ball_m[2] > 1.15 and not left.physics_fault
    both = attempt("left_right", 0.5, seed=0)
    assert not both.success and "right hand no longer touches" in both.reason
    # at y 0.1 the goal is Table 5.6's x_obj: at_goal and at_obj are one objective, and the
    # step's result names it for the objective the step runs until
    mid = attempt("left_right", 0.1, seed=0)
    assert mid.reach_error_m is not None and mid.reach_error_m < 0.02 and mid.success, mid.reason


@pytest.mark.parametrize("args, says", [
    (["--survey-step", "0"], "--survey-step must be in (0, 0.8] m, got 0"),
    (["--trials", "10", "--evaluate-from", "11"], "--evaluate-from must be in 1..10"),
    (["--radius-m", "-1"], "--radius-m must be positive"),
])
def test_bad_options_are_usage_errors_before_anything_runs(tmp_path, args, says):
    """Each exits 2 with its one-line message and writes nothing."""
    r = cbl("experiment", "transport", *args, "--out", tmp_path / "out")
    assert r.returncode == 2 and says in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()
