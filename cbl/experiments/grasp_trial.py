"""One grasp trial of section 4.5: reset the scene, reach the open hand to a start pose around
the object (from above, then down), a guarded move until the fingertips touch (pi_gm, eq. 5.13),
then the sliding grasp controller pi_sgx (eq. 4.31) until the force and moment residuals hold.

Every phase is a step of a checked program (``programs/grasp_trial.cbl``) with the set-up's
targets bound to its constants and the grasp's contacts to its set ``fingers``, run by
:meth:`cbl.runtime.program.Program.run`; only the set-up (the start pose and the guarded move's
inward targets) uses where the object is.
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl.experiments.opposition import contact_line_orientation
from cbl.experiments.start_pose import StartPose, solve_start, tip_offsets
from cbl.experiments.templates import points, program
from cbl.robot.resources import contact_frame
from cbl.runtime.program import Hooks

NAMES = ("r1", "r2", "r3")
# How far inside the object's surface the guarded move aims each fingertip centre [m] (the tips
# start 5 mm or more outside it; the set-up knows the object's radius, the controller does not).
# Measured on seed 0: at 5 mm a roll nudged 1.4 cm by the reach in left every target in free air
# (trial 13 ended with no tip touching) and a high F3 stopped short of the roll's top; at 15 mm
# 26/30 trials converged, against 24/30.
GUARD_DEPTH_M = 0.015
# Side start: the first reach ends this far back along the approach axis [m], then the reach in
# slides the open fingers past the object's sides; tilts under VIA_BELOW_TILT_RAD go there via the
# untilted pose (see trial_values). At -0.5 a start tilted -0.47 rad (trial 15 of
# seed 1) was still swinging its fingers round the roll when the 3 s reach ended, and the reach in
# knocked the roll off the table; via the untilted pose it converges.
BACK_M = 0.10
VIA_BELOW_TILT_RAD = -0.3


class TrialOutcome(BaseModel):
    """What one trial stores (part of the experiment's JSON)."""

    model_config = ConfigDict(extra="forbid")

    index: int
    tilt_rad: float  # the start's tilt
    drawn_tilt_rad: float | None = None  # the drawn tilt, when the arm could not reach it (reachable_tilt)
    azimuth_rad: float
    orientation_before_rad: float
    orientation_after_rad: float
    reached: bool
    touched: bool
    converged: bool
    status: str
    force_residual: float | None  # None: a virtual finger touches nothing (no value)
    moment_residual_nm: float | None
    contacts_touching: int
    object_moved_m: float
    wall_s: float
    simulated_s: float
    # per grasp-controller cycle; stored in grasp.json only with ``--traces``
    force_residual_trace: list[float] = []
    moment_residual_trace: list[float] = []
    force_error_trace_n: list[float] = []
    # the physics watchdog's largest values over the trial (cbl.sim.watchdog: speed_m_s, penetration_m, ...)
    watchdog_peaks: dict[str, float] = {}
    # how far the object moved during each step of the program, in program order (the reaches,
    # the guarded move, the sliding grasp) [m]
    step_moved_m: list[float] = []
    # how each step ended and how long it ran, in program order [status, s simulated]
    step_status: list[str] = []
    step_simulated_s: list[float] = []


def _value(x: float) -> float | None:
    return None if math.isnan(x) else float(x)


def open_for_tilt(kin, params, pose: StartPose, clearance_m: float = 0.065) -> StartPose:
    """The start pose with the hand opened so that every fingertip centre stays ``clearance_m``
    from the object's axis horizontally, the pose's offset from the axis included: a tilted
    contact line brings the tips cos(tilt) closer (measured: at 0.77 rad tilt the flexion-0.9
    hand put the tips 4.7 cm from the axis, inside the roll's 5 cm radius, and the reach down
    knocked it), and the drawn offset of up to 1.4 cm brings one side closer still (measured,
    seed 5150 trial 5: a tip centre 5.8 cm from the axis, 1.8 mm inside the roll's rim at the
    start pose)."""
    offset = np.asarray(pose.offset_m, float)

    def horizontal(f):
        offsets = tip_offsets(kin, params, dataclasses.replace(pose, flexion_rad=f))
        return min(float(np.linalg.norm(offset + d[:2])) for d in offsets)

    lo, hi = 0.0, pose.flexion_rad  # smaller flexion opens the hand
    if horizontal(hi) >= clearance_m:
        return pose
    for _ in range(20):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if horizontal(mid) >= clearance_m else (lo, mid)
    return dataclasses.replace(pose, flexion_rad=lo)


def reachable_tilt(kin, params, pose: StartPose, axis_point, solve_m: float = 1e-3) -> StartPose:
    """The start pose, or, if the arm cannot reach it, the reachable pose nearest to it on the
    way to the untilted one (the tilt bisected toward 0, the hand re-opened for each tilt).

    The solver clips the arm at its joint limits and returns what it reached: for three of the
    first 25 palm-down starts of seed 5150 (tilts -0.78 to -0.93 rad) it stopped 0.11-0.37 m + rad
    from the pose, with a fingertip 4 cm from the roll's axis, inside it, and the reach to that
    "start" drove the tip into the roll and knocked it off the table (trial 2: 0.88 m). Random
    restarts of the solver found no better solution, so the start is not reachable."""

    def solves(p: StartPose) -> bool:
        p = open_for_tilt(kin, params, p)
        return solve_start(kin, params, p, axis_point)[1] < solve_m

    if solves(pose) or pose.approach == "side":
        return pose
    lo, hi = 0.0, pose.tilt_rad  # lo solves (the untilted pose), hi does not
    for _ in range(12):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if solves(dataclasses.replace(pose, tilt_rad=mid)) else (lo, mid)
    return dataclasses.replace(pose, tilt_rad=lo)


def clear_of_table(kin, params, pose: StartPose, clearance_m: float = 0.008) -> StartPose:
    """The start pose raised just enough that the lowest fingertip stays ``clearance_m`` above the
    table (a side approach tilted 55 deg puts the low tip 9 cm under the centroid)."""
    floor = params.layout.table_top_z_m + params.hand.tip_radius_m + clearance_m
    low = pose.height_m + min(float(o[2]) for o in tip_offsets(kin, params, pose))
    return pose if low >= floor else dataclasses.replace(pose, height_m=pose.height_m + floor - low)


def trial_values(kin, params, pose: StartPose, axis_point,
                 radius_m: float = 0.05) -> tuple[bool, dict, StartPose]:
    """Whether the trial reaches via the untilted pose, the values of its program's
    constants (``programs/grasp_trial.cbl``): the
    reach targets (via the untilted drawn-back pose for side starts tilted under
    VIA_BELOW_TILT_RAD), the open hand and the guarded-move targets, and the start pose used
    (:func:`reachable_tilt`)."""
    pose = open_for_tilt(kin, params, reachable_tilt(kin, params, pose, axis_point))
    if pose.approach == "side":
        # Drawn back along the approach axis, then in: the open fingers pass beside the object.
        pose = clear_of_table(kin, params, pose)
        q_up, _ = solve_start(kin, params, pose, axis_point, back_m=BACK_M)
    else:
        lift = 0.10 + 0.07 * abs(math.sin(pose.tilt_rad))  # the low side's tips clear the roll's top
        q_up, _ = solve_start(kin, params, pose, axis_point, lift_m=lift)
    q_st, _ = solve_start(kin, params, pose, axis_point, seed_q=q_up)
    tips = lambda q: [kin.frame_pose(q, contact_frame(c)).position for c in ("r1", "r2", "r3")]  # noqa: E731
    up, st = tips(q_up), tips(q_st)

    stop = radius_m + params.hand.tip_radius_m - GUARD_DEPTH_M
    centre = (st[0] + (st[1] + st[2]) / 2) / 2 if pose.spread_rad == 0 else np.mean(st, axis=0)

    def inward(p):
        # Toward the fingers' centre, as a closing hand moves its tips, until the tip centre is
        # GUARD_DEPTH_M inside the surface (horizontal distance ``stop`` from the axis). Moving
        # horizontally instead left F3 above the roll's top whenever a tilt under -0.8 rad put
        # it there (5 of 30 trials of seed 0 never touched).
        d = centre - p
        a = np.array([p[0] - axis_point[0], p[1] - axis_point[1]])
        # |a + s d_xy| = stop, the smaller root s in [0, 1]
        qa, qb, qc = float(d[:2] @ d[:2]), 2 * float(a @ d[:2]), float(a @ a) - stop ** 2
        if qc <= 0 or qa < 1e-12:
            return p
        disc = qb * qb - 4 * qa * qc
        s = 1.0 if disc < 0 else min(1.0, (-qb - math.sqrt(disc)) / (2 * qa))
        return p + max(s, 0.0) * d

    f = pose.flexion_rad
    reach = ("r3", "r2", "r1")  # the reach lists F3 first
    values = {"hand": tuple(round(v, 4) for v in (pose.spread_rad, f, f, f)),
              **points("away", reach, up[::-1]), **points("start", reach, st[::-1]),
              # every fingertip guards its own approach (a virtual contact's average would stop
              # when one member touches and leave the other in the air)
              **points("gm", ("r1", "r2", "r3"), [inward(p) for p in st])}
    via = pose.approach == "side" and pose.tilt_rad < VIA_BELOW_TILT_RAD
    if via:
        # Via the untilted drawn-back pose: from the ready pose (palm down) the fingertip reach
        # straight to a side pose tilted under -0.75 rad stalled 6 cm short with the hand over
        # the roll (trial 8 of seed 0; measured while clear_of_table still raised such starts by
        # up to 7 cm, not re-measured since); a joint-space reach to the solved pose swept the
        # hand through the roll.
        q_via, _ = solve_start(kin, params, dataclasses.replace(pose, tilt_rad=0.0), axis_point, back_m=BACK_M)
        values.update(points("via", reach, tips(q_via)[::-1]))
    return via, values, pose


class Measure(Hooks):
    """What a trial measures, by step name: the orientation and the open hand's posture at the
    start pose (before the guarded move), the contacts touching after it, the sliding grasp's
    force-term track; every step runs (the reaches and the guarded move end on their time
    limits or a stall; the sliding grasp is judged after the program)."""

    def __init__(self, robot, contacts: int, object_id: str):
        self.robot, self.contacts, self.object_id = robot, contacts, object_id
        self.step_moved: list[float] = []
        self.step_status: list[str] = []
        self.step_simulated_s: list[float] = []
        self._at_start = None
        self.before: float | None = None
        self.reached = self.touched = self.converged = False
        self.force_track = None

    @property
    def status(self) -> str:
        """How the last step that ran ended ("not-run" before any)."""
        return self.step_status[-1] if self.step_status else "not-run"

    def _object_position(self) -> np.ndarray:
        return self.robot.world.object_pose(self.object_id)[0]

    def before_step(self, step, executor) -> None:
        self._at_start = self._object_position()
        if step.name == "pi_gm":  # the reach to the start pose has ended
            c = self.robot.sense()
            self.before = contact_line_orientation([c.frame_position(contact_frame(n)) for n in NAMES], self.contacts,
                                                   [c.readings[n].in_contact for n in NAMES])
            self.reached = executor.objective("open")[0].low

    def after_step(self, step, outcome, executor) -> None:
        self.step_moved.append(float(np.linalg.norm(self._object_position() - self._at_start)))
        self.step_status.append(str(outcome.status))
        self.step_simulated_s.append(float(outcome.simulated_s))
        if step.name == "pi_gm":
            c = self.robot.sense()
            self.touched = sum(c.readings[n].in_contact for n in NAMES) >= self.contacts
        elif step.name == "grasped":
            self.converged = outcome.converged
            self.force_track = step.tracks(executor, "phi_f")[0]

    def go_on(self, step, outcome) -> bool:
        return True


def run_trial(scene_world, robot, scene, index: int, pose: StartPose, contacts: int,
              object_id: str, radius_m: float = 0.05) -> TrialOutcome:
    """Reset the scene and run one trial on it."""
    wall0 = time.perf_counter()
    scene_world.reset()
    robot.servo.hold_current()
    axis_point, _ = scene_world.world.object_pose(object_id)
    via, values, used = trial_values(robot.kin, robot.params, pose, axis_point, radius_m)
    values["fingers"] = ("r1", "r23") if contacts == 2 else ("r1", "r2", "r3")
    values["kappa_touch"] = robot.settings.contact_threshold_n  # the slide's `while touching`
    prog = program("grasp_trial", values, robot.settings, scene, without=() if via else ("pi_via",))
    t0 = robot.time_s
    m = Measure(robot, contacts, object_id)
    prog.run(robot, hooks=m)
    grasped = prog.executor.objective("grasped")
    c = robot.sense()
    # Residuals of contacts that touch nothing read zero: "grasped" then holds vacuously, so a
    # trial counts as converged only with every virtual finger on the object.
    sides = (("r1",), ("r2", "r3")) if contacts == 2 else (("r1",), ("r2",), ("r3",))
    converged = m.converged and all(any(c.readings[n].in_contact for n in side) for side in sides)
    after = contact_line_orientation([c.frame_position(contact_frame(n)) for n in NAMES], contacts,
                                     [c.readings[n].in_contact for n in NAMES])
    moved = float(np.linalg.norm(scene_world.world.object_pose(object_id)[0] - axis_point))
    return TrialOutcome(
        index=index, tilt_rad=used.tilt_rad, azimuth_rad=pose.azimuth_rad,
        drawn_tilt_rad=pose.tilt_rad if used.tilt_rad != pose.tilt_rad else None,
        orientation_before_rad=m.before if m.before is not None else float("nan"),
        orientation_after_rad=after, reached=m.reached, touched=m.touched, converged=converged, status=m.status,
        force_residual=_value(grasped[0].error), moment_residual_nm=_value(grasped[1].error),
        contacts_touching=int(sum(c.readings[n].in_contact for n in NAMES)), object_moved_m=moved,
        wall_s=time.perf_counter() - wall0, simulated_s=robot.time_s - t0,
        force_residual_trace=[float(e) for e in grasped[0].errors],
        moment_residual_trace=[float(e) for e in grasped[1].errors],
        force_error_trace_n=[float(e) for e in m.force_track.errors] if m.force_track else [],
        step_moved_m=m.step_moved, step_status=m.step_status, step_simulated_s=m.step_simulated_s)
