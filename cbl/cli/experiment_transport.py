"""``cbl experiment transport``: which grasp transports the beach ball where (thesis section
5.5.4; see :mod:`cbl.bimanual.transport_experiment`). Progress on stderr;
``transport_ESTIMATE.json``, ``fig_5_8_ESTIMATE.png`` and every attempt's record in ``--out``.

:mod:`cbl.cli.experiment` adds it with ``add_parser(sub)`` and calls ``run(args)``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from cbl.bimanual.transport_experiment import describe, run_transport, write_results
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.errors import UsageError
from cbl.experiments.progress import progress_for


def add_parser(sub) -> None:
    """Add ``transport`` to the ``cbl experiment`` subparsers."""
    p = sub.add_parser("transport", help="learning which grasp transports the ball where (section 5.5.4)")
    p.add_argument("--trials", type=int, default=30, help="trials per experiment (default 30)")
    p.add_argument("--experiments", type=int, default=1, help="experiments, seeded SEED, SEED+1, ... (default 1)")
    p.add_argument("--seed", type=int, default=0, help="seed of the goals, the ties and the simulator")
    p.add_argument("--survey-step", type=float, default=0.1, metavar="M",
                   help="the survey tries every grasp at goals this far apart on the line [m] (default 0.1)")
    p.add_argument("--evaluate-from", type=int, default=21, metavar="T",
                   help="trials T to the last are compared with a random choice of grasp (default 21)")
    p.add_argument("--radius-m", type=float, metavar="R",
                   help="choose by the optimistic estimate: only experiences within R of the goal count, "
                        "the untried prior 1 weighs as one at R (default: the thesis's two nearest, however far); "
                        "with --resume into the same --out the survey is reused")
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/transport)")
    add_sweep_arguments(p)


def run(args) -> int:
    """Run the experiment; exit 2 on bad usage."""
    if args.trials < 1 or args.experiments < 1:
        raise UsageError("--trials and --experiments must be at least 1")
    if not 0 < args.survey_step <= 0.8:
        raise UsageError(f"--survey-step must be in (0, 0.8] m, got {args.survey_step:g}")
    if not 1 <= args.evaluate_from <= args.trials:
        raise UsageError(f"--evaluate-from must be in 1..{args.trials} (the trials), got {args.evaluate_from}")
    if args.radius_m is not None and not args.radius_m > 0:
        raise UsageError(f"--radius-m must be positive, got {args.radius_m:g}")
    out = Path(args.out) if args.out else Path("runs") / "transport"
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out}: exists and is not a folder")
    out.mkdir(parents=True, exist_ok=True)
    result = run_transport(seed=args.seed, experiments=args.experiments, trials=args.trials, step=args.survey_step,
                           first=args.evaluate_from, out=out, backend=sweep_backend(args), resume=args.resume,
                           progress=progress_for(sys.stderr), radius_m=args.radius_m)
    write_results(result, out)
    print("\n".join(describe(result)) + f"\nresults in {out}")
    return 0
