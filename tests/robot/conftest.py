"""Shared set-ups for the robot tests: worlds with a servo, and a guarded fingertip press."""

from __future__ import annotations

import numpy as np

from cbl.robot import names
from cbl.robot.resources import CONTACTS, contact_frame


def arm_dofs(contact: str) -> tuple[str, ...]:
    """The seven arm joints that move ``contact``."""
    return names.arm_joints(CONTACTS[contact][0])


def tip_jacobian(servo, contact: str) -> np.ndarray:
    """3 x 7 linear Jacobian of a fingertip centre over its arm joints, at the measured q."""
    kin, world = servo.kin, servo.world
    q, _ = world.joint_state()
    q_pin = np.zeros(kin.nq)
    q_pin[servo._pin_order] = q
    jac = kin.frame_jacobian(q_pin, contact_frame(contact))[:3]
    return jac[:, [kin.index(j) for j in arm_dofs(contact)]]


def press_tip(world, servo, cells, contact: str, direction, *, speed_m_s: float = 0.02,
          force_n: float = 2.0, timeout_s: float = 3.0, period_s: float = 0.005) -> bool:
    """Move a fingertip along ``direction`` (world) until its load cell reads ``force_n``,
    then hold for 0.3 s. Returns whether the force was reached."""
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    steps = int(round(period_s / world.timestep_s))
    dofs = arm_dofs(contact)
    t = 0.0
    while t < timeout_s:
        if np.linalg.norm(cells.read(contact).force_n) >= force_n:
            world.settle(0.3)
            return True
        jac = tip_jacobian(servo, contact)
        dq = jac.T @ np.linalg.solve(jac @ jac.T + 1e-6 * np.eye(3),
                                     direction * speed_m_s * period_s)
        servo.command_delta(dict(zip(dofs, dq)))
        world.step(steps)
        t += period_s
    return False


import pytest  # noqa: E402


@pytest.fixture(scope="module")
def kin():
    """The Pinocchio model of the default Dexter."""
    from cbl.robot.kinematics import Kinematics

    return Kinematics()


@pytest.fixture
def world():
    """A fresh world with a servo holding the ready pose."""
    from cbl.sim.servo import JointServo
    from cbl.sim.world import World

    w = World()
    w.servo = JointServo(w)
    yield w
    w.close()


@pytest.fixture
def press():
    """The guarded fingertip press :func:`press_tip`."""
    return press_tip
