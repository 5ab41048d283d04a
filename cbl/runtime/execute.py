"""Running one step: sense, evaluate the plan, track every objective, command the servo, step.

Each control cycle (``Settings.control_period_s``):

1. sense (joints, kinematics, load cells);
2. evaluate the plan (:mod:`cbl.runtime.compose`) to a joint rate [rad/s]; times the period it is
   a displacement, scaled down as a whole if any joint would exceed the speed limit;
3. joint limits: a DOF the displacement would push past its limit is locked (its column removed
   from every Jacobian) and the plan is evaluated again, so the other DOFs make up for it;
   whatever remains is clipped, so a command never leaves the limits;
4. update the tracks of the objectives the step runs or watches (``until``, ``while``); those of
   the others (state bits cover objectives no longer running, eq. 3.39) every
   ``Settings.idle_objective_period_s`` and on the step's last cycle;
5. stop when one of the step's end conditions (:mod:`cbl.runtime.endings`, one per clause,
   checked in order) ends it, else command and step.

A :class:`cbl.errors.PhysicsFault` from the simulator (the watchdog of :mod:`cbl.sim.watchdog`)
ends the step with status ``physics-fault``: a blow-up is not a control outcome.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from cbl.errors import PhysicsFault, SensorUnavailable
from cbl.runtime import references as R
from cbl.runtime.compose import Evaluator
from cbl.runtime.convergence import Track
from cbl.runtime.effectors.kinematic import PositionJacobian
from cbl.runtime.endings import Cycle, Ending, Status, conditions_of, first_ending
from cbl.runtime.limits import limit_blocked
from cbl.robot.transforms import norm
from cbl.runtime.plan import PlanPrimitive, PlanSubjectTo
from cbl.runtime.sensors.vision import frames_taken


def plan_primitives(node) -> list[PlanPrimitive]:
    """Every primitive of a plan, nested reference controllers included."""
    out: list[PlanPrimitive] = []

    def ref(r):
        if isinstance(r, R.RefController):
            walk(r.node)
        for name in ("args", "members"):
            for a in getattr(r, name, ()):
                ref(a)
        for name in ("axis", "angle", "point", "direction"):
            if hasattr(r, name):
                ref(getattr(r, name))

    def walk(n):
        if isinstance(n, PlanSubjectTo):
            for t in n.terms:
                walk(t)
        else:
            out.append(n)
            if n.reference is not None:
                ref(n.reference)

    walk(node)
    return out


def idle_every(settings, period_s: float | None = None) -> int:
    """Control cycles from one update of the idle objectives (neither run nor watched by the
    step) to the next, ``Settings.idle_objective_period_s`` (or ``period_s``) in cycles; 1 is
    every cycle."""
    period = settings.idle_objective_period_s if period_s is None else period_s
    return max(1, round(period / settings.control_period_s))


@dataclass
class StepOutcome:
    """How a step ended."""

    status: Status
    converged: bool
    cycles: int
    simulated_s: float
    wall_s: float
    message: str | None = None
    fault: PhysicsFault | None = None  # set when status is physics-fault


class Executor:
    """Runs plans on a :class:`cbl.runtime.state.Robot` and tracks the objectives M.

    Args:
        robot: the robot.
        settings: runtime settings.
        probes: (name, probe) per objective of M, in bit order.
    """

    def __init__(self, robot, settings, probes: list[tuple[str, PlanPrimitive]]):
        self.robot = robot
        self.settings = settings
        self.evaluator = Evaluator(settings)
        self.probes = [p for _, p in probes]
        self.tracks = [Track(p.ident, name, p.low_error, settings.tolerance(p.domain)) for name, p in probes]
        self.cycle_cost_s: list[float] = []
        self.every_cycle: frozenset[str] = frozenset()  # idents a harness reads every cycle
        self._last_controller: tuple | None = None  # what the previous step ran (see run_step)

    def _blocked(self, node, cycle, mine) -> list[str]:
        """The joint limits that alone hold the step's controller back (see
        :mod:`cbl.runtime.limits`); empty when every running objective is at low error."""
        return [] if all(t.low for t in mine) else limit_blocked(self.evaluator, node, cycle, self.robot)

    def track(self, ident: str) -> Track:
        """The track of the objective ``ident`` (``potential^sensor(reference)``)."""
        return next(t for t in self.tracks if t.ident == ident)

    def objective(self, name: str) -> list[Track]:
        """The tracks of the program's objective ``name``: one, or one per term of a
        conjunction (``grasped[1]``, ``grasped[2]``)."""
        found = [t for t in self.tracks if t.name == name or t.name.startswith(f"{name}[")]
        if not found:
            raise KeyError(f"no objective {name!r}; the program's are {', '.join(t.name for t in self.tracks)}")
        return found

    def joint_command(self, node, cycle, records: dict, ramp: float = 1.0) -> np.ndarray:
        """The displacement [rad] to send this cycle (times ``ramp``), inside the joint limits."""
        s, robot = self.settings, self.robot
        dt = s.control_period_s * ramp
        mask = np.ones(robot.n)
        now = robot.targets()
        targets = now
        step = np.zeros(robot.n)
        self.evaluator.struck.clear()
        for _ in range(4):
            records.clear()
            # No mask until a DOF is locked: J * 1 is J, so the first pass skips the products.
            y, _ = self.evaluator.output(node, cycle, mask if (mask == 0).any() else None, records)
            step = y * dt
            biggest = float(np.max(np.abs(step))) if step.size else 0.0
            if biggest > s.max_joint_speed_rad_s * dt:
                step *= s.max_joint_speed_rad_s * dt / biggest
            after = targets + step
            out = (((after < robot.lower) & (step < 0)) | ((after > robot.upper) & (step > 0))) & (mask > 0)
            if not out.any():
                break
            mask[out] = 0.0
        if self.evaluator.struck:
            targets = stopped_where_struck(cycle, now, self.evaluator.struck)
        return np.clip(targets + step, robot.lower, robot.upper) - now

    def observe(self, cycle, records: dict, idle: bool = True, watched: frozenset = frozenset(),
                busy: bool = True, idle_view: bool | None = None) -> None:
        """Update the objectives' tracks from this cycle's records (or a probe): with ``busy``
        those the step runs or watches (``watched``: its ``until`` and ``while`` objectives),
        with ``idle`` the others, except those whose evaluation takes camera frames, which
        ``idle_view`` decides (``idle`` if None; see ``Settings.idle_objective_period_s`` and
        ``idle_view_period_s``)."""
        by_ident = {p.ident: rec for p, rec in records.values()}
        probe_records: dict = {}
        settle = self.settings.settling_window_s
        idle_view = idle if idle_view is None else idle_view
        for track, probe in zip(self.tracks, self.probes):
            is_idle = not track.running and track.ident not in watched
            if not ((idle_view if track.takes_frames else idle) if is_idle else busy):
                continue
            frames = frames_taken(self.robot) if is_idle and not track.takes_frames else None
            rec = by_ident.get(track.ident) if track.running else None
            if rec is not None:
                track.update(cycle.time_s, rec.error, rec.gradient, settle)
            else:
                try:
                    e = self.evaluator.error(probe, cycle, probe_records)
                except SensorUnavailable:
                    # A watched objective whose sensor has no value now (no blob in view) does
                    # not hold; it must not end the step that is running something else.
                    track.update(cycle.time_s, float("nan"), None, settle)
                    continue
                finally:
                    if frames is not None and frames_taken(self.robot) != frames:
                        track.takes_frames = True
                track.update(cycle.time_s, norm(e), None, settle)

    def run_step(self, node, until: list[str] | None, timeout_s: float, interrupted=None,
                 holding: list[str] | None = None, duration_s: float | None = None,
                 on_cycle=None) -> StepOutcome:
        """Run ``node`` until one of its end conditions (:func:`cbl.runtime.endings.conditions_of`)
        ends the step: it converges (``until`` None) or the ``until`` objectives hold; with
        ``duration_s`` (``for``) exactly that long instead. ``holding`` (``while``) objectives
        must keep a low error: the step ends ``dropped`` once one has been at or above its
        threshold (or without a value) for a whole settling window, the same window that
        convergence is judged over. Low error, not p = 1 (eq. 3.37): an objective kept while
        something moves, a grasp force while the object is lifted, changes as it is kept, and
        its rate then says nothing about whether it is still met. A window, not one cycle:
        contact forces jitter (measured lifting the towel roll: the hold's internal-force error
        sits at 0.02-0.23 N with single 5 ms samples at 0.6-0.75 N). ``on_cycle()``, if given,
        runs after every physics step of the step. A :class:`cbl.errors.PhysicsFault` from the
        physics ends the step with status ``physics-fault``."""
        s, robot = self.settings, self.robot
        running = {p.ident: p for p in plan_primitives(node)}
        for t in self.tracks:
            p = running.get(t.ident)
            t.start_step(p is not None, p.tolerance if p is not None else None)
        mine = [self.track(i) for i in running]
        ends = [self.track(i) for i in until] if until else []
        keeps = [self.track(i) for i in holding] if holding else []
        cycle = None
        conditions = conditions_of(mine, ends, keeps, s, timeout_s, duration_s,
                                   blocked=lambda: self._blocked(node, cycle, mine))
        t0, wall0, cycles = robot.time_s, time.perf_counter(), 0
        # A step that goes on running the previous step's controller (a lift, then a hold at
        # the top) does not ramp in again: restarting its command from zero jolted a held box
        # (measured: its hold error 0.71 -> 0.95 N).
        controller = tuple(p.text for p in plan_primitives(node))
        ramp_s = 0.0 if controller == self._last_controller else s.ramp_s

        def outcome(ending: Ending) -> StepOutcome:
            return StepOutcome(ending.status, ending.converged, cycles, robot.time_s - t0,
                               time.perf_counter() - wall0, ending.message)

        self._last_controller = controller
        watched = frozenset((until or []) + (holding or [])) | self.every_cycle
        every, view_every = idle_every(s), idle_every(s, s.idle_view_period_s)
        latched = robot.world.watchdog.fault
        if latched is not None:  # a blow-up in an earlier step: nothing here can run
            return StepOutcome(Status.PHYSICS_FAULT, False, 0, 0.0, 0.0, _fault_text(latched), latched)
        while True:
            c0 = time.perf_counter()
            cycle = robot.sense()
            records: dict = {}
            ramp = min(1.0, (robot.time_s - t0 + s.control_period_s) / ramp_s) if ramp_s > 0 else 1.0
            dq = self.joint_command(node, cycle, records, ramp)
            idle, idle_view = cycles % every == 0, cycles % view_every == 0
            self.observe(cycle, records, idle, watched, idle_view=idle_view)
            self.cycle_cost_s.append(time.perf_counter() - c0)
            cycles += 1
            # The end conditions read only running and watched objectives.
            ending = first_ending(conditions, Cycle(robot.time_s - t0, all(t.converged for t in mine)))
            if ending is None and interrupted is not None and interrupted():
                ending = Ending(Status.INTERRUPTED, "interrupted (Ctrl-C)")
            if ending is not None:
                if not (idle and idle_view):  # the idle objectives as the step leaves them
                    self.observe(cycle, records, not idle, watched, busy=False, idle_view=not idle_view)
                return outcome(ending)
            robot.command(dq)
            try:
                robot.step(s.control_period_s)
            except PhysicsFault as exc:
                return StepOutcome(Status.PHYSICS_FAULT, False, cycles, robot.time_s - t0,
                                   time.perf_counter() - wall0, _fault_text(exc), exc)
            if on_cycle is not None:
                on_cycle()


def stopped_where_struck(cycle, targets: np.ndarray, struck: set[str]) -> np.ndarray:
    """The servo targets with the arm joints that move a struck contact (a guarded tip's first
    touch, eq. 5.13) set to where those joints are: the move stops where the tip struck. The
    servo's targets lead a moving arm (measured: 1-2 cm at the tip at 0.1-0.45 m/s), and that
    lead, held against the surface, pressed the tip for 40 ms after the strike (36 N, and
    6.7 N still 50 ms after it) until the force term had taken it back."""
    robot, tip = cycle.robot, PositionJacobian()
    moves = np.zeros(robot.n, bool)
    for name in struck:
        moves |= np.abs(tip.leaf(cycle, name)).max(axis=0) > 0.0
    return np.where(moves & robot.arm, cycle.q_act, targets)


def _fault_text(exc: PhysicsFault) -> str:
    return f"{exc} at {exc.sim_time_s:.3f} s simulated"
