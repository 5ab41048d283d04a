"""``cbl vision trials``: the localize-reach-grasp program run at seeded towel-roll positions,
judged against the true pose.

:func:`run_program` checks, lowers and runs a ``.cbl`` program in a scene through
:meth:`cbl.runtime.program.Program.run` and hands the robot, before its world is closed, to an
``inspect`` callback; a runtime fault (no blob) is returned as the step result it produced, not
raised. The measurements against truth (:func:`cbl.experiments.opposition.opposition_angle`,
:func:`object_truth`) read the simulator's true object pose: they judge a run afterwards and are
never fed to a controller.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from cbl.compiler.api import check_source
from cbl.errors import CompileError, RuntimeFailure, UsageError
from cbl.experiments.opposition import opposition_angle
from cbl.experiments.start_pose import grasp_params
from cbl.robot.resources import contact_frame
from cbl.runtime.program import Program
from cbl.experiments.work import Trials, WorkItem
from cbl.runtime.settings import Settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.vision.placement import truth_of
from cbl.world.objects import get_object
from cbl.world.scene import Scene

# The step that closes the hand: every step before it is the reach.
CLOSE_STEP = "opposed"


@dataclass
class Trial:
    """How one run ended.

    Attributes:
        result: the :class:`cbl.runtime.result.RunResult` (also for a fault: the partial one).
        program: the lowered :class:`cbl.runtime.program.Program` (its steps by name).
        failure: the fault, if a step raised one (e.g. ``no-blob``).
        measured: what ``inspect`` returned.
        wall_s: wall time of the whole trial [s].
    """

    result: object
    failure: RuntimeFailure | None
    measured: object
    wall_s: float
    program: Program | None = None


def run_program(text: str, path: str, scene, *, seed: int = 0, settings=None, plot_dir=None,
                inspect=None, on_start=None, params=None) -> Trial:
    """Run program ``text`` (named ``path``) in ``scene``.

    Args:
        on_start: called with the :class:`cbl.runtime.state.Robot` before the program runs.
        inspect: called with the robot after the program ended; its value is ``measured``.
        params: the robot's :class:`cbl.robot.params.RobotParams` (default: the default table).
    """
    t0 = time.perf_counter()
    check = check_source(text, path)
    if not check.ok:
        raise CompileError(check.diagnostics)
    program = Program(check, settings, scene)
    if plot_dir is not None:
        Path(plot_dir).mkdir(parents=True, exist_ok=True)
    world = SceneWorld(scene, params, seed=seed)
    try:
        robot = Robot(world, settings)
        if on_start is not None:
            on_start(robot)
        failure = None
        try:
            result = program.run(robot, plot_dir=Path(plot_dir) if plot_dir else None,
                                 program_path=path, seed=seed)
        except RuntimeFailure as exc:
            failure, result = exc, getattr(exc, "partial", None)
        measured = inspect(robot) if inspect is not None else None
    finally:
        world.close()
    return Trial(result, failure, measured, time.perf_counter() - t0, program)


def towel_roll_scene(x_m: float, y_m: float, *, instance: str = "roll", joints_rad=None):
    """Dexter in the ready pose with the towel roll upright at (x, y) on the table."""
    robot = {"pose": "ready"}
    if joints_rad:
        robot["joints_rad"] = dict(joints_rad)
    return Scene.model_validate({
        "schema_version": 1,
        "description": f"towel roll upright at ({x_m:.3f}, {y_m:.3f})",
        "objects": [{"name": "towel_roll", "id": instance, "position_m": [x_m, y_m, 0.851],
                     "rpy_rad": [0, 0, 0]}],
        "robot": robot})


def object_truth(world, instance: str):
    """(centre [m], unit major axis) of a scene object from its true pose (judging only)."""
    pos, quat = world.object_pose(instance)
    rot = np.array(world.pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
    truth = truth_of(get_object(world.objects[instance].kind), pos, rot)
    return truth.centre_m, truth.major_axis


def fingertips(world, contacts) -> np.ndarray:
    """(k, 3) world positions of fingertip centres [m]."""
    return np.array([world.link_pose(contact_frame(c))[0] for c in contacts])


def opposition_angle_deg(points: np.ndarray, axis) -> float:
    """:func:`cbl.experiments.opposition.opposition_angle` in degrees."""
    return math.degrees(opposition_angle(points, axis))


# ---- localize-reach-grasp trials (``cbl vision trials``) ----------------------------------------

# Towel-roll positions [m] are drawn in front of the right hand and inside both cameras' views
# from the ready pose, where the hands do not hide the roll from the head.
TRIAL_REGION = ((0.48, 0.58), (-0.12, -0.02))
# A fingertip touches when its load cell reads more than the runtime's own contact threshold
# (0.25 N), the force under which the residuals over that contact have no value.
TOUCH_N = Settings().contact_threshold_n


@dataclass(frozen=True)
class LrgOutcome:
    """One localize-reach-grasp run, judged against the true pose.

    Attributes:
        seed: trial seed (simulator noise and position).
        x_m, y_m: where the roll stood [m].
        steps: (status, simulated s) per step that ran.
        reached: every step before the close (the step named ``opposed``: track, lift, over the
            roll, lowered around it) converged.
        grasped: the last step ended with its objective holding, both r1 and a member of r23
            touch the roll, and the roll is still upright within 3 cm of where it stood.
        opposition_deg: angle of the r1-r23 line to the roll's true axis after the reach [deg].
        roll_moved_m: how far the roll's centre moved [m]; upright: its axis within 10 degrees
            of vertical at the end.
        reason: why it did not end grasped (None if it did).
        wall_s: wall time [s].
        final_errors: the last step's objectives, name -> |e| at its end (None: no value, a
            contact touching nothing).
    """

    seed: int
    x_m: float
    y_m: float
    steps: tuple
    reached: bool
    grasped: bool
    opposition_deg: float | None
    roll_moved_m: float
    upright: bool
    reason: str | None
    wall_s: float
    final_errors: dict | None = None


def trial_positions(n: int, seed: int = 0) -> list[tuple[float, float]]:
    """``n`` seeded towel-roll positions in :data:`TRIAL_REGION`."""
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = TRIAL_REGION
    return [(float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))) for _ in range(n)]


def lrg_trial(text: str, path: str, xy, seed: int, params=None) -> LrgOutcome:
    """Run the localize-reach-grasp program ``text`` with the roll at ``xy`` (robot ``params``,
    default :func:`cbl.experiments.start_pose.grasp_params`: Barrett's flat open finger rest,
    whose open fingertips span 28 cm and close around the 10 cm roll at about 1 rad)."""
    start = towel_roll_scene(*xy)

    def inspect(robot):
        w = robot.world
        centre, axis = object_truth(w, "roll")
        tips = fingertips(w, ("r1", "r2", "r3"))
        line = np.array([tips[0], tips[1:].mean(axis=0)])
        cells = robot.cells.read_all()
        touch = {c: float(np.linalg.norm(cells[c].force_n)) > TOUCH_N for c in ("r1", "r2", "r3")}
        return centre, axis, opposition_angle_deg(line, axis), touch

    trial = run_program(text, path, start, seed=seed, inspect=inspect,
                        params=params if params is not None else grasp_params())
    centre, axis, angle, touch = trial.measured
    steps = tuple((s.status, s.simulated_s) for s in trial.result.steps) if trial.result else ()
    n_steps = len(trial.result.steps) if trial.result else 0
    try:
        reach_steps = trial.program.step(CLOSE_STEP).index - 1
    except KeyError:
        raise UsageError(f"{path}: no step runs until {CLOSE_STEP}; the trials judge every step before "
                         "that close as the reach") from None
    reached = n_steps >= reach_steps and all(s.converged for s in trial.result.steps[:reach_steps])
    moved = float(np.linalg.norm(np.asarray(centre)[:2] - np.asarray(xy)))
    upright = abs(float(axis[2])) > math.cos(math.radians(10))
    last_ok = trial.result is not None and trial.result.ok
    grasped = last_ok and touch["r1"] and (touch["r2"] or touch["r3"]) and upright and moved < 0.03
    reason = None
    if not grasped:
        if trial.failure is not None:
            reason = f"fault in step {n_steps}: {trial.failure}"
        elif not last_ok:
            bad = next(s for s in trial.result.steps if not s.converged)
            reason = f"step {bad.index} {bad.status}: {bad.message}"
        elif not upright or moved >= 0.03:
            reason = f"the roll was knocked {'over' if not upright else 'away'} ({moved * 100:.1f} cm)"
        else:
            reason = f"grasp objective holds but contacts touching: {touch}"
        if not upright and "knocked" not in reason:
            reason += f"; the roll was knocked over ({moved * 100:.1f} cm)"
    final = ({o.name: o.error for o in trial.result.steps[-1].objectives}
             if trial.result and trial.result.steps else None)
    return LrgOutcome(seed, float(xy[0]), float(xy[1]), steps, reached, grasped, angle, moved,
                      upright, reason, trial.wall_s, final)


@dataclass(frozen=True)
class LrgTrials(Trials):
    """``cbl vision trials`` for the trial runner: item params are the roll's (x, y) [m], the
    item seed the trial's; each trial builds and closes its own world."""

    kind: ClassVar[str] = "lrg"
    result_type: ClassVar[type] = LrgOutcome
    text: str
    path: str

    def run(self, item: WorkItem[tuple[float, float]], state) -> LrgOutcome:
        return lrg_trial(self.text, self.path, item.params, seed=item.seed)

    def describe(self, item, o: LrgOutcome) -> str:
        steps = " ".join(f"{s}({t:.1f}s)" for s, t in o.steps)
        angle = "n/a" if o.opposition_deg is None else f"{o.opposition_deg:.1f} deg"
        return (f"trial {item.id}, roll at ({o.x_m:.3f}, {o.y_m:.3f}): {steps}; "
                f"reached {'yes' if o.reached else 'no'}, grasped {'yes' if o.grasped else 'no'}"
                f" (roll moved {o.roll_moved_m * 100:.1f} cm, opposition {angle}{_errors_text(o.final_errors)})"
                + (f" -- {o.reason}" if o.reason else "") + f" [{o.wall_s:.0f} s wall]")


def _errors_text(errors: dict | None) -> str:
    """The last step's objective errors for a progress line: '; opposed 0.012, grasped[2] 0.0006'."""
    if not errors:
        return ""
    return "; " + ", ".join(f"{k} {'no value' if v is None else f'{v:.3g}'}" for k, v in errors.items()
                            if not k.startswith(("phi_", "pi_")))
