"""The guarded move with several fingertips (eq. 5.13): ``pi_gm|M(x)``, a position term toward x
subject to the force term ``kappa_gm * unit(sigma_f(M))``, must not press a tip past kappa_gm.

Three rules here and two in the evaluator and the executor (a touching tip presses along its
located normal, ``Evaluator.held_unit``; the arm stops where a tip strikes,
``cbl.runtime.execute.stopped_where_struck``), each measured on the table (tests/grasp/test_guarded_move.py: the right hand palm
down, its three tips aimed 25 cm under the table top):

* **Touching tips first** (:func:`force_output`). The force term maps every tip's force error
  through the transpose, and the tips of one hand share the arm's joints: with one tip on the
  table and another just above it, the arm settled where the two errors cancel in those joints,
  the touching tip pressing 2 kappa_gm (measured: 1.05-1.3 N for a second; 1.5 N with two tips
  off). The tips that touch now regulate their forces first, and the others move only in the
  null space of the touching tips' position Jacobians (eq. 3.30 within the term): they can no
  longer press a touching tip.
* **A tip that bounced off comes back slowly** (:func:`force_output`). After a tip strikes and
  leaves the surface its force term asks for kappa_gm along the normal it kept (see
  ``Evaluator.held_unit``) and drives it back; how fast depends on the arm's compliance there,
  and the strike that follows on that speed (measured: 3.2-3.6 N 0.17 s after the first
  contact). The tips off the surface come back at ``Settings.guarded_reapproach_m_s``, each
  along the direction its force term pushes it, as a velocity (the damped pseudo-inverse) in
  the null space of the touching tips.
* **The approach is bounded** (:func:`cap_speed`). What a tip presses when it strikes is the
  servo's lead over the arm times its stiffness plus the arm's momentum, both growing with the
  approach speed (measured: 36 N, and 6.7 N still 50 ms after contact, at 0.45 m/s). The
  position term under a guarded force term moves no tip faster than
  ``Settings.guarded_approach_m_s``.
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.effectors.base import kinematic_members
from cbl.robot.transforms import norm
from cbl.runtime.linalg import damped_solve, project_out
from cbl.runtime.sensors.contact import touching_average


def single_tips(p) -> bool:
    """Whether every resource of the term is one physical contact (a virtual contact's force is
    shared among its members instead, ``Evaluator.member_shares``)."""
    return all(len(r.leaves) == 1 for r in p.effector.resources)


def tip_jacobians(cycle, p, mask) -> list[np.ndarray]:
    """Each tip's position Jacobian (3 x n), masked by the locked DOFs: the rows
    ``Evaluator.direction_rows`` blocks for a guarded term."""
    blocks = kinematic_members(p.effector.impl, cycle, p.effector.resources)
    return [leaves[0] * mask if mask is not None and p.actuated else leaves[0] for leaves in blocks]


def force_output(cycle, p, mask, j: np.ndarray, grad: np.ndarray, ref: np.ndarray,
                 reapproach_m_s: float, damping: float, threshold: float) -> np.ndarray:
    """The guarded force term's output: y_t + N(J_t) y_o (eq. 3.30), y_t the transpose's sum
    (K^-1 J_i)^T g_i over the tips touching now, y_o the same over the tips that have not
    touched yet. A tip that touched before (a nonzero reference item) but not now is sent back
    toward the surface at ``reapproach_m_s``, along the direction its force term moves it:
    J_b^# v in the null space of J_t (eq. 3.9, damped). Before any tip has touched, and with
    every tip touching, it is the transpose's sum, as for any force term."""
    k = len(p.effector.resources)
    g = grad.reshape(k, -1)
    blocks = j.reshape(k, g.shape[1], -1)
    items = np.asarray(ref, float).reshape(k, -1)
    touching = [norm(touching_average(cycle, r)[1]) > 0.0 for r in p.effector.resources]
    parts = [blocks[i].T @ g[i] for i in range(k)]
    back = [i for i in range(k) if not touching[i] and norm(items[i]) > 0.0]
    if all(touching) or not (any(touching) or back):
        return sum(parts)
    tips = tip_jacobians(cycle, p, mask)
    touch_rows = np.vstack([tips[i] for i in range(k) if touching[i]]) if any(touching) else None

    def free(x: np.ndarray) -> np.ndarray:  # N(J_t) x
        return x if touch_rows is None else project_out(touch_rows, x, threshold)

    y = sum((parts[i] for i in range(k) if touching[i]), np.zeros(blocks.shape[2]))
    y = y + free(sum((parts[i] for i in range(k) if not touching[i] and i not in back),
                     np.zeros(blocks.shape[2])))
    if back and reapproach_m_s > 0:
        rows, speeds = [], []
        for i in back:
            d = tips[i] @ parts[i]  # where the force term moves the tip: toward the surface
            if norm(d) > 1e-12:
                rows.append(np.vstack([free(r) for r in tips[i]]))
                speeds.append(reapproach_m_s * d / norm(d))
        if rows:
            y = y + free(damped_solve(np.vstack(rows), np.concatenate(speeds), damping, threshold))
    return y


def cap_speed(c: np.ndarray, tips: list[np.ndarray], v_max: float) -> np.ndarray:
    """``c`` (a subordinate's joint velocity) scaled down so that no guarded tip moves faster
    than ``v_max`` [m/s]."""
    if v_max <= 0 or not tips:
        return c
    fastest = max(norm(j @ c) for j in tips)
    return c * (v_max / fastest) if fastest > v_max else c
