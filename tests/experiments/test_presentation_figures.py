"""Section 7.4.2 on a fake runner: the box lying drops the lift when grasped far from its centre,
standing it never does; the learner's estimates per presentation show it, as Fig. 7.9 and the
acceptance read them (no simulation)."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.experiments.lrg_learning import LrgRecord, LrgResults, run_learning
from cbl.experiments.presentation import Shown, shown_in
from cbl.experiments.presentation_figures import (cg_acceptance, draw_presentations, presentation_grids,
                                                  rerun_acceptance)
from cbl.learning.from_cbl import load_schema
from tests.learning.test_robot_lift import LiftRunner
from tests.learning.test_robot_process import SCHEMA

SCHEDULE = (Shown("butter_cracker_box", "lying"), Shown("butter_cracker_box", "standing"))
# 40-trial learning runs on the fake: seconds each, in the default run, out of the fast lane
pytestmark = pytest.mark.slow


class BoxRunner(LiftRunner):
    """Lying (even trials) the lift drops beyond kappa 0.35; standing (odd) never; the context
    says which (the major axis and its elevation)."""

    def begin(self, experiment, trial):
        super().begin(experiment, trial)
        self.shown = shown_in(SCHEDULE, trial)
        self.drops_beyond = 0.35 if self.shown.pose == "lying" else 2.0

    def read(self, sensor):
        lying = self.shown.pose == "lying"
        return {"sigma_cent3(cam_l, cam_r)": (0.53, -0.07, 0.79 if lying else 0.89),
                "sigma_maj3(cam_l, cam_r)": (0.0, -0.137, 0.0) if lying else (0.0, 0.0, 0.137),
                "sigma_phi(cam_l, cam_r)": (0.0 if lying else 1.55,)}[sensor]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cg")
    schema = load_schema(SCHEMA, "S_lrght2")
    results = run_learning(schema, BoxRunner, out, experiments=1, trials=40, seed=4, contacts=2,
                           schema_name="S_lrght2", present=",".join(map(str, SCHEDULE)))
    return out, results


def test_records_say_what_was_shown_and_what_the_trial_achieved(run):
    _, results = run
    rs = results.of("schema")
    assert [r.shown for r in rs[:3]] == ["butter_cracker_box:lying", "butter_cracker_box:standing",
                                         "butter_cracker_box:lying"]
    assert results.present == "butter_cracker_box:lying,butter_cracker_box:standing"
    for r in rs:   # lifted trials succeed with the grasp's graded outcome, the others 0
        lifted = r.states[-1] == "11111"
        assert (r.success > 0) == lifted and (not lifted or r.success == pytest.approx(r.outcome))
    lying_far = [r for r in rs if r.shown.endswith("lying") and r.parameters["kappa"] > 0.35]
    assert lying_far and all(r.success == 0.0 for r in lying_far)


def test_the_estimates_per_presentation_show_where_the_lift_holds(run, tmp_path):
    out, results = run
    grids = {g.shown: g for g in presentation_grids(out, results, n=11)}
    lying, standing = grids["butter_cracker_box:lying"], grids["butter_cracker_box:standing"]
    assert lying.trials == standing.trials == 20 and lying.experiments == 1
    # lying, far from the centre the estimate is lower by more than 0.3; standing it is not
    assert lying.best_where(0.6, 1.0) + 0.3 <= lying.best_where(0.0, 0.3) == pytest.approx(1.0)
    assert standing.best_where(0.6, 1.0) == pytest.approx(standing.best_where(0.0, 0.3))
    lying_line, standing_line = cg_acceptance(list(grids.values()), contacts=2).splitlines()
    assert lying_line.startswith("butter_cracker_box:lying: best estimate near the centre")
    assert "(wanted at least 0.3: met)" in lying_line and "(wanted less than 0.15: met)" in standing_line
    path = draw_presentations(list(grids.values()), tmp_path)
    assert path.name == "fig_7_9.png" and path.read_bytes().startswith(b"\x89PNG")


def test_re_runs_are_judged_against_the_estimate_at_their_point(run):
    out, results = run
    grids = presentation_grids(out, results, n=11)
    lying = next(g for g in grids if g.shown.endswith("lying"))
    theta, kappa, est = lying.peak()
    reruns = LrgResults(seed=0, experiments=1, trials=8, records=[
        LrgRecord(mode="sweep", experiment=0, trial=k, shown=lying.shown, parameters={"theta": theta, "kappa": kappa},
                  success=est if k % 2 else est - 0.1) for k in range(8)])
    text = rerun_acceptance(grids, reruns)
    assert f"measured {est - 0.05:.3f} over 8 trials, estimated {est:.3f}: within 0.15" in text


def test_redraw_draws_fig_7_9_and_judges_re_runs(run, tmp_path, capsys):
    """``--redraw`` of a run that showed the box lying and standing writes fig_7_9.png and prints
    the acceptance; ``--reruns`` adds each re-run point against its estimate."""
    from cbl.cli.main import main
    from cbl.experiments.lrg_learning import RESULTS_FILE

    out, _ = run
    reruns = tmp_path / "reruns"
    reruns.mkdir()
    rs = LrgResults(seed=1, experiments=1, trials=2, present="butter_cracker_box:lying", records=[
        LrgRecord(mode="sweep", experiment=0, trial=k, shown="butter_cracker_box:lying",
                  parameters={"theta": 1.5, "kappa": 0.1}, success=1.0) for k in range(2)])
    (reruns / RESULTS_FILE).write_text(rs.model_dump_json())
    assert main(["experiment", "lrg-learning", "--redraw", "--out", str(out), "--reruns", str(reruns)]) == 0
    text = capsys.readouterr().out
    assert (out / "fig_7_9.png").exists() and "butter_cracker_box:lying: best estimate near the centre" in text
    assert "re-run butter_cracker_box:lying theta 1.500 kappa 0.10: measured 1.000 over 2 trials" in text


def test_a_re_run_sweep_of_an_ungraded_schema_succeeds_when_it_lifts(tmp_path):
    """``--sweep --at`` points of S_lrght2: a lifted trial succeeds 1, a dropped one 0 (no class
    is graded, so the grasp's outcome is its bit)."""
    from cbl.experiments.lrg_learning import run_sweep

    schema = load_schema(SCHEMA, "S_lrght2")
    res = run_sweep(schema, BoxRunner, tmp_path, n_theta=2, n_kappa=2, per_cell=2, seed=0, contacts=2,
                    points=[(1.5, 0.0), (1.5, 0.8)], present=",".join(map(str, SCHEDULE)))
    got = {(r.parameters["kappa"], r.shown.split(":")[1]): (r.states[-1], r.success) for r in res.of("sweep")}
    assert got == {(0.0, "lying"): ("11111", 1.0), (0.0, "standing"): ("11111", 1.0),
                   (0.8, "lying"): ("01111", 0.0), (0.8, "standing"): ("11111", 1.0)}
