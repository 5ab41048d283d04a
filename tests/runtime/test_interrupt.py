"""An interrupt during a step: `cbl run`, which watches for it, gets the interrupted step in its
result; any other caller, such as an experiment running one program per trial, gets the
interrupt itself, so that Ctrl-C or SIGTERM stops the whole sweep."""

from __future__ import annotations

import pytest

from cbl.runtime.program import Hooks, Program
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from tests.runtime.runtime_helpers import check, empty_scene

TEXT = ("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9]) timeout 2\n"
        "run phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.2, 0.9]) timeout 2\n")


class InterruptAt(Hooks):
    """Raises KeyboardInterrupt (what SIGTERM becomes in `cbl`) at the 20th cycle."""

    def __init__(self):
        self.cycles = 0

    def after_cycle(self, step, executor):
        self.cycles += 1
        if self.cycles == 20:
            raise KeyboardInterrupt

    def go_on(self, step, outcome):
        return True   # an experiment's harness goes on after a failed step


@pytest.mark.sim
@pytest.mark.parametrize("watching", [False, True])
def test_an_interrupt_reaches_a_caller_that_does_not_watch_for_it(watching):
    program = Program(check(TEXT), None, empty_scene())
    world = SceneWorld(empty_scene(), seed=0)
    try:
        hooks = InterruptAt()
        if not watching:
            with pytest.raises(KeyboardInterrupt):
                program.run(Robot(world), hooks=hooks)
            assert hooks.cycles == 20   # nothing ran after it
        else:
            result = program.run(Robot(world), hooks=hooks, interrupted=lambda: False)
            assert result.status == "interrupted" and [s.status for s in result.steps] == ["interrupted"]
    finally:
        world.close()
