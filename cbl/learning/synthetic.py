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

  times log-normal noise (sigma ``noise``), where theta*(c) = 1.2 + 0.25 c and kappa* = 0.4;
  a grasp with no converged reach has error ``e_unreached``.

The process draws its noise from a generator seeded by (seed, experiment, trial), so a trial's
result does not depend on the trials before it.
"""

from __future__ import annotations

import math

import numpy as np

from cbl.errors import PhysicsFault
from cbl.learning.instantiation import Action, Instantiation, ParameterRange
from cbl.learning.process import ActionResult, TrialStart
from cbl.learning.schema import AbstractSchema, ContextFeature
from cbl.learning.outcome import graded_outcome

E0 = 0.002
KAPPA_STAR = 0.4
POSITION_ONLY_THETA = 0.3
E_FLOOR = 0.0002
E_SCALE = 0.01
W_THETA = 0.5
W_KAPPA = 0.35
E_UNREACHED = 0.05

TRACK, REACH, GRASP = 0b001, 0b010, 0b100


def theta_star(c: float) -> float:
    """The best reach orientation in context c [rad]."""
    return 1.2 + 0.25 * c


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


def grasp_error(theta: float, kappa: float, c: float) -> float:
    """The noiseless error at convergence of a grasp after a reach to (theta, kappa) in context c."""
    return E_FLOOR + E_SCALE * (((theta - theta_star(c)) / W_THETA) ** 2 + ((kappa - KAPPA_STAR) / W_KAPPA) ** 2)


def reach_pose(action: Action) -> tuple[float, float]:
    """(theta, kappa) a reach action leaves the hand at."""
    if action.key == "pi_reach_rt":
        return action.values[0], action.values[1]
    return POSITION_ONLY_THETA, action.values[0]


def expected_outcome(action: Action, c: float, p_reach: float = 0.95) -> float:
    """The noiseless outcome of a trial that reaches with ``action`` in context c and then grasps
    (what a perfect estimator would give for P*(reach | s, c))."""
    theta, kappa = reach_pose(action)
    return p_reach * graded_outcome(grasp_error(theta, kappa, c), E0)


class SyntheticProcess:
    """The process described in the module docstring.

    Args:
        seed: seeds every trial's noise with (experiment, trial).
        p_reach: probability that a reach after the track converges.
        noise: sigma of the log-normal factor on the grasp error.
        fault_rate: probability that a grasp ends in a physics fault.
    """

    def __init__(self, seed: int = 0, p_reach: float = 0.95, noise: float = 0.2, fault_rate: float = 0.0):
        self.seed, self.p_reach, self.noise, self.fault_rate = seed, p_reach, noise, fault_rate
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
        e = grasp_error(*self._pose, self._c) if self._state & REACH else E_UNREACHED
        e *= math.exp(self.noise * self._rng.standard_normal())
        self._state |= GRASP
        return ActionResult(self._state, error=e)
