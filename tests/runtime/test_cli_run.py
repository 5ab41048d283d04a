"""``cbl run`` end to end through a subprocess: exit codes, result.json, plots, errors, seeds."""

from __future__ import annotations

import pytest
import json
import subprocess
import sys
from pathlib import Path

import pytest
from tests.cli import cbl as cbl_here

ROOT = Path(__file__).resolve().parents[2]
REACH = "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) until converged timeout 5\n"


def cbl(*args, cwd=ROOT) -> subprocess.CompletedProcess:
    """Run the cbl command line in a fresh interpreter."""
    return subprocess.run([sys.executable, "-m", "cbl", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def _strip_wall(data: dict) -> dict:
    data = dict(data, wall_s=None, real_time_factor=None)
    data["steps"] = [dict(s, wall_s=None) for s in data["steps"]]
    return data


@pytest.mark.sim
def test_run_writes_results_and_plot(tmp_path):
    """A reach program exits 0, reports its step, and leaves result.json and a PNG per step."""
    out = tmp_path / "out"
    r = cbl("run", "programs/reach.cbl", "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "step 1/1" in r.stdout and "converged (low error)" in r.stdout
    data = json.loads((out / "result.json").read_text())
    assert data["schema_version"] == 2 and data["ok"] is True and data["status"] == "completed"
    step = data["steps"][0]
    assert step["controller"] == "phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])"
    assert step["converged"] and step["low_error"] and step["cycles"] > 0 and step["simulated_s"] > 0
    assert step["objectives"][0]["error"] < 0.005
    assert data["state_bits"] == "1"
    png = out / step["plot"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.sim
def test_json_flag_prints_the_result(tmp_path):
    """--json prints the same result.json on stdout, progress going to stderr."""
    prog = tmp_path / "reach.cbl"
    prog.write_text(REACH)
    r = cbl("run", prog, "--out", tmp_path / "o", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == json.loads((tmp_path / "o" / "result.json").read_text())
    assert "step 1/1" in r.stderr


@pytest.mark.sim
def test_same_seed_same_result(tmp_path):
    """Two runs under one seed give identical results apart from wall-clock times."""
    prog = tmp_path / "reach.cbl"
    prog.write_text(REACH)
    runs = []
    for name in ("a", "b"):
        r = cbl("run", prog, "--seed", 3, "--out", tmp_path / name)
        assert r.returncode == 0, r.stdout + r.stderr
        runs.append(_strip_wall(json.loads((tmp_path / name / "result.json").read_text())))
    assert runs[0] == runs[1]


def test_bad_scene_path_names_the_program_line(tmp_path):
    """A scene that cannot be read is a diagnostic at the program's scene line, exit 1."""
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "no/such/scene.json"\n' + REACH.split("\n", 1)[1])
    r = cbl_here("run", prog, "--out", tmp_path / "o")
    assert r.returncode == 1
    assert f"{prog}:2:1: error[scene]" in r.stdout and "cannot read scene file" in r.stdout


def test_refused_controller_names_the_program_line(tmp_path):
    """A step the runtime cannot lower (a stereo sensor given one camera twice) is refused
    before the simulation, naming the .cbl line, exit 1, with no result written."""
    prog = tmp_path / "p.cbl"
    prog.write_text("use dexter\n\nrun phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(cam_l, cam_l)) timeout 1\n")
    r = cbl_here("run", prog, "--out", tmp_path / "o")
    assert r.returncode == 1
    assert f"{prog}:3:33: error[vision]: sigma_cent3(cam_l, cam_l) needs two different cameras" in r.stdout
    assert not (tmp_path / "o" / "result.json").exists()


@pytest.mark.sim
def test_failed_step_ends_the_program_with_exit_1(tmp_path):
    """A step that stalls ends the program: exit 1, later steps never run."""
    prog = tmp_path / "p.cbl"
    prog.write_text("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([2.0, -0.30, 0.90]) timeout 10\n"
                    + REACH.split("\n", 1)[1])
    r = cbl("run", prog, "--out", tmp_path / "o")
    assert r.returncode == 1
    data = json.loads((tmp_path / "o" / "result.json").read_text())
    assert data["ok"] is False and len(data["steps"]) == 1 and data["steps"][0]["status"] == "stalled"


def test_checker_errors_exit_1_and_missing_program_exits_2(tmp_path):
    """A program with type errors prints diagnostics (exit 1); a missing file is usage (exit 2)."""
    prog = tmp_path / "p.cbl"
    prog.write_text("use dexter\nrun phi_p|tau_p(r1)^sigma_f(r1)([0.5, 0.0, 0.9])\n")
    r = cbl_here("run", prog)
    assert r.returncode == 1 and "sensor-mismatch" in r.stdout
    assert cbl_here("run", tmp_path / "missing.cbl").returncode == 2


@pytest.mark.sim
def test_ctrl_c_writes_the_results_so_far(tmp_path):
    """Ctrl-C during a step ends the run with exit 130 and a result.json holding the finished step
    and the interrupted one (written atomically: it parses)."""
    import signal

    prog = tmp_path / "long.cbl"
    # the second target is out of reach: the step runs until it stalls (seconds) or is interrupted
    prog.write_text(REACH + "run phi_p|tau_p(r1)^sigma_p(r1)([2.0, -0.30, 0.90]) until converged timeout 600\n")
    out = tmp_path / "o"
    proc = subprocess.Popen([sys.executable, "-m", "cbl", "run", str(prog), "--out", str(out)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = []
    for line in proc.stdout:  # wait until the second step has started
        lines.append(line)
        if line.startswith("step 2/2"):
            break
    proc.send_signal(signal.SIGINT)
    rest, err = proc.communicate(timeout=60)
    text = "".join(lines) + rest
    assert proc.returncode == 130, text + err
    assert "interrupted (SIGINT): results so far written" in text and "Traceback" not in err
    data = json.loads((out / "result.json").read_text())
    assert data["ok"] is False and data["status"] == "interrupted"
    assert [s["status"] for s in data["steps"]][0].startswith("converged")
    assert data["steps"][1]["status"] == "interrupted"
