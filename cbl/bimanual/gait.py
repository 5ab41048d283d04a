"""The rotation-gait experiment of section 5.5.3 on a transition model: ``experiments``
independent learners of ``trials`` trials each (at most 15 controllers, restarted at the start
state); after every trial the greedy policy is run once without exploration or learning.

Figures (Fig. 5.6): controllers per rotation by trial (a trial that earns no reward counts its
15), mean over experiments; the first trial after which the greedy policy runs the four-action
gait; and the learned policy followed from the start (Table 5.7).

The world here is a :class:`cbl.bimanual.mdp.ModelBackend` over an experience file (transitions
observed on the simulator) or over Table 5.7's known transitions; the learner does not see that
model, only its transitions.
"""

from __future__ import annotations

import io
import json
from dataclasses import asdict, dataclass

import numpy as np

from cbl.bimanual.learn import Learner, greedy_rollout, is_shortest_gait, policy_table
from cbl.bimanual.mdp import BimanualEnv, Experience, ModelBackend


@dataclass
class GaitRun:
    """One experiment: per trial, the controllers the learning trial used and whether it was
    rewarded, and whether the greedy policy after it ran the shortest gait."""

    algorithm: str
    seed: int
    controllers: list[int]
    rewarded: list[bool]
    greedy_shortest: list[bool]
    policy: list[tuple[str, str]]

    def first_shortest(self) -> int | None:
        """The first trial (1-based) after which the greedy policy runs the shortest gait."""
        return next((i + 1 for i, ok in enumerate(self.greedy_shortest) if ok), None)


def run_experiment(world: Experience, algorithm: str, trials: int, seed: int,
                   planning_steps: int = 20, max_steps: int = 15) -> GaitRun:
    """One learner of ``algorithm`` over ``trials`` trials in a world drawn from ``world``."""
    env = BimanualEnv(ModelBackend(world, seed=seed), max_steps=max_steps)
    probe = BimanualEnv(ModelBackend(world, seed=seed + 1), max_steps=max_steps)
    learner = Learner(algorithm, planning_steps=planning_steps if algorithm == "dyna" else 0, seed=seed)
    controllers, rewarded, shortest = [], [], []
    for _ in range(trials):
        history = learner.trial(env)
        won = any(r > 0 for _, _, r in history)
        controllers.append(len(history) if won else max_steps)
        rewarded.append(won)
        shortest.append(is_shortest_gait(*greedy_rollout(learner, probe)))
    return GaitRun(algorithm, seed, controllers, rewarded, shortest, policy_table(learner, probe))


def summarise(runs: list[GaitRun]) -> dict:
    """Mean controllers per rotation by trial, how many experiments ran the shortest gait
    greedily after trial 20 (or the last), and the median first trial of it."""
    curve = np.mean([r.controllers for r in runs], axis=0).round(3).tolist()
    probe = min(20, len(runs[0].greedy_shortest)) - 1
    firsts = [r.first_shortest() for r in runs]
    found = [f for f in firsts if f is not None]
    return {"algorithm": runs[0].algorithm, "experiments": len(runs), "trials": len(runs[0].controllers),
            "controllers_per_rotation": curve,
            "shortest_after_trial_20": sum(r.greedy_shortest[probe] for r in runs),
            "first_shortest": firsts,
            "median_first_shortest": float(np.median(found)) if len(found) == len(runs) else None}


def to_json(runs_by_algorithm: dict[str, list[GaitRun]]) -> str:
    """All runs and summaries as JSON (schema_version 1)."""
    return json.dumps({"schema_version": 1,
                       "summaries": {a: summarise(r) for a, r in runs_by_algorithm.items()},
                       "runs": {a: [asdict(x) for x in r] for a, r in runs_by_algorithm.items()}}, indent=1) + "\n"


def plot_curves(runs_by_algorithm: dict[str, list[GaitRun]]) -> bytes:
    """Fig. 5.6: mean controllers per rotation by trial, one line per algorithm (PNG bytes)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # imported where used (its import cost)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 4))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for algorithm, runs in runs_by_algorithm.items():
        curve = np.mean([r.controllers for r in runs], axis=0)
        ax.plot(np.arange(1, len(curve) + 1), curve, label=f"{algorithm} ({len(runs)} experiments)")
    ax.axhline(4, color="grey", linestyle=":", label="shortest gait (4)")
    ax.set_xlabel("trial")
    ax.set_ylabel("controllers per rotation")
    ax.legend()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    return buf.getvalue()
