"""Where a sweep's items run: in this process, or in a local pool of worker processes.

Both yield ``(item, result)`` as items finish, in whatever order they finish; the sweep puts the
results back in the items' order. The Ray backend (:mod:`cbl.experiments.ray_backend`) is the
third, for clusters.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from cbl.experiments.work import TrialFailed, Trials, WorkItem, release_state, run_here


def default_workers() -> int:
    """The cores this process may use (its CPU affinity where the platform tells it)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - macOS, Windows
        return os.cpu_count() or 1


class Backend(ABC):
    """Runs items and yields each as it finishes."""

    @abstractmethod
    def map(self, trials: Trials, items: Sequence[WorkItem]) -> Iterator[tuple[WorkItem, object]]:
        """Run every item of ``items``; yield ``(item, result)`` in the order they finish.

        Raises:
            TrialFailed: an item raised (items still running are abandoned).
        """

    def describe(self) -> str:
        """How it runs, for the start of a sweep's output."""
        return type(self).__name__


class InProcess(Backend):
    """One item after another in this process (``--workers 1``)."""

    def map(self, trials, items):
        try:
            for item in items:
                yield item, run_here(trials, item)
        finally:
            release_state()

    def describe(self) -> str:
        return "in this process"


def _exit_with_parent(parent: int) -> None:
    """A pool worker's initializer: end the worker once the process that started it is gone.

    A parent killed outright (SIGKILL, out of memory) runs no clean-up, and a worker left behind
    would go on simulating for nobody. When its parent dies, a process is re-parented, so its
    parent id changes; a daemon thread looks once a second.
    """
    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="cbl-parent-watch", daemon=True).start()


class ProcessPool(Backend):
    """A pool of ``workers`` local processes. They are started with ``spawn``, never forked,
    so that no PyBullet client, Pinocchio model or thread of this process is copied into them;
    each builds its own state (:meth:`Trials.setup`) on its first item and keeps it.

    A sweep that ends early (an item failed, the user interrupted it, the caller stopped reading)
    terminates the workers that are still running an item: their results would not be recorded,
    and a learning experiment can run for many minutes. A worker whose parent is killed outright
    ends within a second (:func:`_exit_with_parent`).
    """

    def __init__(self, workers: int):
        if workers < 1:
            raise ValueError(f"workers must be at least 1, got {workers}")
        self.workers = workers

    def map(self, trials, items):
        if not items:
            return
        others = set(multiprocessing.active_children())
        pool = ProcessPoolExecutor(max_workers=min(self.workers, len(items)),
                                   mp_context=multiprocessing.get_context("spawn"),
                                   initializer=_exit_with_parent, initargs=(os.getpid(),))
        futures = {pool.submit(run_here, trials, item): (k, item) for k, item in enumerate(items)}
        finished = False
        try:
            pending = set(futures)
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                # the finished ones in item order, so that ties do not depend on set order
                for f in sorted(done, key=lambda f: futures[f][0]):
                    try:
                        result = f.result()
                    except BrokenProcessPool:
                        raise TrialFailed(futures[f][1].id, "WorkerDied", "a worker process ended abruptly "
                                          "(killed, out of memory or crashed) while it ran", "a worker process") from None
                    yield futures[f][1], result
            finished = True
        finally:
            # After a failure or an interrupt, drop what has not started and end what is running
            pool.shutdown(wait=finished, cancel_futures=True)
            if not finished:
                for worker in set(multiprocessing.active_children()) - others:
                    worker.terminate()

    def describe(self) -> str:
        return f"{self.workers} local worker processes"
