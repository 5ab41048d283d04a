"""The trial runner's options end to end through ``cbl`` (no trial runs: each case is refused
before the first trial): bad --workers, --workers with --ray, and a resume of another sweep."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def cbl(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cbl", *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


def test_bad_workers_is_a_usage_error(tmp_path):
    """--workers 0 exits 2 with a one-line message, no traceback."""
    r = cbl("experiment", "grasp", "--trials", "1", "--workers", "0", "--out", tmp_path)
    assert r.returncode == 2
    assert "error: --workers must be at least 1, got 0" in r.stderr and "Traceback" not in r.stderr


def test_workers_with_ray_is_a_usage_error(tmp_path):
    """--workers and --ray together exit 2 saying they exclude each other."""
    r = cbl("vision", "trials", "-n", "1", "--workers", "2", "--ray", "auto", "--out", tmp_path)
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
    r = cbl("experiment", "grasp", "--trials", "2", "--seed", "0", "--resume", "--workers", "1", "--out", tmp_path)
    assert r.returncode == 2, r.stderr
    assert "cannot resume" in r.stderr and "seed 1 there, 0 here" in r.stderr
    assert json.loads((trials / "sweep.json").read_text()) == manifest
    assert (trials / "0000.json").read_text() == "{}"
