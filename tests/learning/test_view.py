"""The view of what was learned: a grid of estimates from a run folder, as a table and a contour PNG,
read without changing the folder."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from cbl.learning.experience import EXPERIENCE_FILE
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.synthetic import KAPPA_STAR, SyntheticProcess, synthetic_schema, theta_star
from cbl.learning.view import (format_success_curve, format_success_table, load_learner, plot_success_contour,
                               plot_success_curve, success_curve, success_grid)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    SchemaLearner(synthetic_schema(), LearnerConfig(seed=2), out).run(SyntheticProcess(2), 50)
    return out


def test_grid_peaks_near_the_known_maximum_and_reads_without_writing(run_dir):
    """P* over (kappa, theta) at c = 0 is highest within 0.3 rad and 0.25 of the true maximum; files are unchanged."""
    before = {p.name: p.read_bytes() for p in run_dir.iterdir()}
    grid = success_grid(load_learner(run_dir), "pi_reach_rt", "kappa", "theta", (0.0,), n=15)
    assert grid.values.shape == (15, 15) and grid.trials == 50
    i, j = np.unravel_index(np.argmax(grid.values), grid.values.shape)
    assert abs(grid.ys[i] - theta_star(0.0)) <= 0.3 and abs(grid.xs[j] - KAPPA_STAR) <= 0.25
    assert grid.values.max() > 0.6 > grid.values.min()
    assert {p.name: p.read_bytes() for p in run_dir.iterdir()} == before


def test_table_rows_and_columns_match_the_grid(run_dir):
    """The text table has a header, one row per theta value (largest first) and the grid's numbers."""
    grid = success_grid(load_learner(run_dir), "pi_reach_rt", "kappa", "theta", (0.5,), n=5)
    lines = format_success_table(grid).splitlines()
    assert lines[0].startswith("P*(a | s, c) of pi_reach_rt, context (0.5), 50 trials")
    assert len(lines) == 2 + 5
    assert lines[2].split()[0] == f"{grid.ys[-1]:.3f}"
    assert [float(v) for v in lines[2].split()[1:]] == pytest.approx(grid.values[-1], abs=5e-4)


def test_contour_png_is_written(run_dir, tmp_path):
    """The plot is a PNG file of plausible size."""
    grid = success_grid(load_learner(run_dir), "pi_reach_rt", "kappa", "theta", (0.0,), n=9, quantity="p_success")
    out = tmp_path / "contour.png"
    plot_success_contour(grid, out)
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_unknown_template_or_parameter_is_a_readable_error(run_dir):
    """Asking for a parameter the template lacks names the ones it has."""
    learner = load_learner(run_dir)
    with pytest.raises(ValueError, match="pi_reach_rt has no parameter phi; it has theta, kappa"):
        success_grid(learner, "pi_reach_rt", "phi", "theta", (0.0,))
    with pytest.raises(ValueError, match="no instantiation pi_nope"):
        success_grid(learner, "pi_nope", "kappa", "theta", (0.0,))
    assert (run_dir / EXPERIENCE_FILE).exists()


def test_the_readme_example_runs(tmp_path, monkeypatch):
    """The Python example in cbl/learning/README.md runs as written and leaves its files."""
    readme = Path(__file__).resolve().parents[2] / "cbl" / "learning" / "README.md"
    code = re.findall(r"```python\n(.*?)```", readme.read_text(encoding="utf-8"), re.S)
    assert len(code) == 1
    monkeypatch.chdir(tmp_path)
    exec(compile(code[0], str(readme), "exec"), {})
    run = tmp_path / "runs" / "synthetic"
    assert len((run / EXPERIENCE_FILE).read_text().splitlines()) == 80
    assert (run / "contour.png").read_bytes()[:4] == b"\x89PNG"


def test_curve_along_one_parameter_of_the_position_only_reach(tmp_path):
    """For a one-parameter template the curve gives one estimate per value, as text and as PNG."""
    out = tmp_path / "run"
    SchemaLearner(synthetic_schema(position_only=True), LearnerConfig(seed=0), out).run(SyntheticProcess(0), 30)
    curve = success_curve(load_learner(out), "pi_reach_p", "kappa", (0.0,), n=11)
    assert curve.xs[0] == 0.0 and curve.xs[-1] == 1.0 and curve.values.shape == (11,)
    assert ((0 <= curve.values) & (curve.values <= 1)).all() and curve.points
    lines = format_success_curve(curve).splitlines()
    assert len(lines) == 2 + 11 and float(lines[-1].split()[1]) == pytest.approx(curve.values[-1], abs=5e-4)
    plot_success_curve(curve, tmp_path / "curve.png")
    assert (tmp_path / "curve.png").read_bytes()[:4] == b"\x89PNG"
