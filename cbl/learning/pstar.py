"""P*(a | s, c): the largest probability of a successful trajectory after taking a (eq. 6.14).

With T_s(s, a), the deterministic next state of a successful action (eq. 6.13),

    P*(a | s, c) = P(success | s, c, a) * max_{a' in B(T_s(s, a))} P*(a' | T_s(s, a), c)   (6.14)

where B(s) is the set of actions the policy allows in s (eq. 6.11; the sample D_{s,c} in the
sample-based variant of Table 6.2), and the max is 1 at an absorbing state (nothing more has to
succeed) and 0 where B is empty. The context c is fixed for a trial (section 6.4), so it is bound
into ``p_success``. Values are memoised: one :class:`PStar` serves one model of P(success); make a
new one when the model changes (in a chain schema that is once a trial). It is written over any
hashable state and action so that the same code serves schemas whose T_s depends on the action.
Where the model can estimate many (state, action) pairs at once (``p_many``, the k-NN estimator's
batch), the first value asked for has the tree below it estimated level by level, one batch per
level: every pair the recursion of eq. 6.14 would reach, no more.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from typing import Generic, TypeVar

S = TypeVar("S", bound=Hashable)
A = TypeVar("A", bound=Hashable)


class PStar(Generic[S, A]):
    """Memoised eq. 6.14.

    Args:
        p_success: P(success | s, c, a) for the trial's context c.
        choices: B(s), the actions allowed in s.
        successor: T_s(s, a) of eq. 6.13.
        absorbing: whether s is absorbing.
        p_many: P(success | s, c, a) for a sequence of (s, a) pairs at once, the same numbers as
            ``p_success`` (default: ``p_success`` for each).

    Example:
        >>> p = {"a1": 0.5, "a2": 0.8, "b1": 0.9, "b2": 0.4}
        >>> ps = PStar(lambda s, a: p[a], lambda s: {0: ["a1", "a2"], 1: ["b1", "b2"]}.get(s, []),
        ...            lambda s, a: s + 1, lambda s: s == 2)
        >>> ps.value(0, "a2"), ps.best(0)          # 0.8 * 0.9
        (0.7200000000000001, ('a2', 0.7200000000000001))
    """

    def __init__(self, p_success: Callable[[S, A], float], choices: Callable[[S], Sequence[A]],
                 successor: Callable[[S, A], S], absorbing: Callable[[S], bool],
                 p_many: Callable[[Sequence[tuple[S, A]]], Sequence[float]] | None = None):
        self._p_many = p_many if p_many is not None else (lambda pairs: [p_success(s, a) for s, a in pairs])
        self._choices = choices
        self._next = successor
        self._absorbing = absorbing
        self._p: dict[tuple[S, A], float] = {}       # P(success | s, c, a)
        self._after: dict[tuple[S, A], S] = {}       # T_s(s, a)
        self._values: dict[tuple[S, A], float] = {}
        self._best: dict[S, float] = {}
        self.evaluations = 0  # estimates of P(success): with the memo, one per (state, action)

    def _estimate(self, pairs: Sequence[tuple[S, A]]) -> None:
        """Estimate P(success) of ``pairs`` and of every pair below them in the tree, a level at a time."""
        while pairs:
            todo = [pair for pair in dict.fromkeys(pairs) if pair not in self._p]
            self.evaluations += len(todo)
            for pair, p in zip(todo, self._p_many(todo) if todo else ()):
                self._p[pair] = float(p)
                self._after[pair] = self._next(*pair)
            below = dict.fromkeys(self._after[pair] for pair in todo)
            pairs = [(s, a) for s in below if s not in self._best and not self._absorbing(s) for a in self._choices(s)]

    def value(self, state: S, action: A) -> float:
        """P*(a | s, c), eq. 6.14."""
        key = (state, action)
        if key not in self._values:
            if key not in self._p:
                self._estimate([key])
            self._values[key] = self._p[key] * self.value_of_state(self._after[key])
        return self._values[key]

    def values(self, state: S, actions: Sequence[A]) -> list[float]:
        """P*(a | s, c) for each of ``actions``, the tree below them estimated together."""
        if any((state, a) not in self._p for a in actions):
            self._estimate([(state, a) for a in actions])
        return [self.value(state, a) for a in actions]

    def value_of_state(self, state: S) -> float:
        """max_{a in B(s)} P*(a | s, c): 1 at an absorbing state, 0 where B(s) is empty."""
        if state not in self._best:
            if self._absorbing(state):
                self._best[state] = 1.0
            else:
                self._best[state] = max(self.values(state, self._choices(state)), default=0.0)
        return self._best[state]

    def best(self, state: S) -> tuple[A | None, float]:
        """pi*(s, c) of eq. 6.11 and its value: the first action of B(s) with the largest P*."""
        best_a, best_v = None, -1.0
        choices = self._choices(state)
        for a, v in zip(choices, self.values(state, choices)):
            if v > best_v:
                best_a, best_v = a, v
        return best_a, max(best_v, 0.0)
