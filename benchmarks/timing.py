"""Timing helper shared by the benchmark scripts."""

from __future__ import annotations

import time


def per_call(fn, n: int) -> float:
    """Mean wall time of one call of ``fn`` [s] over ``n`` calls, after one warm-up call."""
    fn()
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n
