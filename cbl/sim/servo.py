"""Joint-level PD servo of Dexter: libbarrett-like gains, gravity compensation, joint limits,
and the Barrett finger coupling with its breakaway clutch.

Each physics step the servo turns actuated targets (by DOF name, see
:func:`cbl.robot.coupling.actuated_dofs`) into joint targets, then applies
tau = clip(kp (q_ref - q) - kd dq, +-effort) + g(q) as joint torques. The coupling is done here,
not with PyBullet gear constraints, because a gear constraint spoils the fingertip load-cell
readings (shared/DEXTER.md).

Arm damping: libbarrett's derivative gains were tuned on the real WAM, whose motors' reflected
inertia and cable drives add damping the simulated links lack; with those gains alone the
simulated arm rings (damping ratio kd / (2 sqrt(kp M_ii)) 0.08-0.28 at 5-11 Hz, J7 0.10, J4 0.08).
Measured under the sliding grasp on the towel roll: the slide's wrist commands rang the hand at 6-7 Hz (J7 tracking error 10 mrad
rms), the r23 members' forces swung 0.02-1.3 N and the tips lost contact. Each arm joint's kd is
raised to at least ``2 arm_damping_ratio sqrt(kp M_ii(q))`` (M_ii: the joint's diagonal of the
mass matrix at q), damping dq as a drive's friction does. 0.5, not 0.7: at 0.7 the lag behind a
moving target (kd v / kp) let a posture motion in tau_p's null space move the fingertip 5.8 mm.

Finger clutch: the proximal joint can only take ``breakaway_torque_nm``; when it sits saturated
and still for ``breakaway_time_s`` while the motor asks it to close further, the clutch breaks
away: the proximal target freezes where the link stopped and the distal joint alone keeps
following the motor (q_dist = m / 3). Opening the motor below the stop re-engages the clutch.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from cbl.errors import SimulationError
from cbl.robot import names
from cbl.robot.coupling import FingerClutch, actuated_dofs, actuated_from_full
from cbl.robot.names import finger_dof
from cbl.robot.kinematics import Kinematics


@dataclass
class _FingerTrack:
    clutch: FingerClutch
    stuck_s: float = 0.0


def _clip(x: np.ndarray, lo, hi) -> np.ndarray:
    """np.clip's result (for floats, NaN and signed zeros alike) without its wrapper's cost, a
    few microseconds at every physics step."""
    return np.minimum(np.maximum(x, lo), hi)


class JointServo:
    """PD servo on every actuated DOF of a :class:`~cbl.sim.world.World`.

    Args:
        world: the world to drive; the servo registers itself as a pre-step hook.
        kinematics: Pinocchio model for gravity compensation and the arm damping's mass matrix
            (built if not given).
        finger_rate_rad_s: maximum speed of the finger and spread references [rad/s].
        breakaway_time_s: how long the proximal joint must be saturated and still to break away.
        arm_damping_ratio: least damping ratio of each arm joint's PD loop (0 keeps libbarrett's
            kd as it is).
    """

    def __init__(self, world, kinematics: Kinematics | None = None, *,
                 finger_rate_rad_s: float = 1.5, breakaway_time_s: float = 0.02,
                 arm_damping_ratio: float = 0.5):
        self.world = world
        p = world.params
        self.kin = kinematics or Kinematics(urdf_path=world.urdf_path)
        self.dofs = actuated_dofs()
        self.finger_rate = finger_rate_rad_s
        self.breakaway_time_s = breakaway_time_s
        self.arm_damping_ratio = arm_damping_ratio
        self.ratio = p.hand.distal_per_proximal
        self.breakaway_torque = p.hand.breakaway_torque_nm
        self.hold_gains = p.hand.clutch_hold_gains
        self.hold_effort = p.hand.clutch_hold_effort_nm
        joints = world.movable_joints
        self._row = {n: i for i, n in enumerate(joints)}
        self._pin_order = np.array([self.kin.index(n) for n in joints])
        kp, kd, effort, lo, hi = (np.zeros(len(joints)) for _ in range(5))
        for side in names.SIDES:
            for i in range(7):
                r = self._row[names.arm_joint(side, i + 1)]
                kp[r], kd[r] = p.wam.gains[i].kp, p.wam.gains[i].kd
                effort[r] = p.wam.limits[i].effort_nm
                lo[r], hi[r] = p.wam.limits[i].lower_rad, p.wam.limits[i].upper_rad
            for f in ("f1", "f2"):
                r = self._row[names.spread_joint(side, f)]
                kp[r], kd[r] = p.hand.spread_gains.kp, p.hand.spread_gains.kd
                effort[r] = p.hand.spread_limit.effort_nm
                lo[r], hi[r] = p.hand.spread_limit.lower_rad, p.hand.spread_limit.upper_rad
            for f in names.FINGERS:
                for joint, lim in ((names.proximal_joint(side, f), p.hand.proximal_limit),
                                   (names.distal_joint(side, f), p.hand.distal_limit)):
                    r = self._row[joint]
                    kp[r], kd[r] = p.hand.finger_gains.kp, p.hand.finger_gains.kd
                    effort[r], lo[r], hi[r] = lim.effort_nm, lim.lower_rad, lim.upper_rad
        head = {"head_pan": (p.head.gains, p.head.pan_limit),
                "head_tilt": (p.head.gains, p.head.tilt_limit),
                "cam_l_verge": (p.head.vergence_gains, p.head.vergence_limit),
                "cam_r_verge": (p.head.vergence_gains, p.head.vergence_limit)}
        for joint, (gains, lim) in head.items():
            r = self._row[joint]
            kp[r], kd[r], effort[r] = gains.kp, gains.kd, lim.effort_nm
            lo[r], hi[r] = lim.lower_rad, lim.upper_rad
        self.kp, self.kd, self.effort, self.lower, self.upper = kp, kd, effort, lo, hi
        self._arm_rows = np.array([self._row[names.arm_joint(s, i + 1)]
                                   for s in names.SIDES for i in range(7)])
        self._fingers = {finger_dof(s, f): (self._row[names.proximal_joint(s, f)],
                                            self._row[names.distal_joint(s, f)])
                         for s in names.SIDES for f in names.FINGERS}
        self._spreads = {f"{s}_spread": (self._row[names.spread_joint(s, "f1")],
                                         self._row[names.spread_joint(s, "f2")])
                         for s in names.SIDES}
        self._direct = {d: self._row[d] for d in self.dofs
                        if d not in self._fingers and d not in self._spreads}
        self._dof_limits = self._actuated_limits()
        self._index_arrays()
        # counts every change of a finger's clutch, so that what depends on the clutches (the
        # coupling S, _clutch_arrays) is remade only after one
        self.clutch_changes = 0
        self._clutch_cache = None
        self.hold_current()
        world.add_pre_step(self._apply, stateful=self)

    def _index_arrays(self) -> None:
        """Row and DOF index arrays, and the gains and limits the 1 kHz hook reads, so that it
        runs as array operations (the same float operations per DOF as a loop, so states stay
        bit for bit)."""
        order = list(self.dofs) + [d for d in self._dof_limits if d not in self.dofs]
        self._order = tuple(order)
        self._col = {d: i for i, d in enumerate(order)}
        self._lo = np.array([self._dof_limits[d][0] for d in order])
        self._hi = np.array([self._dof_limits[d][1] for d in order])
        self._rate_limited = np.array([d not in self._direct for d in order])
        self._direct_rows = np.array(list(self._direct.values()), int)
        self._direct_cols = np.array([self._col[d] for d in self._direct], int)
        self._spread_a = np.array([a for a, _ in self._spreads.values()], int)
        self._spread_b = np.array([b for _, b in self._spreads.values()], int)
        self._spread_cols = np.array([self._col[d] for d in self._spreads], int)
        self._finger_names = tuple(self._fingers)
        self._prox_rows = np.array([a for a, _ in self._fingers.values()], int)
        self._dist_rows = np.array([b for _, b in self._fingers.values()], int)
        self._finger_cols = np.array([self._col[d] for d in self._fingers], int)
        self._arm_pin = self._pin_order[self._arm_rows]
        # each joint's reference: a DOF's own (arm, head, both spread joints), the finger's
        # proximal value or ratio times it (distal), as indices into [DOFs, proximal, distal]
        n_dof, n_fingers = len(order), len(self._finger_names)
        gather = np.full(len(self.world.movable_joints), -1, int)
        gather[self._direct_rows] = self._direct_cols
        gather[self._spread_a] = gather[self._spread_b] = self._spread_cols
        gather[self._prox_rows] = n_dof + np.arange(n_fingers)
        gather[self._dist_rows] = n_dof + n_fingers + np.arange(n_fingers)
        if (gather < 0).any():
            raise SimulationError("a movable joint follows no actuated DOF")
        self._gather = gather
        self._kd_arm, self._kp_arm = self.kd[self._arm_rows], self.kp[self._arm_rows]
        self._neg_effort = -self.effort
        # a proximal joint off its open stop (the clutch test below)
        self._prox_off_stop = self.lower[self._prox_rows] + 0.05
        self._q_pin = np.zeros(self.kin.nq)  # Pinocchio's order; every entry set each step

    # -- commands ------------------------------------------------------------------------------
    def _actuated_limits(self) -> dict[str, tuple[float, float]]:
        lim = {d: (self.lower[r], self.upper[r]) for d, r in self._direct.items()}
        for d, (a, _) in self._spreads.items():
            lim[d] = (self.lower[a], self.upper[a])
        for d, (prox, dist) in self._fingers.items():
            lim[d] = (0.0, self.upper[dist] / self.ratio)
        return lim

    def hold_current(self) -> None:
        """Make the current joint positions the targets (and re-engage every clutch)."""
        q, _ = self.world.joint_state()
        full = dict(zip(self.world.movable_joints, q.tolist()))
        self.target = {d: float(v) for d, v in actuated_from_full(full).items()}
        for d, (a, _) in self._spreads.items():
            self.target[d] = float(q[a])
        self._set_arrays(self.target, self.target)
        self._tracks = {d: _FingerTrack(FingerClutch()) for d in self._fingers}
        self.clutch_changes += 1

    def _set_arrays(self, target: Mapping[str, float], reference: Mapping[str, float]) -> None:
        self._tgt = np.array([target[d] for d in self._order])
        self._ref = np.array([reference[d] for d in self._order])

    @property
    def reference(self) -> dict[str, float]:
        """What each actuated DOF's joints follow now [rad]: the target, reached by the
        fingers and spread at ``finger_rate_rad_s``."""
        return dict(zip(self._order, self._ref.tolist()))

    def command(self, targets: Mapping[str, float]) -> None:
        """Set absolute targets [rad] by actuated DOF name; clipped to the joint limits."""
        for dof, value in targets.items():
            if dof not in self._dof_limits:
                raise SimulationError(f"no actuated DOF named {dof!r}")
            lo, hi = self._dof_limits[dof]
            v = min(max(float(value), lo), hi)  # np.clip's order, on floats
            self.target[dof] = v
            self._tgt[self._col[dof]] = v

    def command_delta(self, deltas: Mapping[str, float]) -> None:
        """Move targets by displacements [rad] by actuated DOF name."""
        self.command({d: self.target[d] + v for d, v in deltas.items()})

    def clutches(self) -> dict[str, FingerClutch]:
        """Clutch state of every finger DOF (for :func:`cbl.robot.coupling.coupling_matrix`)."""
        return {d: t.clutch for d, t in self._tracks.items()}

    # -- the control law -----------------------------------------------------------------------
    def _joint_reference(self, broken: np.ndarray, hold: np.ndarray, any_broken: bool) -> np.ndarray:
        r = self._ref
        m = r[self._finger_cols]
        prox = np.where(broken, np.minimum(m, hold), m) if any_broken else m
        # every joint's reference gathered from the DOFs' (see _index_arrays)
        ref = np.concatenate((r, prox, self.ratio * m))[self._gather]
        return _clip(ref, self.lower, self.upper)

    def _clutch_arrays(self) -> tuple[list, np.ndarray, np.ndarray, bool]:
        """The fingers' tracks in the servo's finger order, whether each clutch is broken away,
        where each holds its proximal joint and whether any is broken: remade only after a
        clutch changes."""
        cached = self._clutch_cache
        if cached is None or cached[0] != self.clutch_changes:
            tracks = [self._tracks[d] for d in self._finger_names]
            broken = np.array([t.clutch.broken for t in tracks])
            cached = self._clutch_cache = (self.clutch_changes, tracks, broken,
                                           np.array([t.clutch.proximal_hold_rad for t in tracks]),
                                           bool(broken.any()))
        return cached[1], cached[2], cached[3], cached[4]

    def _apply(self) -> None:
        dt = self.world.timestep_s
        step = self.finger_rate * dt
        lim = self._rate_limited  # fingers and spread move at a bounded speed, the rest at once
        self._ref = np.where(lim, self._ref + _clip(self._tgt - self._ref, -step, step), self._tgt)
        q, dq = self.world.joint_arrays()  # read-only, not changed here
        q_pin = self._q_pin
        q_pin[self._pin_order] = q
        tracks, broken, hold, any_broken = self._clutch_arrays()
        ref = self._joint_reference(broken, hold, any_broken)
        # the gains are the constant arrays but where the arm's damping or a broken clutch
        # changes them
        kp, kd, effort, neg_effort = self.kp, self.kd, self.effort, self._neg_effort
        if self.arm_damping_ratio > 0:
            kd = kd.copy()
            m = self.kin.mass_diagonal(q_pin, self._arm_pin)
            least = 2 * self.arm_damping_ratio * np.sqrt(self._kp_arm * m)
            kd[self._arm_rows] = np.maximum(self._kd_arm, least)
        if any_broken:
            kp, kd, effort = kp.copy(), kd.copy(), effort.copy()
            prox = self._prox_rows[broken]
            kp[prox], kd[prox], effort[prox] = self.hold_gains.kp, self.hold_gains.kd, self.hold_effort
            neg_effort = -effort
        tau = _clip(kp * (ref - q) - kd * dq, neg_effort, effort)
        prox = self._prox_rows
        limit = self.breakaway_torque
        pushing = tau[prox].tolist()
        q_prox_a = q[prox]
        speed = dq[prox].tolist()
        q_prox = q_prox_a.tolist()
        # Blocked while closing, not pushed back onto its open stop: a link held at the stop by
        # something pressing it open is not what breaks the clutch away.
        off_stop = (q_prox_a > self._prox_off_stop).tolist()
        m_ref = self._ref[self._finger_cols].tolist()
        tau[prox] = np.minimum(tau[prox], limit)
        for k, track in enumerate(tracks):
            if track.clutch.broken:
                if m_ref[k] < track.clutch.proximal_hold_rad - 1e-3:
                    track.clutch, track.stuck_s = FingerClutch(), 0.0
                    self.clutch_changes += 1
            elif pushing[k] >= limit and abs(speed[k]) < 0.05 and off_stop[k]:
                track.stuck_s += dt
                if track.stuck_s >= self.breakaway_time_s:
                    track.clutch = FingerClutch(True, q_prox[k])
                    self.clutch_changes += 1
            else:
                track.stuck_s = 0.0
        tau += self.kin.gravity_torques(q_pin)[self._pin_order]
        pb = self.world.pb
        pb.setJointMotorControlArray(self.world.robot_id, self.world.movable_indices,
                                     pb.TORQUE_CONTROL, forces=tau.tolist(),
                                     physicsClientId=self.world.cid)

    # -- snapshot support ----------------------------------------------------------------------
    def get_state(self):
        """Controller state for :meth:`World.snapshot`."""
        return (dict(self.target), dict(self.reference),
                {d: (t.clutch, t.stuck_s) for d, t in self._tracks.items()})

    def set_state(self, state) -> None:
        """Restore a state from :meth:`get_state`."""
        target, reference, tracks = state
        self.target = dict(target)
        self._set_arrays(target, reference)
        self._tracks = {d: _FingerTrack(c, s) for d, (c, s) in tracks.items()}
        self.clutch_changes += 1
