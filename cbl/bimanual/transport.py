"""Object transport (thesis section 5.5.4): which grasp carries the beach ball where.

Each trial draws a goal for the ball's centre on a line parallel to Dexter's frontal plane and to
the ground (x and z fixed, y drawn), estimates for each of the three grasps the probability that
transporting in it reaches the goal, runs the best grasp's program (its re-grasp macro action,
then the reach in the null space of that grasp) and adds the outcome to the grasp's experience.

- :data:`GRASPS`: the three grasps and their programs (``programs/bimanual_transport/``); the
  goal is bound through the compiler (``x_goal``).
- :func:`attempt`: one transport on the simulator, judged by :func:`judge`.
- :class:`SuccessModel`: per grasp, the distance-weighted average of the outcomes of the two
  experiences nearest the goal (the thesis's model; an untried grasp estimates 1, so each is
  tried).
- :func:`learn`: the trials, each learning from the last.

The sweeps that run attempts on many processes and the figure are in
:mod:`cbl.bimanual.transport_experiment`.
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl import CHECKOUT
from cbl.bimanual.session import run_session
from cbl.learning.knn import neighbour_mean
from cbl.runtime.endings import SUCCESS, Status

PROGRAMS = CHECKOUT / "programs" / "bimanual_transport"
SETTINGS = PROGRAMS / "transport.settings.json"
# The goal line: the ball's centre at the held start's x and height, y along the line.
LINE_X_M, LINE_Z_M = 0.50, 1.25
# How far the ball's true centre may end from the goal in a success: the carried ball sits
# 1-4 cm off its hand's fingertip centroid (it rolls a little on an open palm), so the reach's
# own 2 cm on the contacts leaves the ball up to about 5 cm off the goal.
GOAL_TOLERANCE_M = 0.05
REACH = "at_goal"  # the objective every transport program's reach runs until, its last step


@dataclass(frozen=True)
class Grasp:
    """One of the three grasps of Fig. 5.7: its program and the hands that must still touch the
    ball when the transport ends (Table 5.6's contact bits)."""

    name: str
    program: Path
    hands: tuple[str, ...]
    label: str


GRASPS = (
    Grasp("left_gravity", PROGRAMS / "left_gravity.cbl", ("left",), "left hand / gravity"),
    Grasp("left_right", PROGRAMS / "left_right.cbl", ("left", "right"), "left / right hands"),
    Grasp("right_gravity", PROGRAMS / "right_gravity.cbl", ("right",), "right hand / gravity"),
)
GRASP_NAMES = tuple(g.name for g in GRASPS)
_BY_NAME = {g.name: g for g in GRASPS}
# Table 5.6's contact bits: CONTACT LEFT is the rightmost of the eleven, CONTACT RIGHT the next
_CONTACT_BIT = {"left": -1, "right": -2}


def grasp(name: str) -> Grasp:
    """The grasp called ``name`` (KeyError if none)."""
    return _BY_NAME[name]


class Attempt(BaseModel):
    """One transport on the simulator.

    Attributes:
        grasp: the grasp's name.
        goal_y_m: the goal's y on the line [m].
        seed: the simulator's noise seed.
        success: :func:`judge`'s verdict.
        reason: why not, or "".
        statuses: every step's ending.
        states: Table 5.6's state after every step.
        ball_m: the ball's true centre at the end [m].
        reach_error_m: the reach's objective ``at_goal`` when the program ended [m] (None: no
            value, or the program ended before the reach).
        ball_error_m: the ball's distance from the goal [m].
        physics_fault: the simulator's watchdog stopped the run.
        simulated_s, wall_s: the run's simulated and wall time [s].
    """

    model_config = ConfigDict(frozen=True)

    grasp: str
    goal_y_m: float
    seed: int
    success: bool
    reason: str
    statuses: list[str]
    states: list[str]
    ball_m: list[float]
    reach_error_m: float | None
    ball_error_m: float
    physics_fault: bool
    simulated_s: float
    wall_s: float


def programs_digest() -> str:
    """A digest of everything the attempts' outcomes depend on outside the code: the transport
    programs and settings, the state file they use and the scene. A sweep stores it so that a
    resume after any of them changed is refused instead of mixing old and new outcomes."""
    files = sorted(PROGRAMS.glob("*")) + [CHECKOUT / "programs" / "bimanual_state.cbl",
                                          CHECKOUT / "scenes" / "beach_ball_held.json"]
    h = hashlib.sha256()
    for f in files:
        h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def goal_of(y: float) -> list[float]:
    """The goal point on the line at ``y``."""
    return [LINE_X_M, float(y), LINE_Z_M]


def judge(g: Grasp, statuses: Sequence[str], final_state: str, reach: tuple[float | None, float] | None,
          error_m: float) -> str:
    """Why a transport failed, or "" for a success (the thesis: "if the controller converged
    without reaching the goal position, the trial was considered a failure").

    Args:
        statuses: every step's ending, the reach's last.
        reach: the reach's objective (``at_goal``) when the program ended: (error, its low-error
            threshold) [m], error None with no value; None if the program ended before the reach.
        error_m: the ball's true distance from the goal [m].

    A success: every step of the re-grasp ended with its objective holding; the reach ended at
    its goal, its objective under the low-error threshold (transport.settings.json: 2 cm) when
    the step ended, converged there or still creeping toward it when its time was up (under the
    right hand's rotation grasp the reach's last centimetre goes at about 1 mm/s, measured, and
    an objective converges only on a still gradient); the grasp's hands still touch the ball
    (Table 5.6's contact bits); and the ball's true centre is within :data:`GOAL_TOLERANCE_M` of
    the goal.
    """
    if reach is None:
        return f"the program ended at step {len(statuses)} ({statuses[-1]}), before the reach"
    failed = next((i for i, s in enumerate(statuses[:-1]) if s not in SUCCESS), None)
    if failed is not None:
        return f"step {failed + 1} (the re-grasp) ended {statuses[failed]}"
    reach_error, threshold = reach
    if reach_error is None or reach_error > threshold:
        where = "no value" if reach_error is None else f"{100 * reach_error:.1f} cm off"
        return f"the reach ended {statuses[-1]} short of its goal ({where})"
    lost = [h for h in g.hands if final_state[_CONTACT_BIT[h]] != "1"]
    if lost:
        return f"the {' and '.join(lost)} hand no longer touches the ball"
    if error_m > GOAL_TOLERANCE_M:
        return f"the ball ended {100 * error_m:.1f} cm from the goal"
    return ""


def attempt(grasp_name: str, goal_y: float, seed: int) -> Attempt:
    """Run ``grasp_name``'s program with its goal at ``goal_y`` on a new simulated world."""
    g = grasp(grasp_name)
    wall0 = time.perf_counter()
    session = run_session(g.program, binds={"x_goal": goal_of(goal_y)}, settings_path=SETTINGS, seed=seed)
    statuses = [s.status for s in session.steps]
    states = [s.state for s in session.steps]
    ball = session.steps[-1].ball_m
    error = float(np.linalg.norm(np.subtract(ball, goal_of(goal_y))))
    fault = str(Status.PHYSICS_FAULT) in statuses
    last = session.result.steps[-1]
    reach = None
    if session.steps[-1].name == REACH:
        found = [o for o in last.objectives if o.name == REACH]
        reach = (found[0].error, found[0].low_error_threshold) if found else (None, 0.0)
    reason = judge(g, statuses, states[-1], reach, error)
    return Attempt(grasp=grasp_name, goal_y_m=float(goal_y), seed=seed, success=not reason,
                   reason=reason, statuses=statuses, states=states, ball_m=ball,
                   reach_error_m=None if reach is None else reach[0],
                   ball_error_m=error, physics_fault=fault,
                   simulated_s=float(sum(s.simulated_s for s in session.steps)),
                   wall_s=time.perf_counter() - wall0)


class SuccessModel:
    """P(success | goal, grasp): the distance-weighted average (weights 1/d) of the outcomes of
    the two experiences of that grasp nearest the goal (section 5.5.4); an experience at the goal
    itself decides alone. A grasp with no experience estimates ``prior``.

    With ``radius_m`` (the optimistic estimate) only those of the two within ``radius_m`` of the
    goal count, and the prior counts as an experience at ``radius_m`` would (weight 1/radius):
    a goal far from every experience of a grasp estimates the prior, one near a failure close to
    0. The thesis's estimate (no radius) borrows the nearest experiences however far they are: one
    early failure of a grasp at the far end of the line makes that grasp look hopeless everywhere,
    and greedy choice never tries it again where it would succeed.
    """

    K = 2

    def __init__(self, prior: float = 1.0, radius_m: float | None = None, min_distance_m: float = 1e-6):
        self.prior, self.radius_m, self.min_distance_m = prior, radius_m, min_distance_m
        self.data: dict[str, list[tuple[float, float]]] = {n: [] for n in GRASP_NAMES}

    def add(self, grasp_name: str, goal_y: float, success: bool) -> None:
        """One more experience."""
        self.data[grasp_name].append((float(goal_y), 1.0 if success else 0.0))

    def estimate(self, grasp_name: str, goal_y: float | np.ndarray) -> np.ndarray:
        """The estimate at one goal or an array of them."""
        ys = np.atleast_1d(np.asarray(goal_y, dtype=float))
        seen = self.data[grasp_name]
        if not seen:
            return np.full(ys.shape, self.prior)
        at = np.array([y for y, _ in seen])
        outcome = np.array([o for _, o in seen])
        d = np.abs(ys[:, None] - at[None, :])
        optimistic = self.radius_m is not None
        return neighbour_mean(d, outcome, self.K, inverse_distance=True, min_distance=self.min_distance_m,
                              prior=self.prior, prior_weight=1.0 / self.radius_m if optimistic else 0.0,
                              near=d <= self.radius_m if optimistic else None)


class Trial(BaseModel):
    """One learning trial: the goal, every grasp's estimate before it, the choice and its attempt."""

    model_config = ConfigDict(frozen=True)

    index: int
    goal_y_m: float
    estimates: dict[str, float]
    chosen: str
    attempt: Attempt


def trial_seed(seed: int, index: int) -> int:
    """The simulator seed of trial ``index`` (1-based) of the experiment seeded ``seed``: every
    grasp tried on that trial's goal runs with it, the chosen one and the baseline's others."""
    return int(np.random.SeedSequence([seed, index]).generate_state(1)[0])


def goals(seed: int, trials: int, span: tuple[float, float]) -> list[float]:
    """The trials' goals, uniform over ``span`` (y from, to) [m]."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0]))
    return [float(y) for y in rng.uniform(span[0], span[1], size=trials)]


def choose(model: SuccessModel, goal_y: float, rng: np.random.Generator) -> tuple[str, dict[str, float]]:
    """The grasp with the highest estimate (a tie broken at random) and every estimate."""
    est = {n: float(model.estimate(n, goal_y)[0]) for n in GRASP_NAMES}
    best = max(est.values())
    tied = [n for n in GRASP_NAMES if est[n] >= best - 1e-12]
    return tied[int(rng.integers(len(tied)))], est


def learn(seed: int, trials: int, span: tuple[float, float],
          run: Callable[[str, float, int], Attempt] = attempt,
          on_trial: Callable[[Trial], None] | None = None, done: Sequence[Trial] = (),
          radius_m: float | None = None) -> list[Trial]:
    """The learning experiment: ``trials`` trials in order, each choosing greedily from the
    experience of those before it (:class:`SuccessModel` with ``radius_m``). ``done`` are trials
    already run (a resumed experiment): they are replayed into the model, not run again.
    ``on_trial`` is told of each new trial."""
    model = SuccessModel(radius_m=radius_m)
    rng = np.random.default_rng(np.random.SeedSequence([seed, 1]))
    out: list[Trial] = []
    for i, y in enumerate(goals(seed, trials, span), start=1):
        chosen, est = choose(model, y, rng)
        if i <= len(done):
            t = done[i - 1]
            if (t.index, t.goal_y_m, t.chosen) != (i, y, chosen):
                raise ValueError(f"trial {i} on disk ({t.chosen} at y {t.goal_y_m:+.3f}) is not this "
                                 f"experiment's ({chosen} at y {y:+.3f})")
        else:
            t = Trial(index=i, goal_y_m=y, estimates=est, chosen=chosen, attempt=run(chosen, y, trial_seed(seed, i)))
            if on_trial is not None:
                on_trial(t)
        model.add(t.chosen, t.goal_y_m, t.attempt.success)
        out.append(t)
    return out


def model_of(trials: Sequence[Trial], radius_m: float | None = None) -> SuccessModel:
    """The success model after ``trials``."""
    m = SuccessModel(radius_m=radius_m)
    for t in trials:
        m.add(t.chosen, t.goal_y_m, t.attempt.success)
    return m
