"""The trial runner on a synthetic sweep (no simulation): the same results for 1 and 2 workers
and on a local Ray instance, records that survive a kill and a resume that finishes the sweep as
an uninterrupted run would, refused resumes, damaged records, failures and progress output."""

from __future__ import annotations

import io
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from tests.experiments.runner_helpers import Draw, Draws, expected, items

from cbl.errors import UsageError
from cbl.experiments.backend import InProcess, ProcessPool
from cbl.experiments.progress import BarProgress, LineProgress, progress_for
from cbl.experiments.runner import ResumeMismatch, SweepInProgress, backend_for, run_sweep, without_timing
from cbl.experiments.work import TrialFailed, WorkItem

HERE = Path(__file__).resolve().parent


def _comparable(results):
    return [without_timing(Draws(), r) for r in results]


def _check_values(results, work):
    """Every result is what its own seed gives, in the items' order."""
    assert [r.id for r in results] == [w.id for w in work]
    for r, w in zip(results, work):
        assert r.draws == expected(w)


def test_one_and_two_workers_give_identical_results():
    """1 worker in process and 2 spawned workers return the same results, in item order, each
    the value its seed gives; the 2-worker run really ran in other processes."""
    work = items(8)
    one = run_sweep(Draws(), work, backend=InProcess())
    two = run_sweep(Draws(), work, backend=ProcessPool(2))
    _check_values(one, work)
    assert _comparable(one) == _comparable(two)
    assert {r.pid for r in one} == {os.getpid()}
    assert os.getpid() not in {r.pid for r in two}


@pytest.mark.slow
def test_local_ray_gives_identical_results():
    """Items run as tasks on a local Ray instance (2 CPUs) give the results of one worker."""
    import ray  # in the test extra: a missing Ray fails this test, never skips it
    from tests.experiments import runner_helpers

    from cbl.experiments.ray_backend import RayCluster

    ray.init(num_cpus=2, include_dashboard=False, logging_level="WARNING")
    try:
        # Ray's workers do not share pytest's sys.path: ship the helper module by value
        ray.cloudpickle.register_pickle_by_value(runner_helpers)
        work = items(6)
        on_ray = run_sweep(Draws(), work, backend=RayCluster("local"))
    finally:
        ray.shutdown()
    _check_values(on_ray, work)
    assert _comparable(on_ray) == _comparable(run_sweep(Draws(), work))
    assert os.getpid() not in {r.pid for r in on_ray}


def test_records_read_back_equal_results_and_keep_nan(tmp_path):
    """Each item's record holds its result; NaN reads back as NaN, and the results returned are
    the ones a resume reads back."""
    work = items(4)
    fresh = run_sweep(Draws(), work, out=tmp_path, parameters={"count": 4})
    record = json.loads((tmp_path / "trials" / "0000.json").read_text())
    assert record["id"] == "0000" and record["seed"] == work[0].seed and record["kind"] == "draws"
    assert record["result"]["draws"] == expected(work[0])
    again = run_sweep(Draws(), work, out=tmp_path, parameters={"count": 4}, resume=True)
    assert [r.model_dump_json() for r in again] == [r.model_dump_json() for r in fresh]
    assert str(again[0].undefined) == "nan"


@pytest.mark.slow
def test_killed_sweep_keeps_finished_items_and_resume_matches_uninterrupted(tmp_path):
    """A sweep killed (SIGKILL) mid-run keeps its finished records untouched; --resume runs only
    the rest and ends with the results of an uninterrupted run."""
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, str(HERE / "runner_helpers.py"), str(out), "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 60
    try:
        while time.monotonic() < deadline:
            done = list((out / "trials").glob("0*.json")) if (out / "trials").exists() else []
            if len(done) >= 3:
                break
            assert proc.poll() is None, proc.stderr.read().decode()
            time.sleep(0.05)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(10)
    kept = {p.name: p.read_bytes() for p in (out / "trials").glob("0*.json")}
    assert 3 <= len(kept) < 12
    resumed = subprocess.run([sys.executable, str(HERE / "runner_helpers.py"), str(out), "1", "--resume"],
                             capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{len(kept)} of 12 items finished" in resumed.stdout
    assert resumed.stdout.count("] item ") == 12 - len(kept)  # only the rest ran
    assert {p.name: p.read_bytes() for p in (out / "trials").glob("0*.json") if p.name in kept} == kept
    work = items(12, sleep_s=0.4)
    final = run_sweep(Draws(), work, out=out, parameters={"count": 12}, resume=True)  # reads only
    uninterrupted = run_sweep(Draws(), [WorkItem(w.id, w.seed, Draw(w.params.n)) for w in work])
    _check_values(final, work)
    assert _comparable(final) == _comparable(uninterrupted)


def _children(pid: int) -> set[int]:
    """The processes whose parent is ``pid`` (Linux's /proc)."""
    found = set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:  # ended while we looked
            continue
        if int(fields[1]) == pid:
            found.add(int(stat.parent.name))
    return found


def _alive(pids: set[int]) -> set[int]:
    """Those of ``pids`` that still run (a zombie has ended)."""
    alive = set()
    for pid in pids:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            alive.add(pid)
    return alive


def _start_slow_sweep(out: Path, via_cli: bool) -> tuple[subprocess.Popen, set[int]]:
    """Start a 2-worker sweep whose items take 60 s and return it with its two workers' pids."""
    if via_cli:  # through cbl's entry point, with the synthetic sweep as its subcommand
        code = ("import sys; sys.path.insert(0, sys.argv[1]); import cbl.cli.main as m; "
                "m.SUBCOMMANDS += (('draws', 'runner_helpers', 'a synthetic sweep'),); "
                "raise SystemExit(m.main(['draws', *sys.argv[2:]]))")
        command = [sys.executable, "-c", code, str(HERE), str(out), "2", "--sleep", "60"]
    else:
        command = [sys.executable, str(HERE / "runner_helpers.py"), str(out), "2", "--sleep", "60"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.monotonic() + 60
    while len(workers := _children(proc.pid)) < 2:
        assert proc.poll() is None, proc.stderr.read()
        assert time.monotonic() < deadline, "the sweep's two workers did not start"
        time.sleep(0.1)
    time.sleep(1.0)  # let them take their items
    return proc, workers


def _wait_gone(pids: set[int], seconds: float) -> set[int]:
    deadline = time.monotonic() + seconds
    while _alive(pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return _alive(pids)


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads worker processes from /proc")
def test_sigterm_ends_a_sweep_and_its_workers(tmp_path):
    """SIGTERM to the cbl process alone (not its group) ends it as an interrupt: exit 143,
    "terminated", and the workers running 60-second items end with it."""
    proc, workers = _start_slow_sweep(tmp_path / "out", via_cli=True)
    try:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=30)
        assert proc.returncode == 143, err
        assert "draws: terminated" in err
        assert _wait_gone(workers, 10) == set()
    finally:
        os.killpg(proc.pid, signal.SIGKILL)


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads worker processes from /proc")
def test_workers_end_when_their_parent_is_killed(tmp_path):
    """A sweep killed outright (SIGKILL to its process alone) runs no clean-up; its workers notice
    that their parent is gone and end within seconds instead of finishing 60-second items."""
    proc, workers = _start_slow_sweep(tmp_path / "out", via_cli=False)
    try:
        proc.kill()
        proc.wait(10)
        assert _wait_gone(workers, 10) == set()
    finally:
        os.killpg(proc.pid, signal.SIGKILL)


def test_a_sweep_stopped_early_ends_its_running_workers():
    """A caller that stops reading the results (or fails on one) leaves no worker running."""
    work = items(1) + [WorkItem(f"slow{k}", k, Draw(1, sleep_s=60.0)) for k in range(2)]
    results = ProcessPool(2).map(Draws(), work)
    first, _ = next(results)
    assert first.id == "0000"
    running = multiprocessing.active_children()
    assert running
    results.close()
    deadline = time.monotonic() + 10
    while any(p.is_alive() for p in running) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(p.is_alive() for p in running)


def test_resume_with_other_parameters_is_refused(tmp_path):
    """A resume against a folder made with other parameters names them and runs nothing."""
    run_sweep(Draws(), items(3), out=tmp_path, parameters={"count": 3, "seed": 7})
    with pytest.raises(ResumeMismatch, match=r"cannot resume.*seed 7 there, 8 here"):
        run_sweep(Draws(), items(3, seed=8), out=tmp_path, parameters={"count": 3, "seed": 8}, resume=True)
    with pytest.raises(ResumeMismatch, match="item 0000 differs"):
        run_sweep(Draws(), items(3, seed=8), out=tmp_path, parameters={"count": 3, "seed": 7}, resume=True)


def test_new_sweep_over_unfinished_one_is_refused(tmp_path):
    """Without resume, a folder holding part of an unfinished sweep is refused (its items would
    be lost); a finished sweep's folder is reused."""
    work = items(4)
    run_sweep(Draws(), work, out=tmp_path, parameters={"count": 4})
    run_sweep(Draws(), work, out=tmp_path, parameters={"count": 4})  # finished: replaced
    (tmp_path / "trials" / "0002.json").unlink()
    with pytest.raises(SweepInProgress, match="3 of 4 finished items"):
        run_sweep(Draws(), work, out=tmp_path, parameters={"count": 4})


def test_damaged_record_is_reported_and_run_again(tmp_path):
    """A damaged record is named in the progress output and its item is run again."""
    work = items(3)
    first = run_sweep(Draws(), work, out=tmp_path, parameters={})
    (tmp_path / "trials" / "0001.json").write_text('{"schema_version": 1, "kind": "dra')
    out = io.StringIO()
    again = run_sweep(Draws(), work, out=tmp_path, parameters={}, resume=True, progress=LineProgress(out))
    assert "0001.json: damaged record" in out.getvalue()
    assert out.getvalue().count("] item ") == 1
    assert _comparable(again) == _comparable(first)


def test_failed_item_is_typed_and_earlier_records_stay(tmp_path):
    """An item that raises in a worker process comes back as TrialFailed naming it, with the
    error's type and message; every item reported finished before it is on disk."""
    work = items(3) + [WorkItem("0003", 1, Draw(1, sleep_s=0.5, fail=True))]
    out = io.StringIO()
    with pytest.raises(TrialFailed, match=r"0003 failed: ValueError: item 0003 was told to fail"):
        run_sweep(Draws(), work, backend=ProcessPool(2), out=tmp_path, parameters={}, progress=LineProgress(out))
    reported = {line.split("] item ")[1].split(":")[0] for line in out.getvalue().splitlines() if "] item " in line}
    assert reported  # which of 0000-0002 beat the failure depends on the workers' start-up
    assert {p.stem for p in (tmp_path / "trials").glob("0*.json")} == reported


def test_progress_lines_when_not_a_terminal():
    """Not a terminal: a title, then one line per item with its count, the item's own line and
    an ETA (none on the last)."""
    out = io.StringIO()
    assert isinstance(progress_for(out), LineProgress)
    run_sweep(Draws(), items(3), progress=progress_for(out))
    lines = out.getvalue().splitlines()
    assert lines[0] == "draws: 3 items (in this process)"
    assert [line.split(" (")[0] for line in lines[1:]] == [
        f"[{k + 1}/3] item {w.id}: total {r.total:.3f}" for k, (w, r) in enumerate(zip(items(3), run_sweep(Draws(), items(3))))]
    assert "ETA" in lines[1] and "ETA" in lines[2] and "ETA" not in lines[3]


def test_progress_bar_on_a_terminal():
    """On a terminal the progress is a bar with an ETA, the item lines printed above it."""

    class Tty(io.StringIO):
        def isatty(self):
            return True

    out = Tty()
    progress = progress_for(out)
    assert isinstance(progress, BarProgress)
    run_sweep(Draws(), items(2), progress=progress)
    text = out.getvalue()
    assert "item 0000: total" in text and "item 0001: total" in text and "ETA" in text and "2/2" in text


def test_backend_choice_and_bad_options():
    """--workers 1 runs in process, more in a pool; bad or conflicting options are usage errors."""
    assert isinstance(backend_for(1), InProcess)
    assert isinstance(backend_for(3), ProcessPool) and backend_for(3).workers == 3
    with pytest.raises(UsageError, match="at least 1"):
        backend_for(0)
    with pytest.raises(UsageError, match="exclude each other"):
        backend_for(2, "auto")


def test_bad_item_ids_are_rejected():
    """Item ids name files: duplicates and path characters are refused."""
    with pytest.raises(ValueError, match="unique"):
        run_sweep(Draws(), [WorkItem("a", 1, Draw(1)), WorkItem("a", 2, Draw(1))])
    with pytest.raises(ValueError, match="names a file"):
        run_sweep(Draws(), [WorkItem("../x", 1, Draw(1))])


def test_worker_that_dies_is_a_typed_failure(tmp_path):
    """A worker process killed while it runs an item ends the sweep with TrialFailed naming an
    item, not a raw pool error; the items finished before are on disk."""
    work = items(2) + [WorkItem("0002", 1, Draw(1, sleep_s=30.0))]
    with pytest.raises(TrialFailed, match="WorkerDied"):
        run_sweep(Draws(), work, backend=ProcessPool(2), out=tmp_path, parameters={}, progress=_KillSlowWorker())
    assert {p.name for p in (tmp_path / "trials").glob("0*.json")} == {"0000.json", "0001.json"}


class _KillSlowWorker(LineProgress):
    """Once both quick items are in, kill the worker processes (the slow item is still running)."""

    def __init__(self):
        super().__init__(io.StringIO())

    def advance(self, line):
        super().advance(line)
        if self.done == 2:
            for child in multiprocessing.active_children():
                os.kill(child.pid, signal.SIGKILL)
