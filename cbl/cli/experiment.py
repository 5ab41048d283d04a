"""``cbl experiment grasp``: the grasp experiments of thesis section 4.5 (see
:mod:`cbl.experiments.grasp`), and ``cbl experiment hold``: grasp, hold and lift (see
:mod:`cbl.cli.experiment_hold`), and the others each in its own ``cbl.cli.experiment_*``. Progress on stderr; results in ``--out``."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from cbl.cli import experiment_generalize, experiment_hold, experiment_lrg, experiment_transport
from cbl.cli.common import write_atomic
from cbl.errors import UsageError
from cbl.experiments.grasp import SCENES, plot_orientations, plot_residuals, run_experiment
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.experiments.progress import progress_for


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="experiment", required=True)
    g = sub.add_parser("grasp", help="sliding-grasp trials from many hand orientations (section 4.5)")
    g.add_argument("--object", default="towel_roll", choices=tuple(SCENES))
    g.add_argument("--contacts", type=int, default=2, choices=(2, 3))
    g.add_argument("--trials", type=int, default=30)
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--max-tilt-deg", type=float, default=60.0,
                   help="largest tilt of the contact line from the good orientation [deg]")
    g.add_argument("--approach", choices=("side", "above"),
                   help="start beside the object, palm facing its axis (default for --contacts 2), "
                        "or palm down above it (default for --contacts 3)")
    g.add_argument("--traces", action="store_true",
                   help="store every trial's per-cycle residual traces in grasp.json (MBs for 30 trials)")
    g.add_argument("--out", metavar="DIR", help="output folder (default runs/grasp_OBJECT_N)")
    add_sweep_arguments(g)
    experiment_hold.add_parser(sub)
    experiment_lrg.add_parser(sub)
    experiment_generalize.add_parser(sub)
    experiment_transport.add_parser(sub)


def run(args) -> int:
    """Run the chosen experiment; results in ``--out``."""
    if args.experiment == "hold":
        return experiment_hold.run(args)
    if args.experiment == "lrg-learning":
        return experiment_lrg.run(args)
    if args.experiment == "generalize":
        return experiment_generalize.run(args)
    if args.experiment == "transport":
        return experiment_transport.run(args)
    if args.trials < 1:
        raise UsageError(f"--trials must be at least 1, got {args.trials}")
    if not 0 < args.max_tilt_deg <= 90:
        raise UsageError(f"--max-tilt-deg must be in (0, 90], got {args.max_tilt_deg:g}")

    backend = sweep_backend(args)
    out = Path(args.out) if args.out else Path("runs") / f"grasp_{args.object}_{args.contacts}"
    out.mkdir(parents=True, exist_ok=True)
    result = run_experiment(args.object, args.contacts, args.trials, args.seed,
                            math.radians(args.max_tilt_deg), progress=progress_for(sys.stderr),
                            approach=args.approach, backend=backend, out=out, resume=args.resume)
    traces = {"force_residual_trace", "moment_residual_trace", "force_error_trace_n"}
    exclude = None if args.traces else {"outcomes": {"__all__": traces}}
    write_atomic(out / "grasp.json", result.model_dump_json(indent=2, exclude=exclude) + "\n")
    write_atomic(out / "orientation.png", plot_orientations(result))
    write_atomic(out / "residuals.png", plot_residuals(result))
    print(f"{result.object}, {result.contacts} contacts: {result.converged}/{result.trials} converged, "
          f"{result.good} good (within {result.good_band_rad:.2f} rad of "
          f"{'pi/2' if result.good_orientation_rad > 0.1 else '0'}), {result.faults} physics faults; "
          f"mean {result.mean_wall_s:.1f} s "
          f"wall per trial; results in {out}")
    return 0
