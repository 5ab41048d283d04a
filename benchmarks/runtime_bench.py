"""Per-cycle cost of compiled controllers next to a fair hand-written numpy + Pinocchio loop of
the same control law, in the same process (a benchmark, not a timed test).

    .venv/bin/python benchmarks/runtime_bench.py

The hand-written loop is what a person would write for one law: it reads the joint positions
and runs the kinematics (no load cells: the law uses no force), keeps the finger coupling S as
a constant, and maps gradients by a solve-based damped least squares J^T (J J^T + lambda^2 I)^-1
and projects by solving against the superior rows. Both sides run the same law with the same
gains, damping and targets, and every run checks that they give the same command (to 1e-9).
Timings are medians of interleaved blocks (compiled, hand-written, compiled, ...), so a shared
machine's load falls on both alike; the physics step is excluded. ``pi_sgx|(r1, r23)`` is not
here: its law (shared member forces, direction null spaces, a nested reference) has no
hand-written counterpart yet.
"""

from __future__ import annotations

import os
import statistics
import time

import numpy as np

from cbl.compiler.api import check_source
from cbl.robot.resources import ACTUATED_GROUPS, contact_frame
from cbl.runtime.compose import Evaluator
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
        return ev.output(node, c, None, {})[0]  # no joint locked, as Executor.joint_command passes

    return cycle


class HandSense:
    """The hand-written loop's sensing: joint positions and Pinocchio's kinematics only."""

    def __init__(self, robot):
        self.robot, self.kin, self.pin = robot, robot.kin, robot.pin
        self.rows = robot._pin_of_movable  # noqa: SLF001 - the same joint order as Robot.sense
        self.S = robot.coupling()  # constant: no clutch breaks away in free space

    def __call__(self) -> np.ndarray:
        r = self.robot
        q_movable, _ = r.world.joint_state()
        q = np.zeros(self.kin.nq)
        q[self.rows] = q_movable
        self.pin.computeJointJacobians(self.kin.model, self.kin.data, q)
        self.pin.updateFramePlacements(self.kin.model, self.kin.data)
        return q

    def jacobian(self, fid: int) -> np.ndarray:
        lw = self.pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        return self.pin.getFrameJacobian(self.kin.model, self.kin.data, fid, lw)[:3] @ self.S


def dls(j: np.ndarray, g: np.ndarray, damping: float) -> np.ndarray:
    """J^T (J J^T + lambda^2 I)^-1 g."""
    return j.T @ np.linalg.solve(j @ j.T + damping ** 2 * np.eye(j.shape[0]), g)


def project(rows: np.ndarray, x: np.ndarray) -> np.ndarray:
    """x minus its component in the row space of full-rank ``rows``."""
    return x - rows.T @ np.linalg.solve(rows @ rows.T, rows @ x)


def hand_reach(robot, s):
    sense = HandSense(robot)
    fid = robot.kin.model.getFrameId(contact_frame("r1"))
    target = np.array([0.5, -0.3, 0.9])

    def cycle():
        sense()
        x = robot.kin.data.oMf[fid].translation
        return dls(sense.jacobian(fid), 4.0 * (target - x), s.damping)

    return cycle


def hand_chain(robot, s):
    sense = HandSense(robot)
    kin = robot.kin
    f1, f2 = (kin.model.getFrameId(contact_frame(c)) for c in ("r1", "r2"))
    t1, t2 = np.array([0.5, -0.3, 0.9]), np.array([0.45, -0.3, 0.9])
    idx = np.array([robot.dof_index[d] for d in ACTUATED_GROUPS["right_arm"]])
    mid = (robot.lower[idx] + robot.upper[idx]) / 2
    readout = robot._readout[idx]  # noqa: SLF001 - actuated coordinates of the arm's joints
    shrink = 1.0 / (1.0 + s.damping ** 2)  # the selection's damped inverse is sel^T / (1 + lambda^2)

    def cycle():
        q = sense()
        j1, j2 = sense.jacobian(f1), sense.jacobian(f2)
        g1 = dls(j1, 4.0 * (t1 - kin.data.oMf[f1].translation), s.damping)
        g2 = dls(j2, 4.0 * (t2 - kin.data.oMf[f2].translation), s.damping)
        g3 = np.zeros(robot.n)
        g3[idx] = shrink * 1.5 * (mid - readout @ q)
        return g1 + project(j1, g2) + project(np.vstack([j1, j2]), g3)

    return cycle


def per_cycle_us(fn, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n * 1e6


def compare(a_fn, b_fn, blocks: int = 7, n: int = N // 7) -> tuple[float, float]:
    """Median per-cycle cost [us] of each, over interleaved blocks."""
    for _ in range(50):
        a_fn(), b_fn()
    a, b = [], []
    for _ in range(blocks):
        a.append(per_cycle_us(a_fn, n))
        b.append(per_cycle_us(b_fn, n))
    return statistics.median(a), statistics.median(b)


def main() -> None:
    s = Settings()
    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    robot = Robot(sw, s)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; medians of interleaved blocks")
    for name, text, hand in (("reach", REACH, hand_reach), ("three-level chain", CHAIN, hand_chain)):
        comp, fair = compiled(robot, text, s), hand(robot, s)
        diff = float(np.max(np.abs(comp() - fair())))
        if diff > 1e-9:
            raise SystemExit(f"{name}: compiled and hand-written commands differ by {diff:.3g}")
        a, b = compare(comp, fair)
        print(f"{name:18s} compiled {a:7.1f} us/cycle   hand-written {b:7.1f} us/cycle   ratio {a / b:.2f}"
              f"   (same command: max |difference| {diff:.1e} rad/s)")
    sw.close()


if __name__ == "__main__":
    main()
