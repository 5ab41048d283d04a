"""A watched objective's rate is judged over the settling window, not per cycle."""

from __future__ import annotations

import numpy as np

from cbl.runtime.convergence import Track


def _feed(track, errors, dt=0.005, settle=0.25):
    for i, e in enumerate(errors):
        track.update(i * dt, float(e), None, settle)


def test_noisy_but_flat_watched_error_converges():
    """A force residual at 0.1 with +-0.03 noise per cycle (6/s per-cycle rate) converges within a second."""
    rng = np.random.default_rng(0)
    track = Track("fr", "fr", low_error=0.2, tolerance=0.0)
    _feed(track, 0.1 + rng.uniform(-0.03, 0.03, 200))
    assert track.holds


def test_falling_watched_error_is_not_converged():
    """An error still falling at 1/s (over the 0.2/s tolerance of a 0.2 threshold) does not converge."""
    track = Track("fr", "fr", low_error=0.2, tolerance=0.0)
    _feed(track, 0.5 - 1.0 * 0.005 * np.arange(80))
    assert not track.converged


def test_no_value_restarts_the_window():
    """After a NaN (no contact), a watched objective needs a full settling window of values again."""
    track = Track("fr", "fr", low_error=0.2, tolerance=0.0)
    _feed(track, [0.1] * 100)
    assert track.holds
    track.update(0.5, float("nan"), None, 0.25)
    assert not track.holds
    for i in range(10):
        track.update(0.505 + i * 0.005, 0.1, None, 0.25)
    assert not track.converged
    for i in range(10, 60):
        track.update(0.505 + i * 0.005, 0.1, None, 0.25)
    assert track.holds
