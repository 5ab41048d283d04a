"""The bimanual MDP's actions on the simulated Dexter: every action is a checked program of
``programs/bimanual_actions/`` run through :meth:`cbl.runtime.program.Program.run` on the robot
as the last action left it. Every reset builds a new world and runs ``programs/bimanual_start.cbl``
in it: restoring a PyBullet snapshot instead keeps some solver state from before (measured: the
ball 1e-9 m elsewhere after the same action), and a trial must not depend on the one before it
(same seed, same trial)."""

from __future__ import annotations

from cbl.bimanual.contact_rotation import contact_rotation_deg
from cbl.bimanual.mdp import ACTIONS, ROOT, Backend, Outcome
from cbl.bimanual.session import BALL, load_program, run_on
from cbl.world.objects import get_object
from cbl.bimanual.state import read_state
from cbl.robot.transforms import matrix_from_quat
from cbl.runtime.endings import Status
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld

START_PROGRAM = ROOT / "programs" / "bimanual_start.cbl"
BALL_RADIUS_M = get_object("beach_ball").dims[0]


class SimBackend(Backend):
    """Actions on the simulator. ``close()`` when done.

    Args:
        seed: the simulator's noise seed when ``reset`` is given none.
        progress: called with each step's progress line, or None.
    """

    def __init__(self, seed: int = 0, progress=None):
        self.start, self.scene = load_program(START_PROGRAM)
        self.actions = [load_program(a.path)[0] for a in ACTIONS]
        self.seed, self.progress = seed, progress
        self.scene_world = None
        self.robot = None
        self.start_session = None
        self.view = None  # the located contacts when the last action (or the start) ended
        self.sessions = []

    def _ball(self):
        return matrix_from_quat(self.robot.world.object_pose(BALL)[1])

    def reset(self, seed: int | None) -> Outcome:
        self.close()
        world_seed = self.seed if seed is None else seed  # the sensor-noise seed of this trial
        self.scene_world = SceneWorld(self.scene, seed=world_seed)
        self.robot = Robot(self.scene_world, self.start.settings)
        self.start_session = run_on(self.robot, self.start, "start", world_seed, self.progress)
        self.view = self.start_session.steps[-1].contacts
        return Outcome(self.start_session.steps[-1].state, self._ball())

    def act(self, action: int) -> Outcome:
        session = run_on(self.robot, self.actions[action], ACTIONS[action].name, self.seed, self.progress)
        self.sessions.append(session)
        statuses = tuple(s.status for s in session.steps)
        fault = any(s == str(Status.PHYSICS_FAULT) for s in statuses)
        state = session.steps[-1].state if session.steps else read_state(self.actions[action].executor)
        measured = None
        if session.steps:
            after = session.steps[-1].contacts
            measured = contact_rotation_deg(self.view, after, ACTIONS[action].held, BALL_RADIUS_M)
            self.view = after
        return Outcome(state, self._ball(), fault, statuses, measured)

    def close(self) -> None:
        """Disconnect the simulator (if a world is up)."""
        if self.scene_world is not None:
            self.scene_world.close()
            self.scene_world = None
