"""The robot process of S_lrg read through a fake runner: states, context, errors, faults."""

from __future__ import annotations

import math

import pytest

from cbl.experiments.lrg_process import (GRASP_STEP, GRASPS, TEMPLATES, RobotProcess, RunReport, StepReport,
                                         opposition_deg)
from cbl.experiments.templates import program, template
from cbl.learning.errors import LearningError
from cbl.learning.from_cbl import load_schema
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.runtime.program import Program

SCHEMA = "schemas/localize_reach_grasp.cbl"


def initial_residual(theta):
    """The fake's moment residual where the close leaves the contacts [N m]: lowest at theta 0."""
    return 0.003 + 0.03 * theta


def final_residual(theta):
    """The fake's moment residual at the slide's end [N m]: nearly flat and lowest at theta pi/2,
    as the simulated sliding grasp's is (it does not rank the reaches as the initial one does)."""
    return 0.006 - 0.002 * theta


class FakeRunner:
    """Answers each template with a canned report of the S_lrg (3 contacts) or S_lrg2 (2)
    templates; the initial moment residual grows with theta, the final one falls a little."""

    def __init__(self, fault_on=None, reach_fails=False, contacts=3, holds=lambda theta: True):
        self.runs, self.fault_on, self.reach_fails, self.open = [], fault_on, reach_fails, False
        self.holds = holds  # theta -> whether the grasp after that reach holds
        self.roll_xy_m = (0.53, -0.07)
        self.theta = None
        self.reach, self.grasp = f"lrg_reach{contacts}", f"lrg_grasp{contacts}"
        self.opp = GRASPS[self.grasp]

    def begin(self, experiment, trial):
        assert not self.open
        self.open, self.theta = True, None

    def end(self):
        self.open = False

    def read(self, sensor):
        return {"sigma_cent3(cam_l, cam_r)": (0.53, -0.07, 0.97), "sigma_maj3(cam_l, cam_r)": (0.0, 0.0, 0.12)}[sensor]

    def run(self, name, values):
        self.runs.append((name, dict(values)))
        if name == self.fault_on:
            return RunReport((StepReport(None, "physics-fault", False, False, {},
                                         "physics fault: towel_roll speed 12.5 over the bound 5"),))
        opp = self.opp
        if name == self.reach:
            self.theta = values["theta"]
            ok = not self.reach_fails
            return RunReport(tuple(StepReport("converged", "converged" if ok else "timeout", ok, ok, {})
                                   for _ in range(3)))
        if name == self.grasp and self.theta is None:   # no reach before: the fingers close on air
            return RunReport((StepReport(opp.close_step, "timeout", False, False, {}),
                              StepReport(opp.grasp_step, "timeout", False, False,
                                         {opp.force_term: 0.9, opp.moment_term: 0.05})))
        if name == self.grasp:
            tips = ((0.05, 0, 1), (-0.05, 0.02, 1), (-0.05, -0.02, 1)) if len(opp.contacts) == 3 else \
                ((0.05, 0, 1), (-0.05, 0, 1))
            held = self.holds(self.theta)
            return RunReport((StepReport(opp.close_step, "timeout", False, False, {}),
                              StepReport(opp.grasp_step, "objective-holds" if held else "stalled", held, held,
                                         {opp.force_term: 0.02, opp.moment_term: final_residual(self.theta)})),
                             first_errors={opp.moment_term: initial_residual(self.theta)}, tips_m=tips, axis=(0, 0, 1))
        return RunReport((StepReport("tracked", "objective-holds", True, True, {}),))


@pytest.fixture(scope="module")
def schema():
    return load_schema(SCHEMA, "S_lrg")


@pytest.mark.parametrize("contacts, name", [(3, "S_lrg"), (2, "S_lrg2")])
def test_a_trial_sets_each_bit_reads_the_context_and_grades_the_grasp(contacts, name):
    """A full trial of S_lrg (3 contacts) or S_lrg2 (2) reaches 111, reads the six context numbers
    after the track, and the grasp's error is its initial moment residual; the final residuals and
    the opposition's angle are measured."""
    schema = load_schema(SCHEMA, name)
    runner = FakeRunner(contacts=contacts)
    process = RobotProcess(schema, runner)
    learner = SchemaLearner(schema, LearnerConfig(seed=3))
    rec = learner.run_trial(process)
    assert rec.states == ["000", "001", "011", "111"] and rec.reached_absorbing
    assert rec.context == [0.53, -0.07, 0.97, 0.0, 0.0, 0.12]
    theta = rec.actions[1].parameters["theta"]
    assert [r[0] for r in runner.runs] == ["lrg_track", f"lrg_reach{contacts}", f"lrg_grasp{contacts}"]
    assert runner.runs[1][1] == rec.actions[1].parameters
    assert rec.actions[2].error == pytest.approx(initial_residual(theta))
    m = process.measures[(0, 0)]
    assert m.initial_moment_residual_nm == pytest.approx(initial_residual(theta))
    assert m.final_moment_residual_nm == pytest.approx(final_residual(theta))
    assert m.final_force_residual == 0.02 and m.angle_deg == pytest.approx(90.0)


def test_the_final_grade_reports_the_slides_end(schema):
    """With grade "final" the grasp's error is the moment residual at the slide's end."""
    learner = SchemaLearner(schema, LearnerConfig(seed=3))
    rec = learner.run_trial(RobotProcess(schema, FakeRunner(), grade="final"))
    assert rec.actions[2].error == pytest.approx(final_residual(rec.actions[1].parameters["theta"]))


def test_a_failed_reach_ends_the_trial_without_its_bit(schema):
    """A reach whose steps time out leaves the state at 001 and the grasp never runs."""
    runner = FakeRunner(reach_fails=True)
    rec = SchemaLearner(schema, LearnerConfig(seed=0)).run_trial(RobotProcess(schema, runner))
    assert rec.states == ["000", "001", "001"] and not rec.reached_absorbing
    assert [r[0] for r in runner.runs] == ["lrg_track", "lrg_reach3"]


def test_a_physics_fault_is_reported_and_kept_out_of_experience(schema):
    """A physics-fault step becomes the trial's fault with the watchdog's fields; the estimator learns nothing."""
    learner = SchemaLearner(schema, LearnerConfig(seed=0))
    rec = learner.run_trial(RobotProcess(schema, FakeRunner(fault_on="lrg_reach3")))
    assert rec.physics_fault is not None and rec.physics_fault.body == "towel_roll"
    assert rec.physics_fault.quantity == "speed" and rec.physics_fault.value == 12.5
    assert learner.estimator.count == 0


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_learner_learns_the_reach_with_the_lowest_initial_residual(schema, seed):
    """Graded by the initial moment residual (the default), 20 greedy trials end choosing theta
    near 0, where the fake's initial residual is lowest, although its final residual is lowest at
    pi/2: the last five choices' mean is under 0.35 rad."""
    learner = SchemaLearner(schema, LearnerConfig(seed=seed))
    learner.run(RobotProcess(schema, FakeRunner()), 20)
    late = [r.actions[1].parameters["theta"] for r in learner.records[-5:]]
    assert sum(late) / len(late) < 0.35


def test_graded_by_the_final_residual_the_learner_goes_the_other_way(schema):
    """Graded by the final residual the same learner ends above pi/4: the map the default avoids."""
    learner = SchemaLearner(schema, LearnerConfig(seed=1))
    learner.run(RobotProcess(schema, FakeRunner(), grade="final"), 20)
    late = [r.actions[1].parameters["theta"] for r in learner.records[-5:]]
    assert sum(late) / len(late) > math.pi / 4


def test_templates_bind_the_schema_parameters():
    """Every template the process runs checks, and the reach binds theta and kappa through the compiler."""
    for name in TEMPLATES.values():
        assert template(name).ok
    prog = program("lrg_reach3", {"theta": 0.3, "kappa": 0.7}, None, None)
    assert prog.check.constants["theta"][0] == (0.3,) and prog.check.constants["kappa"][0] == (0.7,)
    assert [s.name for s in Program(template("lrg_grasp3")).steps] == ["opposed3", GRASP_STEP]
    assert [s.name for s in Program(template("lrg_grasp2")).steps] == ["opposed2", "grasped2"]


def test_an_instantiation_without_a_template_is_refused(schema):
    """A schema naming an instantiation the robot has no template for is a LearningError naming it."""
    bad = schema.model_copy(update={"instantiations": {**schema.instantiations,
                                    "reach": (schema.instantiations["reach"][0].model_copy(update={"key": "nope"}),)}})
    with pytest.raises(LearningError, match="nope"):
        RobotProcess(bad, FakeRunner())


def test_opposition_angle_of_tilted_contacts():
    """Three contacts in a plane containing the axis are at 0 degrees to it, a level plane at 90;
    two contacts on a level line are at 90, on a line along the axis at 0."""
    assert opposition_deg(((0, 0, 0), (0, 1, 0), (0, 0, 1)), (0, 0, 1)) == pytest.approx(0.0)
    assert opposition_deg(((0, 0, 0), (1, 0, 0), (0, 1, 0)), (0, 0, 1)) == pytest.approx(90.0)
    assert opposition_deg(((0, 0, 0), (1, 0, 0)), (0, 0, 1)) == pytest.approx(90.0)
    assert opposition_deg(((0, 0, 0), (0, 0, 1)), (0, 0, 1)) == pytest.approx(0.0)


def test_the_initial_residual_is_the_first_with_a_value():
    """The watch keeps the slide's errors from its first cycle at which the moment residual has a
    value: a contact still short of the roll (no value, NaN) does not leave it empty."""
    from types import SimpleNamespace

    from cbl.experiments.lrg_process import Watch

    opp = GRASPS["lrg_grasp2"]
    watch = Watch(None, opp)
    step = SimpleNamespace(name=opp.grasp_step)
    for moment in (float("nan"), float("nan"), 0.004, 0.002):
        tracks = [SimpleNamespace(name=opp.force_term, error=0.5), SimpleNamespace(name=opp.moment_term, error=moment)]
        watch.after_cycle(step, SimpleNamespace(objective=lambda name, tracks=tracks: tracks))
    assert watch.first == {opp.force_term: 0.5, opp.moment_term: 0.004}
