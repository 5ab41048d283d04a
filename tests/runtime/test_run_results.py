"""The results folder of ``cbl run`` is trustworthy: one run at a time, no stale results, a
result.json after every step, and signals never lost or reported as success."""

from __future__ import annotations

import fcntl
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from tests.cli import cbl as cbl_here

ROOT = Path(__file__).resolve().parents[2]
REACH = "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) until converged timeout 5\n"
# out of reach: the step runs until it stalls (seconds) or is interrupted
LONG = "run phi_p|tau_p(r1)^sigma_p(r1)([2.0, -0.30, 0.90]) until converged timeout 600\n"


def cbl(*args, cwd=ROOT) -> subprocess.CompletedProcess:
    """Run the cbl command line in a fresh interpreter."""
    return subprocess.run([sys.executable, "-m", "cbl", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def start_run(prog: Path, out: Path, until_line: str, *extra) -> tuple[subprocess.Popen, str]:
    """Start ``cbl run`` and read its output until a line starting with ``until_line``."""
    proc = subprocess.Popen([sys.executable, "-m", "cbl", "run", str(prog), "--out", str(out), *extra], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    for line in proc.stdout:
        seen.append(line)
        if line.startswith(until_line):
            return proc, "".join(seen)
    proc.wait(timeout=60)
    raise AssertionError(f"the run ended before {until_line!r}: {''.join(seen)}{proc.stderr.read()}")


def program(tmp_path: Path, *steps: str) -> Path:
    prog = tmp_path / "p.cbl"
    prog.write_text("use dexter\n" + "".join(steps))
    return prog


def test_out_naming_a_file_is_a_message(tmp_path):
    """--out naming an existing file is a usage message (exit 2), not an internal error."""
    target = tmp_path / "taken"
    target.write_text("keep me")
    r = cbl_here("run", program(tmp_path, REACH), "--out", target)
    assert r.returncode == 2
    assert f"--out {target}: is a file, not a folder" in r.stderr and "internal error" not in r.stderr
    assert target.read_text() == "keep me"


def test_busy_folder_is_refused_and_left_alone(tmp_path):
    """A folder another run holds (its lock taken) is refused with a message, its files untouched."""
    out = tmp_path / "o"
    out.mkdir()
    (out / "result.json").write_text('{"ok": true}')
    fd = os.open(out / ".cbl-run.lock", os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        os.write(fd, b"4242\n")
        r = cbl_here("run", program(tmp_path, REACH), "--out", out)
    finally:
        os.close(fd)
    assert r.returncode == 2
    assert f"--out {out}: another cbl run is writing there (process 4242)" in r.stderr
    assert (out / "result.json").read_text() == '{"ok": true}'


@pytest.mark.sim
def test_two_runs_into_one_folder_do_not_mix(tmp_path):
    """While one run writes into a folder a second run into it is refused; the first completes."""
    out = tmp_path / "o"
    first, _ = start_run(program(tmp_path, REACH, LONG), out, "step 2/2")
    other = tmp_path / "other.cbl"
    other.write_text("use dexter\n" + REACH)
    r = cbl("run", other, "--out", out)
    first.send_signal(signal.SIGINT)
    first.communicate(timeout=60)
    assert r.returncode == 2 and "another cbl run is writing there" in r.stderr
    data = json.loads((out / "result.json").read_text())
    assert data["program"].endswith("p.cbl") and len(data["steps"]) == 2
    assert sorted(p.name for p in out.glob("*.png")) == ["step_01.png", "step_02.png"]


@pytest.mark.sim
def test_killed_run_leaves_its_finished_steps_marked_running_never_a_stale_ok(tmp_path):
    """SIGKILL during step 2 leaves result.json with step 1 and status running (not the previous
    run's ok: true); the previous run's step plots are gone, other files stay."""
    out = tmp_path / "o"
    out.mkdir()
    (out / "result.json").write_text('{"ok": true, "status": "completed"}')
    (out / "step_07.png").write_bytes(b"old")
    (out / "notes.txt").write_text("mine")
    proc, _ = start_run(program(tmp_path, REACH, LONG), out, "step 2/2")
    proc.kill()
    proc.wait(timeout=60)
    data = json.loads((out / "result.json").read_text())
    assert data["status"] == "running" and data["ok"] is False
    assert [s["status"] for s in data["steps"]] == ["converged"]
    assert not (out / "step_07.png").exists() and (out / "notes.txt").read_text() == "mine"
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.sim
def test_sigterm_is_handled_as_sigint(tmp_path):
    """SIGTERM ends the running step, writes the results (status interrupted) and exits 143."""
    out = tmp_path / "o"
    proc, text = start_run(program(tmp_path, REACH, LONG), out, "step 2/2")
    proc.send_signal(signal.SIGTERM)
    rest, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, text + rest + err
    assert "interrupted (SIGTERM): results so far written" in rest and "Traceback" not in err
    data = json.loads((out / "result.json").read_text())
    assert data["status"] == "interrupted" and data["ok"] is False
    assert [s["status"] for s in data["steps"]] == ["converged", "interrupted"]


# Runs ``cbl run`` with the step plot sending SIGINT to its own process: the signal arrives after
# the last control cycle, while the last step is being plotted.
SIGNAL_WHILE_PLOTTING = """
import os, signal, sys
import cbl.runtime.plots as plots
real = plots.plot_step
def plot_then_signal(*args, **kw):
    real(*args, **kw)
    os.kill(os.getpid(), signal.SIGINT)
plots.plot_step = plot_then_signal
from cbl.cli.main import main
sys.exit(main(["run", sys.argv[1], "--out", sys.argv[2]]))
"""


@pytest.mark.sim
def test_ctrl_c_after_the_last_cycle_is_not_swallowed(tmp_path):
    """A Ctrl-C that arrives while the last step is plotted makes the run interrupted (exit 130,
    ok false), not a success."""
    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-c", SIGNAL_WHILE_PLOTTING, str(program(tmp_path, REACH)), str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 130, r.stdout + r.stderr
    assert "interrupted (SIGINT)" in r.stdout and "FAILED" in r.stdout
    data = json.loads((out / "result.json").read_text())
    assert data["status"] == "interrupted" and data["ok"] is False
    assert data["steps"][0]["status"] == "converged"


CRASH_WHILE_PLOTTING = """
import sys
import cbl.runtime.plots as plots
def broken(*args, **kw):
    raise RuntimeError("plotting failed")
plots.plot_step = broken
from cbl.cli.main import main
sys.exit(main(["run", sys.argv[1], "--out", sys.argv[2]]))
"""


@pytest.mark.sim
def test_an_internal_error_leaves_a_failed_result_not_a_running_one(tmp_path):
    """An error cbl did not expect (here in plotting) is reported as internal (exit 2) and the
    stored result says failed, not running."""
    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-c", CRASH_WHILE_PLOTTING, str(program(tmp_path, REACH)), str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "internal error" in r.stderr, r.stdout + r.stderr
    data = json.loads((out / "result.json").read_text())
    assert data["status"] == "failed" and data["ok"] is False
