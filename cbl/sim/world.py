"""The PyBullet world: floor, table, Dexter, objects; stepping, snapshots and exact reset.

Settings fit for grasping (shared/DEXTER.md): 1 ms step, 150 solver iterations, the robot loaded
with URDF_USE_INERTIA_FROM_FILE and its fixed links kept (the fingertip load cells are fixed
joints). DIRECT mode only. The simulation is deterministic: the same commands from the same
state give bit-identical states; ``seed`` drives the only randomness cbl adds (sensor noise).
"""

from __future__ import annotations

import operator
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from cbl.errors import SimulationError
from cbl.robot import names
from cbl.robot.params import RobotParams, default_params
from cbl.robot.urdf import write_urdf
from cbl.world.objects import create_body, get_object
from cbl.sim.watchdog import DEFAULT_BOUNDS, Watchdog, WatchdogBounds

# PyBullet's ceiling on joint speeds [rad/s] (see _load_robot)
JOINT_SPEED_CEILING_RAD_S = 1000.0
# Rolling friction of the floor: without it a cylinder knocked off the table rolls on for as long
# as it is simulated (measured: a towel roll rolled 8.3 m across the floor in 23 s). PyBullet
# combines it with the other body's lateral friction (rolling_a friction_b + friction_a
# rolling_b): 0.003 x the roll's 0.6 is a 1.8 mm rolling resistance, a cardboard tube on a hard
# floor. Not on the table: there PyBullet applies it at the corners of a standing object's face
# too, resisting its rocking under a grasp (it moved the hold test's squeeze error 0.100 ->
# 0.103 N); not on the objects, so that fingertip contacts keep none.
FLOOR_ROLLING_FRICTION = 0.003
# Half the side of the robot's own floor (see _build_floor) [m]: far past its reach.
ROBOT_FLOOR_HALF_M = 5.0
# a joint state's position and velocity (getJointStates)
_POSITION, _VELOCITY = operator.itemgetter(0), operator.itemgetter(1)


@dataclass(frozen=True)
class ObjectHandle:
    """A body the world created for a scene object."""

    instance: str
    body_id: int
    kind: str  # library name, e.g. towel_roll


class World:
    """A PyBullet DIRECT client holding Dexter, a table and objects.

    Args:
        params: robot parameter table (default Dexter).
        gui: open the PyBullet GUI instead of DIRECT mode (needs a display).
        timestep_s: physics step [s].
        solver_iterations: constraint solver iterations per step.
        seed: seed of :attr:`rng`, the generator for any sensor noise.
        gravity_m_s2: magnitude of gravity along -z.
        bounds: the physics watchdog's bounds (:mod:`cbl.sim.watchdog`); every step is checked.
    """

    def __init__(self, params: RobotParams | None = None, *, timestep_s: float = 1e-3,
                 solver_iterations: int = 150, seed: int = 0, gravity_m_s2: float = 9.81,
                 gui: bool = False, bounds: WatchdogBounds = DEFAULT_BOUNDS):
        import pybullet  # pybullet is imported where a world is made: its import cost

        self.pb = pybullet
        self.params = params or default_params()
        self.timestep_s = timestep_s
        self.solver_iterations = solver_iterations
        self.gravity = np.array([0.0, 0.0, -gravity_m_s2])
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.gui = gui
        if gui and not os.environ.get("DISPLAY"):
            raise SimulationError("--gui needs a display (DISPLAY is not set); run headless and open the plots")
        # The GUI only shows the same simulation: stepping, physics and results are identical.
        self.cid = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        if self.cid < 0:
            raise SimulationError(f"could not start a PyBullet {'GUI' if gui else 'DIRECT'} client")
        self._pre_step: list[Callable[[], None]] = []
        self._stateful: list = []
        self.objects: dict[str, ObjectHandle] = {}
        self.time_s = 0.0
        self._joints: tuple[np.ndarray, np.ndarray] | None = None  # see joint_state
        self.watchdog = Watchdog(self, bounds)
        self._configure()
        self._build_static()
        self._load_robot()
        self._build_floor()

    # -- setup ---------------------------------------------------------------------------------
    def _configure(self) -> None:
        pb, cid = self.pb, self.cid
        pb.resetSimulation(physicsClientId=cid)
        pb.setPhysicsEngineParameter(fixedTimeStep=self.timestep_s,
                                     numSolverIterations=self.solver_iterations,
                                     deterministicOverlappingPairs=1, physicsClientId=cid)
        pb.setGravity(*self.gravity, physicsClientId=cid)

    def _build_static(self) -> None:
        pb, cid, lay = self.pb, self.cid, self.params.layout
        sx, sy, sz = lay.table_size_m
        half = [sx / 2, sy / 2, sz / 2]
        centre = [lay.table_near_x_m + sx / 2, 0.0, lay.table_top_z_m - sz / 2]
        leg_h = lay.table_top_z_m - sz
        leg_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[0.025, 0.025, leg_h / 2],
                                       rgbaColor=[0.45, 0.33, 0.22, 1], physicsClientId=cid)
        legs = [[dx * (sx / 2 - 0.04), dy * (sy / 2 - 0.04), -sz / 2 - leg_h / 2]
                for dx in (-1, 1) for dy in (-1, 1)]
        self.table_id = pb.createMultiBody(
            0, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=cid),
            pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.62, 0.47, 0.32, 1],
                                 physicsClientId=cid),
            basePosition=centre, linkMasses=[0] * 4, linkCollisionShapeIndices=[-1] * 4,
            linkVisualShapeIndices=[leg_vis] * 4, linkPositions=legs,
            linkOrientations=[[0, 0, 0, 1]] * 4, linkInertialFramePositions=[[0, 0, 0]] * 4,
            linkInertialFrameOrientations=[[0, 0, 0, 1]] * 4, linkParentIndices=[0] * 4,
            linkJointTypes=[pb.JOINT_FIXED] * 4, linkJointAxis=[[0, 0, 1]] * 4,
            physicsClientId=cid)
        pb.changeDynamics(self.table_id, -1, lateralFriction=lay.table_friction,
                          physicsClientId=cid)

    def _build_floor(self) -> None:
        # Created after the table and the robot: TinyRenderer draws bodies in creation order and
        # its cost follows screen coverage, so a floor drawn last loses most of its pixels to the
        # depth test (a head-camera render 45 -> ~35 ms, images bit-identical).
        pb, cid = self.pb, self.cid
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
        self.floor_id = pb.createMultiBody(0, plane, -1, physicsClientId=cid)
        pb.changeDynamics(self.floor_id, -1, rollingFriction=FLOOR_ROLLING_FRICTION,
                          physicsClientId=cid)
        # The robot meets a floor of its own, a slab whose top is the plane. Every robot
        # link's bounding box overlaps the plane's unbounded one, so with the plane the
        # broadphase paired all 40 links with it and the narrowphase tested each pair every
        # step (about 15 us of a 200-300 us step in a grasp), though no task brings a hand
        # near the floor; the slab's box meets a link's only when the link comes down to it.
        # Its visual is a speck buried in it, so the cameras see the plane alone.
        n_links = pb.getNumJoints(self.robot_id, physicsClientId=cid)
        for link in range(-1, n_links):
            pb.setCollisionFilterPair(self.robot_id, self.floor_id, link, -1, 0, physicsClientId=cid)
        speck = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[1e-3] * 3, visualFramePosition=[0, 0, -0.4],
                                     physicsClientId=cid)
        slab = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[ROBOT_FLOOR_HALF_M, ROBOT_FLOOR_HALF_M, 0.5],
                                       physicsClientId=cid)
        self.robot_floor_id = pb.createMultiBody(0, slab, speck, basePosition=[0, 0, -0.5],
                                                 physicsClientId=cid)

    def _load_robot(self) -> None:
        pb, cid = self.pb, self.cid
        self.urdf_path = write_urdf(self.params)
        self.robot_id = pb.loadURDF(str(self.urdf_path), useFixedBase=True,
                                    flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"torso": -1}
        for i in range(pb.getNumJoints(self.robot_id, physicsClientId=cid)):
            info = pb.getJointInfo(self.robot_id, i, physicsClientId=cid)
            self.joint_index[info[1].decode()] = i
            self.link_index[info[12].decode()] = i
        self.movable_joints: tuple[str, ...] = names.all_joints()
        self.movable_indices = [self.joint_index[n] for n in self.movable_joints]
        # PyBullet clamps every joint at 100 rad/s by default, which hides a diverging joint
        # from the watchdog (its joint-speed bound is 130 rad/s); no normal trial came near
        # either (fastest 42 rad/s), so only a blow-up sees the higher ceiling.
        for i in self.movable_indices:
            pb.changeDynamics(self.robot_id, i, maxJointVelocity=JOINT_SPEED_CEILING_RAD_S,
                              physicsClientId=cid)
        # Free the joints from PyBullet's default velocity motors: the servo applies torques.
        pb.setJointMotorControlArray(self.robot_id, self.movable_indices, pb.VELOCITY_CONTROL,
                                     forces=[0.0] * len(self.movable_indices),
                                     physicsClientId=cid)
        for side in names.SIDES:
            for finger in names.FINGERS:
                pb.enableJointForceTorqueSensor(
                    self.robot_id, self.joint_index[names.loadcell_joint(side, finger)], True,
                    physicsClientId=cid)
                pb.changeDynamics(self.robot_id, self.link_index[names.tip_link(side, finger)],
                                  lateralFriction=self.params.hand.tip_friction,
                                  physicsClientId=cid)
        self.set_joint_positions(self.params.ready_pose_rad)

    # -- objects -------------------------------------------------------------------------------
    def add_object(self, instance: str, kind: str, position_m: Sequence[float],
                   orientation_xyzw: Sequence[float] = (0, 0, 0, 1), *,
                   mass_kg: float | None = None, friction: float | None = None) -> ObjectHandle:
        """Create a library object (see :mod:`cbl.world.objects`) at a pose; return its handle."""
        if instance in self.objects:
            raise SimulationError(f"an object named {instance!r} is already in the world")
        spec = get_object(kind)
        body = create_body(self, spec, position_m, orientation_xyzw, mass_kg=mass_kg,
                           friction=friction)
        self.pb.setCollisionFilterPair(body, self.robot_floor_id, -1, -1, 0, physicsClientId=self.cid)
        handle = ObjectHandle(instance, body, kind)
        self.objects[instance] = handle
        return handle

    def object_pose(self, instance: str) -> tuple[np.ndarray, np.ndarray]:
        """Position [m] and quaternion (x, y, z, w) of an object."""
        pos, orn = self.pb.getBasePositionAndOrientation(self.objects[instance].body_id,
                                                         physicsClientId=self.cid)
        return np.array(pos), np.array(orn)

    # -- joints --------------------------------------------------------------------------------
    def set_joint_positions(self, positions: Mapping[str, float]) -> None:
        """Teleport joints (by name) to positions [rad] with zero velocity; no simulation."""
        for name, value in positions.items():
            if name not in self.joint_index:
                raise SimulationError(f"no joint named {name!r}")
            self.pb.resetJointState(self.robot_id, self.joint_index[name], float(value), 0.0,
                                    physicsClientId=self.cid)
        self._joints = None

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Positions [rad] and velocities [rad/s] of :attr:`movable_joints` (copies).

        Read once per physics step and kept until the state changes: the watchdog's read after
        a step serves the servo before the next one."""
        q, dq = self.joint_arrays()
        return q.copy(), dq.copy()

    def joint_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """The read-only arrays behind :meth:`joint_state` (no copies; for per-step checks)."""
        if self._joints is None:
            states = self.pb.getJointStates(self.robot_id, self.movable_indices,
                                            physicsClientId=self.cid)
            n = len(states)
            q = np.fromiter(map(_POSITION, states), float, n)
            dq = np.fromiter(map(_VELOCITY, states), float, n)
            q.flags.writeable = dq.flags.writeable = False
            self._joints = (q, dq)
        return self._joints

    def joint_positions(self) -> dict[str, float]:
        """Positions [rad] of the movable joints by name."""
        q, _ = self.joint_state()
        return dict(zip(self.movable_joints, q.tolist()))

    def link_pose(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        """World position [m] and rotation matrix of a robot link's URDF frame."""
        pb = self.pb
        if link == "torso":
            pos, orn = pb.getBasePositionAndOrientation(self.robot_id, physicsClientId=self.cid)
        else:
            st = pb.getLinkState(self.robot_id, self.link_index[link],
                                 computeForwardKinematics=True, physicsClientId=self.cid)
            pos, orn = st[4], st[5]
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return np.array(pos), rot

    # -- time ----------------------------------------------------------------------------------
    def add_pre_step(self, hook: Callable[[], None], stateful=None) -> None:
        """Call ``hook`` before every physics step; ``stateful`` (with ``get_state`` and
        ``set_state``) is saved and restored with :meth:`snapshot`."""
        self._pre_step.append(hook)
        if stateful is not None:
            self._stateful.append(stateful)

    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps, running the pre-step hooks (servo) before each; the
        watchdog checks the state each step produced.

        The watchdog checks a step's result just before the next step (and after the last), so
        its joint read is the one the servo uses.

        Raises:
            PhysicsFault: the watchdog saw a blow-up, now or at an earlier step (it latches
                until :meth:`restore`).
        """
        pb, cid, check = self.pb, self.cid, self.watchdog.check
        self.watchdog.raise_latched()
        for i in range(n):
            if i:
                check(self.time_s)
            for hook in self._pre_step:
                hook()
            pb.stepSimulation(physicsClientId=cid)
            self._joints = None
            self.time_s += self.timestep_s
        check(self.time_s)

    def settle(self, duration_s: float) -> None:
        """Simulate ``duration_s`` seconds."""
        self.step(int(round(duration_s / self.timestep_s)))

    # -- snapshots -----------------------------------------------------------------------------
    def snapshot(self) -> "Snapshot":
        """Save the full state (physics, controller state, clock, noise generator)."""
        sid = self.pb.saveState(physicsClientId=self.cid)
        return Snapshot(sid, self.time_s, [s.get_state() for s in self._stateful],
                        self.rng.bit_generator.state)

    def restore(self, snap: "Snapshot") -> None:
        """Put the world back exactly as it was at ``snap``."""
        self.pb.restoreState(stateId=snap.state_id, physicsClientId=self.cid)
        self._joints = None
        self.time_s = snap.time_s
        for s, state in zip(self._stateful, snap.controller_states):
            s.set_state(state)
        self.rng.bit_generator.state = snap.rng_state
        self.watchdog.reset()

    def close(self) -> None:
        """Disconnect the PyBullet client."""
        if self.cid is not None and self.pb.isConnected(physicsClientId=self.cid):
            self.pb.disconnect(physicsClientId=self.cid)
        self.cid = None

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


@dataclass(frozen=True)
class Snapshot:
    """A saved world state (see :meth:`World.snapshot`)."""

    state_id: int
    time_s: float
    controller_states: list
    rng_state: dict
