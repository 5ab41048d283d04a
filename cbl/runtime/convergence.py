"""Convergence and state (section 3.4.2).

Every objective (phi, sigma) with its reference is tracked every cycle, running or not: its
error |e| and a gradient magnitude. While a running controller contains the objective, the
gradient is what the objective contributes to the controller's output (its projected gradient,
eq. 3.30); otherwise, since "to determine controller convergence, it is not necessary to know
the effector transform", it is the rate of change of the error |d|e|/dt| (smoothed), compared
with ``low_error / settling_window``.

An objective is *converged* when its gradient has stayed under its tolerance for the settling
window, *converged with low error* (p = 1, eq. 3.37) when its error is also under the
potential's threshold. The state is the set of objectives with p = 1 (eq. 3.38), written as a
bit vector b(s) = p(m_|M|) ... p(m_1) (eq. 3.39): the first objective is the rightmost bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class Track:
    """The history and convergence state of one objective."""

    ident: str
    name: str
    low_error: float
    tolerance: float
    running: bool = False
    error: float = float("nan")
    gradient: float = float("nan")
    rate: float = 0.0
    small_since: float | None = None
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
        self.small_since = None
        self.converged = False
        self.times, self.errors, self.gradients = [], [], []

    def update(self, t: float, error: float, gradient: float | None, settle_s: float) -> None:
        """Record one cycle; ``gradient`` None means "not running": use the error's rate.
        An error of NaN is a sensor without a value: not small, not converged, and the rate
        starts afresh when the value returns."""
        if math.isnan(error):
            self._last, self.rate, self.small_since, self.converged = None, 0.0, None, False
            self.error, self.gradient = error, float("nan")
            self.times.append(t)
            self.errors.append(error)
            self.gradients.append(float("nan"))
            return
        if self._last is not None and t > self._last[0]:
            dt = t - self._last[0]
            raw = abs(error - self._last[1]) / dt
            alpha = min(1.0, dt / max(settle_s / 4, dt))
            self.rate += alpha * (raw - self.rate)
        self._last = (t, error)
        if gradient is None:
            g, tol = self.rate, self.low_error / max(settle_s, 1e-3) / 4
        else:
            g, tol = gradient, self.tolerance
        self.error, self.gradient = error, g
        if g < tol:
            if self.small_since is None:
                self.small_since = t
        else:
            self.small_since = None
        self.converged = self.small_since is not None and t - self.small_since >= settle_s - 1e-9
        self.times.append(t)
        self.errors.append(error)
        self.gradients.append(g)


def state_bits(tracks: list[Track]) -> str:
    """b(s) of eq. 3.39: the last objective leftmost, the first rightmost."""
    return "".join("1" if t.holds else "0" for t in reversed(tracks))
