"""The sliding grasp pi_sgx|(r1, r23) (eq. 4.31) on the simulated towel roll, from the open hand
placed above the roll with its fingertips about 5 mm from the surface (the set-up knows where the
roll is; the controllers see only the load cells)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("pybullet")

from cbl.compiler.api import check_source  # noqa: E402
from cbl.experiments.start_pose import StartPose, grasp_params, solve_start  # noqa: E402
from cbl.robot.resources import contact_frame  # noqa: E402
from cbl.runtime.execute import Executor  # noqa: E402
from cbl.runtime.program import Program  # noqa: E402
from cbl.runtime.settings import Override, Settings  # noqa: E402
from cbl.runtime.state import Robot  # noqa: E402
from cbl.sim.scene_world import SceneWorld  # noqa: E402
from cbl.world.scene import load_scene  # noqa: E402

GM = "pi_gm.phi_p"


@pytest.fixture(scope="module")
def slid():
    """Run guarded move then 8 s of sliding; return per-cycle contact states and residuals."""
    scene = load_scene("scenes/towel_roll.json")
    sw = SceneWorld(scene, grasp_params())
    robot = Robot(sw, Settings(overrides={GM: Override(gain=1.5)}))
    axis, _ = sw.world.object_pose("roll")
    q, _ = solve_start(robot.kin, robot.params, StartPose(0.0, 0.0, (0.0, 0.0), 0.89), axis)
    sw.world.set_joint_positions({n: float(q[robot.kin.index(n)]) for n in sw.world.movable_joints})
    sw.servo.hold_current()
    sw.world.step(100)
    tips = [robot.kin.frame_pose(q, contact_frame(n)).position for n in ("r1", "r2", "r3")]
    gm = []
    for p in tips:
        h = np.array([axis[0] - p[0], axis[1] - p[1], 0.0])
        gm.append(p + 0.02 * h / np.linalg.norm(h))
    vec = ", ".join("[" + ", ".join(f"{v:.4f}" for v in p) + "]" for p in gm)
    text = ("use dexter\nobjective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)\n"
            f"run pi_gm|(r1, r2, r3)({vec}) timeout 3\nrun pi_sgx|(r1, r23) timeout 8\n")
    check = check_source(text, "slide.cbl")
    program = Program(check, robot.settings, scene)
    ex = Executor(robot, program.settings, program.objectives)
    gm_step, slide_step = program.steps
    ex.run_step(gm_step.plan, None, gm_step.timeout_s)
    log = []
    step = robot.step

    def logged(seconds):
        step(seconds)
        c = robot.sense()
        r = c.readings
        log.append((r["r1"].in_contact, r["r2"].in_contact or r["r3"].in_contact,
                    float(np.linalg.norm(r["r1"].force_n)),
                    float(np.linalg.norm(r["r2"].force_n + r["r3"].force_n))))
    robot.step = logged
    ex.run_step(slide_step.plan, None, slide_step.timeout_s)
    fr, mr = ex.tracks[0], ex.tracks[1]  # the two terms of "grasped"
    moved = float(np.linalg.norm(sw.world.object_pose("roll")[0] - axis))
    sw.close()
    return log, fr, mr, moved


@pytest.mark.sim
def test_sliding_reaches_low_residuals(slid):
    """The force residual falls under 0.1 and the moment residual under 0.005 N m while both
    virtual fingers touch, and the roll is not pushed away (< 1 cm)."""
    _, fr, mr, moved = slid
    e_fr, e_mr = np.array(fr.errors), np.array(mr.errors)
    ok = np.isfinite(e_fr) & (e_fr < 0.1) & np.isfinite(e_mr) & (e_mr < 0.005)
    assert ok.mean() > 0.5
    assert moved < 0.01


@pytest.mark.sim
def test_sliding_keeps_contact_with_a_light_force(slid):
    """During sliding both virtual fingers touch almost always, each pressing between 0.3 and
    2.5 N (kappa_f = 1 N)."""
    log, *_ = slid
    a = np.array(log[100:], float)  # after the 0.5 s ramp
    both = (a[:, 0] > 0) & (a[:, 1] > 0)
    assert both.mean() > 0.9
    assert np.percentile(a[both, 2], 5) > 0.3 and np.percentile(a[both, 2], 95) < 2.5
    assert np.percentile(a[both, 3], 5) > 0.3 and np.percentile(a[both, 3], 95) < 2.5
