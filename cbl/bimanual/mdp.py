"""The bimanual manipulation MDP of thesis section 5.5.2 as a Gymnasium environment.

States are Table 5.6's bit vectors (:mod:`cbl.bimanual.state`); actions are the controllers of
Table 5.5 run in the null space of one of the three force-closure controllers (controllers 5, 1
and 2), and controller 5 on its own (the hold), each a checked program in
``programs/bimanual_actions/``. For the rotation gait the two
macro actions of section 5.5.3 replace their constituents, which are not actions of their own.

An action whose superior's grasp does not hold in the current state (no hold to run under) is
masked: ``info["action_mask"]`` has a 0 for it. Taken anyway, it ends at once as a failed
transition: the state does not change, no reward, nothing is simulated, and the step counts
toward the trial's 15. A physics fault (the simulator's watchdog) ends the trial truncated with
``info["physics_fault"]`` set; it is recorded but never enters the experience the learners see
(:class:`Experience` drops it).

Reward (section 5.5.3): 1 for a transition into the start state 10000001111 whose net rotation
of the ball since the last time the start state was entered is positive about the axis
perpendicular to Dexter's frontal plane (world x), by at least ``min_rotation_deg``; else 0. The
rotation is measured as the thesis measured it, from the displacement of the contacts of the
hands an action holds the ball with (:mod:`cbl.bimanual.contact_rotation`; ``info["rotation_deg"]``,
None once an action since that entry had no measurement), and reported beside the ball's true
pose (``info["true_rotation_deg"]``). A backend that measures no contacts (the transition model)
reports its own rotation as the measurement.

Two backends run the actions: :class:`SimBackend` on the simulated Dexter through the checked
programs, and :class:`ModelBackend`, a transition model learned from executions (counts of
observed transitions with their rotations), which the learners' planning and the breadth-first
search use.
"""

from __future__ import annotations

import json
import math
from abc import ABC, abstractmethod
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cbl import CHECKOUT
from cbl.bimanual.state import NAMES, START, holding_of
from cbl.compiler.bind import load_template
from cbl.compiler.format import fmt
from cbl.fileio import write_atomic
from cbl.robot import names

ROOT = CHECKOUT
ACTION_DIR = ROOT / "programs" / "bimanual_actions"
MAX_STEPS = 15  # controllers per trial (section 5.5.3)


@dataclass(frozen=True)
class Action:
    """One action: its program in ``programs/bimanual_actions/`` and the Table 5.6 bit of the
    force-closure controller it runs under (controller 5: held; 1: grasp_lg; 2: grasp_rg), or
    None for the force-closure controller run on its own, which needs the bits ``requires``."""

    name: str
    superior: str | None
    slides: tuple[str, ...] = ()  # hands the action moves over the ball (no rotation measurement)
    requires: tuple[str, ...] = ()

    @property
    def needs(self) -> tuple[str, ...]:
        """The bits that must be set for the action to run (its mask)."""
        return (self.superior,) if self.superior is not None else self.requires

    @property
    def held(self) -> tuple[str, ...]:
        """The hands the action holds the ball with: their contacts turn with it."""
        return tuple(side for side in names.SIDES if side not in self.slides)

    @property
    def path(self) -> Path:
        """The checked program that runs this action."""
        return ACTION_DIR / f"{self.name}.cbl"

    @property
    def text(self) -> str:
        """The action's controllers as its program writes them (a macro action's joined by
        ``;``), printed from the checked program."""
        return " ; ".join(fmt(step.source.controller) for step in load_template(self.path).steps)


ACTIONS: tuple[Action, ...] = (
    Action("slide_right", "held", ("right",)),
    Action("slide_left", "held", ("left",)),
    Action("rotate_right_on_left", "grasp_lg"),
    Action("rotate_left_on_right", "grasp_rg"),
    Action("rotate_left_on_hold", "held"),
    Action("rotate_right_on_hold", "held"),
    Action("grasp_left_macro", "grasp_rg", ("left",)),
    Action("grasp_right_macro", "grasp_lg", ("right",)),
    # the slides under the other hand's grasp against gravity: on the simulator the slide under
    # pi_gf moves the ball with both hands instead (experiments/bimanual/README.md)
    Action("slide_right_on_left", "grasp_lg", ("right",)),
    Action("slide_left_on_right", "grasp_rg", ("left",)),
    # controller 5 alone, from both hands on the ball: the hold the rotation grasps under pi_gf
    # need after a slide under controller 1 or 2, which leaves no HOLD bit
    Action("hold", None, requires=("contact_left", "contact_right")),
)
ACTION_INDEX = {a.name: i for i, a in enumerate(ACTIONS)}  # an action's number by its name
# Table 5.7: the learned gait, four actions per rotation.
TABLE_5_7 = ("slide_right", "rotate_right_on_left", "grasp_left_macro", "rotate_left_on_hold")


def action_mask(bits: str) -> np.ndarray:
    """1 for each action whose superior's bit (or, run on its own, whose required bits) is set
    in ``bits``.

    >>> action_mask(START).tolist()
    [1, 1, 1, 0, 1, 1, 0, 1, 1, 0, 1]
    """
    held = holding_of(bits)
    return np.array([1 if all(b in held for b in a.needs) else 0 for a in ACTIONS], dtype=np.int8)


def rotation_text(info: dict) -> str:
    """``info``'s rotations for a progress line: the contacts' measurement and the true pose's."""
    measured = "not measured" if info["rotation_deg"] is None else f"{info['rotation_deg']:+.1f} deg"
    return f"{measured} (true {info['true_rotation_deg']:+.1f} deg)"


def observation(bits: str) -> np.ndarray:
    """The observation: Table 5.6's bits, CONTACT LEFT first (index 0)."""
    return np.array([int(b) for b in reversed(bits)], dtype=np.int8)


def rotation_about_x_deg(r_from: np.ndarray, r_to: np.ndarray) -> float:
    """The x component [deg] of the rotation vector that takes orientation ``r_from`` to ``r_to``
    (both 3x3, world frame): the net rotation about the axis perpendicular to the frontal plane.

    >>> c, s = math.cos(0.5), math.sin(0.5)
    >>> round(rotation_about_x_deg(np.eye(3), np.array([[1, 0, 0], [0, c, -s], [0, s, c]])), 3)
    28.648
    """
    r = np.asarray(r_to) @ np.asarray(r_from).T
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if angle < 1e-9:
        return 0.0
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2 * math.sin(angle))
    return float(math.degrees(angle * axis[0]))


@dataclass(frozen=True)
class Outcome:
    """What an action did: the new state, the ball's orientation after it (3x3), whether the
    simulation faulted, the action's step statuses, and the ball's rotation about x [deg] as the
    held hands' contacts measured it (None: not measured; :mod:`cbl.bimanual.contact_rotation`)."""

    state: str
    ball_rotation: np.ndarray
    physics_fault: bool = False
    statuses: tuple[str, ...] = ()
    contact_rotation_deg: float | None = None


class Backend(ABC):
    """What runs the actions: the simulated robot or a learned model."""

    @abstractmethod
    def reset(self, seed: int | None) -> Outcome:
        """Put the system in the start state; the outcome of getting there."""

    @abstractmethod
    def act(self, action: int) -> Outcome:
        """Run ``ACTIONS[action]`` from the current state."""


class Experience:
    """Observed transitions (state, action, next state, rotation [deg]), physics faults kept
    apart: they are recorded (``faults``) but never counted as transitions."""

    def __init__(self):
        self.counts: dict[tuple[str, int], Counter] = defaultdict(Counter)
        self.rotations: dict[tuple[str, int, str], list[float]] = defaultdict(list)
        self.faults: list[tuple[str, int]] = []

    def add(self, state: str, action: int, outcome: Outcome, rotation_deg: float | None) -> None:
        """Record one transition with its measured rotation (None: counted, no rotation kept),
        or one fault."""
        if outcome.physics_fault:
            self.faults.append((state, action))
            return
        self.counts[(state, action)][outcome.state] += 1
        if rotation_deg is not None:
            self.rotations[(state, action, outcome.state)].append(rotation_deg)

    def merge(self, other: "Experience") -> None:
        """Add ``other``'s transitions, rotations and faults after this one's."""
        for key, nexts in other.counts.items():
            self.counts[key].update(nexts)
        for key, rotations in other.rotations.items():
            self.rotations[key].extend(rotations)
        self.faults.extend(other.faults)

    def successors(self, state: str, action: int) -> Counter:
        """Next states seen after ``action`` from ``state``, with counts."""
        return self.counts.get((state, action), Counter())

    def to_json(self) -> dict:
        """A plain record (schema_version 1) of every transition and fault."""
        return {"schema_version": 1,
                "transitions": [{"state": s, "action": ACTIONS[a].name, "next": n, "count": c,
                                 "rotations_deg": self.rotations[(s, a, n)]}
                                for (s, a), nexts in sorted(self.counts.items()) for n, c in sorted(nexts.items())],
                "faults": [{"state": s, "action": ACTIONS[a].name} for s, a in self.faults]}

    @classmethod
    def from_json(cls, data: dict) -> "Experience":
        """Read :meth:`to_json`'s record back (raises ValueError on an unknown action or schema)."""
        if data.get("schema_version") != 1:
            raise ValueError("an experience file has schema_version 1")
        index = ACTION_INDEX
        exp = cls()
        for t in data["transitions"]:
            if t["action"] not in index:
                raise ValueError(f"unknown action {t['action']!r}; the actions are {', '.join(index)}")
            holding_of(t["state"]), holding_of(t["next"])
            key = (t["state"], index[t["action"]])
            exp.counts[key][t["next"]] += int(t["count"])
            exp.rotations[(t["state"], index[t["action"]], t["next"])].extend(float(r) for r in t["rotations_deg"])
        exp.faults = [(f["state"], index[f["action"]]) for f in data.get("faults", [])]
        return exp

    def save(self, path: Path) -> None:
        """Write atomically as JSON."""
        write_atomic(path, json.dumps(self.to_json(), indent=1) + "\n")


class ModelBackend(Backend):
    """A learned transition model: next states drawn in proportion to how often each was seen,
    the ball turned by the mean rotation seen on that transition. A state-action pair never
    seen leaves the state as it is (an unknown transition fails)."""

    def __init__(self, experience: Experience, seed: int = 0):
        self.experience = experience
        self.rng = np.random.default_rng(seed)
        self.state = START
        self.angle_deg = 0.0

    def reset(self, seed: int | None) -> Outcome:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.state, self.angle_deg = START, 0.0
        return Outcome(START, np.eye(3))

    def act(self, action: int) -> Outcome:
        before = self.angle_deg
        nexts = self.experience.successors(self.state, action)
        if nexts:
            states = sorted(nexts)
            p = np.array([nexts[s] for s in states], float)
            nxt = states[int(self.rng.choice(len(states), p=p / p.sum()))]
            seen = self.experience.rotations.get((self.state, action, nxt))
            self.angle_deg += float(np.mean(seen)) if seen else 0.0  # never measured: no turn
            self.state = nxt
        a = math.radians(self.angle_deg)
        rot = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
        return Outcome(self.state, rot, contact_rotation_deg=self.angle_deg - before)


class BimanualEnv(gym.Env):
    """The MDP as a ``gymnasium.Env``: ``Discrete(len(ACTIONS))`` actions,
    ``MultiBinary(11)`` observations (Table 5.6, CONTACT LEFT first); ``info`` carries the
    state string, ``action_mask``, ``rotation_deg`` (net rotation about world x since the last
    entry into the start state, as the contacts measured it; None if some action since had no
    measurement), ``true_rotation_deg`` (the same from the ball's true pose), ``masked`` and
    ``physics_fault``.

    Args:
        backend: a :class:`SimBackend` or :class:`ModelBackend`.
        min_rotation_deg: least net rotation that earns the reward.
        max_steps: controllers per trial before it is truncated.
    """

    metadata = {"render_modes": []}

    def __init__(self, backend: Backend, min_rotation_deg: float = 45.0, max_steps: int = MAX_STEPS):
        self.backend = backend
        self.min_rotation_deg = min_rotation_deg
        self.max_steps = max_steps
        self.action_space = spaces.Discrete(len(ACTIONS))
        self.observation_space = spaces.MultiBinary(len(NAMES))
        self.experience = Experience()
        self.state = START
        self._ref = np.eye(3)
        self._last = np.eye(3)
        self._net: float | None = 0.0  # measured rotation since the last entry into the start
        self._steps = 0

    def _info(self, masked: bool = False, fault: bool = False) -> dict:
        return {"state": self.state, "action_mask": action_mask(self.state), "rotation_deg": self._net,
                "true_rotation_deg": rotation_about_x_deg(self._ref, self._last), "masked": masked,
                "physics_fault": fault}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        out = self.backend.reset(seed)
        self.state, self._ref, self._last, self._steps = out.state, out.ball_rotation, out.ball_rotation, 0
        self._net = 0.0
        return observation(self.state), self._info()

    def step(self, action):
        action = int(action)
        self._steps += 1
        truncated = self._steps >= self.max_steps
        if not action_mask(self.state)[action]:
            return observation(self.state), 0.0, False, truncated, self._info(masked=True)
        before = self.state
        out = self.backend.act(action)
        measured = out.contact_rotation_deg
        self.experience.add(before, action, out, measured)
        if out.physics_fault:
            return observation(self.state), 0.0, False, True, self._info(fault=True)
        self.state, self._last = out.state, out.ball_rotation
        self._net = None if self._net is None or measured is None else self._net + measured
        info = self._info()
        reward, terminated = 0.0, False
        if self.state == START and before != START:
            if info["rotation_deg"] is not None and info["rotation_deg"] >= self.min_rotation_deg:
                reward, terminated = 1.0, True
            self._ref, self._net = self._last, 0.0  # counted from each entry into the start
        return observation(self.state), reward, terminated, truncated, info
