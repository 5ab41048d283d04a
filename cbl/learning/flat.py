"""The flat learner of section 6.1: the search over controller sequences that schemas avoid.

Tabular SARSA(lambda) (:mod:`cbl.learning.tabular`) whose state is the controller state bits (the
abstract state the process reports) and whose actions are the same sampled instantiations of
every class as the schema learner's first D (drawn from the same seed), runnable in any order.
An episode ends at a grasp (an action of a graded class) or after ``max_actions`` actions; the
reward is the grasp's outcome as the schema learner scores it
(:func:`cbl.learning.outcome.action_outcome`: 0 for a grasp that did not converge), 0 for every
other action. Exploration is epsilon-greedy. A physics fault ends the episode with no backup, so the
fault's data never reach the table.

:meth:`FlatSarsaLearner.snapshot` is the learner after an episode (its table, its generator's
state, the episodes done); :meth:`FlatSarsaLearner.resume` goes on from one, with the same
episodes after it as a learner never stopped (each episode's start is seeded by the process from
the experiment and the episode, not from the learner's generator).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cbl.learning.instantiation import Action
from cbl.learning.outcome import action_outcome
from cbl.learning.process import Process
from cbl.learning.samples import SampleConfig, initial_samples
from cbl.learning.schema import AbstractSchema
from cbl.learning.tabular import QTable, Traces, epsilon_greedy, sarsa_lambda_backup


class FlatConfig(BaseModel):
    """The flat learner's settings (the step sizes of a tabular SARSA(lambda))."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 0
    experiment: int = 0
    epsilon: float = Field(0.1, ge=0.0, le=1.0)
    alpha: float = Field(0.3, gt=0.0, le=1.0)
    gamma: float = Field(1.0, ge=0.0, le=1.0)
    lam: float = Field(0.9, ge=0.0, le=1.0)
    initial_q: float = 0.0
    max_actions: int = Field(6, ge=1)
    samples: SampleConfig = SampleConfig()


class FlatSnapshot(BaseModel):
    """The flat learner between episodes, as stored with an experiment's records.

    Attributes:
        episodes: the episodes done.
        rng_state: ``numpy.random.Generator.bit_generator.state`` after the last of them.
        q: every backed-up Q(s, a) as (state bits, index of the action in the learner's sampled
            instantiations, value); the instantiations are drawn again from the seed.
    """

    model_config = ConfigDict(extra="forbid")

    episodes: int = Field(ge=0)
    rng_state: dict
    q: list[tuple[int, int, float]]


class FlatEpisode(NamedTuple):
    """One episode: the actions run, the bits after each, the grasp outcome (0 without a grasp)."""

    actions: tuple[Action, ...]
    states: tuple[int, ...]
    outcome: float
    fault: bool


class FlatSarsaLearner:
    """SARSA(lambda) over (state bits, instantiation) with no schema structure."""

    def __init__(self, schema: AbstractSchema, config: FlatConfig):
        self.schema = schema
        self.config = config
        self.rng = np.random.default_rng([config.seed, config.experiment])
        self.actions: tuple[Action, ...] = tuple(a for acts in initial_samples(schema, config.samples, self.rng).values()
                                                 for a in acts)
        self.q = QTable(config.initial_q)
        self.episodes: list[FlatEpisode] = []   # the episodes run by this object
        self.done = 0                          # every episode, those before a resume included

    @classmethod
    def resume(cls, schema: AbstractSchema, config: FlatConfig, snap: FlatSnapshot) -> FlatSarsaLearner:
        """The learner of ``snap``: its table and generator restored, ``snap.episodes`` done."""
        learner = cls(schema, config)
        index = dict(enumerate(learner.actions))
        for state, a, value in snap.q:
            if a not in index:
                raise ValueError(f"the snapshot's action {a} is not one of the {len(index)} sampled instantiations")
            learner.q[(state, index[a])] = value
        learner.rng.bit_generator.state = snap.rng_state
        learner.done = snap.episodes
        return learner

    def snapshot(self) -> FlatSnapshot:
        """What :meth:`resume` needs to go on from here."""
        index = {a: i for i, a in enumerate(self.actions)}
        q = sorted((int(s), index[a], float(v)) for (s, a), v in self.q.values.items())
        return FlatSnapshot(episodes=self.done, rng_state=self.rng.bit_generator.state, q=q)

    def run(self, process: Process, episodes: int) -> list[FlatEpisode]:
        """Run episodes until ``episodes`` are done; return those run by this object."""
        while self.done < episodes:
            self.run_episode(process)
        return self.episodes

    def run_episode(self, process: Process) -> FlatEpisode:
        cfg, schema = self.config, self.schema
        state = process.start(cfg.experiment, self.done).state
        traces = Traces()
        action = epsilon_greedy(self.q, state, self.actions, cfg.epsilon, self.rng)
        done, states, outcome, fault = [], [state], 0.0, False
        for step in range(cfg.max_actions):
            result = process.execute(action)
            done.append(action)
            states.append(result.state)
            if result.fault is not None:
                fault = True
                break
            graded = action.cls in schema.graded
            # the schema learner's rule (eq. 6.9): a grasp that did not converge (its bit unset) failed
            held = bool(result.state & (1 << schema.classes.index(action.cls)))
            reward = action_outcome(held, result.error, schema.graded[action.cls]) if graded else 0.0
            terminal = graded or step == cfg.max_actions - 1
            outcome = reward if graded else outcome
            nxt = None if terminal else epsilon_greedy(self.q, result.state, self.actions, cfg.epsilon, self.rng)
            sarsa_lambda_backup(self.q, traces, state, action, reward, result.state, nxt,
                                cfg.alpha, cfg.gamma, cfg.lam, terminal)
            if terminal:
                break
            state, action = result.state, nxt
        episode = FlatEpisode(tuple(done), tuple(states), outcome, fault)
        self.episodes.append(episode)
        self.done += 1
        return episode
