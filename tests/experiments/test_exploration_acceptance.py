"""Chapter 8's acceptance on hand-made records: a greedy experiment that settles and one that does
not, curiosity ahead of random and behind it, and the separate evaluation from a sweep."""

from __future__ import annotations

from cbl.experiments.exploration_acceptance import (Evaluation, curiosity_acceptance, evaluation_from_sweep,
                                                    exploration_acceptance, greedy_acceptance)
from cbl.experiments.lrg_learning import LrgRecord, LrgResults

TWO, THREE = "close_slide2", "close_slide"
EVALUATED = {TWO: Evaluation(TWO, {"theta": 1.571, "kappa": 0.5}, 0.59, 3, "sweep2"),
             THREE: Evaluation(THREE, {"theta": 0.0, "kappa": 0.75}, 0.64, 1, "sweep3")}


def _record(mode, e, t, grasp, two, three, fault=False):
    return LrgRecord(mode=mode, experiment=e, trial=t, grasp=grasp, estimates={TWO: two, THREE: three},
                     physics_fault=fault)


def test_a_greedy_experiment_that_keeps_one_grasp_and_underestimates_the_other_meets_it():
    settled = [_record("greedy", 0, t, TWO if t < 3 or t == 11 else THREE, 0.2, 0.7) for t in range(20)]
    split = [_record("greedy", 1, t, (TWO, THREE)[t % 2], 0.5, 0.5) for t in range(20)]
    lines = greedy_acceptance(settled + split, EVALUATED)
    assert "exp 0: close_slide 9/10 (settled); close_slide2 estimated 0.200 < evaluated 0.590" in lines[1]
    assert "exp 1:" in lines[2] and "5/10 (not settled)" in lines[2]
    assert lines[-1].strip() == "met in 1 of 2 experiments"


def test_settling_on_a_grasp_whose_rival_is_estimated_as_well_as_measured_does_not_meet_it():
    rs = [_record("greedy", 0, t, THREE, 0.6, 0.7) for t in range(12)]
    lines = greedy_acceptance(rs, EVALUATED)
    assert "close_slide2 estimated 0.600 >= evaluated 0.590" in lines[1]
    assert lines[-1].strip() == "met in 0 of 1 experiments"


def test_physics_faults_do_not_count_among_the_last_ten_trials():
    rs = [_record("greedy", 0, t, THREE, 0.1, 0.7) for t in range(12)]
    rs += [_record("greedy", 0, t, TWO, 0.1, 0.7, fault=True) for t in range(12, 16)]
    assert "close_slide 6/6 (settled)" in greedy_acceptance(rs, EVALUATED)[1]


def _rising(mode, speed, experiments=2, trials=40):
    """Estimates that rise linearly to 0.6 (three contacts) and 0.55 (two) at ``speed`` per trial."""
    return [_record(mode, e, t, THREE, min(0.55, speed * t / 2), min(0.6, speed * t)) for e in range(experiments)
            for t in range(trials)]


def test_curiosity_whose_estimates_rise_faster_than_random_and_end_good_meets_it():
    lines = curiosity_acceptance(_rising("curiosity", 0.06), _rising("random", 0.02), 40, EVALUATED)
    text = "\n".join(lines)
    assert "close_slide (found first), trials 5-15" in text and "close_slide2 (the other), trials 20-40" in text
    assert "curiosity's estimates rise faster: yes" in text
    assert "curiosity ends with good instantiations of both grasps: yes" in text


def test_curiosity_behind_random_does_not_meet_it():
    text = "\n".join(curiosity_acceptance(_rising("curiosity", 0.01), _rising("random", 0.06), 40, EVALUATED))
    assert "curiosity's estimates rise faster: no" in text
    # 0.4 after 40 trials at 0.01 a trial, against 0.64 measured: not good
    assert "curiosity ends with good instantiations of both grasps: no" in text


def test_the_separate_evaluation_is_the_sweeps_best_cell_without_faults():
    """Faults are left out, and a grasp that did not hold succeeds 0 whatever its residual."""
    def cell(theta, outcome, fault=False, grasped=True):
        return LrgRecord(mode="sweep", experiment=0, trial=0, parameters={"theta": theta, "kappa": 0.5},
                         outcome=outcome, grasped=grasped, physics_fault=fault)
    sweep = LrgResults(seed=0, experiments=1, trials=1, records=[
        cell(0.0, 0.4), cell(0.0, 0.6), cell(1.0, 0.9, fault=True), cell(1.0, 0.3), cell(1.5, 0.45),
        cell(0.5, 0.95, grasped=False)])
    ev = evaluation_from_sweep(TWO, sweep, "here")
    assert (ev.parameters["theta"], ev.success, ev.trials) == (0.0, 0.5, 2)
    assert evaluation_from_sweep(TWO, LrgResults(seed=0, experiments=1, trials=1), "here") is None


def test_the_acceptance_names_what_the_run_has():
    results = LrgResults(seed=0, experiments=2, trials=40,
                         records=_rising("curiosity", 0.06) + _rising("random", 0.02))
    text = exploration_acceptance(results, {})
    assert "greedy" not in text and "curiosity against random" in text
    assert "no separate evaluation" in text


def test_the_heading_says_how_many_experiments_stopped_short():
    partial = [r for r in _rising("random", 0.02, experiments=3) if r.experiment < 2 or r.trial < 11]
    lines = curiosity_acceptance(_rising("curiosity", 0.06), partial, 40, EVALUATED)
    assert lines[0] == "curiosity against random (2 and 3 (1 partial) experiments):"
