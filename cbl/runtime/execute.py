"""Running one step: sense, evaluate the plan, track every objective, command the servo, step.

Each control cycle (``Settings.control_period_s``):

1. sense (joints, kinematics, load cells);
2. evaluate the plan (:mod:`cbl.runtime.compose`) to a joint rate [rad/s]; times the period it is
   a displacement, scaled down as a whole if any joint would exceed the speed limit;
3. joint limits: a DOF the displacement would push past its limit is locked (its column removed
   from every Jacobian) and the plan is evaluated again, so the other DOFs make up for it;
   whatever remains is clipped, so a command never leaves the limits;
4. update every objective's track (state bits cover objectives no longer running, eq. 3.39);
5. stop when the step's end condition holds, when it stalls or times out, else command and step.

A :class:`cbl.errors.PhysicsFault` from the simulator (the watchdog of :mod:`cbl.sim.watchdog`)
ends the step with status ``physics-fault``: a blow-up is not a control outcome.
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass

import numpy as np

from cbl.errors import PhysicsFault, RuntimeFailure

from cbl.runtime import references as R
from cbl.runtime.compose import Evaluator
from cbl.runtime.convergence import Track
from cbl.runtime.plan import PlanPrimitive, PlanSubjectTo


# Failure codes of sensors that have no value for a while (the camera sees no blob): an
# objective that is only watched records "no value" instead of ending the step.
UNAVAILABLE = frozenset({"vision", "no-blob"})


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


@dataclass
class StepOutcome:
    """How a step ended."""

    status: str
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
        self._last_controller: tuple | None = None  # what the previous step ran (see run_step)

    def track(self, ident: str) -> Track:
        return next(t for t in self.tracks if t.ident == ident)

    def joint_command(self, node, cycle, records: dict, ramp: float = 1.0) -> np.ndarray:
        """The displacement [rad] to send this cycle (times ``ramp``), inside the joint limits."""
        s, robot = self.settings, self.robot
        dt = s.control_period_s * ramp
        mask = np.ones(robot.n)
        targets = robot.targets()
        step = np.zeros(robot.n)
        for _ in range(4):
            records.clear()
            y, _ = self.evaluator.output(node, cycle, mask, records)
            step = y * dt
            biggest = float(np.max(np.abs(step))) if step.size else 0.0
            if biggest > s.max_joint_speed_rad_s * dt:
                step *= s.max_joint_speed_rad_s * dt / biggest
            after = targets + step
            out = (((after < robot.lower) & (step < 0)) | ((after > robot.upper) & (step > 0))) & (mask > 0)
            if not out.any():
                break
            mask[out] = 0.0
        return np.clip(targets + step, robot.lower, robot.upper) - targets

    def observe(self, cycle, records: dict) -> None:
        """Update every objective's track from this cycle's records (or a probe)."""
        by_ident = {p.ident: rec for p, rec in records.values()}
        probe_records: dict = {}
        settle = self.settings.settling_window_s
        for track, probe in zip(self.tracks, self.probes):
            rec = by_ident.get(track.ident) if track.running else None
            if rec is not None:
                track.update(cycle.time_s, rec.error, rec.gradient, settle)
            else:
                try:
                    e = self.evaluator.error(probe, cycle, probe_records)
                except RuntimeFailure as exc:
                    if exc.code not in UNAVAILABLE:
                        raise
                    # A watched objective whose sensor has no value now (no blob in view) does
                    # not hold; it must not end the step that is running something else.
                    track.update(cycle.time_s, float("nan"), None, settle)
                    continue
                track.update(cycle.time_s, float(np.linalg.norm(e)), None, settle)

    def run_step(self, node, until: list[str] | None, timeout_s: float, interrupted=None,
                 holding: list[str] | None = None, duration_s: float | None = None) -> StepOutcome:
        """Run ``node`` until it converges (``until`` None) or the ``until`` objectives hold; with
        ``duration_s`` (``for``) for exactly that long instead. ``holding`` (``while``) objectives
        must keep a low error: the step ends ``dropped`` once one has been at or above its
        threshold (or without a value) for a whole settling window, the same window that
        convergence is judged over. Low error, not p = 1 (eq. 3.37): an objective kept while
        something moves, a grasp force while the object is lifted, changes as it is kept, and
        its rate then says nothing about whether it is still met. A window, not one cycle:
        contact forces jitter (measured lifting the towel roll: the hold's internal-force error
        sits at 0.02-0.23 N with single 5 ms samples at 0.6-0.75 N)."""
        s, robot = self.settings, self.robot
        running = {p.ident: p for p in plan_primitives(node)}
        for t in self.tracks:
            p = running.get(t.ident)
            t.start_step(p is not None, p.tolerance if p is not None else None)
        mine = [self.track(i) for i in running]
        ends = [self.track(i) for i in until] if until else []
        keeps = [self.track(i) for i in holding] if holding else []
        not_low: dict[str, float | None] = {}  # since when each kept objective is not low
        watched = mine + [t for t in ends if t not in mine]
        t0, wall0, cycles = robot.time_s, time.perf_counter(), 0
        # A step that goes on running the previous step's controller (a lift, then a hold at
        # the top) does not ramp in again: restarting its command from zero jolted a held box
        # (measured: its hold error 0.71 -> 0.95 N).
        controller = tuple(p.text for p in plan_primitives(node))
        ramp_s = 0.0 if controller == self._last_controller else s.ramp_s
        self._last_controller = controller
        history: deque = deque()
        latched = robot.world.watchdog.fault
        if latched is not None:  # a blow-up in an earlier step: nothing here can run
            return StepOutcome("physics-fault", False, 0, 0.0, 0.0, _fault_text(latched), latched)
        while True:
            c0 = time.perf_counter()
            cycle = robot.sense()
            records: dict = {}
            ramp = min(1.0, (robot.time_s - t0 + s.control_period_s) / ramp_s) if ramp_s > 0 else 1.0
            dq = self.joint_command(node, cycle, records, ramp)
            self.observe(cycle, records)
            self.cycle_cost_s.append(time.perf_counter() - c0)
            cycles += 1
            elapsed = robot.time_s - t0
            converged = all(t.converged for t in mine)
            outcome = None
            for t in keeps:
                before = not_low.get(t.ident)
                not_low[t.ident] = None if t.low else (elapsed if before is None else before)
            gone = [t for t in keeps if not_low[t.ident] is not None
                    and elapsed - not_low[t.ident] >= s.settling_window_s - 1e-9]
            if gone:
                names = ", ".join(f"{t.name} ({_value(t.error)} >= {t.low_error:g})" for t in gone)
                outcome = ("dropped", False, f"{names}: not low for {s.settling_window_s:g} s, "
                           f"{elapsed:.2f} s into the step")
            elif duration_s is not None:
                if elapsed >= duration_s - 1e-9:
                    outcome = ("completed", True, None)
            elif until is None and converged:
                outcome = ("converged", True, None)
            elif until is not None and all(t.holds for t in ends):
                outcome = ("objective-holds", True, None)
            elif until is not None and converged:
                outcome = ("converged-without-objective", False,
                           "the controller converged but the objective does not hold")
            elif elapsed >= timeout_s - 1e-9:
                outcome = ("timeout", False, f"no convergence within {timeout_s:g} s")
            else:
                # Progress is a falling error or a falling gradient (a subordinate approaching
                # its constrained optimum keeps its error but its projected gradient decays).
                score = sum(t.error / t.low_error for t in watched)
                push = sum(t.gradient / t.tolerance for t in mine)
                history.append((elapsed, score, push))
                while len(history) > 1 and history[1][0] <= elapsed - s.stall_window_s:
                    history.popleft()
                old_t, old, old_push = history[0]
                keep = 1 - s.stall_progress
                # With an ``until``, a step whose end objectives are all at low error is settling,
                # not stalled (a sliding grasp's force term stays noisy while its residuals hold).
                judged = ends if until else watched
                if elapsed - old_t >= s.stall_window_s - 1e-9 and score > keep * old and push > keep * old_push \
                        and not all(t.low for t in judged):
                    outcome = ("stalled", False, f"no progress in {s.stall_window_s:g} s "
                               f"(errors {old:.3g} -> {score:.3g} thresholds)")
            if outcome is None and interrupted is not None and interrupted():
                outcome = ("interrupted", False, "interrupted (Ctrl-C)")
            if outcome is not None:
                return StepOutcome(outcome[0], outcome[1], cycles, robot.time_s - t0,
                                   time.perf_counter() - wall0, outcome[2])
            robot.command(dq)
            try:
                robot.step(s.control_period_s)
            except PhysicsFault as exc:
                return StepOutcome("physics-fault", False, cycles, robot.time_s - t0,
                                   time.perf_counter() - wall0, _fault_text(exc), exc)


def _fault_text(exc: PhysicsFault) -> str:
    return f"{exc} at {exc.sim_time_s:.3f} s simulated"


def _value(x: float) -> str:
    return "no value" if math.isnan(x) else f"{x:.3g}"
