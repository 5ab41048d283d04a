"""Experiment 7.3's harness on a fake runner: records per mode, the sweep, figures and the redraw."""

from __future__ import annotations

import math

import pytest

from cbl.cli.main import main
from cbl.experiments.lrg_learning import (RESULTS_FILE, draw_figures, load_results, run_learning, run_sweep,
                                          sweep_cells, sweep_grid, summary)
from cbl.learning.from_cbl import load_schema
from tests.learning.test_robot_process import FakeRunner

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
    assert r.initial_moment_residual_nm == pytest.approx(3 * (0.001 + 0.01 * r.parameters["theta"]))
    assert r.angle_deg == pytest.approx(90.0) and r.states == ["000", "001", "011", "111"]


def test_a_finished_run_is_not_run_again(run, schema):
    """Calling the experiment again on its folder runs nothing: every (mode, experiment, trial) is there."""
    out, results = run
    runner = FakeRunner()
    again = run_learning(schema, lambda: runner, out, experiments=2, trials=8, seed=0, modes=("schema", "random"))
    assert runner.runs == [] and len(again.records) == len(results.records)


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
    """A 7 x 5 sweep of three cells runs them in the given order, and its best cell is theta 0, where
    the fake's residual is lowest."""
    grid = sweep_grid(schema, 7, 5)
    assert len(grid) == 35 and grid[0] == (0.0, 0.0) and grid[-1] == pytest.approx((math.pi / 2, 1.0))
    results = run_sweep(schema, FakeRunner, tmp_path, n_theta=7, n_kappa=5, per_cell=2, seed=0, cells=[32, 2, 17])
    assert [r.experiment for r in results.records] == [32, 32, 2, 2, 17, 17]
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
