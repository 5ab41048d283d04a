"""The robot as a :class:`cbl.learning.process.Process`: S_lrg's actions run on the simulated Dexter.

Each instantiation of ``schemas/localize_reach_grasp.cbl``'s schemas is a checked template in
``cbl/experiments/programs/`` (:data:`TEMPLATES`: ``lrg_track``, the reaches ``lrg_reach3``,
``lrg_reach2``, ``lrg_reachpos3``, the grasps ``lrg_grasp3``, ``lrg_grasp2``, S_lrght2's hold and
lift ``lrg_hold2``, ``lrg_lift2``) whose parameters are named constants;
:meth:`RobotProcess.execute` binds the chosen action's values through the compiler
(:func:`cbl.experiments.templates.program`, i.e. :func:`cbl.compiler.bind.bind`) and runs it
with :meth:`cbl.runtime.program.Program.run` and hooks on the trial's robot, the same
check -> plan -> execute path as ``cbl run``. Each trial shows the object of its presentation
schedule (:mod:`cbl.experiments.presentation`; the towel roll standing by default).

What the learner is told, read from the run's steps and objectives:

- the abstract state (eq. 6.18-6.22): a class's bit is set when every step of its action
  converged (a step ``until`` an objective converges when that objective holds, i.e. has low
  error), the grasp's close excepted: it ends on contact or its time limit, and the slide after
  it always runs and judges the grasp, as in the grasp trials of section 4.5. Earlier bits are
  kept, as T' (eq. 7.24) requires of a successful transition;
- the context (section 7.2.3): the schema's context sensors (``sigma_cent3(cam_l, cam_r)``,
  ``sigma_maj3(cam_l, cam_r)``) read once the first action has converged;
- the grasp's graded error (section 7.2.3): by default (``grade="initial"``) the moment residual
  (``grasped3[2]``, ``grasped2[2]``) on the slide's first cycle with every contact touching (the
  first cycle, unless a contact the close left short of the roll gives the residual no value
  until the slide brings it on), i.e. where the close left the contacts; with ``grade="final"`` the residual at the slide's end. The thesis grades "the
  controller error at grasp convergence" and judges the learning by the initial residual (Fig.
  7.3): on Dexter a good reach gave both a low one. The simulated sliding grasp ends at about
  0.005 N m whatever the reach (or stalls a little above it from the best reaches, whose
  initial residual is 0.001), so its final residual does not rank reaches and the learner would
  learn away from the sweep's best cell: the initial residual is the reach's quality as the grasp
  controller meets it;
- a physics fault (a step with status ``physics-fault``, or :class:`cbl.errors.PhysicsFault`
  raised) is reported as the action's fault, which keeps the trial out of experience.

What the experiment records besides (:class:`TrialMeasures`, judged from the simulator's truth
and never fed to a controller): the moment residual on the first cycle of the slide at which it has
a value (the thesis's "initial moment residual", Fig. 7.3), the final force and moment residuals, and the angle between
the contacts' plane and the roll's true axis at the start of the grasp (Fig. 7.4).

The simulator sits behind :class:`Runner` (:class:`SimRunner`), so the process's reading of
outcomes is tested with a fake runner without PyBullet.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Literal, NamedTuple, Protocol

import numpy as np

from cbl.errors import PhysicsFault, RuntimeFailure
from cbl.experiments.hold import HOLD_THRESHOLD_N, OBJECTS
from cbl.experiments.opposition import opposition_angle
from cbl.experiments.start_pose import grasp_params
from cbl.experiments.templates import program
from cbl.experiments.presentation import INSTANCE, TOWEL_ROLL, Shown, jittered, scene_of, shown_in
from cbl.experiments.vision_trials import fingertips, object_truth
from cbl.learning.errors import LearningError
from cbl.learning.instantiation import Action
from cbl.learning.process import ActionResult, TrialStart
from cbl.learning.schema import AbstractSchema
from cbl.robot.resources import contacts_of
from cbl.runtime.endings import Status
from cbl.runtime.program import Hooks
from cbl.runtime.settings import Override
from cbl.runtime.sensors.vision import vision_of
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld

# The template that runs each instantiation key of S_lrg and S_lrg2 (schemas/localize_reach_grasp.cbl);
# an unnamed instantiation's key is its canonical text.
TRACK_KEY = "pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5"
TEMPLATES = {TRACK_KEY: "lrg_track", "rmaj3_pmaj": "lrg_reach3", "close_slide": "lrg_grasp3",
             "rmaj2_pmaj": "lrg_reach2", "close_slide2": "lrg_grasp2", "squeeze2": "lrg_hold2", "lift2": "lrg_lift2",
             "pmaj3": "lrg_reachpos3"}


class Opposition(NamedTuple):
    """A grasp template's contacts and step names: the close (judged by the slide after it, as
    the grasp trials of section 4.5 are) and the slide, whose objective grades the grasp.

    Attributes:
        close_step, grasp_step: the steps' names (their objectives).
        contacts: the grasp's contacts in order (``r23``: the virtual contact of r2 and r3, eq. 4.32).
    """

    close_step: str
    grasp_step: str
    contacts: tuple[str, ...]

    @property
    def moment_term(self) -> str:
        return f"{self.grasp_step}[2]"

    @property
    def force_term(self) -> str:
        return f"{self.grasp_step}[1]"


GRASPS = {"lrg_grasp3": Opposition("opposed3", "grasped3", ("r1", "r2", "r3")),
          "lrg_grasp2": Opposition("opposed2", "grasped2", ("r1", "r23"))}
# A lift template (S_lrght2's transport): the step that clears the table, which ends on its limit
# as often as not (the grasp force controller holds the contacts back) and is judged by the lift
# after it, as the close is by the slide; the contacts whose centroid the runner binds to
# ``lift_from`` when the lift starts.
class Lift(NamedTuple):
    """A lift template's clear step and the contacts its ``lift_from`` is the centroid of."""

    clear_step: str
    contacts: tuple[str, ...]


LIFTS = {"lrg_lift2": Lift("clear", ("r1", "r23"))}
# The templates that hold the object: their hold objective's low-error threshold and the grasp
# force controller's kappa_gf [N/m] for the object shown, as cbl experiment hold measured them
# (cbl/experiments/hold.py: lifting needs 2 mu N >= m g per virtual finger pair).
# The lift starts at half the default position gain (2/s), as cbl experiment hold's transport.
HOLDING = {"lrg_hold2": {},
           "lrg_lift2": {"held": Override(low_error=HOLD_THRESHOLD_N), "pi_lift.phi_p": Override(gain=2.0)}}
KAPPA_GF = {"towel_roll": OBJECTS["towel_roll"].kappa_gf_n_per_m,
            "butter_cracker_box": OBJECTS["cracker_box"].kappa_gf_n_per_m}
# An object without a measured gain is squeezed as the box is: the runtime's default (20 N/m)
# held grasps of four grocery items that all dropped in the lift (section 7.5's first training
# trials), as the box's did at that gain.
DEFAULT_HOLD_KAPPA_GF = OBJECTS["cracker_box"].kappa_gf_n_per_m


def hold_kappa_gf(name: str) -> float:
    """The grasp force gain [N/m] of eq. 5.5 that the holding templates squeeze ``name`` with."""
    return KAPPA_GF.get(name, DEFAULT_HOLD_KAPPA_GF)
CLOSE_STEP, GRASP_STEP = GRASPS["lrg_grasp3"].close_step, GRASPS["lrg_grasp3"].grasp_step
MOMENT_TERM, FORCE_TERM = GRASPS["lrg_grasp3"].moment_term, GRASPS["lrg_grasp3"].force_term
# What grades the grasp (the error the outcome 1 / (1 + e / e0) reads, see RobotProcess).
Grade = Literal["initial", "final"]
_FAULT = re.compile(r"physics fault: (\S+) (\S+) (\S+) over the bound (\S+)")


class StepReport(NamedTuple):
    """One step of an action's run: its name (None: unnamed), status, end, and objective errors."""

    name: str | None
    status: str
    converged: bool
    low_error: bool
    errors: dict[str, float | None]
    message: str | None = None


class RunReport(NamedTuple):
    """What a :class:`Runner` saw of one template's run.

    Attributes:
        steps: the steps that ran, in order.
        first_errors: objective name -> error on the first control cycle of the grasp step at
            which its moment residual has a value (empty when it did not run; the last cycle's
            when it never had one).
        tips_m: positions of the grasp's contacts at the start of the close, i.e. where the reach
            left them (None: it did not run).
        axis: the roll's true axis at that moment (judging only).
        fault: a physics fault that ended the run.
    """

    steps: tuple[StepReport, ...]
    first_errors: dict[str, float | None] = {}
    tips_m: tuple | None = None
    axis: tuple | None = None
    fault: PhysicsFault | None = None


class Runner(Protocol):
    """Runs templates on one trial's world (the simulator, or a fake in tests)."""

    def begin(self, experiment: int, trial: int) -> None:
        """A fresh world for this trial."""

    def run(self, template: str, values: Mapping[str, float]) -> RunReport:
        """Template ``template`` with ``values`` bound, run to its end."""

    def read(self, sensor: str) -> tuple[float, ...]:
        """A context sensor transform's value now (its cbl text, ``sigma_cent3(cam_l, cam_r)``)."""

    def end(self) -> None:
        """Close the trial's world."""


@dataclass
class TrialMeasures:
    """What one trial measured besides what the learner is told (Fig. 7.3, 7.4)."""

    roll_xy_m: tuple[float, float] | None = None
    shown: str | None = None
    initial_moment_residual_nm: float | None = None
    final_force_residual: float | None = None
    final_moment_residual_nm: float | None = None
    angle_deg: float | None = None
    steps: list = field(default_factory=list)


def opposition_deg(tips_m, axis) -> float:
    """Angle [deg] in [0, 90] of the opposition to ``axis`` (Fig. 7.4), 90 when it is perpendicular
    to the axis (level contacts around a standing roll): for three contacts the angle between
    their plane and the axis, for two the angle between the line through them and the axis."""
    a = math.degrees(opposition_angle(tips_m, axis))
    return 90.0 - a if len(tips_m) == 3 else a


def _none(x: float) -> float | None:
    return None if x is None or not math.isfinite(x) else float(x)


class RobotProcess:
    """S_lrg's actions on a :class:`Runner` (the process of Table 6.2's steps 1-2 and 5-6).

    Args:
        schema: the action schema (its classes, context sensors and instantiation keys).
        runner: what runs the templates (:class:`SimRunner` for the simulated Dexter).
        grade: the grasp's error the learner is told: the moment residual on the slide's first
            cycle (``initial``) or at its end (``final``).
    """

    def __init__(self, schema: AbstractSchema, runner: Runner, grade: Grade = "initial"):
        unknown = sorted({t.key for ts in schema.instantiations.values() for t in ts} - set(TEMPLATES))
        if unknown:
            raise LearningError(f"schema {schema.name}: no robot template runs the instantiation(s) "
                                f"{', '.join(unknown)} (the robot runs {', '.join(TEMPLATES)})")
        if grade not in ("initial", "final"):
            raise LearningError(f"grade {grade!r}: the grasp is graded by its initial or final moment residual")
        self.schema, self.runner, self.grade = schema, runner, grade
        self.state = 0
        self.context_read = False
        self.measures: dict[tuple[int, int], TrialMeasures] = {}
        self._current: TrialMeasures | None = None
        self._open = False

    def start(self, experiment: int, trial: int) -> TrialStart:
        """A fresh world (the roll at its jittered place) and state 0 (nothing converged)."""
        self.close()
        self.runner.begin(experiment, trial)
        self._open = True
        self.state, self.context_read = self.schema.start_state, False
        self._current = self.measures[(experiment, trial)] = TrialMeasures(
            roll_xy_m=getattr(self.runner, "roll_xy_m", None),
            shown=str(s) if (s := getattr(self.runner, "shown", None)) is not None else None)
        return TrialStart(self.state)

    def execute(self, action: Action) -> ActionResult:
        """Run ``action``'s template with its values bound; the next state, error, context, fault."""
        template = self.schema.template(action.cls, action.key)
        report = self.runner.run(TEMPLATES[action.key], action.parameters(template))
        opp = GRASPS.get(TEMPLATES[action.key])
        lift = LIFTS.get(TEMPLATES[action.key])
        judged_later = {opp.close_step if opp else None, lift.clear_step if lift else None} - {None}
        m = self._current
        m.steps.extend(s._asdict() for s in report.steps)
        fault = report.fault or next((_fault_of(s) for s in report.steps if s.status == Status.PHYSICS_FAULT.value),
                                     None)
        done = bool(report.steps) and report.steps[-1].converged and \
            all(s.converged for s in report.steps if s.name not in judged_later)
        if done and fault is None:
            self.state |= 1 << self.schema.classes.index(action.cls)
        error = context = None
        if opp is not None:   # a grasp: measured whether or not the schema grades it
            grasp = next((s for s in report.steps if s.name == opp.grasp_step), None)
            if grasp is not None:
                m.final_moment_residual_nm = _none(grasp.errors.get(opp.moment_term))
                m.final_force_residual = _none(grasp.errors.get(opp.force_term))
                m.initial_moment_residual_nm = _none(report.first_errors.get(opp.moment_term))
                if action.cls in self.schema.graded:
                    error = m.initial_moment_residual_nm if self.grade == "initial" else m.final_moment_residual_nm
            if report.tips_m is not None and report.axis is not None:
                m.angle_deg = opposition_deg(report.tips_m, report.axis)
        if done and fault is None and not self.context_read:
            context = tuple(v for f in self.schema.context for v in self.runner.read(f.sensor))
            self.context_read = True
        return ActionResult(self.state, error=error, context=context, fault=fault)

    def close(self) -> None:
        """Close the current trial's world, if one is open."""
        if self._open:
            self.runner.end()
            self._open = False


def contact_points(world, contacts) -> np.ndarray:
    """(k, 3) world positions [m] of ``contacts``' fingertips; a virtual contact ``r23`` is the
    midpoint of r2 and r3 (eq. 4.32)."""
    return np.array([np.mean(fingertips(world, contacts_of(c)), axis=0) for c in contacts])


def _fault_of(step: StepReport) -> PhysicsFault:
    """The :class:`PhysicsFault` a ``physics-fault`` step's message states."""
    m = _FAULT.search(step.message or "")
    if m is None:
        return PhysicsFault(step.name or "unknown", step.message or "physics-fault", float("nan"), float("nan"))
    return PhysicsFault(m[1], m[2], float(m[3]), float(m[4]))


class Watch(Hooks):
    """The hooks of one template's run: the grasp step's first errors with a moment residual,
    where the fingertips and the roll's axis are when the close starts, every step's report; the
    slide runs after the close however the close ended."""

    def __init__(self, robot: Robot, opposition: Opposition | None, lift: Lift | None = None):
        self.robot, self.opp, self.lift = robot, opposition, lift
        self.first: dict[str, float | None] = {}
        self.tips = self.axis = None
        self.reports: list[StepReport] = []

    def before_step(self, step, executor) -> None:
        if self.opp is not None and step.name == self.opp.close_step:
            self.tips = tuple(map(tuple, contact_points(self.robot.world, self.opp.contacts)))
            self.axis = tuple(object_truth(self.robot.world, INSTANCE)[1])

    def after_cycle(self, step, executor) -> None:
        if self.opp is not None and step.name == self.opp.grasp_step and self.first.get(self.opp.moment_term) is None:
            # a residual over a contact that touches nothing has no value (cbl.runtime.sensors.residual)
            self.first = {t.name: _none(t.error) for t in executor.objective(step.name)}

    def after_step(self, step, outcome, executor) -> None:
        errors = {t.name: _none(t.error) for t in executor.tracks}
        self.reports.append(StepReport(step.name, str(outcome.status), outcome.converged, False, errors,
                                       outcome.message))

    def go_on(self, step, outcome) -> bool:
        if outcome.converged:
            return True
        later = (self.opp.close_step if self.opp else None, self.lift.clear_step if self.lift else None)
        return step.name in later and outcome.status != Status.PHYSICS_FAULT


class SimRunner:
    """Templates run on the simulated Dexter: one :class:`SceneWorld` per trial showing the
    schedule's object for that trial (:mod:`cbl.experiments.presentation`; the towel roll
    standing by default) at its jittered place, the right hand's flat open rest
    (:func:`cbl.experiments.start_pose.grasp_params`).

    Args:
        seed: the series' seed (places and simulator noise come from it and the trial).
        position: (seed, experiment, trial) -> (x, y) [m]; default :func:`jittered`.
        schedule: what trial t shows (entry t mod its length).
    """

    def __init__(self, seed: int = 0, settings=None,
                 position: Callable[[int, int, int], tuple[float, float]] = jittered,
                 schedule: tuple[Shown, ...] = TOWEL_ROLL):
        self.seed, self.settings, self.position, self.schedule = seed, settings, position, schedule
        self.world = self.robot = self.scene = None
        self.roll_xy_m = self.shown = None

    def begin(self, experiment: int, trial: int) -> None:
        self.roll_xy_m = self.position(self.seed, experiment, trial)
        self.shown = shown_in(self.schedule, trial)
        self.scene = scene_of(self.shown, self.roll_xy_m)
        sim_seed = (self.seed * 1_000_003 + experiment * 1_009 + trial) % 2 ** 31
        self.world = SceneWorld(self.scene, grasp_params(), seed=sim_seed)
        self.robot = Robot(self.world, self.settings)

    def run(self, template: str, values: Mapping[str, float]) -> RunReport:
        lift = LIFTS.get(template)
        if lift is not None:  # lift from where the contacts are now
            values = {**values, "lift_from": tuple(contact_points(self.robot.world, lift.contacts).mean(axis=0))}
        prog = program(template, values, self._settings_of(template), self.scene)
        watch = Watch(self.robot, GRASPS.get(template), lift)
        try:
            result = prog.run(self.robot, hooks=watch)
        except RuntimeFailure as exc:   # no blob, a sensor that cannot be read: the action failed
            result = getattr(exc, "partial", None)
            watch.reports.append(StepReport(None, Status.FAULT.value, False, False, {}, str(exc)))
        except PhysicsFault as exc:
            return RunReport(tuple(watch.reports), watch.first, watch.tips, watch.axis, exc)
        steps = list(watch.reports)
        if result is not None:   # low error as the run's result judged it (every objective of the step)
            for i, r in enumerate(result.steps[:len(steps)]):
                steps[i] = steps[i]._replace(low_error=r.low_error)
        return RunReport(tuple(steps), watch.first, watch.tips, watch.axis)

    def _settings_of(self, template: str):
        """The settings ``template`` runs with: the trial's, and for a template that holds the
        object its hold threshold and lift gain. The shown object's kappa_gf goes to the robot,
        whose sigma_c reads it (eq. 5.5), for the rest of the trial."""
        s = self.robot.settings
        if template not in HOLDING:
            return s
        kappa_gf = hold_kappa_gf(self.shown.object)
        if kappa_gf != s.kappa_gf:
            s = self.robot.settings = s.model_copy(update={"kappa_gf": kappa_gf})
        return s.model_copy(update={"overrides": {**s.overrides, **HOLDING[template]}})

    def read(self, sensor: str) -> tuple[float, ...]:
        m = re.fullmatch(r"(sigma_\w+)\(([^)]*)\)", sensor.replace(" ", ""))
        vision = vision_of(self.robot)
        if m is None or not hasattr(vision, m[1]):
            raise LearningError(f"the robot cannot read the context sensor {sensor}")
        value = getattr(vision, m[1])(*m[2].split(","))
        return tuple(float(v) for v in np.atleast_1d(value))

    def end(self) -> None:
        if self.world is not None:
            self.world.close()
        self.world = self.robot = None
