"""Section 7.4.2 on a fake runner: the box lying drops the lift when grasped far from its centre,
standing it never does; the learner's estimates per presentation show it, as Fig. 7.9 and the
acceptance read them (no simulation)."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.experiments.lrg_learning import LrgRecord, LrgResults, gather, run_learning
from cbl.experiments.presentation import Shown, shown_in
from cbl.experiments.presentation_figures import (PresentationGrid, cg_acceptance, draw_presentations,
                                                  learner_grids, mean_grids, presentation_grids, rerun_acceptance)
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


def _grid(shown, values, learner, trials=4):
    return PresentationGrid(shown, np.array([0.0, 0.5, 1.0]), np.array([0.0, np.pi / 2]), np.array(values, float),
                            1, trials, [(0.0, np.pi / 2, 1.0)] * trials, learner=learner)


def test_the_mean_over_learners_halves_what_one_learner_found_so_each_is_judged_too():
    """A learner that found the lift at the centre and one that never lifted: the mean's centre
    estimate is half the first's, its gap under 0.3; the first learner alone meets it."""
    found = [_grid("box:lying", [[0, 0, 0], [0.8, 0.2, 0.0]], 0), _grid("box:standing", [[0] * 3, [0] * 3], 0)]
    never = [_grid("box:lying", [[0] * 3, [0] * 3], 1), _grid("box:standing", [[0] * 3, [0] * 3], 1)]
    mean = {g.shown: g for g in mean_grids({0: found, 1: never})}
    lying = mean["box:lying"]
    assert lying.learner is None and lying.experiments == 2 and lying.trials == 8 and len(lying.points) == 8
    assert lying.best_where(0.0, 0.3) == pytest.approx(0.4) and lying.peak() == pytest.approx((np.pi / 2, 0.0, 0.4))
    assert "difference +0.400 (wanted at least 0.3: met)" in cg_acceptance(list(mean.values()))
    alone = cg_acceptance(found).splitlines()[0]
    assert "difference +0.800 (wanted at least 0.3: met)" in alone and "0.000 rad from perpendicular (met)" in alone
    never_line = cg_acceptance(never).splitlines()[0]
    assert "difference +0.000 (wanted at least 0.3: not met)" in never_line


def test_redraw_judges_the_mean_and_each_learner(tmp_path, capsys):
    from cbl.cli.main import main

    out = tmp_path / "two"
    schema = load_schema(SCHEMA, "S_lrght2")
    run_learning(schema, BoxRunner, out, experiments=2, trials=6, seed=4, contacts=2, schema_name="S_lrght2",
                 present=",".join(map(str, SCHEDULE)))
    per = learner_grids(out, gather(out), n=11)
    assert sorted(per) == [0, 1] and all(g.learner == e and g.trials == 3 for e, gs in per.items() for g in gs)
    assert main(["experiment", "lrg-learning", "--redraw", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    heads = [line for line in text.splitlines() if line.endswith(":") and not line.startswith(" ")]
    assert heads == ["mean of 2 learners:", "learner 0:", "learner 1:"]
    assert text.count("  butter_cracker_box:lying: best estimate near the centre") == 3
    assert "learning curve" not in text   # section 7.3's, for a run of one presentation


def test_a_plateau_peaks_at_its_middle_and_a_flat_grid_has_no_peak():
    """k-NN estimates are flat where the same trials are nearest: the peak is the plateau's
    middle, not its first cell, and a grid that is flat everywhere has none."""
    g = PresentationGrid("box:lying", np.array([0.0, 0.5, 1.0]), np.array([0.0, 0.5, 1.0, 1.5]),
                         np.array([[0, 0, 0], [0, 0, 0], [1.0, 0.5, 0], [1.0, 0.5, 0]], float), 1, 4, [])
    assert g.peak() == pytest.approx((1.25, 0.0, 1.0)) and g.plateau() == (1.0, 1.5, 0.0, 0.0)
    line = cg_acceptance([g, PresentationGrid("box:standing", g.kappas, g.thetas, np.zeros((4, 3)), 1, 4, [])])
    lying, standing = line.splitlines()
    assert "peak 1.000 at theta 1.250, kappa 0.00 (the middle of theta 1.000-1.500, kappa 0.00-0.00)" in lying
    assert "0.321 rad from perpendicular (not met)" in lying
    assert standing.endswith("flat at 0.000: no peak (not met)")


def test_summary_counts_each_presentation_from_its_records(run):
    """The run's summary has a line per presentation whose trials, grasps and successes are its
    records' counts, over all its trials and its last ten."""
    from cbl.experiments.lrg_learning import summary

    _, results = run
    text = summary(results)
    rs = results.of("schema")
    for pose in ("lying", "standing"):
        mine = [r for r in rs if r.shown == f"butter_cracker_box:{pose}"]
        tail = sorted(mine, key=lambda r: r.trial)[-10:]
        line = next(x for x in text.splitlines() if x.strip().startswith(f"butter_cracker_box:{pose}:"))
        assert (f"{len(mine)} trials, {sum(r.grasped for r in mine)} grasped, "
                f"{sum(r.success > 0 for r in mine)} succeeded") in line
        assert f"its last 10: {sum(r.success > 0 for r in tail)} succeeded" in line
    assert any(r.success > 0 for r in rs if r.shown.endswith("lying"))
