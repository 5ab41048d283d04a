"""A plain term (pseudo-inverse or constant effector, task null space, fixed reference), and a
subject-to list of plain terms, is evaluated by its kernel from the second cycle on
(Evaluator._plain_term, _plain_list): the same command and records to the bit as the general
path, on seeded random arm configurations. Kinematics only."""

from __future__ import annotations

import numpy as np
import pytest

from cbl.compiler.api import check_source
from cbl.runtime.compose import Evaluator
from cbl.runtime.execute import plan_primitives
from cbl.runtime.plan import PlanSubjectTo
from cbl.runtime.program import Program
from cbl.runtime.settings import Settings
from tests.runtime.test_null_space_priority import KinematicRobot

PROGRAM = """use dexter
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9]) timeout 1
run phi_k|tau_k(right_arm)^sigma_k(right_arm) <| phi_p|tau_p(r2)^sigma_p(r2)([0.45, -0.3, 0.9]) <| phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9]) timeout 1
run phi_p|tau_p(r2)^sigma_p(r2)([0.6, -0.1, 0.8]) <| phi_r|tau_r(r1)^sigma_r(r1)([0.3, -0.2, 0.5]) <| phi_p|tau_p({r1, r2, r3})^sigma_p({r1, r2, r3})([0.5, -0.2, 0.9]) timeout 1
"""
SEEDS = range(25)


@pytest.fixture(scope="module")
def robot():
    return KinematicRobot()


def evaluate(evaluator, plan, cycle):
    records: dict = {}
    y = evaluator.output(plan, cycle, None, records)[0]
    return y, {k: (r.error, r.gradient, r.own) for k, (_, r) in records.items()}


@pytest.mark.parametrize("step", range(3))
def test_plain_terms_give_the_general_paths_bits(robot, step):
    settings = Settings()
    plan = Program(check_source(PROGRAM, "p.cbl"), settings).steps[step].plan
    plain = Evaluator(settings)
    evaluate(plain, plan, robot.cycle(np.random.default_rng(1000)))  # the kernels are made here
    lists = {id(plan)} if isinstance(plan, PlanSubjectTo) else set()
    assert set(plain._plain) == {id(p) for p in plan_primitives(plan)} | lists  # noqa: SLF001 - all plain
    for seed in SEEDS:
        general = Evaluator(settings)  # a first cycle takes the general path
        y_general, rec_general = evaluate(general, plan, robot.cycle(np.random.default_rng(seed)))
        y_plain, rec_plain = evaluate(plain, plan, robot.cycle(np.random.default_rng(seed)))
        assert np.array_equal(y_general, y_plain), seed
        assert rec_general == rec_plain, seed


def test_a_cycle_with_locked_dofs_takes_the_general_path(robot):
    """With a joint mask the kernel is not used: the command is the masked one."""
    settings = Settings()
    plan = Program(check_source(PROGRAM, "p.cbl"), settings).steps[0].plan
    evaluator = Evaluator(settings)
    evaluate(evaluator, plan, robot.cycle(np.random.default_rng(0)))
    mask = np.ones(robot.n)
    mask[robot.dof_index["right_j1"]] = 0.0
    cycle = robot.cycle(np.random.default_rng(3))
    y = evaluator.output(plan, cycle, mask, {})[0]
    assert y[robot.dof_index["right_j1"]] == 0.0
    assert not np.array_equal(y, evaluator.output(plan, cycle, None, {})[0])
