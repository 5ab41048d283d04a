"""Per-cycle cost of compiled controllers next to a hand-written numpy + Pinocchio loop of the
same control law, in the same process (issue 4 benchmark; not a timed test).

    .venv/bin/python benchmarks/runtime_bench.py

Both sides sense the same state (joint read, Pinocchio Jacobians, load cells) and compute the
joint displacement; the physics step is excluded. The sliding grasp controller is left out until
the front end passes vocabulary constants (kappa_f) to programs.
"""

from __future__ import annotations

import time

import numpy as np

from cbl.compiler.api import check_source
from cbl.robot.resources import ACTUATED_GROUPS, contact_frame
from cbl.runtime.compose import Evaluator
from cbl.runtime.linalg import damped_pinv, project_out
from cbl.runtime.plan import PlanContext, lower
from cbl.runtime.settings import Settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import Scene

REACH = "phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])"
CHAIN = ("phi_k|tau_k(right_arm)^sigma_k(right_arm) <| phi_p|tau_p(r2)^sigma_p(r2)([0.45, -0.3, 0.9]) "
         "<| phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])")
N = 2000


def compiled(robot, text, settings):
    check = check_source(f"use dexter\nrun {text}\n", "bench.cbl")
    node = lower(check.steps[0].controller, PlanContext(check.scope, settings=settings))
    ev = Evaluator(settings)

    def cycle():
        c = robot.sense()
        return ev.output(node, c, np.ones(robot.n), {})[0]

    return cycle


def hand_reach(robot, s):
    kin, pin = robot.kin, robot.pin
    fid = kin.model.getFrameId(contact_frame("r1"))
    target = np.array([0.5, -0.3, 0.9])

    def cycle():
        c = robot.sense()
        j = pin.getFrameJacobian(kin.model, kin.data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:3] @ robot.coupling()
        x = kin.data.oMf[fid].translation
        return damped_pinv(j, s.damping, s.singular_value_threshold) @ (4.0 * (target - x)), c

    return cycle


def hand_chain(robot, s):
    kin, pin = robot.kin, robot.pin
    f1, f2 = (kin.model.getFrameId(contact_frame(c)) for c in ("r1", "r2"))
    t1, t2 = np.array([0.5, -0.3, 0.9]), np.array([0.45, -0.3, 0.9])
    idx = np.array([robot.dof_index[d] for d in ACTUATED_GROUPS["right_arm"]])
    mid = (robot.lower[idx] + robot.upper[idx]) / 2
    sel = np.zeros((7, robot.n))
    sel[np.arange(7), idx] = 1

    def cycle():
        c = robot.sense()
        S = robot.coupling()
        lw = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        j1 = pin.getFrameJacobian(kin.model, kin.data, f1, lw)[:3] @ S
        j2 = pin.getFrameJacobian(kin.model, kin.data, f2, lw)[:3] @ S
        thr = s.singular_value_threshold
        g1 = damped_pinv(j1, s.damping, thr) @ (4.0 * (t1 - kin.data.oMf[f1].translation))
        g2 = damped_pinv(j2, s.damping, thr) @ (4.0 * (t2 - kin.data.oMf[f2].translation))
        g3 = damped_pinv(sel, s.damping, thr) @ (1.5 * (mid - c.q_act[idx]))
        return g1 + project_out(j1, g2, thr) + project_out(np.vstack([j1, j2]), g3, thr)

    return cycle


def per_cycle_us(fn) -> float:
    for _ in range(50):
        fn()
    t = time.perf_counter()
    for _ in range(N):
        fn()
    return (time.perf_counter() - t) / N * 1e6


def main() -> None:
    s = Settings()
    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    robot = Robot(sw, s)
    for name, text, hand in (("reach", REACH, hand_reach), ("three-level chain", CHAIN, hand_chain)):
        a = per_cycle_us(compiled(robot, text, s))
        b = per_cycle_us(hand(robot, s))
        print(f"{name:18s} compiled {a:7.1f} us/cycle   hand-written {b:7.1f} us/cycle   ratio {a / b:.2f}")
    sw.close()


if __name__ == "__main__":
    main()
