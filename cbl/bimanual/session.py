"""Run a checked bimanual program on the simulated Dexter and measure what happened to the ball.

The harness reads the program's named objectives and steps, never step positions: after every
step it records the step's name, status, the Table 5.6 state (:mod:`cbl.bimanual.state`), the
ball's true position and rotation, each hand's contact force, and the located contacts from
which :mod:`cbl.bimanual.contact_rotation` measures the ball's rotation as the thesis did.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cbl import CHECKOUT
from cbl.bimanual.contact_rotation import ContactView, view_of
from cbl.bimanual.state import NAMES, read_state
from cbl.compiler.bind import bind, load_template
from cbl.errors import CblError
from cbl.robot.transforms import matrix_from_quat
from cbl.runtime.preflight import preflight
from cbl.runtime.program import Hooks, Program
from cbl.runtime.result import RunResult
from cbl.runtime.settings import load_settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld

ROOT = CHECKOUT
BALL = "ball"
SETTINGS = ROOT / "programs" / "bimanual.settings.json"


@dataclass
class StepRecord:
    """One step as the harness saw it when it ended."""

    index: int
    name: str | None
    controller: str
    status: str
    state: str
    ball_m: list[float]
    ball_rotation: list[list[float]]
    force_left_n: float
    force_right_n: float
    left_m: list[float]
    right_m: list[float]
    simulated_s: float
    contacts: ContactView | None = None

    def hand_angle_deg(self, side: str) -> float:
        """Where a hand's fingertip centroid is around the ball, in the frontal (y, z) plane [deg]:
        0 straight below the ball's centre, 90 on the robot's right (-y), -90 on its left (+y),
        +-180 on top."""
        d = np.asarray(self.left_m if side == "left" else self.right_m) - np.asarray(self.ball_m)
        return float(np.degrees(np.arctan2(-d[1], -d[2])))


@dataclass
class Session:
    """A program's run: its steps, the ball's position at the start and every cycle."""

    program: str
    start_ball_m: list[float]
    steps: list[StepRecord] = field(default_factory=list)
    ball_trace_m: list[list[float]] = field(default_factory=list)
    trace_steps: list[int] = field(default_factory=list)
    force_trace_n: list[tuple[float, float]] = field(default_factory=list)  # (left, right), if traced
    ok: bool = False
    result: RunResult | None = None  # the run's record, its state bits over Table 5.6's objectives

    def step(self, name: str) -> StepRecord:
        """The step named ``name`` (its ``until`` objective or defined controller)."""
        found = [s for s in self.steps if s.name == name]
        if len(found) != 1:
            raise KeyError(f"{len(found)} steps named {name!r}")
        return found[0]


HANDS = {"left": ("l1", "l2", "l3"), "right": ("r1", "r2", "r3")}


def hand_force(cycle, side: str) -> float:
    """Magnitude [N] of the net force on a hand's three fingertips (load cells, world frame)."""
    total = sum(cycle.readings[c].rotation @ np.asarray(cycle.readings[c].force_n, float) for c in HANDS[side])
    return float(np.linalg.norm(total))


class _Recorder(Hooks):
    def __init__(self, session: Session, robot, trace_forces: bool = False):
        self.session, self.robot, self.trace_forces = session, robot, trace_forces

    def after_cycle(self, step, executor) -> None:
        pos, _ = self.robot.world.object_pose(BALL)
        self.session.ball_trace_m.append([float(v) for v in pos])
        self.session.trace_steps.append(step.index)
        if self.trace_forces:
            cycle = self.robot.sense()
            self.session.force_trace_n.append((hand_force(cycle, "left"), hand_force(cycle, "right")))

    def after_step(self, step, outcome, executor) -> None:
        pos, quat = self.robot.world.object_pose(BALL)
        cycle = self.robot.sense()
        fl, fr = hand_force(cycle, "left"), hand_force(cycle, "right")
        left, right = (np.mean([cycle.readings[c].centre_world for c in HANDS[side]], axis=0).tolist()
                       for side in ("left", "right"))
        self.session.steps.append(StepRecord(step.index, step.name, step.controller_text, str(outcome.status),
                                             read_state(executor), [float(v) for v in pos],
                                             matrix_from_quat(quat).tolist(), fl, fr, left, right,
                                             outcome.simulated_s, view_of(cycle, HANDS)))


def load_program(program: str | Path, *, binds: dict | None = None, settings_path: Path = SETTINGS):
    """Check ``program`` (binding ``binds`` to its constants) and lower it: (Program, Scene).

    Raises:
        CblError: the program does not check or bind, names no valid scene, or cannot be lowered.
    """
    template = load_template(program)
    check = bind(template, binds) if binds else template
    pre = preflight(check, program, default_robot="dexter")
    if pre.scene is None:
        raise CblError(f"{program}: a bimanual program names a valid scene")
    return Program(check, load_settings(settings_path), pre.scene), pre.scene


def run_on(robot, prog: Program, name: str, seed: int = 0, progress=None, trace_forces: bool = False) -> Session:
    """Run a lowered program on ``robot`` as it is now, recording every step (and each hand's
    force every cycle with ``trace_forces``)."""
    pos, _ = robot.world.object_pose(BALL)
    session = Session(name, [float(v) for v in pos])
    result = prog.run(robot, hooks=_Recorder(session, robot, trace_forces), progress=progress, seed=seed)
    session.ok = result.ok
    steps = [st.model_copy(update={"state_bits": rec.state}) for st, rec in zip(result.steps, session.steps)]
    session.result = result.model_copy(update={"objectives": list(NAMES), "steps": steps,
                                               "state_bits": steps[-1].state_bits if steps else ""})
    return session


def run_session(program: str | Path, *, binds: dict | None = None, settings_path: Path = SETTINGS,
                seed: int = 0, progress=None, trace_forces: bool = False) -> Session:
    """Check and lower ``program``, build its scene and run it (raises CblError as
    :func:`load_program`)."""
    prog, scene = load_program(program, binds=binds, settings_path=settings_path)
    sw = SceneWorld(scene, seed=seed)
    try:
        return run_on(Robot(sw, prog.settings), prog, str(program), seed, progress, trace_forces)
    finally:
        sw.close()
