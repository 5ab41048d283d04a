"""The two test lanes: a test that starts the simulator carries ``@pytest.mark.sim``, so that
``pytest -m "not sim"`` is a fast lane. An unmarked test that builds a simulated world in this
process fails, naming the marker it lacks."""

from __future__ import annotations

import pytest

from cbl.sim import world as sim_world


@pytest.fixture(autouse=True)
def _simulator_needs_the_sim_marker(request, monkeypatch):
    """Refuse a PyBullet world to a test without the sim marker."""
    if request.node.get_closest_marker("sim") is None:
        def refuse(*args, **kwargs):
            raise RuntimeError(f"{request.node.nodeid} starts the simulator: mark it @pytest.mark.sim")

        monkeypatch.setattr(sim_world.World, "__init__", refuse)
    yield
