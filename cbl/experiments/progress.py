"""Progress of a long sweep: a bar with an ETA on a terminal, one line per item otherwise.

On a terminal (rich) each finished item's line is printed above the bar, so nothing is lost
from the scroll-back; redirected to a file or a pipe, each item is one plain line with its
count and ETA, which logs and CI read well.
"""

from __future__ import annotations

import sys
import time
from abc import ABC, abstractmethod
from typing import TextIO

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress as RichProgress, TextColumn, \
    TimeElapsedColumn, TimeRemainingColumn


def format_duration(seconds: float) -> str:
    """A short duration: ``42s``, ``3m05s``, ``2h14m``.

    Example:
        >>> format_duration(185), format_duration(8040)
        ('3m05s', '2h14m')
    """
    s = int(round(seconds))
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{s % 3600 // 60:02d}m"


class Progress(ABC):
    """Told when a sweep starts, when each item finishes, and when it ends."""

    @abstractmethod
    def start(self, total: int, done: int, title: str) -> None:
        """``total`` items, ``done`` of them already finished (resumed from disk)."""

    @abstractmethod
    def advance(self, line: str) -> None:
        """One more item finished; ``line`` describes it."""

    @abstractmethod
    def note(self, line: str) -> None:
        """A message that is not an item (resuming, a damaged record)."""

    def close(self) -> None:
        """The sweep ended (or failed)."""


class Silent(Progress):
    """No output."""

    def start(self, total, done, title):
        pass

    def advance(self, line):
        pass

    def note(self, line):
        pass


class LineProgress(Progress):
    """One line per finished item: ``[3/10] LINE (1m02s elapsed, ETA 3m10s)``. The ETA is the
    remaining items at the mean rate of the items finished in this run."""

    def __init__(self, stream: TextIO | None = None):
        self.stream = stream
        self.total = self.done = self.started_with = 0
        self.t0 = 0.0

    def _print(self, text: str) -> None:
        print(text, file=self.stream or sys.stderr, flush=True)

    def start(self, total, done, title):
        self.total, self.done, self.started_with = total, done, done
        self.t0 = time.monotonic()
        self._print(title)

    def advance(self, line):
        self.done += 1
        elapsed = time.monotonic() - self.t0
        ran = self.done - self.started_with
        left = self.total - self.done
        eta = f", ETA {format_duration(elapsed / ran * left)}" if left else ""
        self._print(f"[{self.done}/{self.total}] {line} ({format_duration(elapsed)} elapsed{eta})")

    def note(self, line):
        self._print(line)


class BarProgress(Progress):
    """A rich progress bar with elapsed time and ETA; item lines scroll above it."""

    def __init__(self, stream: TextIO | None = None):
        self.console = Console(file=stream or sys.stderr)
        self.bar: RichProgress | None = None
        self.task = None

    def start(self, total, done, title):
        self.bar = RichProgress(BarColumn(), MofNCompleteColumn(),
                                TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                                console=self.console, transient=False)
        self.console.print(title, markup=False, highlight=False)
        self.bar.start()
        self.task = self.bar.add_task("", total=total, completed=done)

    def advance(self, line):
        self.bar.console.print(line, markup=False, highlight=False)
        self.bar.advance(self.task)

    def note(self, line):
        self.console.print(line, markup=False, highlight=False)

    def close(self):
        if self.bar is not None:
            self.bar.stop()


def progress_for(stream: TextIO) -> Progress:
    """A bar if ``stream`` is a terminal, else one line per item."""
    return BarProgress(stream) if stream.isatty() else LineProgress(stream)
