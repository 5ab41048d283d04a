"""Learning the rotation gait (section 5.5.3): Dyna-Q with SARSA(lambda) backups, and the two
baselines the issue asks for, SARSA(lambda) without a model and one-step Q-learning.

Tabular over the MDP's state strings. Every real transition updates Q by a SARSA(lambda) backup
with accumulating eligibility traces (Sutton and Barto, section 7.5) and, for Dyna, the learned
model (counts of next states and the mean reward of each observed (s, a, s')); then
``planning_steps`` simulated transitions from that model, drawn at observed (s, a) pairs, are
backed up one step each (Sutton and Barto's Dyna-Q, section 9.2, with the SARSA target: the
greedy policy's value at the sampled next state). Actions are chosen epsilon-greedily among the
unmasked ones; masked actions are never chosen.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass, field

import numpy as np

from cbl.bimanual.mdp import ACTIONS, TABLE_5_7, BimanualEnv, action_mask

ALGORITHMS = ("dyna", "sarsa", "q")


@dataclass
class Learner:
    """A tabular learner over the bimanual MDP.

    Attributes:
        algorithm: ``dyna`` (Dyna-Q with SARSA(lambda) backups), ``sarsa`` (SARSA(lambda), no
            model) or ``q`` (one-step Q-learning, no model).
        alpha, gamma, lam, epsilon: step size, discount, trace decay, exploration rate.
        planning_steps: simulated backups per real step (Dyna only).
    """

    algorithm: str = "dyna"
    alpha: float = 0.5
    gamma: float = 0.9
    lam: float = 0.8
    epsilon: float = 0.1
    planning_steps: int = 20
    seed: int = 0
    q: dict = field(default_factory=lambda: defaultdict(lambda: np.zeros(len(ACTIONS))))
    model: dict = field(default_factory=lambda: defaultdict(Counter))
    rewards: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm is one of {', '.join(ALGORITHMS)}, not {self.algorithm!r}")
        self.rng = np.random.default_rng(self.seed)

    def greedy(self, state: str) -> int:
        """The unmasked action of highest Q (ties: the first)."""
        mask = action_mask(state)
        values = np.where(mask == 1, self.q[state], -np.inf)
        return int(np.argmax(values))

    def choose(self, state: str) -> int:
        """Epsilon-greedy among the unmasked actions."""
        allowed = np.flatnonzero(action_mask(state))
        if self.rng.random() < self.epsilon:
            return int(self.rng.choice(allowed))
        values = self.q[state][allowed]
        best = allowed[values == values.max()]
        return int(self.rng.choice(best))

    def _value(self, state: str, terminal: bool) -> float:
        return 0.0 if terminal else float(self.q[state][self.greedy(state)])

    def trial(self, env: BimanualEnv) -> list[tuple[str, int, float]]:
        """One learning trial from ``env.reset()``; returns (state, action, reward) per step."""
        obs, info = env.reset(seed=int(self.rng.integers(2 ** 31)))
        state = info["state"]
        action = self.choose(state)
        traces: dict = defaultdict(lambda: np.zeros(len(ACTIONS)))
        history = []
        while True:
            _, reward, terminated, truncated, info = env.step(action)
            nxt = info["state"]
            history.append((state, action, reward))
            if info["physics_fault"]:
                break  # kept out of experience (mdp module docstring)
            self._learn_model(state, action, nxt, reward, terminated)
            next_action = self.choose(nxt)
            if self.algorithm == "q":
                target = reward + self.gamma * self._value(nxt, terminated)
                self.q[state][action] += self.alpha * (target - self.q[state][action])
            else:  # SARSA(lambda), accumulating traces
                future = 0.0 if terminated else float(self.q[nxt][next_action])
                delta = reward + self.gamma * future - self.q[state][action]
                traces[state][action] += 1.0
                for s, e in traces.items():
                    self.q[s] += self.alpha * delta * e
                    e *= self.gamma * self.lam
            if self.algorithm == "dyna":
                self._plan()
            if terminated or truncated:
                break
            state, action = nxt, next_action
        return history

    def _learn_model(self, s: str, a: int, n: str, r: float, terminal: bool) -> None:
        self.model[(s, a)][(n, terminal)] += 1
        key = (s, a, n, terminal)
        count = self.model[(s, a)][(n, terminal)]
        self.rewards[key] = self.rewards.get(key, 0.0) + (r - self.rewards.get(key, 0.0)) / count

    def _plan(self) -> None:
        keys = list(self.model)
        for _ in range(self.planning_steps):
            s, a = keys[int(self.rng.integers(len(keys)))]
            nexts = self.model[(s, a)]
            outcomes = list(nexts)
            p = np.array([nexts[o] for o in outcomes], float)
            n, terminal = outcomes[int(self.rng.choice(len(outcomes), p=p / p.sum()))]
            target = self.rewards[(s, a, n, terminal)] + self.gamma * self._value(n, terminal)
            self.q[s][a] += self.alpha * (target - self.q[s][a])


def greedy_rollout(learner: Learner, env: BimanualEnv) -> tuple[list[str], bool]:
    """Run the greedy policy (no exploration, no learning) for one trial: the action names and
    whether it earned the reward."""
    _, info = env.reset(seed=0)
    names, rewarded = [], False
    while True:
        a = learner.greedy(info["state"])
        _, reward, terminated, truncated, info = env.step(a)
        names.append(ACTIONS[a].name)
        rewarded = rewarded or reward > 0
        if terminated or truncated or info["physics_fault"]:
            return names, rewarded


def is_shortest_gait(names: list[str], rewarded: bool) -> bool:
    """Whether a greedy trial is the four-action rotation of Table 5.7."""
    return rewarded and len(names) == len(TABLE_5_7)


def policy_table(learner: Learner, env: BimanualEnv) -> list[tuple[str, str]]:
    """The greedy policy followed from the start, as Table 5.7: (state, action) per step."""
    _, info = env.reset(seed=0)
    rows = []
    while True:
        a = learner.greedy(info["state"])
        rows.append((info["state"], ACTIONS[a].name))
        _, _, terminated, truncated, info = env.step(a)
        if terminated or truncated or info["physics_fault"]:
            return rows
