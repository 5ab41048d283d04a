"""The trial runner's options end to end through ``cbl``: bad --workers, --workers with --ray and
a resume of another sweep, each refused before any trial runs; and (sim) a vision trial in a
worker process, then resumed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from tests.cli import cbl as cbl_here

ROOT = Path(__file__).resolve().parents[2]


def cbl(*args, timeout_s: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cbl", *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout_s)


def test_bad_workers_is_a_usage_error(tmp_path):
    """--workers 0 exits 2 with a one-line message, no traceback."""
    r = cbl_here("experiment", "grasp", "--trials", "1", "--workers", "0", "--out", tmp_path)
    assert r.returncode == 2
    assert "error: --workers must be at least 1, got 0" in r.stderr and "Traceback" not in r.stderr


def test_workers_with_ray_is_a_usage_error(tmp_path):
    """--workers and --ray together exit 2 saying they exclude each other."""
    r = cbl_here("vision", "trials", "-n", "1", "--workers", "2", "--ray", "auto", "--out", tmp_path)
    assert r.returncode == 2 and "exclude each other" in r.stderr


def test_resume_of_a_sweep_with_other_options_is_refused(tmp_path):
    """--resume into a folder whose sweep had another seed exits 2 naming the difference and
    leaves its records as they were."""
    trials = tmp_path / "trials"
    trials.mkdir()
    manifest = {"schema_version": 1, "kind": "grasp",
                "parameters": {"object": "towel_roll", "contacts": 2, "trials": 2, "seed": 1,
                               "max_tilt_rad": 1.0471975511965976, "approach": "side"}, "items": []}
    (trials / "sweep.json").write_text(json.dumps(manifest))
    (trials / "0000.json").write_text("{}")
    r = cbl_here("experiment", "grasp", "--trials", "2", "--seed", "0", "--resume", "--workers", "1", "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert "cannot resume" in r.stderr and "seed 1 there, 0 here" in r.stderr
    assert json.loads((trials / "sweep.json").read_text()) == manifest
    assert (trials / "0000.json").read_text() == "{}"


def _without_wall(doc: dict) -> str:
    trials = [{k: v for k, v in t.items() if k != "wall_s"} for t in doc["trials"]]
    return json.dumps({**doc, "trials": trials}, sort_keys=True)  # as text: NaN equals NaN


@pytest.mark.sim
def test_vision_trial_in_a_worker_process_then_resumed(tmp_path):
    """``cbl vision trials -n 1 --workers 2`` (one trial: one spawned worker) records the trial;
    the same command with --resume runs none and writes the same vision_trials.json apart from
    wall times."""
    first = cbl("vision", "trials", "-n", "1", "--workers", "2", "--out", tmp_path, timeout_s=900)
    assert first.returncode == 0, first.stderr
    assert first.stdout.count("] trial 0000") == 1 and "grasped" in first.stdout
    done = json.loads((tmp_path / "vision_trials.json").read_text())
    assert sorted(p.name for p in (tmp_path / "trials").glob("0*.json")) == ["0000.json"]
    again = cbl("vision", "trials", "-n", "1", "--workers", "2", "--out", tmp_path, "--resume")
    assert again.returncode == 0, again.stderr
    assert "1 of 1 items finished" in again.stdout and "] trial 0000" not in again.stdout
    assert _without_wall(json.loads((tmp_path / "vision_trials.json").read_text())) == _without_wall(done)
    assert [t["seed"] for t in done["trials"]] == [0]


@pytest.mark.sim
def test_grasp_experiment_finds_its_scene_from_another_folder(tmp_path):
    """Run from a folder with no scenes/, one grasp trial still loads the towel roll's scene
    from the checkout (it used to look for ./scenes/towel_roll.json) and records the trial."""
    r = cbl_here("experiment", "grasp", "--trials", "1", "--workers", "1", "--out", tmp_path / "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "trials" / "0000.json").exists() and "SceneError" not in r.stderr
