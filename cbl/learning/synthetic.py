"""A synthetic localize-reach-grasp process with a known success landscape (no simulation).

It stands in for the robot in tests and in the learner comparison: the same three classes as
S_lrg (eq. 7.22), a context of one number, and a grasp whose error at convergence is a known
function of the reach parameters and the context, so where the maximum lies is known exactly.

- ``track`` (``pi_track``) always converges and reads the context c ("tilt", uniform in [-1, 1]).
- ``reach`` has two templates: ``pi_reach_rt`` (orientation and position: theta in [0, pi/2]
  rad, kappa in [0, 1]) and ``pi_reach_p`` (position only, kappa; the hand keeps theta = 0.3).
  A reach run before the track has no target and fails (the state is unchanged); otherwise it
  converges with probability ``p_reach``.
- ``grasp`` (``pi_grasp``, graded with e0 = 0.002) always converges, with the error

      e = e_floor + e_scale * (((theta - theta*(c)) / w_theta)^2 + ((kappa - kappa*) / w_kappa)^2)

  times log-normal noise (sigma ``noise``); a grasp with no converged reach has error
  ``e_unreached``. The :class:`Landscape` holds the numbers. ``BROAD`` (the default) has
  theta*(c) = 1.2 + 0.25 c inside the range and kappa* = 0.4, a bowl wide enough that every reach
  tells the learner which way is better. ``TWO_BASINS`` is shaped on the two-contact reach of
  the simulated Dexter (`experiments/lrg_learning/README.md`): the error grows linearly with the
  distance from theta = pi/2 (the range's upper end) and kappa 0.7, a second, shallower basin at
  (0.76, 0.87) holds a learner that finds it first, and everywhere else the outcome is a flat,
  noisy 0.05, so nothing far from the basins points toward them.

The process draws its noise from a generator seeded by (seed, experiment, trial), so a trial's
result does not depend on the trials before it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.errors import PhysicsFault
from cbl.learning.instantiation import Action, Instantiation, ParameterRange
from cbl.learning.process import ActionResult, TrialStart
from cbl.learning.schema import AbstractSchema, ContextFeature
from cbl.learning.outcome import graded_outcome

E0 = 0.002
POSITION_ONLY_THETA = 0.3
E_UNREACHED = 0.05


@dataclass(frozen=True)
class Basin:
    """One low region of the grasp error over the reach parameters.

    Attributes:
        theta0, theta_slope: its centre theta*(c) = theta0 + theta_slope * c [rad].
        kappa_star: its centre in kappa.
        w_theta, w_kappa: the widths that make its scaled distance r = 1.
        e_floor, e_scale: the error at its centre, and the error it adds at r = 1 [N m].
        power: how the error grows with r (2: a bowl, 1: a cone).
    """

    theta0: float
    theta_slope: float
    kappa_star: float
    w_theta: float
    w_kappa: float
    e_floor: float
    e_scale: float
    power: float = 2.0

    def theta_star(self, c: float) -> float:
        """The basin's centre in theta in context c [rad]."""
        return self.theta0 + self.theta_slope * c

    def error(self, theta: float, kappa: float, c: float) -> float:
        """The basin's noiseless error after a reach to (theta, kappa) in context c [N m]."""
        r = math.hypot((theta - self.theta_star(c)) / self.w_theta, (kappa - self.kappa_star) / self.w_kappa)
        return self.e_floor + self.e_scale * r ** self.power


@dataclass(frozen=True)
class Landscape:
    """The grasp error: the lowest of its basins' errors, at most ``e_plateau`` (module docstring).
    The first basin is the global optimum."""

    basins: tuple[Basin, ...]
    e_plateau: float = math.inf

    @property
    def best(self) -> Basin:
        return self.basins[0]

    @property
    def kappa_star(self) -> float:
        return self.best.kappa_star

    @property
    def e_floor(self) -> float:
        return self.best.e_floor

    def theta_star(self, c: float) -> float:
        """The best reach orientation in context c [rad]."""
        return self.best.theta_star(c)

    def error(self, theta: float, kappa: float, c: float) -> float:
        """The noiseless grasp error after a reach to (theta, kappa) in context c [N m]."""
        return min(self.e_plateau, min(b.error(theta, kappa, c) for b in self.basins))


BROAD = Landscape((Basin(theta0=1.2, theta_slope=0.25, kappa_star=0.4, w_theta=0.5, w_kappa=0.35,
                         e_floor=0.0002, e_scale=0.01),))
# Fitted to the two-contact schema runs of experiments/lrg_learning (outcomes 0.07, 0.13, 0.22
# and 0.5-0.9 at 0.3, 0.12, 0.06 and 0 rad from pi/2; 0.24-0.28 three times at (0.76, 0.87)).
TWO_BASINS = Landscape((Basin(theta0=math.pi / 2, theta_slope=0.0, kappa_star=0.7, w_theta=0.3, w_kappa=3.0,
                              e_floor=0.0009, e_scale=0.025, power=1.0),
                        Basin(theta0=0.76, theta_slope=0.0, kappa_star=0.87, w_theta=0.3, w_kappa=3.0,
                              e_floor=0.005, e_scale=0.025, power=1.0)), e_plateau=0.04)
KAPPA_STAR = BROAD.kappa_star
E_FLOOR = BROAD.e_floor

TRACK, REACH, GRASP = 0b001, 0b010, 0b100


def theta_star(c: float) -> float:
    """The best reach orientation of ``BROAD`` in context c [rad]."""
    return BROAD.theta_star(c)


def synthetic_schema(position_only: bool = False) -> AbstractSchema:
    """S_lrg over the synthetic process's templates (eq. 7.22, 7.25): the orientation-and-position
    reach alone, as in section 7.3, or with the position-only reach as a second template."""
    theta = ParameterRange(name="theta", low=0.0, high=math.pi / 2, unit="rad")
    kappa = ParameterRange(name="kappa", low=0.0, high=1.0)
    return AbstractSchema(
        name="S_lrg_synthetic", classes=("track", "reach", "grasp"),
        policy={"000": "track", "001": "reach", "011": "grasp"}, absorbing=("111",),
        context=(ContextFeature(name="tilt", sensor="sigma_tilt(cam_l, cam_r)", scale=4.0),),
        instantiations={"track": (Instantiation(key="pi_track"),),
                        "reach": (Instantiation(key="pi_reach_rt", parameters=(theta, kappa)),
                                  *((Instantiation(key="pi_reach_p", parameters=(kappa,)),) if position_only else ())),
                        "grasp": (Instantiation(key="pi_grasp"),)},
        graded={"grasp": E0})




def reach_pose(action: Action) -> tuple[float, float]:
    """(theta, kappa) a reach action leaves the hand at."""
    if action.key == "pi_reach_rt":
        return action.values[0], action.values[1]
    return POSITION_ONLY_THETA, action.values[0]


def expected_outcome(action: Action, c: float, p_reach: float = 0.95, landscape: Landscape = BROAD) -> float:
    """The noiseless outcome of a trial that reaches with ``action`` in context c and then grasps
    (what a perfect estimator would give for P*(reach | s, c))."""
    theta, kappa = reach_pose(action)
    return p_reach * graded_outcome(landscape.error(theta, kappa, c), E0)


class SyntheticProcess:
    """The process described in the module docstring.

    Args:
        seed: seeds every trial's noise with (experiment, trial).
        p_reach: probability that a reach after the track converges.
        noise: sigma of the log-normal factor on the grasp error.
        fault_rate: probability that a grasp ends in a physics fault.
        landscape: where the grasp is good.
    """

    def __init__(self, seed: int = 0, p_reach: float = 0.95, noise: float = 0.2, fault_rate: float = 0.0,
                 landscape: Landscape = BROAD):
        self.seed, self.p_reach, self.noise, self.fault_rate = seed, p_reach, noise, fault_rate
        self.landscape = landscape
        self._rng = np.random.default_rng(seed)
        self._state, self._c, self._pose = 0, 0.0, None
        self.executed = 0

    def start(self, experiment: int, trial: int) -> TrialStart:
        self._rng = np.random.default_rng([self.seed, experiment, trial])
        self._state, self._pose = 0, None
        self._c = float(self._rng.uniform(-1.0, 1.0))
        return TrialStart(0, None)

    @property
    def context(self) -> float:
        """The current trial's context c."""
        return self._c

    def execute(self, action: Action) -> ActionResult:
        self.executed += 1
        u = self._rng.random()  # one draw per action, whatever it is, keeps the stream aligned
        if action.cls == "track":
            self._state |= TRACK
            return ActionResult(self._state, context=(self._c,))
        if action.cls == "reach":
            if self._state & TRACK and u < self.p_reach:
                self._state |= REACH
                self._pose = reach_pose(action)
            return ActionResult(self._state)
        if self.fault_rate and u < self.fault_rate:
            return ActionResult(self._state, fault=PhysicsFault("object", "speed", 40.0, 10.0, 1.0))
        e = self.landscape.error(*self._pose, self._c) if self._state & REACH else E_UNREACHED
        e *= math.exp(self.noise * self._rng.standard_normal())
        self._state |= GRASP
        return ActionResult(self._state, error=e)
