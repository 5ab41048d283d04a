"""The options every multi-trial command takes: ``--workers N``, ``--ray ADDRESS|auto|local``,
``--resume`` (see :mod:`cbl.experiments.runner`)."""

from __future__ import annotations

import argparse

from cbl.experiments.backend import Backend
from cbl.experiments.runner import backend_for


def add_sweep_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the trial runner's options to ``parser``."""
    parser.add_argument("--workers", type=int, metavar="N",
                        help="trials at once in local worker processes (default: this machine's cores; "
                             "1 runs them in this process); results are the same for any N")
    parser.add_argument("--ray", metavar="ADDRESS",
                        help="run the trials as tasks on a Ray cluster: its address, 'auto' (the cluster "
                             "this machine belongs to) or 'local' (start one here); needs pip install 'cbl[ray]'")
    parser.add_argument("--resume", action="store_true",
                        help="keep the trials already finished in the output folder (of a killed run with "
                             "the same options) and run only the rest")


def sweep_backend(args: argparse.Namespace) -> Backend:
    """The backend the options ask for."""
    return backend_for(args.workers, args.ray)
