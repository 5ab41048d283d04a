"""Section 7.4.1 on a fake runner: the towel roll (eccentric) grasps only after a reach that sets
the orientation, the ball (round) after either; the learner's estimates per reach type show it,
as Fig. 7.6, Fig. 7.7 and the acceptance read them (no simulation)."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.experiments.eccentricity_figures import (POSITION, POSITION_AND_ORIENTATION, draw_ecc, ecc_acceptance,
                                                  is_round, mean_estimates, reach_estimates)
from cbl.experiments.lrg_learning import LrgRecord, LrgResults, gather, run_learning
from cbl.experiments.presentation import Shown, shown_in
from cbl.learning.from_cbl import load_schema
from tests.learning.test_robot_process import SCHEMA, FakeRunner

SCHEDULE = (Shown("towel_roll", "standing"), Shown("plastic_ball", "standing"))
pytestmark = pytest.mark.slow   # 40-trial learning runs on the fake: seconds each


class RollAndBall(FakeRunner):
    """Even trials the roll: its grasp holds after the orientation reach at theta under 0.6, never
    after the position-only reach. Odd trials the ball: the grasp holds after either (the
    position-only reach leaves the contacts as theta 0 would). The context's eccentricity says
    which."""

    def begin(self, experiment, trial):
        super().begin(experiment, trial)
        self.shown = shown_in(SCHEDULE, trial)
        self.position_only = False

    def read(self, sensor):
        if sensor == "sigma_ecc(cam_l, cam_r)":
            return (1.0 if self.shown.object == "plastic_ball" else 2.0,)
        return super().read(sensor)

    def run(self, name, values):
        if name == "lrg_reachpos3":
            self.position_only = True
            return super().run(self.reach, {"theta": 0.0, **values})
        return super().run(name, values)


def _holds(runner):
    return lambda theta: runner.shown.object == "plastic_ball" or (not runner.position_only and theta < 0.6)


class Runner(RollAndBall):
    def __init__(self):
        super().__init__()
        self.holds = _holds(self)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("ecc")
    schema = load_schema(SCHEMA, "S_lrgecc")
    results = run_learning(schema, Runner, out, experiments=1, trials=40, seed=2, contacts=3,
                           schema_name="S_lrgecc", present=",".join(map(str, SCHEDULE)))
    return out, results


def test_the_round_object_is_told_by_its_geometry():
    assert is_round("plastic_ball:standing") and not is_round("towel_roll:standing")


def test_each_reach_type_is_estimated_per_object_and_the_acceptance_reads_them(run, tmp_path):
    out, results = run
    per = reach_estimates(out, results, n=11)
    assert sorted(per) == [0]
    by = {(x.shown, x.kind): x for x in per[0]}
    assert set(by) == {(s, k) for s in map(str, SCHEDULE) for k in (POSITION, POSITION_AND_ORIENTATION)}
    roll_po, roll_p = by[("towel_roll:standing", POSITION_AND_ORIENTATION)], by[("towel_roll:standing", POSITION)]
    assert roll_p.thetas.size == 0 and roll_p.values.shape == (1, 21) and roll_po.values.shape == (11, 11)
    assert roll_po.best >= roll_p.best + 0.2 and roll_po.best_at()["theta"] < 0.6
    assert sum(x.trials for x in per[0]) == 40
    lines = ecc_acceptance(mean_estimates(per)).splitlines()
    roll, ball = (next(line for line in lines if line.startswith(s)) for s in ("towel_roll", "plastic_ball"))
    assert "wanted eccentric: at least 0.2 (met)" in roll
    assert "wanted round: within 0.15" in ball
    assert [p.name for p in draw_ecc(mean_estimates(per), tmp_path)] == ["fig_7_6.png", "fig_7_7.png"]
    assert (tmp_path / "fig_7_7.png").read_bytes().startswith(b"\x89PNG")


def test_re_runs_of_the_best_instantiations_are_judged_against_their_estimates(run):
    out, results = run
    means = mean_estimates(reach_estimates(out, results, n=11))
    roll_po = next(x for x in means if x.shown.startswith("towel_roll") and x.kind == POSITION_AND_ORIENTATION)
    at = roll_po.best_at()
    rerun = LrgResults(seed=1, experiments=1, trials=8, records=[
        LrgRecord(mode="sweep", experiment=0, trial=k, shown=roll_po.shown, instantiation=roll_po.key,
                  parameters=at, success=0.0 if k < 4 else 2 * roll_po.at(at)) for k in range(8)])
    text = ecc_acceptance(means, [rerun])
    want = (f"re-run towel_roll:standing {roll_po.key} at kappa {at['kappa']:.3f}, theta {at['theta']:.3f}: "
            f"measured {roll_po.at(at):.3f} over 8 trials, estimated {roll_po.at(at):.3f}: within 0.15")
    assert want in text


def test_redraw_draws_fig_7_6_and_7_7_and_judges_the_run(run, capsys):
    from cbl.cli.main import main

    out, _ = run
    assert main(["experiment", "lrg-learning", "--redraw", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert (out / "fig_7_6.png").exists() and (out / "fig_7_7.png").exists()
    assert "mean of 1 learner:\n" in text and "  towel_roll:standing: position and orientation best" in text
    assert np.isfinite(gather(out).records[0].outcome)


def test_a_flat_estimate_names_no_best_instantiation():
    from cbl.experiments.eccentricity_figures import ReachEstimate

    flat = [ReachEstimate("plastic_ball:standing", "rmaj3_pmaj", POSITION_AND_ORIENTATION, np.linspace(0, 1, 3),
                          np.linspace(0, 1.5, 2), np.zeros((2, 3)), None, 4),
            ReachEstimate("plastic_ball:standing", "pmaj3", POSITION, np.linspace(0, 1, 3), np.array([]),
                          np.zeros((1, 3)), None, 2)]
    assert ecc_acceptance(flat).startswith("plastic_ball:standing: position and orientation flat at 0.000 (4 trials); "
                                           "position flat at 0.000 (2 trials)")
