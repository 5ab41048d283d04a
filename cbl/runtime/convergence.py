"""Convergence and state (section 3.4.2).

Every objective (phi, sigma) with its reference is tracked, running or not: its error |e| and
a gradient magnitude, every cycle while the step runs or watches it, else every
``Settings.idle_objective_period_s`` and on the step's last cycle
(:mod:`cbl.runtime.execute`). While a running controller contains the objective, the
gradient is what the objective contributes to the controller's output (its projected gradient,
eq. 3.30); otherwise, since "to determine controller convergence, it is not necessary to know
the effector transform", it is the rate of change of the error |d|e|/dt|, compared with
``low_error / settling_window / 4``. The rate is the least-squares slope of |e| over the last
settling window, not a per-cycle difference: load-cell noise moves the force residual by 0.01-0.05
a cycle (1-10 per second) while its trend is still, so a per-cycle rate never fell under the
tolerance and ``until opposed`` never held on a watched residual. Until a full window of values
has been seen (since the step started or the sensor last had no value) the rate is infinite.

An objective is *converged* when its gradient has stayed under its tolerance for the settling
window, *converged with low error* (p = 1, eq. 3.37) when its error is also under the
potential's threshold. The state is the set of objectives with p = 1 (eq. 3.38), written as a
bit vector b(s) = p(m_|M|) ... p(m_1) (eq. 3.39): the first objective is the rightmost bit.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np


def window_slope(times: list[float], errors: list[float], since: float) -> float:
    """|slope| [units/s] of the least-squares line through the samples at ``t >= since``."""
    i = bisect.bisect_left(times, since)
    t = np.asarray(times[i:], float)
    e = np.asarray(errors[i:], float)
    if t.size < 2:
        return float("inf")
    # x.mean() is add.reduce(x) / x.size; written out, it skips numpy's mean wrapper (a cost per
    # watched objective per cycle) and gives the same bits.
    t = t - float(np.add.reduce(t)) / t.size
    den = float(t @ t)
    return abs(float(t @ (e - float(np.add.reduce(e)) / e.size)) / den) if den > 0 else float("inf")


@dataclass
class Track:
    """The history and convergence state of one objective."""

    ident: str
    name: str
    low_error: float
    tolerance: float
    running: bool = False
    takes_frames: bool = False  # evaluating it idle once took a camera frame
    error: float = float("nan")
    gradient: float = float("nan")
    rate: float = 0.0
    small_since: float | None = None
    valid_since: float | None = None
    converged: bool = False
    times: list[float] = field(default_factory=list)
    errors: list[float] = field(default_factory=list)
    gradients: list[float] = field(default_factory=list)
    _last: tuple[float, float] | None = None

    @property
    def low(self) -> bool:
        return self.error < self.low_error

    @property
    def holds(self) -> bool:
        """p((phi, sigma)) of eq. 3.37."""
        return self.converged and self.low

    def start_step(self, running: bool, tolerance: float | None) -> None:
        """A new step: whether this objective runs now, and a fresh settling window."""
        self.running = running
        if tolerance is not None:
            self.tolerance = tolerance
        self.small_since = self.valid_since = None
        self.converged = False
        self.times, self.errors, self.gradients = [], [], []

    def update(self, t: float, error: float, gradient: float | None, settle_s: float) -> None:
        """Record one cycle; ``gradient`` None means "not running": use the error's rate.
        An error of NaN is a sensor without a value: not small, not converged, and the rate
        starts afresh when the value returns."""
        if math.isnan(error):
            self._last, self.rate, self.small_since, self.converged = None, 0.0, None, False
            self.valid_since = None
            self.error, self.gradient = error, float("nan")
            self.times.append(t)
            self.errors.append(error)
            self.gradients.append(float("nan"))
            return
        if self.valid_since is None:
            self.valid_since = t
        self._last = (t, error)
        self.times.append(t)
        self.errors.append(error)
        if gradient is None:
            full = t - self.valid_since >= settle_s - 1e-9
            self.rate = window_slope(self.times, self.errors, max(self.valid_since, t - settle_s)) if full \
                else float("inf")
            g, tol = self.rate, self.low_error / max(settle_s, 1e-3) / 4
        else:
            g, tol = gradient, self.tolerance
        self.error, self.gradient = error, g
        if gradient is None:  # the window already spans the settling time
            self.small_since = t if g < tol else None
            self.converged = g < tol
            self.gradients.append(g)
            return
        if g < tol:
            if self.small_since is None:
                self.small_since = t
        else:
            self.small_since = None
        self.converged = self.small_since is not None and t - self.small_since >= settle_s - 1e-9
        self.gradients.append(g)


def state_bits(tracks: list[Track]) -> str:
    """b(s) of eq. 3.39: the last objective leftmost, the first rightmost."""
    return "".join("1" if t.holds else "0" for t in reversed(tracks))
