"""``cbl experiment hold``: grasp, hold and lift an object 10 cm (thesis section 5.2 and the lift
of 7.4.2; see :mod:`cbl.experiments.hold`). Progress on stderr; ``hold.json`` and ``hold.png``
in ``--out``.

:mod:`cbl.cli.experiment` adds it with ``add_parser(sub)`` and calls ``run(args)``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cbl.cli.common import write_atomic
from cbl.errors import UsageError
from cbl.experiments.hold import HOLD_THRESHOLD_N, OBJECTS, describe, plot_hold, run_hold
from cbl.runtime.settings import load_settings

OBJECT_CHOICES = tuple(OBJECTS)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of the hold experiment on a parser of its own."""
    p.add_argument("--object", default="towel_roll", choices=OBJECT_CHOICES,
                   help="towel_roll (upright) or cracker_box (lying, 27 x 7 x 7 cm)")
    p.add_argument("--offset-m", type=float, default=0.0, metavar="X",
                   help="grasp this far from the box's centre along its long axis [m]")
    p.add_argument("--seed", type=int, default=0, help="sensor-noise seed")
    p.add_argument("--settings", metavar="FILE",
                   help="runtime settings JSON (default: the experiment's own, see "
                   "cbl.experiments.hold.default_settings; set kappa_gf in it)")
    p.add_argument("--threshold-n", type=float, default=None, metavar="N",
                   help="low-error threshold of the hold objective's internal-force error [N] (default 0.4)")
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/hold_OBJECT)")


def add_parser(sub) -> argparse.ArgumentParser:
    """Add ``hold`` to the ``cbl experiment`` subparsers."""
    p = sub.add_parser("hold", help="grasp, hold and lift 10 cm (sections 5.2, 7.4.2)")
    add_arguments(p)
    return p


def run(args) -> int:
    """Run the trial; exit 2 on bad usage."""
    try:
        settings = load_settings(args.settings) if args.settings else None
        out = Path(args.out) if args.out else Path("runs") / f"hold_{args.object}"
        if out.exists() and not out.is_dir():
            raise UsageError(f"{out}: exists and is not a folder")
        say = lambda line: print(line, file=sys.stderr, flush=True)  # noqa: E731
        threshold = HOLD_THRESHOLD_N if args.threshold_n is None else args.threshold_n
        if not threshold > 0:
            raise UsageError(f"--threshold-n must be positive, got {args.threshold_n:g}")
        result = run_hold(args.object, args.offset_m, args.seed, settings, threshold, progress=say)
    except UsageError as exc:
        print(f"cbl experiment hold: error: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "hold.json", result.model_dump_json(indent=1) + "\n")
    write_atomic(out / "hold.png", plot_hold([result]))
    print(describe(result) + f"; results in {out}")
    return 0
