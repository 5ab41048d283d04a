"""Breadth-first search for the shortest controller sequence between two states of the
bimanual MDP (section 5.4), over a known or learned transition model. (The thesis's Fig. 5.4 of
observed transitions is ``cbl graph --run`` over :mod:`cbl.bimanual.explore`'s trial results.)"""

from __future__ import annotations

from collections import deque

import numpy as np

from cbl.bimanual.mdp import ACTION_INDEX, ACTIONS, TABLE_5_7, Experience, Outcome
from cbl.bimanual.state import START, holding_of

# Table 5.7's states, read: the first is printed with ten bits (1000001111); the eleven-bit start
# state of the text, 10000001111, is meant.
TABLE_5_7_STATES = (START, "00001001011", "00000010011", "10000010111")


def known_model() -> Experience:
    """The transitions of Table 5.7 as a known model, each seen once; the cycle's rotation is the
    thesis's "approximately 90 degrees", put on the transition that closes it."""
    exp = Experience()
    index = ACTION_INDEX
    states = TABLE_5_7_STATES + (START,)
    for k, name in enumerate(TABLE_5_7):
        exp.add(states[k], index[name], Outcome(states[k + 1], np.eye(3)), 90.0 if k == len(TABLE_5_7) - 1 else 0.0)
    return exp


def likeliest(exp: Experience, state: str, action: int) -> str | None:
    """The next state seen most often after ``action`` from ``state`` (ties: the smaller bits)."""
    nexts = exp.successors(state, action)
    return min(nexts, key=lambda s: (-nexts[s], s)) if nexts else None


def shortest_sequence(exp: Experience, start: str, goal: str) -> list[tuple[str, str]] | None:
    """The fewest actions from ``start`` to ``goal`` if each takes its likeliest transition:
    a list of (action name, state reached), [] when start is goal, None when unreachable. With
    ``goal == start`` it is the shortest cycle back (the rotation gait).

    >>> [a for a, _ in shortest_sequence(known_model(), START, START)] == list(TABLE_5_7)
    True
    """
    holding_of(start), holding_of(goal)
    frontier = deque([start])
    came: dict[str, tuple[str, int] | None] = {}
    cycle = goal == start
    if not cycle:
        came[start] = None
    while frontier:
        s = frontier.popleft()
        for a in range(len(ACTIONS)):
            n = likeliest(exp, s, a)
            if n is None:
                continue
            if cycle and n == goal:
                path = [(ACTIONS[a].name, n)]
                while s != start:
                    prev, pa = came[s]
                    path.append((ACTIONS[pa].name, s))
                    s = prev
                return path[::-1]
            if n not in came:
                came[n] = (s, a)
                if n == goal:
                    path = []
                    while came[n] is not None:
                        prev, pa = came[n]
                        path.append((ACTIONS[pa].name, n))
                        n = prev
                    return path[::-1]
                frontier.append(n)
    return [] if start == goal and not cycle else None
