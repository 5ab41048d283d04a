"""What a sweep runs: seeded work items and the :class:`Trials` that turns one into a result.

A :class:`WorkItem` carries everything its result depends on (an id, a seed, its parameters), so
any process can run it and get the same result: the results of a sweep do not depend on which
backend ran it, with how many workers, or in what order. A :class:`Trials` is a frozen,
hashable configuration (picklable, so a backend can send it to another process); what it
reuses between items in one process, such as a loaded scene, it builds in :meth:`Trials.setup`,
and :func:`run_here` keeps that per process. Reuse only what cannot carry one item's history
into the next: a PyBullet world reset between trials does (see
:class:`cbl.experiments.grasp.GraspTrials`).

Learning experiments are sweeps too: one item is one experiment, whose trials run in order
inside :meth:`Trials.run` because each learns from the last.
"""

from __future__ import annotations

import traceback
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar, Generic, TypeVar

from cbl.errors import CblError

P = TypeVar("P")
R = TypeVar("R")


@dataclass(frozen=True)
class WorkItem(Generic[P]):
    """One independent piece of a sweep.

    Attributes:
        id: unique within the sweep; names the item's record file (letters, digits, ``_.-``).
        seed: the seed of the item's randomness (simulator noise, sampled positions).
        params: the rest of what the result depends on: a frozen dataclass, NamedTuple or pydantic
            model (stored in the sweep's manifest as JSON).
    """

    id: str
    seed: int
    params: P


class Trials(ABC, Generic[P, R]):
    """What to do with one work item. Subclasses are frozen dataclasses (hashable: a process
    that already holds the state of an equal configuration reuses it).

    Attributes:
        kind: names the sweep in its manifest (``grasp``, ``lrg``); a resume checks it.
        result_type: the type of :meth:`run`'s result (a pydantic model or a dataclass): results
            are stored as its JSON and read back through it.
        timing_fields: result fields that measure time, the only ones allowed to differ between
            runs of the same item.
    """

    kind: ClassVar[str]
    result_type: ClassVar[type]
    timing_fields: ClassVar[frozenset[str]] = frozenset({"wall_s"})

    def setup(self) -> Any:
        """Build what :meth:`run` reuses across items in one process (default: nothing)."""
        return None

    def teardown(self, state: Any) -> None:
        """Release what :meth:`setup` built."""

    @abstractmethod
    def run(self, item: WorkItem[P], state: Any) -> R:
        """Run one item with this process's ``state`` (from :meth:`setup`)."""

    def describe(self, item: WorkItem[P], result: R) -> str:
        """One line about a finished item, for progress output."""
        return f"{item.id} done"


class TrialFailed(CblError):
    """An item raised; the error is carried as text so that it crosses process boundaries
    (not every exception survives pickling).

    Attributes:
        item_id: the failed item.
        error_type: the exception's class name.
        message: its message.
        where: ``file:line`` of the innermost frame.
        remote_traceback: the formatted traceback.
    """

    def __init__(self, item_id: str, error_type: str, message: str, where: str, remote_traceback: str = ""):
        self.item_id, self.error_type, self.message, self.where = item_id, error_type, message, where
        self.remote_traceback = remote_traceback
        super().__init__(f"{item_id} failed: {error_type}: {message} (at {where})")

    def __reduce__(self):
        return (TrialFailed, (self.item_id, self.error_type, self.message, self.where, self.remote_traceback))


# The state this process built for the configuration it last ran (one at a time: a Ray worker
# that moves on to another sweep releases the previous one's state).
_state: tuple[Trials, Any] | None = None


def run_here(trials: Trials[P, R], item: WorkItem[P]) -> R:
    """Run ``item`` in this process, building ``trials``' state on first use.

    Raises:
        TrialFailed: the item raised.
    """
    global _state
    try:
        if _state is None or _state[0] != trials:
            release_state()
            _state = (trials, trials.setup())
        return trials.run(item, _state[1])
    except Exception as exc:  # noqa: BLE001 - re-raised as a typed, picklable error
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        raise TrialFailed(item.id, type(exc).__name__, str(exc), f"{frame.filename}:{frame.lineno}",
                          traceback.format_exc()) from exc


def release_state() -> None:
    """Tear down the state :func:`run_here` keeps in this process, if any."""
    global _state
    if _state is not None:
        trials, state = _state
        _state = None
        trials.teardown(state)
