"""``cbl bimanual``: the bimanual case study of thesis section 5.5.

``explore`` runs trials of random unmasked actions of the MDP on the simulated Dexter and writes
their transitions (``experience.json``) and one result per trial (``cbl graph --run DIR`` draws
them as Fig. 5.4); ``path`` prints the shortest controller sequence between two states by
breadth-first search (section 5.4) over Table 5.7's known transitions or a learned
``experience.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from cbl.bimanual.mdp import ACTIONS, Experience
from cbl.bimanual.search import known_model, shortest_sequence
from cbl.bimanual.state import START, holding_of
from cbl.errors import UsageError


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    e = sub.add_parser("explore", help="random trials of the MDP on the simulated Dexter")
    e.add_argument("--trials", type=int, default=3)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--max-steps", type=int, default=15, help="controllers per trial (section 5.5.3: 15)")
    e.add_argument("--out", default="runs/bimanual_explore", metavar="DIR")
    s = sub.add_parser("path", help="the shortest controller sequence between two states (BFS)")
    s.add_argument("--from", dest="start", default=START, metavar="BITS")
    s.add_argument("--to", dest="goal", default=START, metavar="BITS", help="default the start: the shortest cycle")
    s.add_argument("--experience", metavar="FILE", help="a learned model (experience.json); default Table 5.7's")


def run(args) -> int:
    if args.action == "explore":
        from cbl.bimanual.explore import explore  # pybullet only for this action

        if args.trials < 1 or args.max_steps < 1:
            raise UsageError("--trials and --max-steps are at least 1")
        env = explore(args.trials, Path(args.out), args.seed, args.max_steps, progress=print)
        n = sum(sum(c.values()) for c in env.experience.counts.values())
        print(f"{n} transitions, {len(env.experience.faults)} physics faults; wrote {args.out}/experience.json "
              f"and {args.trials} trial results (cbl graph --run {args.out} --out fig_5_4.png)")
        return 0
    try:
        holding_of(args.start), holding_of(args.goal)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    exp = known_model() if args.experience is None else _load(args.experience)
    path = shortest_sequence(exp, args.start, args.goal)
    if path is None:
        print(f"no sequence from {args.start} to {args.goal} in the model")
        return 1
    print(f"{len(path)} action(s) from {args.start}:")
    text = {a.name: a.text for a in ACTIONS}
    for i, (name, state) in enumerate(path, 1):
        print(f"  {i}. {name}: {text[name]}  -> {state}")
    return 0


def _load(path: str) -> Experience:
    try:
        return Experience.from_json(json.loads(Path(path).read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise UsageError(f"{path}: not a bimanual experience file ({exc})") from None
