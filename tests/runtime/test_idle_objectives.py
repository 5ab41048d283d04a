"""Objectives a step neither runs nor watches are tracked at the idle period, the others every cycle."""

from __future__ import annotations

import numpy as np

from cbl.robot.coupling import actuated_dofs
from cbl.runtime.execute import Executor, idle_every
from cbl.runtime.program import Program
from cbl.runtime.settings import Settings
from tests.runtime.runtime_helpers import check

TEXT = """use dexter
objective watched = phi_k^sigma_k(right_hand)([0.0, 0.5, 0.5, 0.5])
objective idle = phi_k^sigma_k(left_hand)([0.0, 0.5, 0.5, 0.5])
run phi_k|tau_k(right_arm)^sigma_k(right_arm) until watched timeout 1
"""


class _Robot:
    """Just the DOF order the posture sensor reads."""

    dofs = actuated_dofs()
    dof_index = {d: i for i, d in enumerate(dofs)}


class _Cycle:
    """A control cycle with actuated coordinates only (the posture sensor's input)."""

    def __init__(self, t: float):
        self.robot, self.time_s, self.cache = _Robot(), t, {}
        self.q_act = np.full(len(_Robot.dofs), 0.1 * t)


def _executor():
    program = Program(check(TEXT), Settings())
    executor = Executor(None, program.settings, program.objectives)
    for t in executor.tracks:
        t.start_step(t.name.startswith("phi_k^sigma_k(right_arm)"), None)
    return executor


def test_a_cycle_without_idle_objectives_updates_only_running_and_watched_ones():
    """observe(idle=False) records the watched objective and leaves the idle one untouched."""
    executor = _executor()
    watched, idle = executor.objective("watched")[0], executor.objective("idle")[0]
    executor.observe(_Cycle(0.0), {}, False, frozenset({watched.ident}))
    assert watched.times == [0.0] and idle.times == []


def test_the_idle_pass_updates_only_idle_objectives():
    """observe(idle=True, busy=False), the step's last cycle, records idle objectives once and
    does not record the watched one a second time."""
    executor = _executor()
    watched, idle = executor.objective("watched")[0], executor.objective("idle")[0]
    cycle = _Cycle(0.5)
    executor.observe(cycle, {}, False, frozenset({watched.ident}))
    executor.observe(cycle, {}, True, frozenset({watched.ident}), busy=False)
    assert watched.times == [0.5] and idle.times == [0.5]
    assert idle.error == np.linalg.norm(np.array([0.0, 0.5, 0.5, 0.5]) - 0.05)


def test_idle_schedule_in_control_cycles():
    """The idle period is counted in control cycles (50 ms: every 10th of 5 ms), 0 is every cycle."""
    assert idle_every(Settings()) == 10
    assert idle_every(Settings(idle_objective_period_s=0)) == 1
    assert idle_every(Settings(idle_objective_period_s=0.001)) == 1
    assert idle_every(Settings(control_period_s=0.01, idle_objective_period_s=0.05)) == 5


def test_an_idle_objective_that_takes_frames_keeps_the_view_period():
    """Once an idle objective's evaluation has taken a camera frame it is tracked only on
    idle_view cycles; the others keep the idle period (the flag is the executor's record of
    what the evaluation did, set here as a frame-taking probe would set it)."""
    executor = _executor()
    watched, idle = executor.objective("watched")[0], executor.objective("idle")[0]
    idle.takes_frames = True
    executor.observe(_Cycle(0.05), {}, True, frozenset({watched.ident}), idle_view=False)
    assert idle.times == []
    executor.observe(_Cycle(0.5), {}, True, frozenset({watched.ident}), idle_view=True)
    assert idle.times == [0.5]
    assert idle_every(Settings(), Settings().idle_view_period_s) == 100
