"""Experiment 7.3's harness on a fake runner: records per mode, the sweep, figures and the redraw."""

from __future__ import annotations

import math

import pytest

from cbl.cli.main import main
from cbl.errors import UsageError
from cbl.experiments.backend import ProcessPool
from cbl.experiments.lrg_learning import (RESULTS_FILE, acceptance, draw_figures, load_results, run_learning,
                                          run_sweep, sweep_cells, sweep_grid, sweep_reach, summary)
from cbl.learning.from_cbl import load_schema
from tests.learning.test_robot_process import FakeRunner, initial_residual

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def schema():
    return load_schema("schemas/localize_reach_grasp.cbl", "S_lrg")


@pytest.fixture(scope="module")
def run(schema, tmp_path_factory):
    """Two experiments of 8 trials of each mode on the fake runner."""
    out = tmp_path_factory.mktemp("lrg")
    results = run_learning(schema, FakeRunner, out, experiments=2, trials=8, seed=0,
                           modes=("schema", "random", "flat"))
    return out, results


def test_every_mode_records_every_trial_with_its_measures(run):
    """Each of schema, random and flat has 2 x 8 records; a schema trial that grasped has its reach
    parameters, six context numbers, the initial moment residual and the plane's angle."""
    _, results = run
    for mode in ("schema", "random", "flat"):
        assert sorted((r.experiment, r.trial) for r in results.of(mode)) == [(e, t) for e in range(2) for t in range(8)]
    r = next(r for r in results.of("schema") if r.grasped)
    assert set(r.parameters) == {"theta", "kappa"} and len(r.context) == 6
    assert r.initial_moment_residual_nm == pytest.approx(initial_residual(r.parameters["theta"]))
    assert r.angle_deg == pytest.approx(90.0) and r.states == ["000", "001", "011", "111"]


def test_a_finished_run_is_not_run_again(run, schema):
    """Resuming a finished run runs nothing: every (mode, experiment, trial) is there."""
    out, results = run
    runner = FakeRunner()
    again = run_learning(schema, lambda: runner, out, experiments=2, trials=8, seed=0, modes=("schema", "random"),
                         resume=True)
    assert runner.runs == [] and len(again.records) == len(results.records)


def test_a_folder_with_results_needs_resume_and_the_same_settings(run, schema):
    """Without --resume a folder with results is refused; a resume with another seed or grade is too."""
    out, _ = run
    with pytest.raises(UsageError, match="--resume"):
        run_learning(schema, FakeRunner, out, experiments=2, trials=8, seed=0)
    with pytest.raises(UsageError, match="seed 0 there, 1 here"):
        run_learning(schema, FakeRunner, out, experiments=2, trials=8, seed=1, resume=True)
    with pytest.raises(UsageError, match="grade initial there, final here"):
        run_learning(schema, FakeRunner, out, experiments=2, trials=8, seed=0, grade="final", resume=True)


@pytest.mark.parametrize("mode", ["schema", "random", "flat"])
def test_a_stopped_experiment_resumes_to_the_uninterrupted_result(schema, tmp_path, mode):
    """An experiment stopped after 5 of 8 trials and resumed records the same trials as one run
    in one go (its records and experience, or the flat learner's snapshot, are in MODE/expK); the
    first five are the stopped run's own, not run again."""
    kw = dict(experiments=1, seed=4, modes=(mode,))
    whole = run_learning(schema, FakeRunner, tmp_path / "whole", trials=8, **kw)
    part = run_learning(schema, FakeRunner, tmp_path / "part", trials=5, **kw)
    resumed = run_learning(schema, FakeRunner, tmp_path / "part", trials=8, resume=True, **kw)
    assert [r.wall_s for r in resumed.records[:5]] == [r.wall_s for r in part.records]  # kept, not run again
    strip = lambda rs: [r.model_dump(exclude={"wall_s"}) for r in rs]  # noqa: E731
    assert strip(resumed.records) == strip(whole.records) and len(whole.records) == 8
    assert [r.mode for r in whole.records] == [mode] * 8


@pytest.mark.slow
def test_two_workers_give_the_same_records_as_one(schema, tmp_path):
    """Experiments and sweep trials run on a pool of two processes give the records of a run in
    this process (apart from wall time), in the same order."""
    strip = lambda rs: [r.model_dump(exclude={"wall_s"}) for r in rs]  # noqa: E731
    one = run_learning(schema, FakeRunner, tmp_path / "a", experiments=2, trials=4, seed=2)
    two = run_learning(schema, FakeRunner, tmp_path / "b", experiments=2, trials=4, seed=2, backend=ProcessPool(2))
    assert strip(one.records) == strip(two.records)
    one = run_sweep(schema, FakeRunner, tmp_path / "c", n_theta=2, n_kappa=2, per_cell=1, seed=2)
    two = run_sweep(schema, FakeRunner, tmp_path / "d", n_theta=2, n_kappa=2, per_cell=1, seed=2, backend=ProcessPool(2))
    assert strip(one.records) == strip(two.records) and len(one.records) == 4


def test_figures_are_drawn_and_redrawn_from_the_json(run, capsys):
    """draw_figures writes Fig. 7.3 and 7.4; `--redraw` draws them again from lrg_learning.json alone."""
    out, results = run
    files = draw_figures(results, out)
    assert [f.name for f in files] == ["fig_7_3.png", "fig_7_4.png"]
    (out / "fig_7_3.png").unlink()
    assert main(["experiment", "lrg-learning", "--redraw", "--out", str(out)]) == 0
    assert (out / "fig_7_3.png").read_bytes()[:8] == PNG
    text = capsys.readouterr().out
    assert "schema: 16 trials" in text and "random: 16 trials" in text and "flat: 16 trials" in text


def test_the_sweep_runs_the_cells_asked_for_and_finds_the_fake_floor(schema, tmp_path):
    """A 7 x 5 sweep of three cells runs just those, and its best cell is theta 0, where the fake's
    residual is lowest."""
    grid = sweep_grid(sweep_reach(schema), 7, 5)
    assert len(grid) == 35 and grid[0] == (0.0, 0.0) and grid[-1] == pytest.approx((math.pi / 2, 1.0))
    results = run_sweep(schema, FakeRunner, tmp_path, n_theta=7, n_kappa=5, per_cell=2, seed=0, cells=[32, 2, 17])
    assert sorted((r.experiment, r.trial) for r in results.records) == [(c, t) for c in (2, 17, 32) for t in (0, 1)]
    cells = sweep_cells(results.records)
    best = min(cells, key=lambda c: c["median_initial_moment_residual_nm"])
    assert best["theta"] == 0.0 and best["grasped"] == 2
    assert "sweep best cell: theta 0.000" in summary(results)
    assert [f.name for f in draw_figures(results, tmp_path)] == ["sweep.png"]
    assert load_results(tmp_path).records == results.records and (tmp_path / RESULTS_FILE).exists()


@pytest.mark.parametrize("argv, needle", [
    (["--redraw", "--out", "NOWHERE"], "no lrg_learning.json to draw from"),
    (["--trials", "0"], "--trials must be at least 1"),
    (["--sweep", "--cells", "40"], "--cells: a 7 x 5 grid has cells 0-34"),
    (["--no-schema"], "runs nothing"),
])
def test_experiment_usage_errors(argv, needle, tmp_path, capsys):
    """Bad options of `cbl experiment lrg-learning` exit 2 with a message naming them."""
    argv = [str(tmp_path / "nowhere") if a == "NOWHERE" else a for a in argv]
    assert main(["experiment", "lrg-learning", *argv, *([] if "--out" in argv else ["--out", str(tmp_path)])]) == 2
    assert needle in capsys.readouterr().err


def test_acceptance_compares_the_late_trials_with_the_best_cell(schema, tmp_path):
    """The acceptance text gives the median initial residual of trials 17-26 and 1-3 and the
    median theta of 17-26, each against the sweep's best cell, as computed from the records."""
    import numpy as np

    learned = run_learning(schema, FakeRunner, tmp_path / "l", experiments=2, trials=26, seed=0)
    sweep = run_sweep(schema, FakeRunner, tmp_path / "s", n_theta=7, n_kappa=5, per_cell=1, seed=0, cells=[2, 12, 30])
    floor = initial_residual(0.0)
    late = [r.initial_moment_residual_nm for r in learned.records if r.trial >= 16 and r.initial_moment_residual_nm]
    early = [r.initial_moment_residual_nm for r in learned.records if r.trial < 3 and r.initial_moment_residual_nm]
    text = acceptance(learned, sweep)
    assert f"{floor:.4g} N m (held 1 of 1):" in text and "theta 0.000 rad kappa 0.50" in text
    assert "held in at least half" not in text
    assert f"median {np.median(late):.4g} N m (n={len(late)}), {np.median(late) / floor:.2f} x the best cell" in text
    assert f"trials 1-3: median {np.median(early):.4g} N m (n={len(early)})" in text
    thetas = [r.parameters["theta"] for r in learned.records if r.trial >= 16]
    assert f"median theta {np.median(thetas):.3f} rad" in text


def test_acceptance_also_judges_against_the_best_cell_whose_grasps_held(schema, tmp_path):
    """When the lowest residual comes from reaches whose grasps do not hold (the fake's theta
    under 0.5), the acceptance adds the same figures against the best cell that held."""
    class Slips(FakeRunner):
        def __init__(self):
            super().__init__(holds=lambda theta: theta > 0.5)

    learned = run_learning(schema, Slips, tmp_path / "l", experiments=1, trials=20, seed=0)
    sweep = run_sweep(schema, Slips, tmp_path / "s", n_theta=7, n_kappa=5, per_cell=1, seed=0, cells=[2, 12, 30])
    text = acceptance(learned, sweep)
    assert "the sweep's best cell theta 0.000 rad kappa 0.50" in text and "(held 0 of 1)" in text
    theta = sweep_grid(sweep_reach(schema), 7, 5)[12][0]
    assert (f"the best cell whose grasps held in at least half its trials theta {theta:.3f} rad kappa 0.50, "
            f"{initial_residual(theta):.4g} N m (held 1 of 1)") in text
    (tmp_path / "f").mkdir()
    assert [f.name for f in draw_figures(learned, tmp_path / "f", sweep)] == ["fig_7_3.png", "fig_7_4.png"]


def test_redraw_gathers_the_records_of_a_stopped_experiment(schema, tmp_path, capsys):
    """A run stopped while its experiments were under way has their trials in MODE/expK only;
    --redraw gathers them into the figures and the summary."""
    run_learning(schema, FakeRunner, tmp_path, experiments=1, trials=4, seed=0)
    results = load_results(tmp_path)
    (tmp_path / RESULTS_FILE).write_text(results.model_copy(update={"records": []}).model_dump_json())
    assert main(["experiment", "lrg-learning", "--redraw", "--out", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert "schema: 4 trials" in text and "  exp 0: 4 trials" in text


def test_the_records_table_has_a_row_per_trial(run):
    """records_table gives a header, a rule and one row per record naming how the grasp ended."""
    from cbl.experiments.lrg_learning import records_table

    _, results = run
    lines = records_table(results).splitlines()
    assert len(lines) == 2 + len(results.records)
    grasped = next(line for line, r in zip(lines[2:], results.records) if r.grasped)
    assert "| timeout, objective-holds |" in grasped


def _curve_results(schema_level, random_level):
    """Two experiments of 26 trials per mode whose initial residual is schema_level(t) and random_level(t)."""
    from cbl.experiments.lrg_learning import LrgRecord, LrgResults

    records = [LrgRecord(mode=mode, experiment=e, trial=t, parameters={"theta": 1.0, "kappa": 0.5},
                         initial_moment_residual_nm=level(t) * (1.0 + 0.01 * e))
               for mode, level in (("schema", schema_level), ("random", random_level)) for e in range(2) for t in range(26)]
    return LrgResults(seed=0, experiments=2, trials=26, records=records)


def test_the_learning_curve_says_where_the_learner_levels_and_when_a_baseline_reaches_it():
    """A learner at 0.01 N m for 9 trials, then 0.001 (x 1.01 in its second experiment): its
    level is their median, 0.001005. The window of trials 9-11 holds four values of six at that
    level, so its median is within 1.5 x at trial 11, and the window of 10-12 is the first at the
    level itself. A baseline at 0.02 until trial 23 reaches the level in the window of 24-26: 26,
    2.2 x 12. Its trials 17-26 are larger (a small one-sided p)."""
    from cbl.experiments.lrg_learning import first_trial_at, learning_curve

    results = _curve_results(lambda t: 0.01 if t < 9 else 0.001, lambda t: 0.02 if t < 23 else 0.001)
    assert first_trial_at(results.of("schema"), 0.0015, 26) == 11
    assert first_trial_at(results.of("random"), 0.0015, 26) == 25
    text = learning_curve(results)
    assert "schema trials 17-26 median 0.001005 N m; the 3-trial window first within 1.5 x of it at trial 11" in text
    assert "random: reaches the schema learner's level at trial 26, 2.2 x the schema learner's 12" in text
    p = float(text.split("one-sided p ")[1])
    assert p < 0.01


def test_a_baseline_that_never_reaches_the_level_says_so():
    """A random baseline that stays at 0.02 N m never reaches the learner's level, and says so."""
    from cbl.experiments.lrg_learning import learning_curve

    text = learning_curve(_curve_results(lambda t: 0.001, lambda t: 0.02))
    assert "random: reaches the schema learner's level never within 26 trials" in text


class PositionOnly(FakeRunner):
    """S_lrgecc on the fake: its position-only reach (pmaj3, template lrg_reachpos3) leaves the
    contacts as the orientation reach at theta 0 would; the context adds the eccentricity."""

    def read(self, sensor):
        return (1.0,) if sensor == "sigma_ecc(cam_l, cam_r)" else super().read(sensor)

    def run(self, name, values):
        if name == "lrg_reachpos3":
            return super().run(self.reach, {"theta": 0.0, **values})
        return super().run(name, values)


def test_a_sweep_of_the_position_only_reach_sets_kappa_alone(tmp_path):
    """``--reach pmaj3`` sweeps S_lrgecc's position-only reach: its grid and points are kappa
    alone, its records say which reach ran, and points or reaches it does not have are refused."""
    ecc = load_schema("schemas/localize_reach_grasp.cbl", "S_lrgecc")
    pmaj3 = sweep_reach(ecc, "pmaj3")
    assert [q.name for q in pmaj3.parameters] == ["kappa"]
    assert sweep_grid(pmaj3, 7, 5) == [(None, k) for k in (0.0, 0.25, 0.5, 0.75, 1.0)]
    res = run_sweep(ecc, PositionOnly, tmp_path / "s", n_theta=7, n_kappa=5, per_cell=2, seed=0,
                    points=[[0.4]], reach="pmaj3")
    assert [(r.instantiation, r.parameters, r.grasped) for r in res.records] == [("pmaj3", {"kappa": 0.4}, True)] * 2
    assert res.reach == "pmaj3" and "sweep best cell: kappa 0.40: median initial" in summary(res)
    with pytest.raises(UsageError, match=r"reach pmaj3 has 1 parameter\(s\) \(KAPPA\): --at 1.2 0.4 gives 2"):
        run_sweep(ecc, PositionOnly, tmp_path / "t", n_theta=7, n_kappa=5, per_cell=1, seed=0,
                  points=[[1.2, 0.4]], reach="pmaj3")
    with pytest.raises(UsageError, match=r"kappa 1.5 is outside \[0, 1\]"):
        run_sweep(ecc, PositionOnly, tmp_path / "t", n_theta=7, n_kappa=5, per_cell=1, seed=0,
                  points=[[1.5]], reach="pmaj3")
    with pytest.raises(UsageError, match="no reach 'pmaj'; its reaches are pmaj3, rmaj3_pmaj"):
        sweep_reach(ecc, "pmaj")
    with pytest.raises(UsageError, match="reach pmaj3 there, rmaj3_pmaj here"):
        run_sweep(ecc, PositionOnly, tmp_path / "s", n_theta=7, n_kappa=5, per_cell=2, seed=0,
                  points=[[1.2, 0.4]], reach="rmaj3_pmaj", resume=True)
    with pytest.raises(UsageError, match="the sweep has cells 0-4"):
        run_sweep(ecc, PositionOnly, tmp_path / "u", n_theta=7, n_kappa=5, per_cell=1, seed=0, cells=[7],
                  reach="pmaj3")


def test_reach_without_sweep_is_a_usage_error(capsys, tmp_path):
    assert main(["experiment", "lrg-learning", "--reach", "pmaj3", "--out", str(tmp_path)]) == 2
    assert "--reach names the reach a sweep runs: use it with --sweep" in capsys.readouterr().err
