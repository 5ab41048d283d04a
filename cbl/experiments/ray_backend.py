"""Run a sweep's items as Ray tasks (``--ray ADDRESS|auto|local``; ``pip install 'cbl[ray]'``).

Each item is one task of one CPU; Ray places them on its cluster's workers, and this module
keeps no scheduler of its own: it submits every item and collects results as they finish
(``ray.wait``). A Ray worker process runs many tasks one after another, so the per-process state
of :func:`cbl.experiments.work.run_here` (a loaded scene) is built once per worker, as in
the local pool. The nodes need cbl installed in the same version as the driver.

Only this module imports ``ray``; everything else works without it.
"""

from __future__ import annotations

import logging

import ray

from cbl.errors import UsageError
from cbl.experiments.backend import Backend
from cbl.experiments.work import TrialFailed, run_here

_run_remote = ray.remote(num_cpus=1)(run_here)


class RayCluster(Backend):
    """Items as Ray tasks.

    Args:
        address: a Ray cluster's address (``ray://host:10001``, ``host:6379``), ``auto`` (the
            cluster this machine belongs to), or ``local`` (start a Ray instance on this machine
            for the sweep). If Ray is already initialised in this process, that instance is used.
    """

    def __init__(self, address: str):
        self.address = address

    def map(self, trials, items):
        if not items:
            return
        started = not ray.is_initialized()
        if started:
            try:
                ray.init(address=None if self.address == "local" else self.address,
                         include_dashboard=False, logging_level=logging.WARNING)
            except ConnectionError as exc:
                raise UsageError(f"--ray {self.address}: {exc}") from None
        pending = {}
        try:
            shared = ray.put(trials)
            order = {}
            for k, item in enumerate(items):
                ref = _run_remote.remote(shared, item)
                pending[ref], order[ref] = item, k
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                for ref in sorted(done, key=order.get):
                    item = pending.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayTaskError as exc:
                        # Ray wraps the task's error; give the caller the typed one
                        raise (exc.cause if isinstance(exc.cause, TrialFailed) else exc) from None
                    yield item, result
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)
            if started:
                ray.shutdown()

    def describe(self) -> str:
        return f"Ray tasks ({self.address})"
