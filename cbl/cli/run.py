"""``cbl run PROGRAM``: run a .cbl program on the simulated Dexter, headless.

Before simulating, the program is checked as ``cbl check`` checks it (the front end, then
:mod:`cbl.runtime.preflight`: the scene file and the robot's resources) and lowered. The scene
is ``--scene FILE`` (relative to the current directory) or the program's ``scene "..."``
(relative to the program's folder); without either, an empty table.

The results folder ``--out`` (default ``runs/<program name>``) belongs to one run at a time: it
is locked for the run (a second run into it is refused with a message), the previous run's
``result.json`` and ``step_NN.png`` are removed at start, and ``result.json`` (see
:mod:`cbl.runtime.result`) is written at start and after every step with status ``running``,
then with the outcome; each write is atomic and fsync'd (:func:`cbl.fileio.write_atomic`), so a
killed run leaves the steps it finished, marked ``running``, and never a stale ``ok``.

Exit status: 0 every step succeeded, 1 the program has errors, was refused, or a step failed,
2 bad usage (an unusable ``--out``, ``--settings`` or ``--scene`` file), 130 SIGINT (Ctrl-C),
143 SIGTERM. The first SIGINT or SIGTERM ends the running step at its next control cycle and the
results so far are written with status ``interrupted``; one that arrives after the last cycle
still makes the run interrupted (never ``ok``); a second one stops at once, writing the steps
finished so far.
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import os
import signal
import sys
from pathlib import Path

from cbl.cli.common import read_text
from cbl.compiler.api import check_file, check_source
from cbl.compiler.diagnostics import render
from cbl.errors import RuntimeFailure, UsageError
from cbl.fileio import fsync_folder, write_atomic
from cbl.runtime.diagnostics import failure_diagnostic_text
from cbl.runtime.abstract_state import SchemaOfRun
from cbl.runtime.preflight import preflight
from cbl.runtime.program import Program
from cbl.runtime.result import RunResult
from cbl.runtime.settings import Settings, load_settings, settings_warnings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld

LOCK_NAME = ".cbl-run.lock"
SIGNALS = (signal.SIGINT, signal.SIGTERM)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("program", metavar="PROGRAM", help=".cbl program to run")
    p.add_argument("--scene", metavar="FILE", help="scene file (overrides the program's scene)")
    p.add_argument("--seed", type=int, default=0, help="seed of the simulator's noise (default 0)")
    p.add_argument("--gui", action="store_true", help="show the PyBullet GUI (needs a display)")
    p.add_argument("--out", metavar="DIR", help="folder for result.json and plots (default runs/NAME)")
    p.add_argument("--json", action="store_true", help="print result.json on stdout (progress goes to stderr)")
    p.add_argument("--settings", metavar="FILE", help="runtime settings JSON (gains, tolerances, periods)")
    p.add_argument("--null-space", choices=("auto", "gradient", "task"),
                   help="null space every subject-to composition uses (default: auto, per effector)")
    p.add_argument("--inverse", choices=("auto", "transpose", "pinv"),
                   help="how every effector maps gradients (default: auto, per effector)")
    p.add_argument("--schema", metavar="[FILE:]NAME",
                   help="compute this action schema's abstract state f(s) every cycle (eq. 6.22): a schema "
                        "the program declares, or one of FILE")


def run(args) -> int:
    if args.gui and not os.environ.get("DISPLAY"):
        raise UsageError("--gui needs a display (DISPLAY is not set); run headless and open the plots")
    text = read_text(args.program)
    sources = {args.program: text}
    out = sys.stderr if args.json else sys.stdout

    def say(line: str) -> None:
        print(line, file=out, flush=True)

    check = check_source(text, args.program)
    settings = _settings(args)
    pre = preflight(check, args.program, args.scene, default_robot="dexter")
    diagnostics = check.diagnostics + pre.diagnostics
    if any(d.is_error for d in diagnostics):
        for d in diagnostics:
            say(render_diagnostic(d, sources))
        return 1
    try:
        program = Program(check, settings, pre.scene, schema=_schema_of_run(args.schema, check))
    except RuntimeFailure as exc:
        say(failure_diagnostic_text(exc, sources))
        return 1
    for d in diagnostics:
        say(render_diagnostic(d, sources))
    for warning in settings_warnings(settings, program):
        say(f"{args.settings}: warning: {warning}")
    out_dir = Path(args.out) if args.out else Path("runs") / Path(args.program).stem
    with _results_folder(out_dir) as folder, _signals_end_the_step() as signalled:
        return _simulate(args, program, pre, settings, folder, signalled, say, sources)


def _simulate(args, program, pre, settings, out_dir: Path, signalled, say, sources) -> int:
    def store(result) -> None:
        nonlocal last
        last = result
        write_atomic(out_dir / "result.json", result.model_dump_json(indent=2) + "\n")

    last = RunResult(program=args.program, scene=pre.scene_path, seed=args.seed, status="running", ok=False,
                     steps=[], objectives=[name for name, _ in program.objectives], state_bits="",
                     simulated_s=0.0, wall_s=0.0, real_time_factor=0.0)
    store(last)
    say(f"{args.program}: {len(program.steps)} step(s), scene {pre.scene_path}, seed {args.seed}")
    code = 0
    try:
        world = SceneWorld(pre.scene, seed=args.seed, gui=args.gui)
        try:
            robot = Robot(world, settings)
            try:
                result = program.run(robot, progress=say, plot_dir=out_dir, program_path=args.program,
                                     scene_path=pre.scene_path, seed=args.seed, interrupted=lambda: bool(signalled),
                                     on_step=store)
            except RuntimeFailure as exc:
                say(failure_diagnostic_text(exc, sources))
                result = getattr(exc, "partial", None) or last
                code = 1
        finally:
            world.close()
    except KeyboardInterrupt:  # a second signal: stop at once, keep the steps finished so far
        result = last
    except Exception:  # an error cbl did not expect: the stored result must not say running
        store(last.model_copy(update={"status": "failed", "ok": False}))
        raise
    while True:  # a signal that arrives while the outcome is written makes it interrupted too
        if signalled and result.status != "interrupted":
            result = result.model_copy(update={"status": "interrupted", "ok": False})
        try:
            store(result)
        except KeyboardInterrupt:
            continue  # the write was cut short by a further signal: it must still happen
        if not signalled or result.status == "interrupted":
            break
    if signalled:
        code = 128 + signalled[0]
        say(f"interrupted ({signal.Signals(signalled[0]).name}): results so far written")
    for r in result.steps:
        if r.status == "physics-fault":  # located at the step's .cbl line, like a runtime fault
            span = program.steps[r.index - 1].step.source.span
            say(failure_diagnostic_text(RuntimeFailure(
                r.message or "physics fault", span, code="physics-fault",
                hint="the simulation left its valid regime while this step ran; this is not an "
                "outcome of the controller (bounds: README, The simulated Dexter)"), sources))
            code = code or 1
    if code == 0:
        code = 0 if result.ok else 1
    say(f"{'ok' if result.ok else 'FAILED'}: state bits {result.state_bits or '(none)'} over "
        f"{len(result.objectives)} objective(s); {result.simulated_s:.3f} s simulated in "
        f"{result.wall_s:.2f} s wall (real-time factor {result.real_time_factor:.2f}); "
        f"results in {out_dir}")
    if args.json:
        print(result.model_dump_json(indent=2))
    return code


@contextlib.contextmanager
def _signals_end_the_step():
    """Yield a list that holds the signal numbers received: the first SIGINT or SIGTERM is only
    recorded (the running step ends at its next control cycle, and the run is reported
    interrupted however late it arrived); a second raises KeyboardInterrupt at once."""
    received: list[int] = []

    def handler(signum, frame):
        received.append(signum)
        if len(received) > 1:
            raise KeyboardInterrupt

    try:
        previous = {s: signal.signal(s, handler) for s in SIGNALS}
    except ValueError:  # not the main thread (an embedding caller): leave signals alone
        yield received
        return
    try:
        yield received
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


@contextlib.contextmanager
def _results_folder(path: Path):
    """Take ``path`` for one run: create it, lock it (refusing one another run holds), and
    remove the files a previous run left (its result.json and step plots, nothing else)."""
    if path.exists() and not path.is_dir():
        raise UsageError(f"--out {path}: is a file, not a folder; name a folder for the results")
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd = os.open(path / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise UsageError(f"--out {path}: cannot use the folder: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            owner = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
            raise UsageError(f"--out {path}: another cbl run is writing there"
                             + (f" (process {owner})" if owner.isdigit() else "")
                             + "; wait for it or choose another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        for old in [path / "result.json", *path.glob("step_[0-9][0-9].png")]:
            old.unlink(missing_ok=True)
        fsync_folder(path)
        yield path
    finally:
        os.close(fd)  # releases the lock (as the process's death would)


def render_diagnostic(d, sources: dict[str, str]) -> str:
    """A diagnostic as ``cbl check`` prints it; one about a file as a whole (no line: a scene
    given with --scene with a bad field) is ``file: severity[code]: message``."""
    if d.span.line > 0:
        return render(d, sources)
    return f"{d.span.file}: {d.severity}[{d.code}]: {d.message}" + (f"\n  help: {d.hint}" if d.hint else "")


def _schema_of_run(spec: str | None, check):
    """The schema ``--schema [FILE:]NAME`` names, with the class patterns of its file."""
    if spec is None:
        return None
    path, _, name = spec.rpartition(":")
    source = check
    if path:
        if not Path(path).is_file():
            raise UsageError(f"--schema {spec}: no file {path}")
        source = check_file(path)
        if any(d.is_error for d in source.diagnostics):
            raise UsageError(f"--schema {spec}: {path} has errors (cbl check {path} shows them)")
    where = path or "the program"
    if name not in source.schemas:
        known = ", ".join(sorted(source.schemas)) or "none"
        raise UsageError(f"--schema {spec}: {where} declares no schema {name} (its schemas: {known})")
    return SchemaOfRun(source.schemas[name], source.classes)


def _settings(args):
    settings = load_settings(args.settings) if args.settings else Settings()
    updates = {}
    if args.null_space:
        updates["null_space"] = args.null_space
    if args.inverse:
        updates["inverse"] = args.inverse
    return settings.model_copy(update=updates) if updates else settings
