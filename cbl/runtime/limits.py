"""Which joint limits hold a controller back, so that a step ends the same way whether its
reference is a posture or a position out of the joints' reach.

The executor locks a DOF that a command would push past its limit (:mod:`cbl.runtime.execute`),
so a controller whose reference lies beyond the limits sees its output fall to zero and would
look converged (a posture reference beyond every joint's limit, "converged, error not low"),
while a position target out of reach makes no progress and stalls. A step whose controller is
converged only because of the locks is therefore ``stalled`` too: :func:`limit_blocked`
evaluates the controller once more with every DOF free and, if its highest-priority primitive
is not at low error and would still move, names the limits it pushes against.
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.plan import PlanSubjectTo


def pushing_limits(robot, y: np.ndarray, settings) -> list[str]:
    """The DOFs that the joint rate ``y`` [rad/s], over one control period and under the speed
    limit, would push past a limit (the executor's own test for locking a DOF), as
    ``right_j2 at its upper limit 2.6 rad``."""
    dt = settings.control_period_s
    step = y * dt
    biggest = float(np.max(np.abs(step))) if step.size else 0.0
    if biggest > settings.max_joint_speed_rad_s * dt:
        step = step * settings.max_joint_speed_rad_s * dt / biggest
    after = robot.targets() + step
    low = (after < robot.lower) & (step < 0)
    high = (after > robot.upper) & (step > 0)
    out = []
    for i in np.flatnonzero(low | high):
        side, value = ("upper", robot.upper[i]) if high[i] else ("lower", robot.lower[i])
        out.append(f"{robot.dofs[i]} at its {side} limit {value:.3g} rad")
    return out


def superior(node):
    """The highest-priority primitive of a plan: the node itself, or the first term of a
    subject-to list (highest priority first), recursively."""
    while isinstance(node, PlanSubjectTo):
        node = node.terms[0]
    return node


def limit_blocked(evaluator, node, cycle, robot) -> list[str]:
    """The joint limits that alone keep the step's controller from its reference: empty unless
    the controller's highest-priority primitive is not at low error and, with no DOF locked,
    has a gradient over its tolerance, and the free command pushes a DOF past a limit.

    Only the superior is judged: a subordinate that ends away from its reference is at the best
    its superiors leave it (eq. 3.30), limits or not."""
    top = superior(node)
    records: dict = {}
    y, _ = evaluator.output(node, cycle, None, records)
    rec = records.get(id(top))
    if rec is None or not rec[1].error >= top.low_error or rec[1].gradient <= top.tolerance:
        return []
    return pushing_limits(robot, y, evaluator.settings)


def limits_message(limits: list[str]) -> str:
    """``blocked by joint limits: A, B and 3 more``."""
    shown = ", ".join(limits[:4]) + (f" and {len(limits) - 4} more" if len(limits) > 4 else "")
    return f"blocked by joint limits: {shown}; the reference is beyond them"
