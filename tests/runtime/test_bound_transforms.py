"""A bound sensor or effector reads what its implementation reads: the one-leaf shortcut for a
single physical resource gives the implementation's own value, bit for bit, and a virtual
contact goes through the implementation's weighted average."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.sim
def test_single_member_shortcut_reads_what_the_implementation_reads():
    from cbl.compiler.api import check_source
    from cbl.runtime.compose import Evaluator
    from cbl.runtime.plan import PlanContext, lower
    from cbl.runtime.settings import Settings
    from cbl.runtime.state import Robot
    from cbl.sim.scene_world import SceneWorld
    from cbl.world.scene import Scene

    sw = SceneWorld(Scene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}}))
    try:
        robot = Robot(sw, Settings())
        text = ("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])"
                " <| phi_p|tau_p(r23)^sigma_p(r23)([0.45, -0.3, 0.9])"
                " <| phi_k|tau_k(right_arm)^sigma_k(right_arm)\n")
        check = check_source(text, "bound.cbl")
        assert not check.errors
        plan = lower(check.steps[0].controller, PlanContext(check.scope, settings=robot.settings))
        terms = {p.sensor.text: p for p in plan.terms}
        one, virtual, joints = (next(p for t, p in terms.items() if key in t) for key in ("(r1)", "(r23)", "right_arm"))
        assert one.sensor._leaf == "r1" and one.effector._leaf == "r1"
        assert virtual.sensor._leaf is None and virtual.effector._leaf is None  # r23 = (r2 + r3) / 2
        assert joints.sensor._leaf is None  # sigma_k reads the arm's joints, not a leaf
        cycle = robot.sense()
        for p in (one, virtual, joints):
            np.testing.assert_array_equal(p.sensor.read(cycle), np.asarray(p.sensor.impl.read(cycle, p.sensor.resources), float))
            np.testing.assert_array_equal(p.effector.jacobian(cycle),
                                          np.asarray(p.effector.impl.jacobian(cycle, p.effector.resources), float))
        assert one.sensor.always_has_value and joints.sensor.always_has_value
        records: dict = {}
        Evaluator(robot.settings).output(plan, cycle, None, records)
        assert all(np.isfinite(rec.error) for _, rec in records.values())
    finally:
        sw.close()
