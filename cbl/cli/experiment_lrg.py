"""``cbl experiment lrg-learning``: Experiment 7.3, learning localize-reach-grasp on the towel roll
(see :mod:`cbl.experiments.lrg_learning`). Progress on stderr; ``lrg_learning.json`` and the
figures (``fig_7_3.png``, ``fig_7_4.png``, ``sweep.png``) in ``--out``; ``--redraw`` draws them
again from the JSON.

:mod:`cbl.cli.experiment` adds it with ``add_parser(sub)`` and calls ``run(args)``.
"""

from __future__ import annotations

import argparse
import functools
import sys
from pathlib import Path

from cbl import CHECKOUT
from cbl.errors import UsageError
from cbl.experiments.lrg_learning import (LEARNING_MODES, RESULTS_FILE, acceptance, draw_figures, gather,
                                          learning_curve, records_table, run_learning, run_sweep, summary)
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.experiments.eccentricity_figures import draw_ecc, ecc_acceptance, mean_estimates, reach_estimates
from cbl.experiments.exploration_acceptance import Evaluation, evaluation_from_sweep, exploration_acceptance
from cbl.experiments.lrg_process import SimRunner
from cbl.experiments.presentation import parse_schedule
from cbl.experiments.presentation_figures import (cg_acceptance, draw_presentations, learner_grids, mean_grids,
                                                rerun_acceptance)
from cbl.learning.from_cbl import SchemaSourceError, load_schema

# the checkout's, so that the command runs from any folder
SCHEMA_FILE = str(CHECKOUT / "schemas" / "localize_reach_grasp.cbl")
# The schema of each opposition: r1, r2, r3 (section 7.3) or r1 against r23.
SCHEMA_OF_CONTACTS = {3: "S_lrg", 2: "S_lrg2"}


def add_parser(sub) -> None:
    p = sub.add_parser("lrg-learning", help="learning localize-reach-grasp on the towel roll (section 7.3)")
    add_arguments(p)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--experiments", type=int, default=8, help="independent learners (default 8)")
    p.add_argument("--trials", type=int, default=26, help="trials per experiment (default 26)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/lrg_learning)")
    p.add_argument("--schema", default=SCHEMA_FILE, metavar="FILE", help="the file declaring S_lrg and S_lrg2 (default: the checkout's schemas/localize_reach_grasp.cbl)")
    p.add_argument("--contacts", type=int, default=3, choices=(2, 3),
                   help="three contacts r1, r2, r3 (S_lrg, section 7.3; default) or r1 against r23 (S_lrg2)")
    p.add_argument("--schema-name", metavar="NAME",
                   help="learn this schema of --schema instead of the one --contacts names, e.g. S_lrg23 "
                        "(two- or three-contact reaches and grasps, chapter 8)")
    p.add_argument("--present", default="towel_roll:standing", metavar="OBJECT[:POSE],...",
                   help="what trial t shows, entry t mod n, at the same jittered place: library objects "
                        "standing or lying (default towel_roll:standing; section 7.4.2: "
                        "butter_cracker_box:lying,butter_cracker_box:standing)")
    p.add_argument("--grade", default="initial", choices=("initial", "final"),
                   help="the grasp's moment residual the learner is graded by: where the close left the "
                        "contacts (default) or at the slide's end")
    p.add_argument("--random", action="store_true", help="also run the random-instantiation baseline")
    p.add_argument("--flat", action="store_true", help="also run the flat SARSA(lambda) learner")
    p.add_argument("--greedy", action="store_true",
                   help="also run the schema learner with greedy action selection (Tables 6.1, 6.2; chapter 8)")
    p.add_argument("--curiosity", action="store_true",
                   help="also run the schema learner with curiosity-based exploration (eq. 8.1)")
    p.add_argument("--curiosity-k", type=int, default=3, metavar="K",
                   help="curiosity's look-back: P* now against P* of the model K trials ago (default 3)")
    p.add_argument("--no-schema", action="store_true", help="skip the schema learner (baselines only)")
    p.add_argument("--sweep", action="store_true", help="the floor sweep instead: a theta x kappa grid, no learning")
    p.add_argument("--grid", type=int, nargs=2, default=(7, 5), metavar=("THETAS", "KAPPAS"))
    p.add_argument("--per-cell", type=int, default=3, help="sweep trials per cell (default 3)")
    p.add_argument("--at", type=float, nargs="+", action="append", metavar="VALUE",
                   help="sweep these reach parameters instead of a grid (repeatable): the reach's values in "
                        "order (THETA KAPPA, or KAPPA for the position-only pmaj3), re-runs of chosen "
                        "instantiations, --per-cell times each")
    p.add_argument("--reach", metavar="KEY",
                   help="the reach template a sweep runs (default the schema's first), e.g. pmaj3 of S_lrgecc")
    p.add_argument("--reruns", metavar="SWEEP_DIR", nargs="+", default=[],
                   help="judge the estimates of a run that showed several presentations against the re-runs "
                        "in these sweep folders (made with --sweep --at)")
    p.add_argument("--cells", type=int, nargs="+", metavar="K",
                   help="run only these sweep cells (numbered theta-major from 0; default all)")
    p.add_argument("--redraw", action="store_true", help="only draw the figures again from --out's JSON")
    p.add_argument("--table", action="store_true", help="also print every trial as a Markdown table row")
    p.add_argument("--against", metavar="SWEEP_DIR",
                   help="also judge the learners' trials against the best cell of this sweep's folder (section 7.3)")
    p.add_argument("--evaluate", action="append", default=[], metavar="GRASP=SWEEP_DIR",
                   help="a separate evaluation of one grasp's best instantiation for chapter 8's acceptance: "
                        "the best cell of a sweep of that grasp, e.g. close_slide2=experiments/lrg_learning/"
                        "sweep2_seed0 (repeat for each grasp)")
    add_sweep_arguments(p)


def _evaluation_folders(given: list[str]) -> list[tuple[str, Path]]:
    """``--evaluate GRASP=SWEEP_DIR`` values as (grasp, folder), checked before anything runs."""
    out = []
    for text in given:
        grasp, sep, folder = text.partition("=")
        if not sep or not grasp or not folder:
            raise UsageError(f"--evaluate {text}: expected GRASP=SWEEP_DIR")
        if not (Path(folder) / RESULTS_FILE).exists():
            raise UsageError(f"--evaluate {text}: no {RESULTS_FILE} in {folder}")
        out.append((grasp, Path(folder)))
    return out


def _evaluations(folders: list[tuple[str, Path]], results) -> dict[str, Evaluation]:
    """The separate evaluations, each of a grasp the run's records estimate."""
    keys = {k for r in results.records for k in r.estimates}
    out: dict[str, Evaluation] = {}
    for grasp, folder in folders:
        if grasp not in keys:
            raise UsageError(f"--evaluate {grasp}={folder}: the run estimates no grasp {grasp!r}"
                             + (f"; it has {', '.join(sorted(keys))}" if keys else " (it has no grasp estimates)"))
        ev = evaluation_from_sweep(grasp, gather(folder), str(folder))
        if ev is None:
            raise UsageError(f"--evaluate {grasp}={folder}: no sweep trial without a physics fault there")
        out[grasp] = ev
    return out


def _judge(per_learner: dict, mean, texts) -> None:
    """Print ``texts`` (a function of one learner's or the mean's estimates, giving lines) for the
    mean and, with several learners, for each: a mean over a learner that found the optimum and
    one that did not halves the first's estimate."""
    n = len(per_learner)
    judged = [(f"mean of {n} learner{'s' if n > 1 else ''}", mean)]
    if len(per_learner) > 1:
        judged += [(f"learner {e}", per_learner[e]) for e in sorted(per_learner)]
    for who, estimates in judged:
        if text := "\n".join(t for t in texts(estimates) if t):
            print(f"{who}:\n" + "\n".join(f"  {line}" for line in text.splitlines()))


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run(args) -> int:
    out = Path(args.out) if args.out else Path("runs") / "lrg_learning"
    evaluate = _evaluation_folders(args.evaluate)
    for folder in args.reruns:
        if not (Path(folder) / RESULTS_FILE).exists():
            raise UsageError(f"--reruns {folder}: no {RESULTS_FILE} there")
    if args.at and not args.sweep:
        raise UsageError("--at names sweep points: use it with --sweep")
    if args.reach and not args.sweep:
        raise UsageError("--reach names the reach a sweep runs: use it with --sweep")
    if args.redraw:
        if not (out / RESULTS_FILE).exists():
            raise UsageError(f"{out}: no {RESULTS_FILE} to draw from")
        results = gather(out)
    else:
        for name in ("experiments", "trials", "per_cell", "curiosity_k"):
            if getattr(args, name) < 1:
                raise UsageError(f"--{name.replace('_', '-')} must be at least 1, got {getattr(args, name)}")
        if args.cells and not all(0 <= c < args.grid[0] * args.grid[1] for c in args.cells):
            raise UsageError(f"--cells: a {args.grid[0]} x {args.grid[1]} grid has cells 0-{args.grid[0] * args.grid[1] - 1}")
        if min(args.grid) < 2:
            raise UsageError(f"--grid needs at least 2 values per parameter, got {args.grid[0]} {args.grid[1]}")
        try:
            schema = load_schema(args.schema, args.schema_name or SCHEMA_OF_CONTACTS[args.contacts])
        except SchemaSourceError as exc:
            raise UsageError(str(exc)) from None
        schedule = parse_schedule(args.present)
        runner = functools.partial(SimRunner, seed=args.seed, schedule=schedule)
        common = dict(seed=args.seed, contacts=args.contacts, grade=args.grade, resume=args.resume,
                      backend=sweep_backend(args), progress=_say, present=",".join(map(str, schedule)))
        learning = dict(schema_name=args.schema_name, curiosity_k=args.curiosity_k)
        if args.sweep:
            results = run_sweep(schema, runner, out, n_theta=args.grid[0], n_kappa=args.grid[1],
                                per_cell=args.per_cell, cells=args.cells, points=args.at, reach=args.reach,
                                **common)
        else:
            modes = ([] if args.no_schema else ["schema"]) + \
                [m for m in ("greedy", "curiosity", "random", "flat") if getattr(args, m)]
            if not modes:
                raise UsageError("--no-schema without --greedy, --curiosity, --random or --flat runs nothing")
            results = run_learning(schema, runner, out, experiments=args.experiments, trials=args.trials,
                                   modes=modes, **common, **learning)
    sweep = None
    if args.against:
        if not (Path(args.against) / RESULTS_FILE).exists():
            raise UsageError(f"--against {args.against}: no {RESULTS_FILE} there")
        sweep = gather(Path(args.against))
    files = draw_figures(results, out, sweep)
    print(summary(results))
    if args.table:
        print(records_table(results))
    if sweep is not None:
        for mode in LEARNING_MODES:
            if results.of(mode):
                print(acceptance(results, sweep, mode))
    if text := exploration_acceptance(results, _evaluations(evaluate, results)):
        print(text)
    reruns = [gather(Path(folder)) for folder in args.reruns]
    if per_learner := learner_grids(out, results):
        grids = mean_grids(per_learner)
        files.append(draw_presentations(grids, out, per_learner=per_learner))
        # section 7.4.2's acceptance and its re-runs, for a run that showed an object lying and standing
        _judge(per_learner, grids, lambda gs: [t, *(rerun_acceptance(gs, r) for r in reruns)]
               if (t := cg_acceptance(gs, results.contacts)) else [])
    if per_reach := reach_estimates(out, results):   # section 7.4.1: a round and an eccentric object
        means = mean_estimates(per_reach)
        files += draw_ecc(means, out)
        _judge(per_reach, means, lambda xs: [ecc_acceptance(xs, reruns)])
    if results.of("schema") and len(parse_schedule(results.present)) == 1:   # section 7.3's curve, one presentation
        print(learning_curve(results))
    print(f"results in {out / RESULTS_FILE}; figures {', '.join(str(f) for f in files) or 'none'}")
    return 0
