"""grasp.json: small without traces, and a trial whose residuals have no value reads back."""

from __future__ import annotations

from cbl.experiments.grasp import GraspExperiment
from cbl.experiments.grasp_trial import TrialOutcome


def _outcome(**kw) -> TrialOutcome:
    base = dict(index=0, tilt_rad=0.1, azimuth_rad=0.0, orientation_before_rad=1.4,
                orientation_after_rad=1.57, reached=True, touched=False, converged=False,
                status="timeout", force_residual=None, moment_residual_nm=None, contacts_touching=0,
                object_moved_m=0.0, wall_s=1.0, simulated_s=1.0, force_residual_trace=[0.1] * 1000)
    base.update(kw)
    return TrialOutcome(**base)


def test_grasp_json_without_traces_round_trips_with_no_value_residuals():
    """Dumped without traces (the default of the command), a no-value trial reads back as None."""
    exp = GraspExperiment(object="towel_roll", contacts=2, trials=1, seed=0, max_tilt_rad=1.0, converged=0,
                          good=0, good_band_rad=0.35, mean_wall_s=1.0, outcomes=[_outcome()])
    exclude = {"outcomes": {"__all__": {"force_residual_trace", "moment_residual_trace", "force_error_trace_n"}}}
    text = exp.model_dump_json(indent=2, exclude=exclude)
    assert len(text) < 2000
    back = GraspExperiment.model_validate_json(text)
    assert back.outcomes[0].force_residual is None and back.outcomes[0].force_residual_trace == []
