"""Exploring the bimanual MDP on the simulated Dexter: trials of random unmasked actions from
the held start, recorded as transitions (:class:`cbl.bimanual.mdp.Experience`) and as one
``cbl run``-style result per trial, whose state bits are Table 5.6's, so that
``cbl graph --run DIR`` draws the explored MDP as the thesis's Fig. 5.4."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cbl.bimanual.mdp import ACTIONS, BimanualEnv, rotation_text
from cbl.bimanual.sim_backend import SimBackend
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


def explore(trials: int, out: Path, seed: int = 0, max_steps: int = 15, progress=None) -> BimanualEnv:
    """Run ``trials`` trials of uniformly random unmasked actions (at most ``max_steps`` each),
    writing ``out/trial_NNN.json`` and ``out/experience.json``; returns the environment (its
    ``experience`` holds the transitions)."""
    out.mkdir(parents=True, exist_ok=True)
    backend = SimBackend(seed=seed)
    env = BimanualEnv(backend, max_steps=max_steps)
    rng = np.random.default_rng(seed)
    try:
        for t in range(trials):
            first = len(backend.sessions)
            _, info = env.reset(seed=seed + t)
            parts = [backend.start_session.result]
            done = False
            while not done:
                allowed = np.flatnonzero(info["action_mask"])
                if allowed.size == 0:
                    break
                action = int(rng.choice(allowed))
                _, reward, terminated, truncated, info = env.step(action)
                done = terminated or truncated
                if progress:
                    progress(f"trial {t + 1}: {ACTIONS[action].name} -> {info['state']}"
                             f" (rotation {rotation_text(info)}{', reward' if reward else ''}"
                             f"{', physics fault' if info['physics_fault'] else ''})")
            parts += [s.result for s in backend.sessions[first:]]
            write_atomic(out / f"trial_{t + 1:03d}.json", join_results(parts, f"trial {t + 1}").model_dump_json(indent=1))
        env.experience.save(out / "experience.json")
    finally:
        backend.close()
    return env
