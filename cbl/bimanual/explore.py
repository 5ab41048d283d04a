"""Exploring the bimanual MDP: trials of uniformly random unmasked actions from the held start,
on the simulated Dexter or on a learned transition model, run through the parallel trial runner
(:mod:`cbl.experiments.runner`: ``--workers``, ``--ray``, ``--resume``).

Each trial is one work item with its own seed (the world's noise and the action draws), so a trial
is the same whichever worker runs it and whatever ran before. Its record holds its transitions
(as :class:`cbl.bimanual.mdp.Experience` writes them) and, on the simulator, one ``cbl run``-style
result of all its programs in order, whose state bits are Table 5.6's: ``DIR/trial_NNN/result.json``,
so that ``cbl graph --run DIR`` draws the explored MDP as the thesis's Fig. 5.4. The trials'
experience, merged in trial order, is ``DIR/experience.json``.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl.bimanual.mdp import ACTIONS, BimanualEnv, Experience, ModelBackend
from cbl.bimanual.sim_backend import SimBackend
from cbl.experiments.backend import Backend as TrialBackend
from cbl.experiments.runner import run_sweep
from cbl.experiments.work import Trials, WorkItem
from cbl.fileio import write_atomic
from cbl.runtime.result import RunResult


def join_results(parts: list[RunResult], name: str) -> RunResult:
    """One record of several programs run one after another (steps renumbered)."""
    steps = [st.model_copy(update={"index": i + 1}) for i, st in enumerate(s for p in parts for s in p.steps)]
    return parts[0].model_copy(update={"program": name, "steps": steps, "ok": all(p.ok for p in parts),
                                       "status": "completed" if all(p.ok for p in parts) else "failed",
                                       "state_bits": steps[-1].state_bits if steps else "",
                                       "simulated_s": sum(p.simulated_s for p in parts),
                                       "wall_s": sum(p.wall_s for p in parts)})


class ExploreParams(NamedTuple):
    trial: int  # 1-based
    max_steps: int


class ExploreTrial(BaseModel):
    """One exploration trial.

    Attributes:
        schema_version: this record's format.
        trial: its number, from 1.
        actions: the actions taken, by name, in order (masked ones are never drawn).
        states: the state after the start and after every action.
        rewarded, physics_fault: whether it ended in the reward or in a fault.
        experience: its transitions (:meth:`Experience.to_json`).
        result: on the simulator, its programs' steps as one run result; None on a model.
        wall_s: wall time [s].
    """

    model_config = ConfigDict(frozen=True)

    schema_version: int = 1
    trial: int
    actions: list[str]
    states: list[str]
    rewarded: bool
    physics_fault: bool
    experience: dict
    result: RunResult | None
    wall_s: float


@dataclass(frozen=True)
class ExploreTrials(Trials):
    """Random trials of the MDP on the simulator, or on the transition model of ``model`` (an
    ``experience.json``) when it is given."""

    kind = "bimanual-explore"
    result_type = ExploreTrial
    model: str | None = None

    def setup(self):
        if self.model is not None:
            return ModelBackend(Experience.from_json(json.loads(Path(self.model).read_text(encoding="utf-8"))))
        return SimBackend()

    def teardown(self, state) -> None:
        if isinstance(state, SimBackend):
            state.close()

    def run(self, item: WorkItem[ExploreParams], backend) -> ExploreTrial:
        t0 = time.perf_counter()
        env = BimanualEnv(backend, max_steps=item.params.max_steps)
        on_robot = isinstance(backend, SimBackend)
        first = len(backend.sessions) if on_robot else 0
        rng = np.random.default_rng(item.seed)
        _, info = env.reset(seed=item.seed)
        actions, states, rewarded, fault = [], [info["state"]], False, False
        done = False
        while not done:
            allowed = np.flatnonzero(info["action_mask"])
            if allowed.size == 0:
                break
            action = int(rng.choice(allowed))
            _, reward, terminated, truncated, info = env.step(action)
            actions.append(ACTIONS[action].name)
            states.append(info["state"])
            rewarded, fault = rewarded or reward > 0, fault or info["physics_fault"]
            done = terminated or truncated
        result = None
        if on_robot:
            result = join_results([backend.start_session.result] + [s.result for s in backend.sessions[first:]],
                                  f"trial {item.params.trial}")
            del backend.sessions[first:]  # a worker runs many trials: keep only this one's
        return ExploreTrial(trial=item.params.trial, actions=actions, states=states, rewarded=rewarded,
                            physics_fault=fault, experience=env.experience.to_json(), result=result,
                            wall_s=time.perf_counter() - t0)

    def describe(self, item, result: ExploreTrial) -> str:
        visited = [s for i, s in enumerate(result.states) if i == 0 or s != result.states[i - 1]]
        end = ", rewarded" if result.rewarded else ", physics fault" if result.physics_fault else ""
        return (f"trial {result.trial}: {len(result.actions)} actions through {' '.join(visited)}{end} "
                f"[{result.wall_s:.0f} s wall]")


def trial_seed(seed: int, trial: int) -> int:
    """The seed of trial ``trial`` (from 1) of a run seeded ``seed``."""
    return (seed * 1_000_003 + trial) % 2 ** 31


def merged_experience(trials: list[ExploreTrial]) -> Experience:
    """The trials' transitions together, in trial order."""
    exp = Experience()
    for t in trials:
        exp.merge(Experience.from_json(t.experience))
    return exp


class ExploreRun(NamedTuple):
    """An exploration's trials in order and their merged transitions."""

    trials: list[ExploreTrial]
    experience: Experience


def explore(trials: int, out: Path, seed: int = 0, max_steps: int = 15, *, model: Path | None = None,
            backend: TrialBackend | None = None, resume: bool = False, progress=None) -> ExploreRun:
    """Run ``trials`` trials of uniformly random unmasked actions (at most ``max_steps`` each) on
    the simulator, or on the transition model in ``model``; writes ``out/trials/`` (the
    runner's records), ``out/trial_NNN/result.json`` (simulator only) and ``out/experience.json``."""
    items = [WorkItem(f"{t:03d}", trial_seed(seed, t), ExploreParams(t, max_steps)) for t in range(1, trials + 1)]
    parameters = {"trials": trials, "seed": seed, "max_steps": max_steps,
                  "model": None if model is None else str(model)}
    done = run_sweep(ExploreTrials(None if model is None else str(Path(model).resolve())), items,
                     backend=backend, out=out, parameters=parameters, resume=resume, progress=progress)
    for t in done:
        if t.result is not None:
            folder = out / f"trial_{t.trial:03d}"
            folder.mkdir(exist_ok=True)
            write_atomic(folder / "result.json", t.result.model_dump_json(indent=1))
    exp = merged_experience(done)
    exp.save(out / "experience.json")
    return ExploreRun(done, exp)
