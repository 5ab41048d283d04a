"""``cbl experiment generalize``: section 7.5's generalization to new objects.

* ``--plan`` fixes the object lists before anything is trained
  (:mod:`cbl.experiments.generalization_plan`): ``plan.json`` and Fig. 7.15.
* The training is a learning run of ``cbl experiment lrg-learning`` on the plan's training
  objects (the plan prints its ``--present``).
* ``--test --training DIR`` runs every test object with and without that experience
  (:mod:`cbl.experiments.generalization`); ``--redraw`` judges a finished test phase again.
  Both print Table 7.1 and the acceptance and draw Fig. 7.12-7.14
  (:mod:`cbl.experiments.generalization_figures`).

:mod:`cbl.cli.experiment` adds it with ``add_parser(sub)`` and calls ``run(args)``.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

from cbl.cli.common import write_atomic
from cbl.cli.experiment_lrg import SCHEMA_FILE
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.errors import UsageError
from cbl.experiments.generalization import load_results, run_test_phase
from cbl.experiments.generalization_figures import acceptance, comparisons, draw, table_7_1
from cbl.experiments.generalization_plan import GeneralizationPlan, describe, draw_fig_7_15, make_plan, plan_table
from cbl.experiments.lrg_process import SimRunner
from cbl.experiments.progress import progress_for
from cbl.fileio import FileReadError, read_user_json, read_user_text
from cbl.learning.from_cbl import SchemaSourceError, load_schema

SURVEY = "experiments/vision_measure/library/vision_measure.json"
PLAN = "experiments/generalization/plan.json"
SCHEMA_NAME = "S_lrght2g"


def add_parser(sub) -> None:
    p = sub.add_parser("generalize", help="generalization to new objects (section 7.5)")
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--plan", action="store_true",
                      help="fix the training and test objects from the survey's features: plan.json, fig_7_15.png")
    what.add_argument("--test", action="store_true",
                      help="run every test object with and without the training experience (--training)")
    what.add_argument("--redraw", action="store_true", help="judge and draw a finished test phase in --out again")
    p.add_argument("--measured", default=SURVEY, metavar="FILE",
                   help=f"--plan: the survey of `cbl vision measure` (default {SURVEY})")
    p.add_argument("--plan-file", default=PLAN, metavar="FILE", help=f"--test: the plan (default {PLAN})")
    p.add_argument("--training", metavar="DIR",
                   help="--test: the training run's learner folder, e.g. runs/train/schema/exp0")
    p.add_argument("--partial-training", action="store_true",
                   help="--test: accept a training run that stopped short of its planned trials")
    p.add_argument("--schema", default=SCHEMA_FILE, metavar="FILE",
                   help="the schema's file (default: the checkout's schemas/localize_reach_grasp.cbl)")
    p.add_argument("--schema-name", default=SCHEMA_NAME, metavar="NAME", help=f"default {SCHEMA_NAME}")
    p.add_argument("--per-object", type=int, default=8, metavar="N",
                   help="--test: trials per object with experience, and as many without (default 8)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", metavar="DIR", help="output folder (default experiments/generalization for --plan, "
                                               "runs/generalize otherwise)")
    add_sweep_arguments(p)


def _plan(args) -> int:
    try:
        survey = read_user_json(args.measured)
    except FileReadError as exc:
        raise UsageError(str(exc)) from None
    if not isinstance(survey, dict):
        raise UsageError(f"{args.measured}: not a `cbl vision measure` survey (expected a JSON object)")
    plan = make_plan(survey, str(args.measured))
    out = Path(args.out or "experiments/generalization")
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "plan.json", plan.model_dump_json(indent=1) + "\n")
    fig = draw_fig_7_15(plan, out)
    print("\n".join(describe(plan)))
    print(plan_table(plan))
    print(f"plan in {out / 'plan.json'}; figure {fig}")
    return 0


def _judge(results, out: Path) -> int:
    per, overall = comparisons(results)
    files = draw(per, overall, out)
    print(table_7_1(per))
    print(acceptance(per, overall))
    print(f"results in {out}; figures {', '.join(str(f) for f in files)}")
    return 0


def run(args) -> int:
    if args.plan:
        return _plan(args)
    out = Path(args.out or "runs/generalize")
    if args.redraw:
        return _judge(load_results(out), out)
    if args.training is None:
        raise UsageError("--test needs --training DIR: the training run's learner folder")
    if args.per_object < 2:
        raise UsageError(f"--per-object must be at least 2 (a t interval needs two trials), got {args.per_object}")
    try:
        plan = GeneralizationPlan.model_validate_json(read_user_text(args.plan_file))
        schema = load_schema(args.schema, args.schema_name)
    except FileReadError as exc:
        raise UsageError(str(exc)) from None
    except SchemaSourceError as exc:
        raise UsageError(str(exc)) from None
    except ValueError as exc:   # pydantic's ValidationError
        raise UsageError(f"{args.plan_file}: not a plan of `cbl experiment generalize --plan`: {exc}") from None
    results = run_test_phase(schema, functools.partial(SimRunner, seed=args.seed), Path(args.training),
                             plan.present(plan.test).split(","), out, per_object=args.per_object, seed=args.seed,
                             backend=sweep_backend(args), resume=args.resume, progress=progress_for(sys.stderr),
                             partial_training=args.partial_training)
    return _judge(results, out)
