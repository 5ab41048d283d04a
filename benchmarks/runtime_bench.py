"""Per-cycle cost of compiled controllers next to a fair hand-written numpy + Pinocchio loop of
the same control law, and against the compiled controller of a base commit (a benchmark, not a
timed test).

    .venv/bin/python benchmarks/runtime_bench.py [--rounds 3] [--base 0e6ec6d]

The hand-written loop is what a person would write for one law: it reads the joint positions
and runs the kinematics (and only the load cells the law uses: none for the reach and the
chain), keeps the finger coupling S as a constant, and maps gradients by a solve-based damped least squares J^T (J J^T + lambda^2 I)^-1
and projects by solving against the superior rows. Both sides run the same law with the same
gains, damping and targets, and every run checks that they give the same command (to 1e-9).

Each round runs this script twice in a fresh process, once on this checkout and once on the base
commit (a ``git worktree`` under the temp folder, on ``PYTHONPATH``); within a process the
compiled and hand-written loops alternate in blocks, so a shared machine's load falls on both
alike. Printed per controller: the medians of CPU time per cycle (``time.process_time``, which
other processes' load inflates less than wall time) and of wall time, the compiled/hand-written
ratio, and this checkout's speed-up over the base. The physics step is excluded.
``pi_sgx|(r1, r23)`` (eq. 4.31: shared member forces, direction null spaces, a nested grasp
reference) runs on the sliding grasp's final contact state, its hand-written loop reading the
three load cells it uses.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from cbl.compiler.api import check_source
from cbl.robot.resources import ACTUATED_GROUPS, contact_frame
from cbl.runtime.compose import Evaluator
from cbl.runtime.execute import Executor
from cbl.runtime.linalg import skew, tangent_basis
from cbl.runtime.plan import PlanContext, lower
from cbl.runtime.preflight import preflight
from cbl.runtime.program import Program
from cbl.runtime.settings import Settings, load_settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import Scene
from timing import base_tree  # benchmarks/timing.py, next to this script

REACH = "phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])"
CHAIN = ("phi_k|tau_k(right_arm)^sigma_k(right_arm) <| phi_p|tau_p(r2)^sigma_p(r2)([0.45, -0.3, 0.9]) "
         "<| phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])")
N = 2000
ROOT = Path(__file__).resolve().parent.parent
BASE = "0e6ec6d"  # the commit before the control-loop work of issue 12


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


def grasp_state():
    """The sliding grasp (``programs/sliding_grasp.cbl``, its settings) run to its end, where
    its last step's ``pi_sgx|(r1, r23)`` has all three fingertips on the towel roll (at the
    step's start r2 is still off it); the world is then left as it is (no physics step), so
    every cycle sees the same contact state."""
    path = Path.cwd() / "programs" / "sliding_grasp.cbl"
    check = check_source(path.read_text(), str(path))
    pre = preflight(check, str(path), None, default_robot="dexter")
    settings = load_settings(path.with_suffix(".settings.json"))
    program = Program(check, settings, pre.scene)
    sw = SceneWorld(pre.scene, seed=0)
    robot = Robot(sw, settings)
    executor = Executor(robot, settings, program.objectives)
    for ls in program.steps:
        ls.run(executor)
    readings = robot.sense().readings
    if any(readings[c].estimate is None for c in ("r1", "r2", "r3")):
        raise SystemExit("pi_sgx: a fingertip is off the roll at the end of the sliding grasp")
    return sw, robot, settings, program.steps[-1].plan


def compiled_plan(robot, plan, settings):
    ev = Evaluator(settings)

    def cycle():
        return ev.output(plan, robot.sense(), None, {})[0]

    return cycle


def gains(plan) -> dict[str, float]:
    """The gain of each potential in the lowered pi_sgx (the hand-written loop's constants)."""
    found: dict[str, float] = {}

    def walk(node):
        for t in getattr(node, "terms", ()):
            walk(t)
        if hasattr(node, "gain"):
            found.setdefault(node.potential.name, node.gain)
            if node.reference is not None and hasattr(node.reference, "node"):
                walk(node.reference.node)
            for a in getattr(node.reference, "args", ()):
                walk(a)

    walk(plan)
    return found


def hand_sgx(robot, s, plan):
    """pi_sgx|(r1, r23) = pi_s|(r1, r23)(pi_gx|(r1, r23)^(r1, r23)) (eq. 4.31) written out: the
    load cells of r1, r2, r3 and the kinematics; r23 the average of r2 and r3 (eq. 4.32)."""
    sense = HandSense(robot)
    kin, world, cells = robot.kin, robot.world, robot.cells
    pb, cid = world.pb, world.cid
    tips = ("r1", "r2", "r3")
    joints = [cells._joints[c] for c in tips]  # noqa: SLF001 - the load cells' joints
    fids = [kin.model.getFrameId(contact_frame(c)) for c in tips]
    k = gains(plan)
    g_p, g_f, g_fr, g_mr = k["phi_p"], k["phi_f"], k["phi_fr"], k["phi_mr"]
    stiff = robot.stiffness
    kappa_f, horizon, damping = 1.0, s.nested_horizon_s, s.damping

    def unit(v):
        n = float(np.linalg.norm(v))
        return v / n if n > 1e-9 else v

    def cycle():
        sense()
        states = pb.getJointStates(world.robot_id, joints, physicsClientId=cid)
        links = pb.getLinkStates(world.robot_id, joints, computeForwardKinematics=True, physicsClientId=cid)
        rd = [cells._reading(c, st[2], ln[4], ln[5]) for c, st, ln in zip(tips, states, links)]  # noqa: SLF001
        est = [r.estimate for r in rd]
        # Contact points, normals, forces of the two virtual fingers r1 and r23 (all touching).
        pts = [e.point_world for e in est]
        nrm = [np.asarray(e.normal_world, float) for e in est]
        force = [-(r.rotation @ r.force_n) for r in rd]
        p1, p23 = pts[0], 0.5 * pts[1] + 0.5 * pts[2]
        n1, n23 = nrm[0], unit(0.5 * nrm[1] + 0.5 * nrm[2])
        # pi_gx: phi_fr|tau_frx (highest) then phi_mr|tau_mrx, by the transpose (eq. 4.27-4.30).
        t1, t23 = tangent_basis(unit(n1)), tangent_basis(unit(n23))
        p1t, p23t = t1 @ t1.T, t23 @ t23.T
        e_fr = -(n1 + n23)
        y_fr = np.concatenate([-p1t.T @ (g_fr * e_fr), -p23t.T @ (g_fr * e_fr)])
        c = (p1 + p23) / 2
        e_mr = -(np.cross(p1 - c, n1) + np.cross(p23 - c, n23))
        j_mr = np.hstack([-skew(unit(n1)) @ p1t, -skew(unit(n23)) @ p23t])
        y_gx = y_fr + project(y_fr[None, :], j_mr.T @ (g_mr * e_mr))
        # pi_s: phi_f|tau_f (highest, forces kappa_f sigma_n shared by the members) then phi_p.
        J = [sense.jacobian(f) for f in fids]
        ref1, ref23 = kappa_f * n1, kappa_f * n23
        y = (J[0] / stiff).T @ (g_f * (ref1 - force[0]))
        rows = [unit(ref1) @ J[0]]
        size = float(np.linalg.norm(ref23))
        for m in (1, 2):  # each member pushes the virtual finger's force along its own normal
            push = np.sign(float(ref23 @ n23)) * size * nrm[m]
            y = y + (J[m] / stiff).T @ (g_f * (0.5 * push - force[m]))
            rows.append(unit(push) @ J[m])
        x = np.concatenate([kin.data.oMf[fids[0]].translation, 0.5 * kin.data.oMf[fids[1]].translation
                            + 0.5 * kin.data.oMf[fids[2]].translation])
        e_p = (x + horizon * y_gx) - x
        j_p = np.vstack([J[0], 0.5 * J[1] + 0.5 * J[2]])
        return y + project(np.vstack(rows), dls(j_p, g_p * e_p, damping))

    return cycle


def per_cycle_us(fn, n: int) -> tuple[float, float]:
    """CPU and wall time of one call of ``fn`` [us], over ``n`` calls."""
    c, t = time.process_time(), time.perf_counter()
    for _ in range(n):
        fn()
    return (time.process_time() - c) / n * 1e6, (time.perf_counter() - t) / n * 1e6


def compare(a_fn, b_fn, blocks: int = 7, n: int = N // 7) -> dict[str, list[tuple[float, float]]]:
    """Per-cycle (CPU, wall) [us] of each, per interleaved block."""
    for _ in range(50):
        a_fn(), b_fn()
    out: dict[str, list[tuple[float, float]]] = {"compiled": [], "hand": []}
    for _ in range(blocks):
        out["compiled"].append(per_cycle_us(a_fn, n))
        out["hand"].append(per_cycle_us(b_fn, n))
    return out


CONTROLLERS = (("reach", REACH, hand_reach), ("three-level chain", CHAIN, hand_chain))
SGX = "pi_sgx|(r1, r23)"


def measure() -> dict:
    """One process's blocks for every controller, with its commands."""
    s = Settings()
    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    robot = Robot(sw, s)
    out = {}

    def run(name, comp, fair):
        command = comp()
        diff = float(np.max(np.abs(command - fair())))
        if diff > 1e-9:
            raise SystemExit(f"{name}: compiled and hand-written commands differ by {diff:.3g}")
        out[name] = {"blocks": compare(comp, fair), "diff": diff, "command": command.tolist()}

    for name, text, hand in CONTROLLERS:
        run(name, compiled(robot, text, s), hand(robot, s))
    sw.close()
    sw, robot, s, plan = grasp_state()
    run(SGX, compiled_plan(robot, plan, s), hand_sgx(robot, s, plan))
    sw.close()
    return out


def run_child(tree: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree))
    proc = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--child"], cwd=tree, env=env,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{tree}: exit {proc.returncode}\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3, help="processes per side (default %(default)s)")
    ap.add_argument("--base", default=BASE, help="base commit (default %(default)s)")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        print(json.dumps(measure()))
        return
    sides = {"base": base_tree(a.base), "this": ROOT}
    runs: dict[str, list[dict]] = {k: [] for k in sides}
    for _ in range(a.rounds):
        for side, tree in sides.items():
            runs[side].append(run_child(tree))
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {a.rounds} processes per side, "
          f"medians of {7 * a.rounds} interleaved blocks of {N // 7} cycles; base {a.base}")
    print(f"{'':18s} {'compiled':>17s} {'hand-written':>17s} {'ratio':>11s} {'base compiled':>17s} "
          f"{'base ratio':>11s} {'speed-up':>11s}")
    print(f"{'us/cycle':18s} {'CPU':>8s} {'wall':>8s} {'CPU':>8s} {'wall':>8s} {'CPU':>5s} {'wall':>5s} "
          f"{'CPU':>8s} {'wall':>8s} {'CPU':>5s} {'wall':>5s} {'CPU':>5s} {'wall':>5s}")
    for name in [c[0] for c in CONTROLLERS] + [SGX]:
        med = {}
        for side in sides:
            for who in ("compiled", "hand"):
                blocks = [b for r in runs[side] for b in r[name]["blocks"][who]]
                med[side, who] = tuple(statistics.median(b[i] for b in blocks) for i in (0, 1))
        (tc, tw), (hc, hw) = med["this", "compiled"], med["this", "hand"]
        (bc, bw), (bhc, bhw) = med["base", "compiled"], med["base", "hand"]
        diff = max(r[name]["diff"] for side in sides for r in runs[side])
        base = ""
        if name != SGX:  # pi_sgx runs on each side's own end state of the sliding grasp
            this_cmd, base_cmd = (np.array(runs[side][0][name]["command"]) for side in ("this", "base"))
            base = f"; as the base's compiled controller to {float(np.max(np.abs(this_cmd - base_cmd))):.1e} rad/s"
        print(f"{name:18s} {tc:8.1f} {tw:8.1f} {hc:8.1f} {hw:8.1f} {tc / hc:5.2f} {tw / hw:5.2f} "
              f"{bc:8.1f} {bw:8.1f} {bc / bhc:5.2f} {bw / bhw:5.2f} {bc / tc:4.2f}x {bw / tw:4.2f}x")
        print(f"{'':18s} same command as the hand-written loop to {diff:.1e} rad/s{base}")


if __name__ == "__main__":
    main()
