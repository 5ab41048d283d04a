"""The outcome of one action, the value k-NN averages (section 7.2.3).

A non-grasp action's outcome is 1 when its transition adheres to T' (eq. 6.9: the next abstract
state is T'(f(s), g(a))) and 0 when it does not. A graded action (the grasp) has an outcome that
falls from 1 toward 0 as its error at convergence rises; the thesis says "inversely proportional to
the controller error", which cannot hold at zero error, so cbl uses

    outcome(e) = 1 / (1 + e / e0)                                       (e >= 0)

which is 1 at e = 0, one half at e = e0, and e0 / e (inversely proportional) for e >> e0. e0 is
the schema's, per graded class, in the controller's error unit (N m for a moment residual).

A graded action that does not converge (its transition does not adhere to T', eq. 6.9) has no
error at convergence: it failed, and its outcome is 0 whatever error it reported. Graded so, a
reach from which grasps reach a low residual but never hold (on the robot, two-contact theta
0.785: 0.0016 N m, held 0 of 3) is not mistaken for one from which they hold (theta pi/2: 0.0016
N m, held 6 of 6).
"""

from __future__ import annotations

import math


def graded_outcome(error: float, e0: float) -> float:
    """1 / (1 + e/e0) (section 7.2.3, the grasp's outcome); a non-finite error gives 0.

    Example:
        >>> graded_outcome(0.0, 0.002), graded_outcome(0.002, 0.002), round(graded_outcome(0.02, 0.002), 4)
        (1.0, 0.5, 0.0909)
    """
    if not math.isfinite(error):
        return 0.0
    return 1.0 / (1.0 + max(error, 0.0) / e0)


def action_outcome(adhered: bool, error: float | None, e0: float | None) -> float:
    """The outcome of an action: 0 if its transition did not adhere to T'; otherwise graded by
    ``error`` for a graded class (``e0`` given) whose controller reported its error, else 1."""
    if not adhered:
        return 0.0
    if e0 is not None and error is not None:
        return graded_outcome(error, e0)
    return 1.0
