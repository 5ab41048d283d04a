"""Section 7.5's test phase on a fake runner: a learner trained on two objects lifts two objects
it never saw more often than a learner without experience, and the comparison reads it (no
simulation)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.cli.main import main
from cbl.errors import UsageError
from cbl.experiments.generalization import GeneralizationResults, load_results, run_test_phase
from cbl.experiments.generalization_figures import (Interval, acceptance, compare, comparisons, draw, mean_interval,
                                                     table_7_1)
from cbl.experiments.lrg_learning import LrgRecord, run_learning
from cbl.experiments.presentation import Shown, shown_in
from cbl.learning.from_cbl import load_schema
from tests.learning.test_robot_lift import LiftRunner
from tests.learning.test_robot_process import SCHEMA

# (sigma_ecc, sigma_len [m], sigma_phi [rad]) the fake's vision reads for each object
FEATURES = {"butter_cracker_box": (3.4, 0.28, 0.0), "grocery_19": (1.25, 0.097, 1.57),
            "grocery_04": (3.2, 0.24, 0.05), "grocery_23": (1.29, 0.126, 1.57)}
TRAINING = (Shown("butter_cracker_box", "lying"), Shown("grocery_19", "standing"))
TEST = ["grocery_04:lying", "grocery_23:standing"]
pytestmark = pytest.mark.slow   # a 40-trial training run on the fake: seconds


class Objects(LiftRunner):
    """The lift holds when the reach went at most 0.35 along the major axis, on every object;
    the context is the object's coarse features."""

    def __init__(self, schedule=TRAINING, seed=0):
        super().__init__(drops_beyond=0.35)
        self.schedule, self.begun = schedule, []

    def begin(self, experiment, trial):
        super().begin(experiment, trial)
        self.shown = shown_in(self.schedule, trial)
        self.begun.append((experiment, trial))

    def read(self, sensor):
        ecc, length, phi = FEATURES[self.shown.object]
        values = {"sigma_ecc(cam_l, cam_r)": (ecc,), "sigma_len(cam_l, cam_r)": (length,),
                  "sigma_phi(cam_l, cam_r)": (phi,)}
        return values[sensor] if sensor in values else super().read(sensor)


@pytest.fixture(scope="module")
def schema():
    return load_schema(SCHEMA, "S_lrght2g")


@pytest.fixture(scope="module")
def tested(schema, tmp_path_factory):
    train = tmp_path_factory.mktemp("train")
    run_learning(schema, Objects, train, experiments=1, trials=40, seed=3, contacts=2, schema_name="S_lrght2g",
                 present=",".join(map(str, TRAINING)))
    out = tmp_path_factory.mktemp("test")
    results = run_test_phase(schema, Objects, train / "schema" / "exp0", TEST, out, per_object=6, seed=1)
    return train, out, results


def test_the_schema_scales_each_feature_by_the_plan_s_range(schema):
    import json
    plan = json.load(open("experiments/generalization/plan.json"))
    scales = {f.sensor.split("(")[0]: f.scale for f in schema.context}
    assert scales == pytest.approx({"sigma_ecc": plan["scale"]["eccentricity"], "sigma_len": plan["scale"]["length_m"],
                                    "sigma_phi": plan["scale"]["elevation_rad"]}, abs=1e-3)


def test_every_test_object_runs_with_and_without_experience_at_paired_places(tested):
    _, out, results = tested
    assert sorted((r.mode, r.shown, r.trial) for r in results.records) == \
        sorted((m, s, k) for m in ("with", "without") for s in TEST for k in range(6))
    assert {r.shown: r.experiment for r in results.records} == {TEST[0]: 0, TEST[1]: 1}
    # every record carries what the process measured in its own trial, whichever object it was
    assert all(r.steps and r.roll_xy_m is not None for r in results.records)
    grasped = [r for r in results.records if r.grasped]
    assert grasped and all(r.initial_moment_residual_nm is not None for r in grasped)
    assert load_results(out).model_dump() == results.model_dump()


def test_experience_carries_the_lift_to_objects_never_seen(tested):
    _, _, results = tested
    lifted = {m: np.mean([(r.success or 0) > 0 for r in results.of(m)]) for m in ("with", "without")}
    assert lifted["with"] >= 0.8 and lifted["with"] > lifted["without"] + 0.2
    assert all(r.parameters["kappa"] <= 0.35 for r in results.of("with"))


def test_a_test_phase_needs_a_learner_of_the_same_schema(tested, tmp_path):
    train, _, _ = tested
    with pytest.raises(UsageError, match="not a learner's folder"):
        run_test_phase(load_schema(SCHEMA, "S_lrght2g"), Objects, train, TEST, tmp_path, per_object=2, seed=0)
    with pytest.raises(UsageError, match="learned S_lrght2g, not S_lrght2"):
        run_test_phase(load_schema(SCHEMA, "S_lrght2"), Objects, train / "schema" / "exp0", TEST, tmp_path,
                       per_object=2, seed=0)


def test_a_training_run_that_stopped_short_is_refused_unless_asked_for(tested, schema, tmp_path):
    """A learner whose learning run recorded fewer trials than it planned (a killed run) is not
    tested by mistake: the test phase refuses it with the counts, and runs on it with
    partial_training."""
    import json
    import shutil

    train, _, _ = tested
    short = tmp_path / "train"
    shutil.copytree(train, short)
    path = short / "schema" / "exp0" / "lrg_records.json"
    kept = json.loads(path.read_text())
    kept["records"] = kept["records"][:25]
    path.write_text(json.dumps(kept))
    with pytest.raises(UsageError, match="stopped at 25 of 40 trials.*--partial-training"):
        run_test_phase(schema, Objects, short / "schema" / "exp0", TEST, tmp_path / "out", per_object=2, seed=0)
    results = run_test_phase(schema, Objects, short / "schema" / "exp0", TEST, tmp_path / "out", per_object=2, seed=0,
                             partial_training=True)
    assert len(results.records) == 2 * 2 * len(TEST)


def _record(mode, shown, k, residual, lifted):
    return LrgRecord(mode=mode, experiment=0, trial=k, shown=shown, initial_moment_residual_nm=residual,
                     success=1.0 if lifted else 0.0)


def test_the_comparison_takes_t_intervals_wilson_intervals_and_welch_s_test():
    from scipy import stats

    with_ = [_record("with", "a:standing", k, r, k < 3) for k, r in enumerate([0.001, 0.002, 0.0015, None])]
    without = [_record("without", "a:standing", k, r, k < 1) for k, r in enumerate([0.004, 0.005, 0.003, 0.006])]
    c = compare("a:standing", with_, without)
    assert c.residual_with.n == 3 and c.residual_with.mean == pytest.approx(0.0015)
    low, high = stats.t.interval(0.95, 2, loc=0.0015, scale=stats.sem([0.001, 0.002, 0.0015]))
    assert (c.residual_with.low, c.residual_with.high) == pytest.approx((low, high))
    want = stats.ttest_ind([0.004, 0.005, 0.003, 0.006], [0.001, 0.002, 0.0015], equal_var=False, alternative="greater")
    assert (c.t, c.p) == pytest.approx((want.statistic, want.pvalue))
    assert c.lift_with.mean == 0.75 and c.lift_with.n == 4 and 0 < c.lift_with.low < 0.75 < c.lift_with.high <= 1
    assert math.isnan(mean_interval([0.1]).low) and mean_interval([]).n == 0
    assert mean_interval([0.002] * 3) == Interval(0.002, 0.002, 0.002, 3)   # no spread, no warning


def test_the_acceptance_counts_a_tie_as_no_improvement(tmp_path):
    recs = []
    for s, (lw, lwo) in {"a:standing": (4, 1), "b:standing": (2, 2), "c:standing": (3, 0), "d:standing": (4, 3)}.items():
        recs += [_record("with", s, k, 0.001 + 0.0002 * k, k < lw) for k in range(4)]
        recs += [_record("without", s, k, 0.004 + 0.0002 * k, k < lwo) for k in range(4)]
    results = GeneralizationResults(seed=0, per_object=4, training="t", test=[f"{c}:standing" for c in "abcd"],
                                    records=recs)
    per, overall = comparisons(results)
    text = acceptance(per, overall)
    assert "ratio 0.30 (wanted at most 0.5: met), intervals apart (met)" in text
    assert "lift probability over all objects: with 0.812 (n=16), without 0.375 (n=16): higher (met)" in text
    assert "objects lifted more often with experience: 3 of 4 (wanted at least 3: met; a tie is no improvement)" in text
    assert table_7_1(per).splitlines()[2].startswith("| a:standing | 0.0013 (4) | 0.0043 (4) |")
    assert [p.name for p in draw(per, overall, tmp_path)] == ["fig_7_12.png", "fig_7_13.png", "fig_7_14.png"]


def test_the_command_tests_and_redraws(tested, capsys):
    _, out, _ = tested
    assert main(["experiment", "generalize", "--redraw", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| grocery_04:lying |" in text and "objects lifted more often with experience:" in text
    assert (out / "fig_7_12.png").exists()
    assert main(["experiment", "generalize", "--test", "--out", str(out)]) == 2
    assert "--test needs --training DIR" in capsys.readouterr().err


def test_the_test_phase_gives_the_same_records_on_two_workers(tested, schema, tmp_path):
    """Each test trial is its own work item: two worker processes record what one process did
    (apart from wall time), and a resumed phase runs nothing again."""
    from cbl.experiments.backend import ProcessPool

    train, _, one = tested
    two = run_test_phase(schema, Objects, train / "schema" / "exp0", TEST, tmp_path / "two", per_object=6, seed=1,
                         backend=ProcessPool(2))
    strip = lambda rs: sorted((r.model_dump(exclude={"wall_s"}) for r in rs), key=repr)  # noqa: E731
    assert strip(one.records) == strip(two.records)
    again = run_test_phase(schema, Objects, train / "schema" / "exp0", TEST, tmp_path / "two", per_object=6, seed=1,
                           resume=True)
    assert [r.wall_s for r in again.records] == [r.wall_s for r in two.records]
