"""What transforms see: the robot adapter and the state of one control cycle.

The sensor interface is deliberately small so that other packages (``cbl.vision``) can plug in:
a sensor gets a :class:`Cycle` and its resolved resources and returns a numpy vector. A cycle
offers the measured configuration, forward kinematics and actuated Jacobians (Pinocchio, computed
once per cycle), the fingertip load-cell readings, and the world itself (``cycle.world``: objects,
cameras via :class:`cbl.sim.camera.StereoHead`-style helpers) for anything else. Values computed
from a cycle may be cached in ``cycle.cache`` under a key of the caller's choosing.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

import numpy as np

from cbl.errors import SimulationError
from cbl.robot.coupling import _driven, actuated_dofs, actuated_from_full, coupling_matrix
from cbl.robot.names import SIDES, arm_joints
from cbl.robot.resources import CONTACTS
from cbl.runtime.settings import Settings
from cbl.sim.loadcell import LoadCells


class Robot:
    """The simulated Dexter as the runtime drives it: sense, then command joint displacements.

    Args:
        scene_world: a :class:`cbl.sim.scene_world.SceneWorld` (world, servo, exact reset).
        settings: the runtime's :class:`cbl.runtime.settings.Settings` (transforms read their
            parameters, e.g. kappa_gf, from here).
    """

    def __init__(self, scene_world, settings=None):
        import pinocchio as pin  # pinocchio is imported where kinematics is built: its import cost

        self.settings = settings or Settings()
        self.scene_world = scene_world
        self.world = scene_world.world
        self.servo = scene_world.servo
        self.kin = self.servo.kin
        self.pin = pin
        self.params = self.world.params
        self.cells = LoadCells(self.world, threshold_n=self.settings.contact_threshold_n)
        self.dofs: tuple[str, ...] = actuated_dofs()
        self.n = len(self.dofs)
        arm = {j for side in SIDES for j in arm_joints(side)}
        self.arm = np.array([d in arm for d in self.dofs])  # the arms' joints among the DOFs
        self.dof_index = {d: i for i, d in enumerate(self.dofs)}
        self._pin_of_movable = np.array([self.kin.index(n) for n in self.world.movable_joints])
        # Measured actuated coordinates are linear in the joint coordinates (finger = distal/3).
        names = self.kin.joint_names
        self._readout = np.zeros((self.n, self.kin.nq))
        for j, joint in enumerate(names):
            act = actuated_from_full({joint: 1.0}, params=self.params)
            for d, v in act.items():
                if v:
                    self._readout[self.dof_index[d], j] = v
        # The servo clips every target to these (JointServo.command); the runtime keeps its
        # commands inside them too, and locks a DOF that a command would push out.
        limits = self.servo._dof_limits  # noqa: SLF001 - the servo's own actuated limits
        self.lower = np.array([limits[d][0] for d in self.dofs])
        self.upper = np.array([limits[d][1] for d in self.dofs])
        # Joint stiffness per actuated DOF, K_j of eq. 3.15, 3.19 [N m/rad].
        row = {n: i for i, n in enumerate(self.world.movable_joints)}

        self.stiffness = np.array([self.servo.kp[row[_driven(d)[0][0]]] for d in self.dofs])
        self._clutch_changes = -1
        self._s = None

    @property
    def time_s(self) -> float:
        return self.world.time_s

    def coupling(self) -> np.ndarray:
        """S (34 x 26) for the current clutch states, recomputed only when a clutch changes."""
        changes = self.servo.clutch_changes
        if changes != self._clutch_changes:
            self._s = coupling_matrix(self.kin.joint_names, self.servo.clutches(), self.dofs, self.params)
            self._clutch_changes = changes
        return self._s

    def sense(self) -> "Cycle":
        """Read the joints and run kinematics: the state of this cycle. A load cell is read
        when a transform first asks for it (most controllers use no force)."""
        q_movable, _ = self.world.joint_state()
        q = np.zeros(self.kin.nq)
        q[self._pin_of_movable] = q_movable
        model, data = self.kin.model, self.kin.data
        self.pin.computeJointJacobians(model, data, q)
        self.pin.updateFramePlacements(model, data)
        return Cycle(self, q, LazyReadings(self.cells), self.world.time_s)

    def targets(self) -> np.ndarray:
        """The servo's current actuated targets [rad]."""
        return np.array([self.servo.target[d] for d in self.dofs])

    def command(self, dq: np.ndarray) -> None:
        """Move the servo targets by ``dq`` [rad], clipped to the joint limits."""
        target = np.clip(self.targets() + dq, self.lower, self.upper)
        self.servo.command(dict(zip(self.dofs, target.tolist())))

    def step(self, seconds: float) -> None:
        """Simulate ``seconds`` (whole physics steps)."""
        self.world.step(max(1, int(round(seconds / self.world.timestep_s))))


class LazyReadings(Mapping):
    """Load-cell readings by contact name, fetched from the simulator on first use (most
    controllers use no force): the six cells' raw wrenches and tip poses in two batched calls,
    then each reading (tip weight removed, contact located,
    :meth:`cbl.sim.loadcell.LoadCells.read_all`) when it is first asked for. A cycle describes
    its own instant, so a first use after the world has stepped (or closed) is refused. With force noise
    every reading is made at sense time, in contact order, so the noise generator's draws do not
    depend on which cells are used."""

    def __init__(self, cells: LoadCells):
        self._cells = cells
        self._time_s = cells.world.time_s
        self._raw: dict | None = None
        self._read: dict = {}
        if cells.noise_n > 0:
            for c in CONTACTS:
                self[c]

    def _fetch(self) -> dict:
        w = self._cells.world
        if w.cid is None:
            raise SimulationError(f"load cells of the cycle at {self._time_s:.3f} s read after the world closed")
        if w.time_s != self._time_s:
            raise SimulationError(f"load cells of the cycle at {self._time_s:.3f} s read after the world "
                                  f"stepped to {w.time_s:.3f} s")
        pb = w.pb
        idx = [self._cells._joints[c] for c in CONTACTS]  # noqa: SLF001 - the cells' own joints
        self._raw = dict(zip(CONTACTS, zip(
            pb.getJointStates(w.robot_id, idx, physicsClientId=w.cid),
            pb.getLinkStates(w.robot_id, idx, computeForwardKinematics=True, physicsClientId=w.cid))))
        return self._raw

    def __getitem__(self, contact: str):
        r = self._read.get(contact)
        if r is None:
            state, link = (self._raw or self._fetch())[contact]
            r = self._read[contact] = self._cells._reading(contact, state[2], link[4], link[5])  # noqa: SLF001
        return r

    def __iter__(self):
        return iter(CONTACTS)

    def __len__(self) -> int:
        return len(CONTACTS)


def once_per_cycle(cycle, key, compute, *args):
    """``compute(cycle, *args)``, worked out once per control cycle and kept in the cycle's
    cache under ``key`` (terms of one controller share it); a test's stand-in cycle without a
    cache computes it every time."""
    cache = getattr(cycle, "cache", None)
    if cache is None:
        return compute(cycle, *args)
    found = cache.get(key)
    if found is None:
        found = cache[key] = compute(cycle, *args)
    return found


class Cycle:
    """The robot's state in one control cycle.

    Attributes:
        robot: the :class:`Robot`.
        q: measured joint coordinates, Pinocchio order [rad].
        q_act: measured actuated coordinates, :attr:`Robot.dofs` order [rad].
        readings: load-cell readings by contact name (:class:`cbl.sim.loadcell.LoadCellReading`).
        time_s: simulated time [s].
        cache: per-cycle memo for transforms.
    """

    def __init__(self, robot: Robot, q: np.ndarray, readings: dict, time_s: float):
        self.robot = robot
        self.q = q
        self.readings = readings
        self.time_s = time_s
        self.cache: dict = {}
        self._s = None  # the coupling S: no clutch changes within a cycle

    @functools.cached_property
    def q_act(self) -> np.ndarray:
        return self.robot._readout @ self.q  # noqa: SLF001 - the robot's own readout

    @property
    def world(self):
        return self.robot.world

    def _fid(self, frame: str) -> int:
        fids = self.robot.__dict__.get("_fids")
        if fids is None:
            fids = self.robot._fids = {}
        fid = fids.get(frame)
        if fid is None:
            fid = fids[frame] = self.robot.kin.model.getFrameId(frame)
        return fid

    def frame_position(self, frame: str) -> np.ndarray:
        """World position of a model frame [m]."""
        return np.array(self.robot.kin.data.oMf[self._fid(frame)].translation)

    def frame_rotation(self, frame: str) -> np.ndarray:
        """World rotation of a model frame."""
        return np.array(self.robot.kin.data.oMf[self._fid(frame)].rotation)

    def jacobian(self, frame: str) -> np.ndarray:
        """6 x 26 actuated Jacobian J S of a frame (linear rows first, world axes)."""
        key = ("J", frame)
        j = self.cache.get(key)
        if j is None:
            r = self.robot
            full = r.pin.getFrameJacobian(r.kin.model, r.kin.data, self._fid(frame),
                                          r.pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            s = self._s
            if s is None:
                s = self._s = r.coupling()
            j = full @ s
            self.cache[key] = j
        return j
