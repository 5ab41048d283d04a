"""Tabular action values and eligibility traces, shared by the flat learner and chapter 5's learners.

SARSA(lambda) (section 2.4.1, [78]) backs up

    delta = r + gamma Q(s', a') - Q(s, a),   e(s, a) <- 1,   Q <- Q + alpha delta e,   e <- gamma lambda e

over every traced pair (replacing traces); Q-learning backs up delta = r + gamma max_a' Q(s', a')
- Q(s, a) for the one pair. A terminal transition has no Q(s', .) term. Dyna-Q (section 5.5.3)
runs these same backups on transitions drawn from its learned model.
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence

import numpy as np

# Traces below this are dropped (they no longer change any value noticeably).
TRACE_FLOOR = 1e-6


class QTable:
    """Q(s, a) with a default value for pairs never backed up.

    Example:
        >>> q = QTable(0.0)
        >>> q[("s", "a")] = 0.5
        >>> q[("s", "a")], q[("s", "b")], q.max("s", ["a", "b"])
        (0.5, 0.0, 0.5)
    """

    def __init__(self, initial: float = 0.0):
        self.initial = initial
        self.values: dict[tuple[Hashable, Hashable], float] = {}

    def __getitem__(self, key: tuple[Hashable, Hashable]) -> float:
        return self.values.get(key, self.initial)

    def __setitem__(self, key: tuple[Hashable, Hashable], value: float) -> None:
        self.values[key] = value

    def max(self, state: Hashable, actions: Sequence[Hashable]) -> float:
        """max_a Q(s, a) over ``actions``."""
        return max(self[(state, a)] for a in actions)

    def greedy(self, state: Hashable, actions: Sequence[Hashable], rng: np.random.Generator) -> Hashable:
        """argmax_a Q(s, a), ties broken uniformly at random."""
        v = np.array([self[(state, a)] for a in actions])
        top = np.flatnonzero(v >= v.max() - 1e-12)
        return actions[int(top[int(rng.integers(len(top)))])]


def epsilon_greedy(q: QTable, state: Hashable, actions: Sequence[Hashable], epsilon: float,
                   rng: np.random.Generator) -> Hashable:
    """A uniform action with probability epsilon, else the greedy one."""
    if rng.random() < epsilon:
        return actions[int(rng.integers(len(actions)))]
    return q.greedy(state, actions, rng)


class Traces:
    """Replacing eligibility traces e(s, a)."""

    def __init__(self):
        self.e: dict[tuple[Hashable, Hashable], float] = {}

    def visit(self, state: Hashable, action: Hashable) -> None:
        """e(s, a) <- 1 (replacing traces)."""
        self.e[(state, action)] = 1.0

    def decay(self, factor: float) -> None:
        """e <- factor e, dropping traces under :data:`TRACE_FLOOR`."""
        self.e = {k: v * factor for k, v in self.e.items() if v * factor >= TRACE_FLOOR}

    def clear(self) -> None:
        self.e.clear()


def sarsa_lambda_backup(q: QTable, traces: Traces, state, action, reward: float, next_state, next_action,
                        alpha: float, gamma: float, lam: float, terminal: bool) -> float:
    """One SARSA(lambda) backup over every traced pair; returns delta."""
    target = reward if terminal else reward + gamma * q[(next_state, next_action)]
    delta = target - q[(state, action)]
    traces.visit(state, action)
    for key, e in traces.e.items():
        q[key] = q[key] + alpha * delta * e
    if terminal:
        traces.clear()
    else:
        traces.decay(gamma * lam)
    return delta


def q_learning_backup(q: QTable, state, action, reward: float, next_state, next_actions: Sequence[Hashable],
                      alpha: float, gamma: float, terminal: bool) -> float:
    """One Q-learning backup of (s, a); returns delta."""
    target = reward if terminal else reward + gamma * q.max(next_state, next_actions)
    delta = target - q[(state, action)]
    q[(state, action)] = q[(state, action)] + alpha * delta
    return delta
