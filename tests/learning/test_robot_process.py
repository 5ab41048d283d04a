"""The robot process of S_lrg read through a fake runner: states, context, errors, faults."""

from __future__ import annotations

import math

import pytest

from cbl.experiments.lrg_process import (GRASP_STEP, MOMENT_TERM, FORCE_TERM, TEMPLATES, RobotProcess, RunReport,
                                         StepReport, plane_angle_deg, roll_position)
from cbl.experiments.templates import program, template
from cbl.learning.errors import LearningError
from cbl.learning.from_cbl import load_schema
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.runtime.program import Program

SCHEMA = "schemas/localize_reach_grasp.cbl"


class FakeRunner:
    """Answers each template with a canned report; the grasp's moment residual grows with theta."""

    def __init__(self, fault_on=None, reach_fails=False):
        self.runs, self.fault_on, self.reach_fails, self.open = [], fault_on, reach_fails, False
        self.roll_xy_m = (0.53, -0.07)
        self.theta = None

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
        if name == "lrg_reach3":
            self.theta = values["theta"]
            ok = not self.reach_fails
            return RunReport(tuple(StepReport("converged", "converged" if ok else "timeout", ok, ok, {})
                                   for _ in range(3)))
        if name == "lrg_grasp3" and self.theta is None:   # no reach before: the fingers close on air
            return RunReport((StepReport("opposed3", "timeout", False, False, {}),
                              StepReport(GRASP_STEP, "timeout", False, False, {FORCE_TERM: 0.9, MOMENT_TERM: 0.05})))
        if name == "lrg_grasp3":
            e = 0.001 + 0.01 * self.theta
            return RunReport((StepReport("opposed3", "timeout", False, False, {}),
                              StepReport(GRASP_STEP, "objective-holds", True, True, {FORCE_TERM: 0.02, MOMENT_TERM: e})),
                             first_errors={MOMENT_TERM: 3 * e},
                             tips_m=((0.05, 0, 1), (-0.05, 0.02, 1), (-0.05, -0.02, 1)), axis=(0, 0, 1))
        return RunReport((StepReport("tracked", "objective-holds", True, True, {}),))


@pytest.fixture(scope="module")
def schema():
    return load_schema(SCHEMA, "S_lrg")


def test_a_trial_sets_each_bit_reads_the_context_and_grades_the_grasp(schema):
    """A full trial reaches 111, reads the six context numbers after the track, and the grasp's
    error is the slide's moment residual; the initial residual and the plane angle are measured."""
    runner = FakeRunner()
    process = RobotProcess(schema, runner)
    learner = SchemaLearner(schema, LearnerConfig(seed=3))
    rec = learner.run_trial(process)
    assert rec.states == ["000", "001", "011", "111"] and rec.reached_absorbing
    assert rec.context == [0.53, -0.07, 0.97, 0.0, 0.0, 0.12]
    theta = rec.actions[1].parameters["theta"]
    assert [r[0] for r in runner.runs] == ["lrg_track", "lrg_reach3", "lrg_grasp3"]
    assert runner.runs[1][1] == rec.actions[1].parameters
    assert rec.actions[2].error == pytest.approx(0.001 + 0.01 * theta)
    m = process.measures[(0, 0)]
    assert m.initial_moment_residual_nm == pytest.approx(3 * (0.001 + 0.01 * theta))
    assert m.final_force_residual == 0.02 and m.angle_deg == pytest.approx(90.0)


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


def test_the_learner_moves_toward_the_low_residual_orientation(schema):
    """With the fake's residual rising with theta, 20 greedy trials end choosing a smaller theta
    than the first uniform draws' mean (pi/4)."""
    learner = SchemaLearner(schema, LearnerConfig(seed=1))
    learner.run(RobotProcess(schema, FakeRunner()), 20)
    late = [r.actions[1].parameters["theta"] for r in learner.records[-5:]]
    assert sum(late) / len(late) < math.pi / 4 - 0.2


def test_templates_bind_the_schema_parameters():
    """Every template the process runs checks, and the reach binds theta and kappa through the compiler."""
    for name in TEMPLATES.values():
        assert template(name).ok
    prog = program("lrg_reach3", {"theta": 0.3, "kappa": 0.7}, None, None)
    assert prog.check.constants["theta"][0] == (0.3,) and prog.check.constants["kappa"][0] == (0.7,)
    assert [s.name for s in Program(template("lrg_grasp3")).steps] == ["opposed3", GRASP_STEP]


def test_an_instantiation_without_a_template_is_refused(schema):
    """A schema naming an instantiation the robot has no template for is a LearningError naming it."""
    bad = schema.model_copy(update={"instantiations": {**schema.instantiations,
                                    "reach": (schema.instantiations["reach"][0].model_copy(update={"key": "nope"}),)}})
    with pytest.raises(LearningError, match="nope"):
        RobotProcess(bad, FakeRunner())


def test_roll_positions_are_seeded_and_within_the_jitter():
    """The roll stands within 2 cm of its place, the same for the same (seed, experiment, trial)."""
    ps = [roll_position(0, e, t) for e in range(3) for t in range(10)]
    assert all(math.dist(p, (0.53, -0.07)) <= 0.02 + 1e-12 for p in ps)
    assert roll_position(0, 1, 2) == roll_position(0, 1, 2) != roll_position(1, 1, 2)


def test_plane_angle_of_tilted_contacts():
    """Contacts in a plane containing the axis are at 0 degrees to it; a level plane is at 90."""
    assert plane_angle_deg(((0, 0, 0), (0, 1, 0), (0, 0, 1)), (0, 0, 1)) == pytest.approx(0.0)
    assert plane_angle_deg(((0, 0, 0), (1, 0, 0), (0, 1, 0)), (0, 0, 1)) == pytest.approx(90.0)
