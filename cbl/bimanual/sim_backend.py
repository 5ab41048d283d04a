"""The bimanual MDP's actions on the simulated Dexter: every action is a checked program of
``programs/bimanual_actions/`` run through :meth:`cbl.runtime.program.Program.run` on one
persistent robot; the start is ``programs/bimanual_start.cbl`` run once, then restored exactly
from a snapshot at every reset (same seed, same trial)."""

from __future__ import annotations

from cbl.bimanual.mdp import ACTIONS, ROOT, Backend, Outcome
from cbl.bimanual.session import BALL, load_program, run_on
from cbl.bimanual.state import read_state
from cbl.robot.transforms import matrix_from_quat
from cbl.runtime.endings import Status
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld

START_PROGRAM = ROOT / "programs" / "bimanual_start.cbl"


class SimBackend(Backend):
    """Actions on the simulator. ``close()`` when done.

    Args:
        seed: the simulator's noise seed.
        progress: called with each step's progress line, or None.
    """

    def __init__(self, seed: int = 0, progress=None):
        self.start, scene = load_program(START_PROGRAM)
        self.actions = [load_program(a.path)[0] for a in ACTIONS]
        self.scene_world = SceneWorld(scene, seed=seed)
        self.robot = Robot(self.scene_world, self.start.settings)
        self.seed, self.progress = seed, progress
        self._snapshot = None
        self.sessions = []

    def _ball(self):
        return matrix_from_quat(self.robot.world.object_pose(BALL)[1])

    def reset(self, seed: int | None) -> Outcome:
        if self._snapshot is None:
            self.start_session = run_on(self.robot, self.start, "start", self.seed, self.progress)
            self._start_state = self.start_session.steps[-1].state
            self._snapshot = self.robot.world.snapshot()
        else:
            self.robot.world.restore(self._snapshot)
        return Outcome(self._start_state, self._ball())

    def act(self, action: int) -> Outcome:
        session = run_on(self.robot, self.actions[action], ACTIONS[action].name, self.seed, self.progress)
        self.sessions.append(session)
        statuses = tuple(s.status for s in session.steps)
        fault = any(s == str(Status.PHYSICS_FAULT) for s in statuses)
        state = session.steps[-1].state if session.steps else read_state(self.actions[action].executor)
        return Outcome(state, self._ball(), fault, statuses)

    def close(self) -> None:
        """Disconnect the simulator."""
        self.scene_world.close()
