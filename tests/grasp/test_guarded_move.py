"""The guarded move (eq. 5.13) on the simulated table: the position term aimed 25 cm below the
table top must not press the fingertips past kappa_gm once they have touched
(cbl/runtime/guarded.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet")

from cbl.compiler.bind import bind, load_template  # noqa: E402
from cbl.experiments.start_pose import StartPose, grasp_params, solve_start  # noqa: E402
from cbl.experiments.templates import points  # noqa: E402
from cbl.robot.resources import contact_frame  # noqa: E402
from cbl.runtime.execute import Executor  # noqa: E402
from cbl.runtime.program import Program  # noqa: E402
from cbl.runtime.state import Robot  # noqa: E402
from cbl.sim.scene_world import SceneWorld  # noqa: E402
from cbl.world.scene import load_scene  # noqa: E402

NAMES = ("r1", "r2", "r3")
KAPPA_GM_N = 0.5  # the prelude's kappa_gm
PROGRAM = Path(__file__).with_name("data") / "guarded_table.cbl"


@pytest.fixture(scope="module", params=[0.05, 0.12], ids=["5cm", "12cm"])
def pressed(request):
    """Run the guarded move with the runtime's default settings from ``request.param`` above
    the table; return per-cycle simulated time and each tip's load-cell force magnitude [s, N],
    and the step's status."""
    scene = load_scene("scenes/empty.json")
    sw = SceneWorld(scene, grasp_params())
    try:
        robot = Robot(sw)
        top = robot.params.layout.table_top_z_m
        centre = np.array([0.5, -0.15, 0.0])
        q, err = solve_start(robot.kin, robot.params, StartPose(0.0, 0.0, (0.0, 0.0), top + request.param), centre)
        assert err < 1e-4
        sw.world.set_joint_positions({n: float(q[robot.kin.index(n)]) for n in sw.world.movable_joints})
        sw.servo.hold_current()
        sw.world.step(100)
        tips = [robot.kin.frame_pose(q, contact_frame(n)).position for n in NAMES]
        below = [t - np.array([0.0, 0.0, request.param + 0.25]) for t in tips]  # 25 cm under the top
        program = Program(bind(load_template(PROGRAM), points("gm", NAMES, below)), robot.settings, scene)
        ex = Executor(robot, program.settings, program.objectives)
        log = []

        def record():
            c = robot.sense()
            log.append([robot.time_s] + [float(np.linalg.norm(c.readings[n].force_n)) for n in NAMES])

        (step,) = program.steps
        outcome = ex.run_step(step.plan, None, step.timeout_s, on_cycle=record)
        return np.array(log), str(outcome.status), request.param
    finally:
        sw.close()


@pytest.mark.sim
def test_guarded_move_keeps_each_tip_under_twice_kappa_gm_from_50_ms_after_contact(pressed):
    """Every tip strikes the table; from 50 ms after its first contact to the end of the step
    its force stays at or under 2 kappa_gm, and the step converges with every tip within phi_f's
    low error (0.15 N) of kappa_gm. Measured: impact peaks 1.4-11.0 N (5 cm, issue 13's case)
    and 7.1-11.2 N (12 cm), at most 0.62 and 0.88 N from 50 ms, every tip at 0.46-0.54 N at
    the end, converged after 2.4 and 3.6 s. Before cbl/runtime/guarded.py: impacts 35-37 N
    (5 cm) and 34-39 N (12 cm), 6.7 and 13.6 N 50 ms after contact, and from 12 cm the step
    stalled with one tip never holding (0.01 N) while another pressed 0.99 N."""
    log, status, height = pressed
    t = log[:, 0]
    for k in range(len(NAMES)):
        f = log[:, k + 1]
        touched = np.nonzero(f > 0.25)[0]
        assert len(touched), f"{NAMES[k]} never touched the table"
        after = f[t >= t[touched[0]] + 0.05]
        assert after.max() <= 2 * KAPPA_GM_N, f"{NAMES[k]}: {after.max():.2f} N"
    assert np.abs(log[-1, 1:] - KAPPA_GM_N).max() <= 0.15
    assert status == "converged", f"from {height * 100:.0f} cm: {status}"
