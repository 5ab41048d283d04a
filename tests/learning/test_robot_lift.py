"""S_lrght2 (section 7.4.2) on a fake runner: the hold and the lift templates, the clear step
judged by the lift after it as the close is by the slide, and a lift that drops its hold failing
the transport (no simulation)."""

from __future__ import annotations

import pytest

from cbl.experiments.lrg_process import LIFTS, TEMPLATES, RobotProcess, RunReport, StepReport
from cbl.experiments.templates import template
from cbl.learning.from_cbl import load_schema
from cbl.learning.learner import LearnerConfig, SchemaLearner
from tests.learning.test_robot_process import SCHEMA, FakeRunner


class LiftRunner(FakeRunner):
    """The two-contact fake with a hold that always holds and a lift that drops the object when
    the reach went further than ``drops_beyond`` along the major axis (far from the centre of
    gravity). Its clear step always ends on its limit, as the simulated box's does."""

    def __init__(self, drops_beyond=0.5, **kw):
        super().__init__(contacts=2, **kw)
        self.drops_beyond, self.kappa = drops_beyond, None

    def read(self, sensor):
        return (0.0,) if sensor == "sigma_phi(cam_l, cam_r)" else super().read(sensor)

    def run(self, name, values):
        if name == "lrg_reach2":
            self.kappa = values["kappa"]
        if name == "lrg_hold2":
            self.runs.append((name, dict(values)))
            return RunReport((StepReport(None, "completed", True, True, {}),))
        if name == "lrg_lift2":
            self.runs.append((name, dict(values)))
            dropped = self.kappa > self.drops_beyond
            return RunReport((StepReport("clear", "timeout", False, False, {}),
                              StepReport("lifted", "dropped" if dropped else "objective-holds", not dropped, False, {}),
                              *(() if dropped else (StepReport(None, "completed", True, True, {}),))))
        return super().run(name, values)


@pytest.fixture(scope="module")
def schema():
    return load_schema(SCHEMA, "S_lrght2")


def _trial(schema, runner, seed):
    learner = SchemaLearner(schema, LearnerConfig(seed=seed))
    return learner.run_trial(RobotProcess(schema, runner)), runner


def test_the_schema_runs_the_hold_and_lift_templates_and_reads_the_elevation(schema):
    assert TEMPLATES["squeeze2"] == "lrg_hold2" and TEMPLATES["lift2"] == "lrg_lift2"
    assert template("lrg_lift2").ok and "lift_from" in template("lrg_lift2").constants
    assert [f.sensor for f in schema.context][-1] == "sigma_phi(cam_l, cam_r)"
    rec, runner = _trial(schema, LiftRunner(drops_beyond=2.0), seed=1)
    assert [r[0] for r in runner.runs] == ["lrg_track", "lrg_reach2", "lrg_grasp2", "lrg_hold2", "lrg_lift2"]
    assert rec.states == ["00000", "00001", "00011", "00111", "01111", "11111"] and rec.reached_absorbing
    assert rec.context[-1] == 0.0 and len(rec.context) == 7
    assert 0.08 <= runner.runs[-1][1]["h"] <= 0.12   # the lift's height is the schema's parameter


def test_a_lift_that_drops_the_hold_fails_the_transport(schema):
    """The clear's timeout is judged by the lift; a lift whose hold drops ends the trial short
    of the absorbing state, with the transport's outcome 0."""
    rec, _ = _trial(schema, LiftRunner(drops_beyond=-1.0), seed=1)
    assert rec.states[-1] == "01111" and not rec.reached_absorbing
    assert rec.actions[-1].cls == "transport" and rec.actions[-1].outcome == 0.0


def test_the_lift_is_bound_where_the_contacts_are():
    assert LIFTS["lrg_lift2"].clear_step == "clear" and LIFTS["lrg_lift2"].contacts == ("r1", "r23")
