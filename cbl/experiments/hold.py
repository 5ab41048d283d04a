"""``cbl experiment hold``: grasp, hold and lift (thesis section 5.2, the lift of 7.4.2).

One trial: the open right hand is placed around the object (the set-up knows where the object is,
as the reach that preceded the thesis's grasps did), then the steps of two checked programs run on
the simulated Dexter, ``programs/hold_grasp.cbl`` with the set-up's guarded-move targets bound to
its constants, then ``programs/hold_lift.cbl`` with the grasped contacts' positions raised:

1. ``pi_gm|(r1, r2, r3)`` guarded move, each fingertip toward the object (eq. 5.13);
2. ``pi_sgx|(r1, r23) until grasped``, the sliding grasp (eq. 4.31);
3. ``pi_gf|(r1, r23) until held``, the grasp force controller squeezes (eq. 5.8, reference
   sigma_c eq. 5.5);
4. ``pi_trans|(r1, r23)(x + 1.5 cm up) until clear``, the transport in the null space of the
   grasp force controller (eq. 5.9), off the table (not judged by the hold objective: on the
   table the table's reaction is part of the contact forces);
5. ``pi_trans|(r1, r23)(x + 10 cm up) until lifted while held``, the lift;
6. ``pi_trans|(r1, r23)(x + 10 cm up) while held for 2``, holding the object up there.

The hold objective is ``held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))``: the grasp force
controller's, on the internal part of the contact forces (sigma_fi, the weight share removed),
with the low-error threshold :data:`HOLD_THRESHOLD_N`. Steps 5 and 6 end "dropped" when it has
not been low for a settling window: that is the lift failing, the verdict ``held`` reports. The
trace also decomposes the error of the raw objective e = sigma_c - sigma_f (:func:`hold_errors`):

* the mean of its items: the net force the contacts apply to the object (sigma_c's net is zero,
  eq. 5.2). Once lifted this is the weight, m g / 2 per virtual finger (1.2 N for the roll);
  it is in every successful lift, so it cannot tell a good hold from a bad one;
* the squeeze along the contact line, the internal force of the grasp map's null space; this
  is all that tau_gf in the object frame (eq. 5.7, :class:`GraspForceJacobian`) acts on, and
  the controller drives it to zero in every trial here;
* what is left, equal and opposite tangential forces at the two sides: a moment on the object
  about the contact centroid. Gravity acting far from the contacts (a grasp far from the CG,
  thesis 7.4.2) shows up here, as "large non-reference forces".

The internal-force error |e - mean(e)| (squeeze plus moment) is the hold objective's error.

Writes ``hold.json`` (a :class:`HoldResult`) and ``hold.png`` (object height, hold-objective
error, per-side forces over time).
"""

from __future__ import annotations

import io
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl import CHECKOUT
from cbl.errors import UsageError
from cbl.experiments.start_pose import StartPose, grasp_params, solve_start
from cbl.experiments.templates import points, program
from cbl.robot.resources import contact_frame
from cbl.robot.transforms import matrix_from_quat
from cbl.runtime.effectors.force import rigid_motions
from cbl.runtime.program import Hooks
from cbl.runtime.sensors.contact import ContactForce
from cbl.runtime.sensors.residual import holding_forces
from cbl.runtime.settings import Override, Settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import load_scene

SCHEMA_VERSION = 1
LIFT_M = 0.10
CLEAR_M = 0.015  # the first, unjudged part of the lift: off the table
SIDES = (("r1",), ("r2", "r3"))
# The trace's phase of each named step of the two programs (programs/hold_grasp.cbl, hold_lift.cbl).
PHASES = {"pi_gm": "guarded move", "grasped": "grasp", "held": "grasp force",
          "clear": "clear", "lifted": "transport", "pi_trans": "hold"}


@dataclass(frozen=True)
class ObjectSetup:
    """Where the open hand starts for one object, and how hard it holds it.

    Attributes:
        scene: scene file.
        instance: the object's id in the scene.
        height_m: fingertip-centroid height of the start pose [m].
        flexion_rad: finger motor angle of the open hand [rad] (sets how far the tips stand off).
        long_axis: the object lies with its long axis horizontal (the offset runs along it and
            the fingertips close perpendicular to it), else it stands upright.
        kappa_gf_n_per_m: grasp force gain of sigma_c (eq. 5.5) [N/m].
        guard_m: how far the guarded move aims each fingertip inward [m].
    """

    scene: str
    instance: str
    height_m: float
    flexion_rad: float
    long_axis: bool
    kappa_gf_n_per_m: float
    guard_m: float = 0.02


# Towel roll: the palm-down start of tests/grasp/test_sliding_grasp.py (tips about 5 mm from the
# surface). Box: tips at the box's mid-height (7 cm box on a 0.751 m table), hand closed to 1.02
# rad, which stands the tip centres 5.4 cm from the box's mid-plane, 1 cm off its faces (measured:
# 1.35 rad put them 2.4 cm from it, 21.5 mm inside the box, a start the physics watchdog refuses).
# kappa_gf: the tips stand 6 cm (roll) and 4.5 cm (box) from their centroid; lifting needs
# 2 mu N >= m g per virtual finger pair: roll 0.25 kg, mu 0.6 -> N >= 2.0 N; box 0.39 kg, mu 0.5
# -> N >= 3.8 N. 60 N/m gives the roll 3.6 N; the box needs 120 N/m (5.4 N; at 60 N/m, 2.7 N, it
# slid out as the lift began). At 120 N/m the roll was pushed against an unsensed finger link
# (r23 read 11 N, r1 3.8 N).
OBJECTS = {
    "towel_roll": ObjectSetup("scenes/towel_roll.json", "roll", 0.89, 0.9, False, 60.0),
    "cracker_box": ObjectSetup("scenes/cracker_box_hold.json", "box", 0.79, 1.02, True, 120.0),
}
# The hold objective's low-error threshold on the internal-force error [N]. The runtime's phi_f
# threshold (0.15 N) is sized for the 0.5-1 N of guarded moves and sliding; holding at 3.6-5.4 N
# per virtual finger the near-centre box settles at 0.17-0.3 N (measured), the roll at 0.1 N.
HOLD_THRESHOLD_N = 0.4


class Sample(BaseModel):
    """One control cycle of the trace."""

    model_config = ConfigDict(extra="forbid")

    t_s: float
    phase: str
    lift_m: float  # object height above its start [m]
    tilt_rad: float  # object rotation relative to the palm since the grasp ended [rad]
    hold_error_n: float  # internal-force error |e - mean(e)| [N]
    raw_error_n: float  # |sigma_c - sigma_f| [N], weight share included
    squeeze_error_n: float  # |P e|, the part in the grasp map's null space (tau_gf's rows) [N]
    gradient: float  # the hold objective's gradient magnitude (its track in the executor)
    still: bool  # the hold objective's gradient is under its tolerance this cycle (section 3.4.2)
    force_n: list[float]  # per virtual finger, |sigma_f| [N]
    reference_n: list[float]  # per virtual finger, |sigma_c| [N]
    touching: list[bool]  # per virtual finger, any member touches


class StepRecord(BaseModel):
    """How one cbl step ended."""

    model_config = ConfigDict(extra="forbid")

    controller: str
    status: str
    simulated_s: float


class HoldResult(BaseModel):
    """The stored result of ``cbl experiment hold``."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    object: str
    offset_m: float
    seed: int
    kappa_gf_n_per_m: float
    threshold_n: float
    steps: list[StepRecord]
    # a step ended physics-fault (the simulation blew up): the figures below are not an outcome
    faults: int = 0
    grasped: bool
    grasp_contacts_m: list[list[float]]  # r1, r23 tip centres in the object frame after the grasp [m]
    lift_m: float  # object height gain at the end of the hold [m]
    dropped: bool  # a virtual finger lost the object after the lift began, or it fell back
    lifted: bool  # lift_m >= 95% of LIFT_M and not dropped
    hold_error_max_transport_n: float  # internal-force error, max over the transport (after the clear step) [N]
    hold_error_max_hold_n: float  # ... over the 2 s hold [N]
    hold_error_median_hold_n: float
    raw_error_median_hold_n: float  # |sigma_c - sigma_f| [N]
    squeeze_error_max_hold_n: float  # |P e| [N]
    held: bool  # the program's `while held for 2` step completed and nothing fell (the lift's success)
    held_throughout: bool  # ... and the transport's `while held` did not drop either
    first_exceeded_s: float | None  # time into the transport the hold error first crossed it
    still_hold_fraction: float  # cycles of the hold with the hold objective's gradient under tolerance
    object_tilt_max_rad: float  # rotation of the object in the grasp during transport and hold
    force_mean_n: list[float]  # per virtual finger, mean |sigma_f| during the hold
    wall_s: float
    trace: list[Sample]


def _angle(r: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))


def default_settings(object_name: str) -> Settings:
    """The runtime settings of the experiment (experiments/hold/README.md says why): the
    object's kappa_gf, the guarded move's position term at 1.5/s as in the sliding-grasp test,
    the transport's and the sliding grasp's position terms at 2/s (half the default: a gentler
    start of the lift), and the hold objective's threshold."""
    return Settings(kappa_gf=OBJECTS[object_name].kappa_gf_n_per_m,
                    overrides={"pi_gm.phi_p": Override(gain=1.5), "pi_trans.phi_p": Override(gain=2.0),
                               "pi_s.phi_p": Override(gain=2.0), "held": Override(low_error=HOLD_THRESHOLD_N)})


def start_pose(kin, params, setup: ObjectSetup, pose_point: np.ndarray, yaw_rad: float,
               offset_m: float) -> tuple[np.ndarray, dict]:
    """The joint configuration of the open hand around the object, and the guarded-move
    targets of ``programs/hold_grasp.cbl`` (each fingertip ``guard_m`` toward the object)."""
    if setup.long_axis:
        along = np.array([-math.sin(yaw_rad), math.cos(yaw_rad), 0.0])  # box long axis: local y
        across = np.array([math.cos(yaw_rad), math.sin(yaw_rad), 0.0])
        offset = tuple(float(v) for v in (offset_m * along)[:2])
    else:
        across, offset = None, (0.0, 0.0)
    pose = StartPose(0.0, yaw_rad if setup.long_axis else 0.0, offset, setup.height_m, setup.flexion_rad)
    q, _ = solve_start(kin, params, pose, pose_point)
    tips = [kin.frame_pose(q, contact_frame(n)).position for n in ("r1", "r2", "r3")]
    gm = []
    for p in tips:
        h = np.array([pose_point[0] - p[0], pose_point[1] - p[1], 0.0])
        if across is not None:  # toward the box's mid-plane, not its centre
            h = float(h @ across) * across
        gm.append(p + setup.guard_m * h / np.linalg.norm(h))
    return q, points("gm", ("r1", "r2", "r3"), gm)


def lift_targets(targets) -> dict:
    """The constants of ``programs/hold_lift.cbl``: r1 and r23 at ``targets`` (LIFT_M up) and
    CLEAR_M up."""
    clear = [np.asarray(t) - np.array([0.0, 0.0, LIFT_M - CLEAR_M]) for t in targets]
    return {**points("clear", ("r1", "r23"), clear), **points("lift", ("r1", "r23"), targets)}


def side_point(cycle, names) -> np.ndarray:
    """A virtual finger's position: its members' mean tip centre [m] (sigma_p, eq. 4.32)."""
    return np.mean([cycle.frame_position(contact_frame(n)) for n in names], axis=0)


def hold_errors(points, forces, kappa: float) -> tuple[float, float, float]:
    """(internal, raw, squeeze) errors [N] of the hold objective, e = sigma_c - sigma_f.

    internal: |e - mean(e)|, without the net force the contacts apply (the weight share);
    raw: |e|; squeeze: |P e|, the part tau_gf acts on (:class:`GraspForceJacobian`).

    >>> p = [np.array([0.05, 0, 0]), np.array([-0.05, 0, 0])]
    >>> f = [np.array([-3.0, 0, 1.2]), np.array([3.0, 0, 1.2])]  # squeeze 3 N, weight 2.4 N
    >>> [round(v, 3) for v in hold_errors(p, f, 60.0)]
    [0.0, 1.697, 0.0]
    """
    e = np.concatenate([c - f for c, f in zip(holding_forces(points, kappa), forces)])  # sigma_c - sigma_f
    items = e.reshape(-1, 3)
    q = rigid_motions(list(points))
    return (float(np.linalg.norm(items - items.mean(axis=0))), float(np.linalg.norm(e)),
            float(np.linalg.norm(e - q @ (q.T @ e))))


class Trace(Hooks):
    """The hooks of both programs: a :class:`Sample` after every control step, the phase named
    by the running step, and how each step ended."""

    every_cycle = ("held",)  # each sample reads the hold objective's track

    def __init__(self, robot, instance: str, kappa: float, progress=None):
        self.robot, self.instance, self.kappa, self.progress = robot, instance, kappa, progress
        self.world = robot.world
        self.z0 = float(self.world.object_pose(instance)[0][2])
        self.phase, self.grip, self.held = "", None, None
        self.samples: list[Sample] = []
        self.steps: list[StepRecord] = []
        self.status: dict[str, str] = {}  # step name -> status
        self._force = ContactForce()

    def before_step(self, step, executor) -> None:
        self.phase = PHASES[step.name]
        self.held = executor.objective("held")[0]

    def after_cycle(self, step, executor) -> None:
        self.record()

    def after_step(self, step, outcome, executor) -> None:
        self.steps.append(StepRecord(controller=step.controller_text, status=str(outcome.status),
                                     simulated_s=outcome.simulated_s))
        self.status[step.name] = str(outcome.status)
        if self.progress:
            self.progress(f"{self.phase}: {outcome.status} after {outcome.simulated_s:.2f} s simulated")

    def go_on(self, step, outcome) -> bool:
        """Every step runs but the sliding grasp's failure ends the trial: the guarded move ends
        on a stall or its time limit (its targets lie inside the object), and the lift's steps
        are all measured even after the hold objective dropped."""
        return step.name != "grasped"

    def relative_rotation(self, cycle) -> np.ndarray:
        """The object's rotation in the palm frame."""
        return cycle.frame_rotation("right_palm").T @ matrix_from_quat(self.world.object_pose(self.instance)[1])

    def record(self):
        c = self.robot.sense()
        x = [side_point(c, s) for s in SIDES]
        ref = holding_forces(x, self.kappa)  # sigma_c of each side
        f = [sum(self._force.leaf(c, n) for n in s) for s in SIDES]  # sigma_f of each side
        internal, raw, squeeze = hold_errors(x, f, self.kappa)
        tilt = _angle(self.grip.T @ self.relative_rotation(c)) if self.grip is not None else 0.0
        held = self.held
        self.samples.append(Sample(
            t_s=self.robot.time_s, phase=self.phase,
            lift_m=float(self.world.object_pose(self.instance)[0][2]) - self.z0, tilt_rad=tilt,
            hold_error_n=internal, raw_error_n=raw, squeeze_error_n=squeeze,
            gradient=float(held.gradient) if held is not None else float("nan"),
            still=bool(held is not None and held.gradient < held.tolerance),
            force_n=[float(np.linalg.norm(v)) for v in f], reference_n=[float(np.linalg.norm(v)) for v in ref],
            touching=[any(c.readings[n].in_contact for n in s) for s in SIDES]))
        return c


def check_args(object_name: str, offset_m: float) -> ObjectSetup:
    """The object's set-up; raises UsageError for an unknown object or an offset it cannot take."""
    if object_name not in OBJECTS:
        raise UsageError(f"unknown object {object_name!r}; choose one of {', '.join(OBJECTS)}")
    setup = OBJECTS[object_name]
    if offset_m and not setup.long_axis:
        raise UsageError(f"--offset-m moves the grasp along a lying object's long axis; "
                         f"{object_name} stands upright")
    if not math.isfinite(offset_m) or abs(offset_m) > 0.10:
        raise UsageError(f"--offset-m {offset_m:g} is too far: the fingertips F1 and F2 sit 2.5 cm "
                         f"either side of it, and the 27 cm box ends 13.5 cm from its centre "
                         f"(at most 0.10 m)")
    return setup


def with_threshold(settings: Settings, threshold_n: float) -> Settings:
    """``settings`` with the hold objective's low-error threshold set to ``threshold_n``."""
    held = settings.overrides.get("held") or Override()
    return settings.model_copy(update={"overrides": {
        **settings.overrides, "held": held.model_copy(update={"low_error": threshold_n})}})


def run_hold(object_name: str, offset_m: float = 0.0, seed: int = 0, settings=None,
             threshold_n: float = HOLD_THRESHOLD_N, root: Path = CHECKOUT, progress=None) -> HoldResult:
    """Run one grasp-hold-lift trial and measure it (raises UsageError on bad arguments)."""
    setup = check_args(object_name, offset_m)
    settings = with_threshold(settings or default_settings(object_name), threshold_n)
    wall0 = time.perf_counter()
    scene = load_scene(root / setup.scene)
    sw = SceneWorld(scene, grasp_params(), seed=seed)
    local: list[list[float]] = []
    try:
        robot = Robot(sw, settings)
        world = sw.world
        point, quat = world.object_pose(setup.instance)
        r0 = matrix_from_quat(quat)
        yaw = math.atan2(r0[1, 1], r0[0, 1]) - math.pi / 2  # the object's local y from world y
        q, gm = start_pose(robot.kin, robot.params, setup, point, yaw, offset_m)
        world.set_joint_positions({n: float(q[robot.kin.index(n)]) for n in world.movable_joints})
        sw.servo.hold_current()
        world.step(100)
        trace = Trace(robot, setup.instance, settings.kappa_gf, progress)
        program("hold_grasp", gm, settings, scene).run(robot, hooks=trace)
        grasped = trace.status.get("grasped") == "objective-holds"
        if grasped:
            c = trace.record()
            trace.grip = trace.relative_rotation(c)
            pos, quat = world.object_pose(setup.instance)
            local = [(matrix_from_quat(quat).T @ (side_point(c, s) - pos)).tolist() for s in SIDES]
            targets = [side_point(c, s) + np.array([0.0, 0.0, LIFT_M]) for s in SIDES]
            program("hold_lift", lift_targets(targets), settings, scene).run(robot, hooks=trace)
    finally:
        sw.close()
    return summarise(object_name, offset_m, seed, settings.kappa_gf, threshold_n, trace, grasped, local,
                     time.perf_counter() - wall0)


def summarise(object_name, offset_m, seed, kappa, threshold, run: Trace, grasped, local, wall_s) -> HoldResult:
    """The figures of one trial from its trace."""
    trace = run.samples
    transport = [s for s in trace if s.phase == "transport"]
    hold = [s for s in trace if s.phase == "hold"]
    up = [s for s in trace if s.phase in ("clear", "transport", "hold")]
    lift = trace[-1].lift_m if trace else 0.0
    peak = max((s.lift_m for s in up), default=0.0)
    lost = any(not all(s.touching) for s in transport + hold)
    dropped = bool(up) and (lost or lift < 0.5 * peak)

    def top(samples, key="hold_error_n"):
        return float(max((getattr(s, key) for s in samples), default=math.inf))

    over = [s.t_s - transport[0].t_s for s in transport + hold if s.hold_error_n >= threshold]
    # the verdict is the program's: its transport and hold steps run `while held`
    held = bool(hold) and not dropped and run.status.get("pi_trans") == "completed"
    return HoldResult(
        object=object_name, offset_m=offset_m, seed=seed, kappa_gf_n_per_m=kappa, threshold_n=threshold,
        steps=run.steps, faults=int(any(s.status == "physics-fault" for s in run.steps)), grasped=grasped,
        grasp_contacts_m=local, lift_m=lift, dropped=dropped,
        lifted=bool(up) and not dropped and lift >= 0.95 * LIFT_M,
        hold_error_max_transport_n=top(transport), hold_error_max_hold_n=top(hold),
        hold_error_median_hold_n=float(np.median([s.hold_error_n for s in hold])) if hold else math.inf,
        raw_error_median_hold_n=float(np.median([s.raw_error_n for s in hold])) if hold else math.inf,
        squeeze_error_max_hold_n=top(hold, "squeeze_error_n"),
        held=held, held_throughout=held and run.status.get("lifted") != "dropped",
        first_exceeded_s=over[0] if over else None,
        still_hold_fraction=float(np.mean([s.still for s in hold])) if hold else 0.0,
        object_tilt_max_rad=float(max((s.tilt_rad for s in up), default=0.0)),
        force_mean_n=[float(np.mean([s.force_n[i] for s in hold])) if hold else 0.0 for i in range(2)],
        wall_s=wall_s, trace=trace)


def plot_hold(results: list[HoldResult]) -> bytes:
    """Object height, hold-objective error and per-side forces over time (one column per trial)."""
    import matplotlib  # matplotlib, like pybullet, is imported where it is used (its import cost)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, len(results), figsize=(5 * len(results), 7), sharex="col", squeeze=False)
    for col, res in enumerate(results):
        t = np.array([s.t_s for s in res.trace])
        t = t - t[0] if t.size else t
        ax_z, ax_e, ax_f = axes[:, col]
        for phase, color in (("clear", "C8"), ("transport", "C2"), ("hold", "C3")):
            ts = [ti for ti, s in zip(t, res.trace) if s.phase == phase]
            if ts:
                for ax in (ax_z, ax_e, ax_f):
                    ax.axvspan(ts[0], ts[-1], color=color, alpha=0.08)
        ax_z.plot(t, [s.lift_m * 100 for s in res.trace], color="C0")
        ax_z.axhline(LIFT_M * 100 * 0.95, color="k", linestyle=":", linewidth=0.8)
        ax_z.set_ylabel("object lift [cm]")
        off = f", offset {res.offset_m * 100:.0f} cm" if res.offset_m else ""
        ax_z.set_title(f"{res.object}{off}: lift {res.lift_m * 100:.1f} cm, "
                       f"{'held' if res.held else 'hold objective dropped out'}", fontsize=9)
        ax_e.plot(t, [s.hold_error_n for s in res.trace], color="C1", label="internal |e - mean e|")
        ax_e.plot(t, [s.raw_error_n for s in res.trace], color="C7", linewidth=0.8, label="|sigma_c - sigma_f|")
        ax_e.plot(t, [max(s.squeeze_error_n, 1e-4) for s in res.trace], color="C9", linewidth=0.8,
                  label="squeeze |P e| (tau_gf's rows)")
        ax_e.axhline(res.threshold_n, color="C1", linestyle=":", linewidth=0.8)
        ax_e.set_yscale("log")
        ax_e.set_ylabel("hold error [N]")
        ax_e.legend(fontsize=7, loc="upper left")
        for i, name in enumerate(("r1", "r23")):
            ax_f.plot(t, [s.force_n[i] for s in res.trace], color=f"C{4 + i}", label=f"|sigma_f({name})|")
        ax_f.plot(t, [s.reference_n[0] for s in res.trace], color="k", linestyle=":", linewidth=0.8,
                  label="|sigma_c|")
        ax_f.set_ylabel("force [N]")
        ax_f.set_xlabel("simulated time [s]")
        ax_f.legend(fontsize=7, loc="upper left")
        for ax in (ax_z, ax_e, ax_f):
            ax.grid(True, alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def describe(res: HoldResult) -> str:
    """One line of figures."""
    steps = ", ".join(s.status for s in res.steps)
    off = f" offset {res.offset_m * 100:+.0f} cm" if res.offset_m else ""
    first = "" if res.first_exceeded_s is None else f", first over at {res.first_exceeded_s:.2f} s"
    return (f"{res.object}{off} seed {res.seed}, kappa_gf {res.kappa_gf_n_per_m:g} N/m: steps [{steps}]; "
            f"lift {res.lift_m * 100:.2f} cm{' DROPPED' if res.dropped else ''}; hold error (internal) "
            f"max {res.hold_error_max_transport_n:.3f} N in transport, max {res.hold_error_max_hold_n:.3f} / "
            f"median {res.hold_error_median_hold_n:.3f} N in hold vs {res.threshold_n:g} N{first} -> "
            f"{'HELD' if res.held else 'hold objective dropped out'}; {res.faults} physics faults; raw |e| median "
            f"{res.raw_error_median_hold_n:.2f} N, squeeze max {res.squeeze_error_max_hold_n:.3f} N; "
            f"gradient still {res.still_hold_fraction:.0%} of the hold; "
            f"object tilt in grasp {math.degrees(res.object_tilt_max_rad):.1f} deg; hold forces "
            f"r1 {res.force_mean_n[0]:.2f} N, r23 {res.force_mean_n[1]:.2f} N; {res.wall_s:.1f} s wall")
