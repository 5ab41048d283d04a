"""Real grasp trials through the trial runner: the same outcomes with 1 and 2 workers."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from cbl.experiments.backend import InProcess, ProcessPool
from cbl.experiments.grasp import GraspTrials, run_experiment, sample_poses
from cbl.experiments.runner import without_timing

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.sim
def test_two_grasp_trials_same_outcomes_for_one_and_two_workers(tmp_path):
    """Trials 0 and 1 of Experiment 1 (seed 0) end the same, cycle for cycle, one after the
    other in one process and at once on two spawned workers."""
    runs = {}
    for name, backend in (("one", InProcess()), ("two", ProcessPool(2))):
        runs[name] = run_experiment("towel_roll", 2, 2, 0, math.radians(60), root=ROOT, backend=backend,
                                    out=tmp_path / name)
    work = GraspTrials("towel_roll", 2, "side", ROOT)
    one, two = ([without_timing(work, o) for o in runs[k].outcomes] for k in ("one", "two"))
    assert one == two
    assert [o["tilt_rad"] for o in one] == [p.tilt_rad for p in sample_poses(2, 0, math.radians(60), 0.0)]
    assert all(len(o["force_residual_trace"]) > 0 for o in one)  # the sliding grasp ran
    assert runs["one"].converged == runs["two"].converged
