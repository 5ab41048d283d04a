"""``cbl bimanual``: the bimanual case study of thesis section 5.5.

``run`` runs one bimanual program and prints Table 5.6's eleven bits and the ball's position after
every step; ``explore`` runs trials of random unmasked actions of the MDP on the simulated Dexter
(or on a learned ``experience.json``) through the trial runner and writes their transitions
(``experience.json``) and one result per trial (``cbl graph --run DIR`` draws them as Fig. 5.4);
``path`` prints the shortest controller sequence between two states by breadth-first search
(section 5.4) over Table 5.7's known transitions or a learned ``experience.json``; ``gait`` runs
the rotation-gait learning experiment (section 5.5.3) on such a transition model, for Dyna-Q with
SARSA(lambda) backups and the model-free baselines, and writes ``gait.json`` and Fig. 5.6;
``execute`` runs Table 5.7's gait (or ``--actions``) on the simulated Dexter for some cycles and
prints each step's state and the ball's rotation.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cbl.bimanual.explore import explore
from cbl.bimanual.gait import plot_curves, run_experiment, summarise, to_json
from cbl.bimanual.mdp import ACTION_INDEX, ACTIONS, TABLE_5_7, BimanualEnv, Experience, rotation_text
from cbl.bimanual.session import SETTINGS, run_session
from cbl.bimanual.sim_backend import SimBackend
from cbl.bimanual.search import known_model, shortest_sequence
from cbl.bimanual.state import BITS, START, holding_of
from cbl.cli.common import print_diagnostics, read_text
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.compiler.api import check_source
from cbl.errors import UsageError
from cbl.experiments.progress import progress_for
from cbl.fileio import write_atomic


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    r = sub.add_parser("run", help="run a bimanual program, printing Table 5.6's state after every step")
    r.add_argument("program", metavar="PROGRAM")
    r.add_argument("--settings", metavar="FILE", help="default programs/bimanual.settings.json")
    r.add_argument("--seed", type=int, default=0)
    e = sub.add_parser("explore", help="random trials of the MDP on the simulated Dexter")
    e.add_argument("--trials", type=int, default=3)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--max-steps", type=int, default=15, help="controllers per trial (section 5.5.3: 15)")
    e.add_argument("--out", default="runs/bimanual_explore", metavar="DIR")
    e.add_argument("--experience", metavar="FILE",
                   help="explore this learned transition model (experience.json) instead of the simulator")
    add_sweep_arguments(e)
    s = sub.add_parser("path", help="the shortest controller sequence between two states (BFS)")
    s.add_argument("--from", dest="start", default=START, metavar="BITS")
    s.add_argument("--to", dest="goal", default=START, metavar="BITS", help="default the start: the shortest cycle")
    s.add_argument("--experience", metavar="FILE", help="a learned model (experience.json); default Table 5.7's")
    g = sub.add_parser("gait", help="learn the rotation gait on a transition model (Fig. 5.6, Table 5.7)")
    g.add_argument("--experience", metavar="FILE", help="the world's transitions (experience.json); default Table 5.7's")
    g.add_argument("--experiments", type=int, default=18)
    g.add_argument("--trials", type=int, default=40)
    g.add_argument("--planning-steps", type=int, default=20, help="simulated backups per real step (Dyna)")
    g.add_argument("--algorithms", nargs="+", default=["dyna", "sarsa", "q"], choices=["dyna", "sarsa", "q"])
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--out", default="runs/bimanual_gait", metavar="DIR")
    x = sub.add_parser("execute", help="run Table 5.7's gait (or another) on the simulated Dexter")
    x.add_argument("--cycles", type=int, default=4)
    x.add_argument("--seed", type=int, default=0)
    x.add_argument("--actions", default=",".join(TABLE_5_7), metavar="NAME,...",
                   help="the gait, the MDP's action names in order (default: Table 5.7's)")


def run(args) -> int:
    if args.action == "explore":

        if args.trials < 1 or args.max_steps < 1:
            raise UsageError("--trials and --max-steps are at least 1")
        model = None if args.experience is None else Path(args.experience)
        if model is not None:
            _load(args.experience)  # a located error before any trial runs
        done, exp = explore(args.trials, Path(args.out), args.seed, args.max_steps, model=model,
                            backend=sweep_backend(args), resume=args.resume, progress=progress_for(sys.stderr))
        n = sum(sum(c.values()) for c in exp.counts.values())
        rewarded = sum(t.rewarded for t in done)
        drawn = f" and {args.trials} trial results (cbl graph --run {args.out} --out fig_5_4.png)" if model is None else ""
        print(f"{n} transitions, {len(exp.faults)} physics faults, {rewarded} of {args.trials} trials rewarded; "
              f"wrote {args.out}/experience.json{drawn}")
        return 0
    if args.action == "run":
        return _run(args)
    if args.action == "gait":
        return _gait(args)
    if args.action == "execute":
        return _execute(args)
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


def _gait(args) -> int:

    if min(args.experiments, args.trials) < 1 or args.planning_steps < 0:
        raise UsageError("--experiments and --trials are at least 1, --planning-steps at least 0")
    world = known_model() if args.experience is None else _load(args.experience)
    runs = {a: [run_experiment(world, a, args.trials, args.seed + e, args.planning_steps)
                for e in range(args.experiments)] for a in args.algorithms}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "gait.json", to_json(runs))
    write_atomic(out / "fig_5_6.png", plot_curves(runs))
    world_name = "Table 5.7's known transitions" if args.experience is None else args.experience
    print(f"world: {world_name}; {args.experiments} experiments x {args.trials} trials")
    for algorithm, r in runs.items():
        sm = summarise(r)
        curve = sm["controllers_per_rotation"]
        print(f"{algorithm}: controllers per rotation, trial 1 {curve[0]:.2f}, trial {min(20, len(curve))} "
              f"{curve[min(20, len(curve)) - 1]:.2f}, last {curve[-1]:.2f}; greedy shortest gait after trial 20 in "
              f"{sm['shortest_after_trial_20']} of {sm['experiments']}; median first trial "
              f"{sm['median_first_shortest'] if sm['median_first_shortest'] is not None else 'n/a (not all found it)'}")
    first = runs[args.algorithms[0]][0]
    print(f"learned policy ({args.algorithms[0]}, experiment 1), as Table 5.7:")
    text = {a.name: a.text for a in ACTIONS}
    for i, (state, name) in enumerate(first.policy, 1):
        print(f"  {i}  {state}  {text[name]}")
    print(f"wrote {out}/gait.json and {out}/fig_5_6.png")
    return 0


def _execute(args) -> int:

    if args.cycles < 1:
        raise UsageError("--cycles is at least 1")
    index = ACTION_INDEX
    gait = [n.strip() for n in args.actions.split(",") if n.strip()]
    unknown = [n for n in gait if n not in index]
    if unknown or not gait:
        raise UsageError(f"--actions: {'no action given' if not gait else 'unknown action ' + ', '.join(unknown)}; "
                         f"the actions are {', '.join(index)}")
    backend = SimBackend(seed=args.seed)
    env = BimanualEnv(backend, max_steps=len(gait) * args.cycles)
    try:
        _, info = env.reset(seed=args.seed)
        print(f"start {info['state']}")
        for cycle in range(1, args.cycles + 1):
            for name in gait:
                _, reward, terminated, truncated, info = env.step(index[name])
                status = "masked" if info["masked"] else ", ".join(backend.sessions[-1].steps[i].status
                                                                  for i in range(len(backend.sessions[-1].steps)))
                print(f"cycle {cycle}: {name} -> {info['state']} ({status}); rotation since the start state "
                      f"{rotation_text(info)}{'; rewarded' if reward else ''}")
                if info["masked"] or info["physics_fault"]:
                    print("the gait cannot go on: the next action's superior does not hold"
                          if info["masked"] else "physics fault")
                    return 1
    finally:
        backend.close()
    return 0


def _run(args) -> int:

    text = read_text(args.program)
    check = check_source(text, args.program)
    if not check.ok:
        print_diagnostics(check.diagnostics, {args.program: text})
        return 1
    session = run_session(args.program, settings_path=Path(args.settings) if args.settings else SETTINGS,
                          seed=args.seed)
    print(f"state bits, Table 5.6 (rightmost first): {', '.join(label for _, label in BITS)}")
    for st in session.steps:
        set_names = [name for name, b in zip((n for n, _ in BITS), reversed(st.state)) if b == "1"]
        print(f"step {st.index} {st.name or ''} {st.status}: {st.state} ({', '.join(set_names) or 'none'}); "
              f"ball at ({st.ball_m[0]:.3f}, {st.ball_m[1]:.3f}, {st.ball_m[2]:.3f}) m")
    return 0 if session.ok else 1
