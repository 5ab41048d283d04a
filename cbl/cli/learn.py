"""``cbl learn``: schema structured learning (Table 6.2) on the simulated Dexter, and its view.

    cbl learn SCHEMA.cbl --scene S --trials N --seed S --out DIR [--resume] [--explore optimistic]
    cbl learn SCHEMA.cbl --scene S --out DIR --greedy-only N   # run what was learned, learn nothing
    cbl learn view DIR --params theta kappa [--context ...] [--png FILE]

Learning appends one record per trial to ``DIR/experience.jsonl`` (:mod:`cbl.learning.experience`)
as the trial ends; ``--resume`` continues it. ``--greedy-only`` runs the greedy policy of the saved
experience and leaves the folder as it was (results on stdout). ``view`` writes the estimated
P* over two parameters as a contour PNG and prints the same numbers (:mod:`cbl.learning.view`).
The robot process is :mod:`cbl.experiments.lrg_process`. Progress on stderr.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cbl.errors import UsageError
from cbl.experiments.lrg_process import RobotProcess, SimRunner
from cbl.experiments.presentation import jittered
from cbl.learning.errors import LearningError
from cbl.learning.experience import EXPERIENCE_FILE
from cbl.learning.from_cbl import SchemaSourceError, load_schema, load_schemas
from cbl.learning.learner import RUN_FILE, LearnerConfig, SchemaLearner
from cbl.learning.view import format_success_table, load_learner, plot_success_contour, success_grid
from cbl.world.scene import load_scene


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("schema", metavar="SCHEMA.cbl|view", help="the schema file, or `view` to look at a run")
    p.add_argument("run_dir", nargs="?", metavar="DIR", help="(view) the run folder")
    p.add_argument("--name", help="which schema of the file (default: S_lrg, or the only one)")
    p.add_argument("--scene", help="scene file: the towel roll's position there is where it stands (jittered 2 cm)")
    p.add_argument("--trials", type=int, default=26, help="trials the run holds when done (default 26)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--experiment", type=int, default=0, help="which experiment of a series")
    p.add_argument("--out", metavar="DIR", help="the run folder (experience.jsonl, learner.json)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--explore", choices=("optimistic", "greedy", "random", "curiosity"), default="optimistic")
    p.add_argument("--greedy-only", type=int, metavar="N",
                   help="run the learned greedy policy N times, learning nothing, the folder unchanged")
    p.add_argument("--params", nargs=2, metavar=("X", "Y"), help="(view) the two parameters")
    p.add_argument("--key", default="rmaj3_pmaj", help="(view) the instantiation (default rmaj3_pmaj)")
    p.add_argument("--context", type=float, nargs="+", help="(view) the context c (default: the last trial's)")
    p.add_argument("--png", help="(view) contour file (default DIR/success_X_Y.png)")
    p.add_argument("--grid", type=int, default=21, help="(view) grid points per parameter")


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run(args) -> int:
    if args.schema == "view":
        return _view(args)
    if args.run_dir is not None:
        raise UsageError(f"unexpected argument {args.run_dir!r} (a DIR follows only `cbl learn view`)")
    if not args.out:
        raise UsageError("--out DIR is required (the run folder)")
    if args.trials < 1:
        raise UsageError(f"--trials must be at least 1, got {args.trials}")
    out = Path(args.out)
    schema = _schema(args)
    centre = _centre(args.scene)
    position = (lambda seed, e, t: jittered(seed, e, t, centre)) if centre else jittered
    process = RobotProcess(schema, SimRunner(seed=args.seed, position=position))
    config = LearnerConfig(seed=args.seed, experiment=args.experiment, explore=args.explore)
    started = (out / RUN_FILE).exists()
    try:
        if args.greedy_only is not None:
            return _greedy(out, schema, process, args.greedy_only)
        if args.resume:
            if not started:
                raise UsageError(f"{out}: nothing to resume (no {RUN_FILE}); run without --resume to start")
            learner = SchemaLearner.resume(out, schema, config)
        else:
            if started or (out / EXPERIENCE_FILE).exists():
                raise UsageError(f"{out}: holds a run already; pass --resume to continue it or choose another --out")
            learner = SchemaLearner(schema, config, out)
        _say(f"learning {schema.name} on the robot: {len(learner.records)}/{args.trials} trials in {out}")
        while len(learner.records) < args.trials:
            record = learner.run_trial(process)
            _say(_trial_line(record, process))
    finally:
        process.close()
    print(f"{schema.name}: {len(learner.records)} trials in {out / EXPERIENCE_FILE}")
    return 0


def _schema(args):
    """The schema to learn: ``--name``, else S_lrg when the file declares it, else its only one."""
    try:
        schemas = load_schemas(args.schema)
        name = args.name or ("S_lrg" if "S_lrg" in schemas else None)
        return load_schema(args.schema, name) if name or len(schemas) != 1 else next(iter(schemas.values()))
    except SchemaSourceError as exc:
        raise UsageError(str(exc)) from None


def _centre(scene_path: str | None) -> tuple[float, float] | None:
    """Where the scene file's towel roll stands (x, y) [m]; None without a scene."""
    if scene_path is None:
        return None
    try:
        scene = load_scene(scene_path)
    except Exception as exc:  # noqa: BLE001 - any unreadable scene is the user's error, named
        raise UsageError(f"{scene_path}: not a scene file: {exc}") from None
    rolls = [o for o in scene.objects if o.name == "towel_roll"]
    if not rolls:
        raise UsageError(f"{scene_path}: no towel_roll in the scene (the robot's learner grasps the towel roll)")
    return float(rolls[0].position_m[0]), float(rolls[0].position_m[1])


def _greedy(out: Path, schema, process: RobotProcess, n: int) -> int:
    if n < 1:
        raise UsageError(f"--greedy-only must be at least 1, got {n}")
    if not (out / RUN_FILE).exists():
        raise UsageError(f"{out}: no {RUN_FILE}: nothing learned to run")
    learner = load_learner(out)
    if learner.schema != schema:
        raise UsageError(f"{out}: was learned with another schema than {schema.name} of the file given")
    start = len(learner.records)
    for i in range(n):
        record = learner.run_greedy(process, start + i)
        print(_trial_line(record, process))
    return 0


def _trial_line(record, process: RobotProcess) -> str:
    m = process.measures.get((record.experiment, record.trial))
    reach = next((a for a in record.actions if a.cls == "reach"), None)
    params = " ".join(f"{k}={v:.3f}" for k, v in reach.parameters.items()) if reach else "-"
    imr = m.initial_moment_residual_nm if m else None
    fault = f" PHYSICS FAULT ({record.physics_fault.body} {record.physics_fault.quantity})" if record.physics_fault else ""
    return (f"trial {record.trial + 1}: states {' '.join(record.states)} reach {params} "
            f"initial moment residual {'-' if imr is None else f'{imr:.4g}'} N m "
            f"absorbing {record.reached_absorbing}{fault} ({record.wall_s:.0f} s)")


def _view(args) -> int:
    if args.run_dir is None:
        raise UsageError("cbl learn view DIR: the run folder is missing")
    out = Path(args.run_dir)
    if not args.params:
        raise UsageError("cbl learn view: --params X Y names the two parameters to plot")
    try:
        learner = load_learner(out)
    except LearningError as exc:
        raise UsageError(str(exc)) from None
    keys = {t.key: t for ts in learner.schema.instantiations.values() for t in ts}
    if args.key not in keys:
        raise UsageError(f"no instantiation {args.key!r} in {learner.schema.name} (it has {', '.join(keys)})")
    names = [p.name for p in keys[args.key].parameters]
    for p in args.params:
        if p not in names:
            raise UsageError(f"{args.key} has no parameter {p!r} (it has {', '.join(names) or 'none'})")
    context = args.context
    width = sum(f.size for f in learner.schema.context)
    if context is None and learner.records:
        context = next((r.context for r in reversed(learner.records) if r.context), None)
    if context is not None and len(context) != width:
        raise UsageError(f"--context needs {width} numbers ({', '.join(f.name for f in learner.schema.context)}), "
                         f"got {len(context)}")
    grid = success_grid(learner, args.key, args.params[0], args.params[1], context, n=args.grid)
    png = Path(args.png) if args.png else out / f"success_{args.params[0]}_{args.params[1]}.png"
    plot_success_contour(grid, png)
    print(format_success_table(grid, every=max(1, args.grid // 6)))
    print(f"contour in {png}")
    return 0


