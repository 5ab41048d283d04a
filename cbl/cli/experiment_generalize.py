"""``cbl experiment generalize``: section 7.5's generalization to new objects. ``--plan`` fixes
the object lists before anything is trained (:mod:`cbl.experiments.generalization_plan`); the
training and test phases are not built yet.

:mod:`cbl.cli.experiment` adds it with ``add_parser(sub)`` and calls ``run(args)``.
"""

from __future__ import annotations

from pathlib import Path

from cbl.cli.common import write_atomic
from cbl.errors import UsageError
from cbl.experiments.generalization_plan import describe, draw_fig_7_15, make_plan, plan_table
from cbl.fileio import FileReadError, read_user_json

SURVEY = "experiments/vision_measure/library/vision_measure.json"


def add_parser(sub) -> None:
    p = sub.add_parser("generalize", help="generalization to new objects (section 7.5): the object lists")
    p.add_argument("--plan", action="store_true",
                   help="fix the training and test objects from the survey's features: plan.json, fig_7_15.png")
    p.add_argument("--measured", default=SURVEY, metavar="FILE",
                   help=f"the survey of `cbl vision measure` (default {SURVEY})")
    p.add_argument("--out", default="experiments/generalization", metavar="DIR",
                   help="output folder (default experiments/generalization)")


def run(args) -> int:
    if not args.plan:
        raise UsageError("only --plan is built: section 7.5's training and test phases are not")
    try:
        survey = read_user_json(args.measured)
    except FileReadError as exc:
        raise UsageError(str(exc)) from None
    if not isinstance(survey, dict):
        raise UsageError(f"{args.measured}: not a `cbl vision measure` survey (expected a JSON object)")
    plan = make_plan(survey, str(args.measured))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "plan.json", plan.model_dump_json(indent=1) + "\n")
    fig = draw_fig_7_15(plan, out)
    print("\n".join(describe(plan)))
    print(plan_table(plan))
    print(f"plan in {out / 'plan.json'}; figure {fig}")
    return 0
