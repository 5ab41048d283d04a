"""``cbl run PROGRAM``: run a .cbl program on the simulated Dexter, headless.

Prints a progress line per step, writes ``result.json`` (see :mod:`cbl.runtime.result`) and a
PNG per step into ``--out`` (default ``runs/<program name>``). Exit status: 0 every step
succeeded, 1 the program has errors, was refused, or a step failed, 2 bad usage, 130 Ctrl-C
(results so far are written).

The scene is ``--scene FILE`` or the program's ``scene "..."``, looked up relative to the
current directory, then the program's folder and its parents; without either, an empty table.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
from pathlib import Path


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


def run(args) -> int:
    from cbl.cli.common import print_diagnostics, read_text, write_atomic
    from cbl.compiler.api import check_source
    from cbl.errors import RuntimeFailure, SceneError, UsageError
    from cbl.runtime.diagnostics import failure_diagnostic_text

    if args.gui and not os.environ.get("DISPLAY"):
        raise UsageError("--gui needs a display (DISPLAY is not set); run headless and open the plots")
    text = read_text(args.program)
    sources = {args.program: text}
    check = check_source(text, args.program)
    if not check.ok:
        print_diagnostics(check.diagnostics, sources, sys.stderr if args.json else sys.stdout)
        return 1
    out = sys.stderr if args.json else sys.stdout

    def say(line: str) -> None:
        print(line, file=out, flush=True)

    settings = _settings(args)
    try:
        scene, scene_path = _scene(args, check)
        from cbl.runtime.program import Program

        program = Program(check, settings, scene)
    except SceneError as exc:
        say(failure_diagnostic_text(RuntimeFailure(str(exc), _scene_span(check), code="scene",
                                                   hint="check the path and the scene file "
                                                   "(cbl scene check FILE)"), sources))
        return 1
    except RuntimeFailure as exc:
        say(failure_diagnostic_text(exc, sources))
        return 1
    out_dir = Path(args.out) if args.out else Path("runs") / Path(args.program).stem
    out_dir.mkdir(parents=True, exist_ok=True)

    from cbl.runtime.state import Robot
    from cbl.sim.scene_world import SceneWorld

    say(f"{args.program}: {len(program.steps)} step(s), scene {scene_path}, seed {args.seed}")
    world = SceneWorld(scene, seed=args.seed, gui=args.gui)
    code = 0
    try:
        robot = Robot(world, settings)
        try:
            with _first_ctrl_c_ends_the_step() as interrupted:
                result = program.run(robot, progress=say, plot_dir=out_dir, program_path=args.program,
                                     scene_path=scene_path, seed=args.seed, interrupted=interrupted)
        except RuntimeFailure as exc:
            say(failure_diagnostic_text(exc, sources))
            result = getattr(exc, "partial", None)
            code = 1
        if getattr(program, "interrupted", False):
            say("interrupted: results so far written")
            code = 130
    finally:
        world.close()
    if result is not None:
        for r in result.steps:
            if r.status == "physics-fault":  # located at the step's .cbl line, like a runtime fault
                span = program.steps[r.index - 1].step.source.span
                say(failure_diagnostic_text(RuntimeFailure(
                    r.message or "physics fault", span, code="physics-fault",
                    hint="the simulation left its valid regime while this step ran; this is not an "
                    "outcome of the controller (bounds: README, Simulated Dexter)"), sources))
                code = 1
        data = result.model_dump_json(indent=2)
        write_atomic(out_dir / "result.json", data + "\n")
        if code == 0:
            code = 0 if result.ok else 1
        say(f"{'ok' if result.ok else 'FAILED'}: state bits {result.state_bits} over "
            f"{len(result.objectives)} objective(s); {result.simulated_s:.3f} s simulated in "
            f"{result.wall_s:.2f} s wall (real-time factor {result.real_time_factor:.2f}); "
            f"results in {out_dir}")
        if args.json:
            print(data)
    return code


@contextlib.contextmanager
def _first_ctrl_c_ends_the_step():
    """The first Ctrl-C ends the running step at its next control cycle, so the steps so far and
    the interrupted one are reported and written; a second Ctrl-C interrupts at once."""
    pressed = []

    def handler(signum, frame):
        if pressed:
            raise KeyboardInterrupt
        pressed.append(signum)

    try:
        previous = signal.signal(signal.SIGINT, handler)
    except ValueError:  # not the main thread (an embedding caller): leave Ctrl-C alone
        yield lambda: False
        return
    try:
        yield lambda: bool(pressed)
    finally:
        signal.signal(signal.SIGINT, previous)


def _settings(args):
    from cbl.runtime.settings import Settings, load_settings

    settings = load_settings(args.settings) if args.settings else Settings()
    updates = {}
    if args.null_space:
        updates["null_space"] = args.null_space
    if args.inverse:
        updates["inverse"] = args.inverse
    return settings.model_copy(update=updates) if updates else settings


def _scene(args, check):
    from cbl.world.scene import Scene, load_scene

    if args.scene:
        return load_scene(args.scene), args.scene
    if check.scene is None:
        return Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}), "(empty)"
    path = resolve_scene(check.scene, args.program)
    return load_scene(path), str(path)


def resolve_scene(name: str, program: str) -> Path:
    """A program's scene path: as written (relative to the current directory), else relative to
    the program's folder or one of its parents; the path as written if none exists."""
    p = Path(name)
    if p.is_absolute() or p.exists():
        return p
    for folder in Path(program).resolve().parents:
        if (folder / p).exists():
            return folder / p
    return p


def _scene_span(check):
    from cbl.compiler import ast

    for st in check.module.statements:
        if isinstance(st, ast.SceneDecl):
            return st.span
    return None
