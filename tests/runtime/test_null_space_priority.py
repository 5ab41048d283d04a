"""Priority of subject-to compositions (eq. 3.30-3.31) holds in both null-space modes, with
pseudo-inverse effectors too: on seeded random arm configurations a subordinate never changes a
superior's first-order progress. Kinematics only (Pinocchio), no simulation."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.compiler.api import check_source
from cbl.robot.coupling import actuated_dofs, actuated_from_full, coupling_matrix
from cbl.robot.kinematics import Kinematics
from cbl.runtime.compose import Evaluator
from cbl.runtime.execute import plan_primitives
from cbl.runtime.program import Program
from cbl.runtime.settings import Settings
from cbl.runtime.state import Cycle

# highest priority on the right: r1's position, then r1's orientation, then r2's position
PROGRAM = """use dexter
const a = [0.45, -0.35, 1.00]
const b = [0.60, -0.10, 0.80]
const o = [0.3, -0.2, 0.5]
run phi_p|tau_p(r2)^sigma_p(r2)(b) <| phi_p|tau_p(r1)^sigma_p(r1)(a) timeout 1
run phi_p|tau_p(r2)^sigma_p(r2)(b) <| phi_r|tau_r(r1)^sigma_r(r1)(o) <| phi_p|tau_p(r1)^sigma_p(r1)(a) timeout 1
"""
SEEDS = range(40)


class KinematicRobot:
    """What a :class:`cbl.runtime.state.Cycle` needs of the robot, from Pinocchio alone."""

    def __init__(self):
        import pinocchio as pin

        self.pin = pin
        self.kin = Kinematics()
        self.dofs = actuated_dofs()
        self.n = len(self.dofs)
        self.dof_index = {d: i for i, d in enumerate(self.dofs)}
        self._readout = np.zeros((self.n, self.kin.nq))
        for j, joint in enumerate(self.kin.joint_names):
            for d, v in actuated_from_full({joint: 1.0}).items():
                if v:
                    self._readout[self.dof_index[d], j] = v
        self._s = coupling_matrix(self.kin.joint_names, None, self.dofs)

    def coupling(self) -> np.ndarray:
        return self._s

    def cycle(self, rng: np.random.Generator) -> Cycle:
        """A cycle at a random configuration inside the joint limits."""
        lo, hi = self.kin.lower, self.kin.upper
        q = lo + rng.uniform(0.1, 0.9, size=lo.shape) * (hi - lo)
        self.pin.computeJointJacobians(self.kin.model, self.kin.data, q)
        self.pin.updateFramePlacements(self.kin.model, self.kin.data)
        return Cycle(self, q, {}, 0.0)


@pytest.fixture(scope="module")
def robot():
    return KinematicRobot()


def progress_losses(robot, null_space: str) -> list[list[float]]:
    """Per step and seed, the largest relative loss of any term's first-order progress when the
    terms below it are added: 1 - (g_k . y_all) / (g_k . y_1..k), g_k = J_k^T grad_k."""
    settings = Settings(null_space=null_space)
    program = Program(check_source(PROGRAM, "p.cbl"), settings)
    evaluator = Evaluator(settings)
    losses = []
    for step in program.steps:
        terms = step.plan.terms  # highest priority first
        worst = []
        for seed in SEEDS:
            cycle = robot.cycle(np.random.default_rng(seed))
            per_term = []
            for k in range(1, len(terms)):
                records: dict = {}
                upto = evaluator.subject_to(type(step.plan)(terms[:k], step.plan.span), cycle, None, records)[0]
                full = evaluator.subject_to(step.plan, cycle, None, {})[0]
                for sup in terms[:k]:
                    g = descent_gradient(evaluator, sup, cycle)
                    base = float(g @ upto)
                    per_term.append(1 - float(g @ full) / base if abs(base) > 1e-9 else 0.0)
            worst.append(max(per_term))
        losses.append(worst)
    return losses


def descent_gradient(evaluator, p, cycle) -> np.ndarray:
    """J^T K e: the joint direction along which the term's potential falls fastest."""
    x = p.sensor.read(cycle)
    e = p.potential.difference(evaluator.reference(p, cycle, x, {}), x)
    return p.effector.jacobian(cycle).T @ p.potential.gradient(e, p.gain)


@pytest.mark.parametrize("null_space", ["gradient", "task"])
def test_subordinates_never_take_a_superiors_progress(robot, null_space):
    """With pseudo-inverse position and orientation effectors, in gradient and in task mode, adding
    subordinates leaves each superior's first-order progress unchanged (to 1e-6, two and three
    levels, 40 seeded configurations)."""
    program = Program(check_source(PROGRAM, "p.cbl"), Settings(null_space=null_space))
    assert {p.inverse for s in program.steps for p in plan_primitives(s.plan)} == {"pinv"}
    two, three = progress_losses(robot, null_space)
    assert max(abs(v) for v in two) < 1e-6, max(two)
    assert max(abs(v) for v in three) < 1e-6, max(three)
