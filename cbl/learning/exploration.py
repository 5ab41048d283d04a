"""How the learner picks the action it runs from B(s): greedy, random, or curiosity (chapter 8).

Each strategy registers itself under its name with the equation it implements. A strategy that
needs the model of k trials ago declares ``lookback_trials``; the learner then passes
P*_k, the P* of the experience from before the last k trials.

- ``greedy`` (Tables 6.1, 6.2 step 4, eq. 6.11): the action of D with the largest P*(a | s, c).
- ``optimistic``: greedy over P* of the optimistic estimates (:meth:`KnnEstimator.p_optimistic`),
  which carry the thesis's "untried looks good" prior from untried templates to untried regions
  of their parameters; D is re-drawn by the same P*. What was learned is still read with the
  thesis's estimate (``run_greedy``, ``greedy_action``).
- ``random`` (chapter 8's baseline): a uniform draw over all feasible instantiations g^{-1}(a'),
  not only D.
- ``curiosity`` (eq. 8.1): the action of D with the largest exploration value
  E_k(s, a) = P*(a | s, c) - P*_k(a | s, c), the rise of its estimate over the last k trials.

Ties are broken uniformly at random with the learner's generator (at the start every estimate is
the prior, and greedy selection is then a uniform choice from D).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import ClassVar, NamedTuple

import numpy as np

from cbl.learning.instantiation import Action, Instantiation, draw_uniform
from cbl.learning.pstar import PStar
from cbl.learning.state import UnderlyingState

EXPLORERS: dict[str, type["Explorer"]] = {}
# Two estimates closer than this are a tie.
TIE_TOLERANCE = 1e-12


def explorer(name: str, equation: str):
    """Register an :class:`Explorer` under ``name``, implementing ``equation``."""
    def register(cls):
        cls.name, cls.equation = name, equation
        EXPLORERS[name] = cls
        return cls
    return register


class Choice(NamedTuple):
    """What a strategy chooses from.

    Attributes:
        cls: the abstract action pi'(f(s)).
        state: the state s (:class:`cbl.learning.state.UnderlyingState`).
        samples: D for the class.
        templates: g^{-1}(a'), all the class's instantiations.
        pstar: P* of the current model.
        pstar_past: P*_k, the model k trials ago (for strategies with ``lookback_trials``).
    """

    cls: str
    state: UnderlyingState
    samples: Sequence[Action]
    templates: Sequence[Instantiation]
    pstar: PStar
    pstar_past: PStar | None = None


class Explorer(ABC):
    """A strategy for choosing the action to run."""

    name: ClassVar[str]
    equation: ClassVar[str]
    lookback_trials: int = 0
    # whether Choice.pstar (and D's re-draw) use the optimistic estimates
    optimistic: ClassVar[bool] = False

    @abstractmethod
    def choose(self, choice: Choice, rng: np.random.Generator) -> Action:
        """The action to run."""


def argmax_random_tie(actions: Sequence[Action], scores: Sequence[float], rng: np.random.Generator) -> Action:
    """The action with the largest score, ties broken uniformly at random."""
    s = np.asarray(scores, float)
    top = np.flatnonzero(s >= s.max() - TIE_TOLERANCE)
    return actions[int(top[int(rng.integers(len(top)))])]


@explorer("greedy", "eq. 6.11")
class Greedy(Explorer):
    """pi*(s, c) = argmax over D of P*(a | s, c)."""

    def choose(self, choice: Choice, rng: np.random.Generator) -> Action:
        return argmax_random_tie(choice.samples, choice.pstar.values(choice.state, choice.samples), rng)


@explorer("optimistic", "eq. 6.11 over optimistic estimates")
class Optimistic(Greedy):
    """pi*(s, c) = argmax over D of P*(a | s, c), P* of the optimistic estimates."""

    optimistic = True


@explorer("random", "chapter 8, random exploration")
class Random(Explorer):
    """A uniform draw over every feasible instantiation of the class."""

    def choose(self, choice: Choice, rng: np.random.Generator) -> Action:
        return draw_uniform(choice.cls, choice.templates, rng)


@explorer("curiosity", "eq. 8.1")
class Curiosity(Explorer):
    """argmax over D of E_k(s, a) = P*(a | s, c) - P*_k(a | s, c).

    Args:
        k: trials of look-back.
    """

    def __init__(self, k: int = 3):
        if k < 1:
            raise ValueError("curiosity needs a look-back of at least one trial")
        self.lookback_trials = k

    def choose(self, choice: Choice, rng: np.random.Generator) -> Action:
        past = choice.pstar_past
        scores = np.subtract(choice.pstar.values(choice.state, choice.samples), past.values(choice.state, choice.samples))
        return argmax_random_tie(choice.samples, scores, rng)


def make_explorer(name: str, curiosity_k: int = 3) -> Explorer:
    """The strategy registered as ``name``."""
    if name not in EXPLORERS:
        raise ValueError(f"no exploration strategy {name!r}; there are {', '.join(sorted(EXPLORERS))}")
    return Curiosity(curiosity_k) if name == "curiosity" else EXPLORERS[name]()
