"""k-NN estimates of P(success | s, c, a) on hand-computed cases (section 7.2.3), and the outcome map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.learning.instantiation import Action, Instantiation, ParameterRange
from cbl.learning.knn import Experience, KnnConfig, KnnEstimator
from cbl.learning.outcome import action_outcome, graded_outcome
from cbl.learning.schema import AbstractSchema, ContextFeature
from cbl.learning.state import UnderlyingState

THETA = ParameterRange(name="theta", low=0.0, high=2.0)   # width 2: distance 1 per 2 rad
KAPPA = ParameterRange(name="kappa", low=0.0, high=1.0)


def schema(context_scale: float = 1.0) -> AbstractSchema:
    return AbstractSchema(
        name="S", classes=("reach", "grasp"), policy={"00": "reach", "01": "grasp"}, absorbing=("11",),
        context=(ContextFeature(name="c", sensor="sigma_c(cam_l)", scale=context_scale),),
        instantiations={"reach": (Instantiation(key="r", parameters=(THETA, KAPPA)),
                                  Instantiation(key="p", parameters=(KAPPA,))),
                        "grasp": (Instantiation(key="g"),)})


S0 = UnderlyingState(0)


def reach(theta, kappa):
    return Action("reach", "r", (theta, kappa))


def test_mean_of_the_k_nearest_by_range_scaled_euclidean_distance():
    """With theta scaled by its 2 rad range, the 2 nearest of three experiences are averaged."""
    est = KnnEstimator(schema(), KnnConfig(k=2))
    for theta, kappa, y in [(0.0, 0.0, 1.0), (2.0, 0.0, 0.0), (0.0, 0.6, 0.5)]:
        est.add(Experience(S0, (0.0,), reach(theta, kappa), y))
    # query (0.8, 0.2): scaled distances sqrt(0.16+0.04)=0.447, sqrt(0.36+0.04)=0.632, sqrt(0.16+0.16)=0.566
    assert est.distances(S0, (0.0,), reach(0.8, 0.2)) == pytest.approx([math.sqrt(0.2), math.sqrt(0.4), math.sqrt(0.32)])
    assert est.p_success(S0, (0.0,), reach(0.8, 0.2)) == pytest.approx((1.0 + 0.5) / 2)


def test_the_optimistic_estimate_counts_the_prior_among_the_near_experiences():
    """Within the radius the prior counts as w more neighbours; beyond it, an experience is no
    neighbour. With k 2, radius 0.5, w 0.5 and the prior 1: amid 0.2 and 0.4 (both near),
    (0.2 + 0.4 + 0.5) / 2.5; with only the 0.4 near, (0.4 + 0.5) / 1.5; with none near, the prior.
    The thesis's estimate at the last query is still the mean of the two nearest, however far."""
    est = KnnEstimator(schema(), KnnConfig(k=2, optimistic_radius=0.5, optimistic_weight=0.5))
    est.add(Experience(S0, (0.0,), reach(0.0, 0.0), 0.2))
    est.add(Experience(S0, (0.0,), reach(0.0, 0.3), 0.4))
    assert est.p_optimistic(S0, (0.0,), reach(0.0, 0.1)) == pytest.approx(1.1 / 2.5)
    assert est.p_optimistic(S0, (0.0,), reach(0.0, 0.7)) == pytest.approx(0.9 / 1.5)   # distances 0.7, 0.4
    assert est.p_optimistic(S0, (0.0,), reach(2.0, 1.0)) == 1.0
    assert est.p_success(S0, (0.0,), reach(2.0, 1.0)) == pytest.approx(0.3)


def test_inverse_distance_weighting():
    """Weights 1/d over the k nearest: (1/0.1 * 1 + 1/0.3 * 0) / (1/0.1 + 1/0.3) = 0.75."""
    est = KnnEstimator(schema(), KnnConfig(k=2, weighting="inverse-distance"))
    est.add(Experience(S0, (0.0,), reach(0.0, 0.1), 1.0))
    est.add(Experience(S0, (0.0,), reach(0.0, 0.5), 0.0))
    assert est.p_success(S0, (0.0,), reach(0.0, 0.2)) == pytest.approx(0.75)
    # an exact match dominates through the distance floor
    assert est.p_success(S0, (0.0,), reach(0.0, 0.1)) == pytest.approx(1.0, abs=1e-4)


def test_context_scale_and_parameter_scale_override_change_which_neighbours_are_nearest():
    """The context's stated scale and a per-parameter override enter the distance as written."""
    data = [(0.0, (0.0,), 1.0), (0.4, (1.0,), 0.0)]   # (kappa, context, outcome)

    def estimate(context_scale, overrides):
        est = KnnEstimator(schema(context_scale), KnnConfig(k=1, parameter_scale=overrides))
        for kappa, c, y in data:
            est.add(Experience(S0, c, Action("reach", "p", (kappa,)), y))
        return est.p_success(S0, (1.0,), Action("reach", "p", (0.1,)))

    # scale 1: distances sqrt(0.01 + 1) vs 0.3 -> the second; context scale 10: 0.1005 vs 0.3 -> the first
    assert estimate(1.0, {}) == 0.0
    assert estimate(10.0, {}) == 1.0
    # kappa measured in units of 0.05: distances sqrt(4 + 1) = 2.24 vs 6 -> the first again
    assert estimate(1.0, {"p.kappa": 0.05}) == 1.0


def test_only_the_same_template_reached_the_same_way_are_neighbours_and_the_prior_fills_the_rest():
    """A template never tried gets the prior; a grasp after one reach template is not a neighbour of one after another."""
    est = KnnEstimator(schema(), KnnConfig(k=3, prior=0.7))
    assert est.p_success(S0, None, reach(1.0, 0.5)) == 0.7
    est.add(Experience(S0, None, reach(1.0, 0.5), 0.0))
    assert est.p_success(S0, None, reach(0.0, 0.0)) == 0.0         # fewer than k: the mean of those there are
    assert est.p_success(S0, None, Action("reach", "p", (0.5,))) == 0.7
    after_r = UnderlyingState(0b01, (reach(1.0, 0.5),))
    after_p = UnderlyingState(0b01, (Action("reach", "p", (0.5,)),))
    est.add(Experience(after_r, (0.0,), Action("grasp", "g"), 0.9))
    assert est.p_success(after_r, (0.0,), Action("grasp", "g")) == 0.9
    assert est.p_success(after_p, (0.0,), Action("grasp", "g")) == 0.7


def test_the_path_parameters_are_features_of_the_grasp_query():
    """Two grasps after reaches at theta 0 and 2: a grasp after a reach at theta 0.2 takes the first's outcome."""
    est = KnnEstimator(schema(), KnnConfig(k=1))
    for theta, y in [(0.0, 0.8), (2.0, 0.1)]:
        est.add(Experience(UnderlyingState(0b01, (reach(theta, 0.5),)), (0.0,), Action("grasp", "g"), y))
    assert est.p_success(UnderlyingState(0b01, (reach(0.2, 0.5),)), (0.0,), Action("grasp", "g")) == 0.8
    assert est.p_success(UnderlyingState(0b01, (reach(1.9, 0.5),)), (0.0,), Action("grasp", "g")) == 0.1


def test_unknown_context_adds_no_distance_and_a_wrong_context_size_is_refused():
    """A query before the context is read compares parameters only; a context of the wrong size raises."""
    est = KnnEstimator(schema(), KnnConfig(k=1))
    est.add(Experience(S0, (5.0,), Action("reach", "p", (0.2,)), 0.3))
    est.add(Experience(S0, (0.0,), Action("reach", "p", (0.9,)), 0.6))
    assert est.p_success(S0, None, Action("reach", "p", (0.25,))) == 0.3
    with pytest.raises(ValueError, match="context has 2 numbers"):
        est.p_success(S0, (0.0, 1.0), Action("reach", "p", (0.25,)))


def test_graded_outcome_falls_from_one_and_is_inversely_proportional_at_large_error():
    """1/(1 + e/e0): 1 at zero error, 1/2 at e0, about e0/e far above it; non-grasp outcomes are 1/0 by T'."""
    assert graded_outcome(0.0, 0.002) == 1.0
    assert graded_outcome(0.002, 0.002) == 0.5
    assert graded_outcome(0.2, 0.002) == pytest.approx(0.002 / 0.2, rel=0.02)
    assert graded_outcome(math.nan, 0.002) == 0.0
    assert action_outcome(True, None, None) == 1.0 and action_outcome(False, None, None) == 0.0
    assert action_outcome(True, 0.006, 0.002) == 0.25
    assert action_outcome(False, 0.0001, 0.002) == 0.0   # a grasp that did not converge failed


def test_a_batch_of_queries_estimates_what_each_query_alone_does():
    """``estimates`` over pairs of several states and templates (one never tried) gives exactly the
    single-query p_success and p_optimistic, with either weighting."""
    rng = np.random.default_rng(3)
    after = UnderlyingState(0b01, (reach(0.5, 0.5),))
    for config in (KnnConfig(k=3), KnnConfig(k=2, weighting="inverse-distance")):
        est = KnnEstimator(schema(), config)
        for _ in range(12):
            est.add(Experience(S0, (float(rng.uniform()),), reach(*rng.uniform(0, 1, 2)), float(rng.uniform())))
            est.add(Experience(after, (0.3,), Action("grasp", "g", ()), float(rng.uniform())))
        pairs = [(S0, reach(*rng.uniform(0, 1, 2))) for _ in range(5)] + [(after, Action("grasp", "g", ())),
                                                                          (S0, Action("reach", "p", (0.4,)))]
        for optimistic, single in ((False, est.p_success), (True, est.p_optimistic)):
            batch = est.estimates((0.3,), pairs, optimistic=optimistic)
            assert list(batch) == [single(s, (0.3,), a) for s, a in pairs]
            assert batch[-1] == config.prior   # template p has no experience
