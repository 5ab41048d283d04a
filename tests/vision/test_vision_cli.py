"""``cbl vision measure`` end to end through a subprocess (module entry point)."""

from __future__ import annotations

import pytest
import json
import subprocess
import sys

from cbl.fileio import parse_user_json
from tests.cli import cbl


@pytest.mark.sim
def test_measure_writes_table_json_and_png(tmp_path):
    """Measuring the towel roll at one pose prints its row, exits 0 and writes JSON and PNG
    with a centroid error under 1 cm."""
    proc = subprocess.run([sys.executable, "-m", "cbl.cli.vision", "measure", "--objects",
                           "towel_roll", "--poses", "1", "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "towel_roll" in proc.stdout and "[1/1] towel_roll" in proc.stderr
    doc = json.loads((tmp_path / "vision_measure.json").read_text())
    assert doc["measurements"][0]["centroid_error_m"] < 0.01
    # JSON, so that a user's reader takes it: the towel roll has no Appendix B row, which is null
    assert parse_user_json((tmp_path / "vision_measure.json").read_text(), "v.json") == doc
    assert doc["measurements"][0]["appendix_eccentricity"] is None
    assert (tmp_path / "vision_measure.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_unknown_object_is_a_usage_error(tmp_path):
    """An object not in the library is refused with the library's names, not a traceback."""
    proc = cbl("vision", "measure", "--objects", "teapot", "--out", tmp_path)
    assert proc.returncode == 2 and "teapot" in proc.stderr
    assert "Traceback" not in proc.stderr and "towel_roll" in proc.stderr
