"""The two test lanes: a test that starts the simulator carries ``@pytest.mark.sim``, so that
``pytest -m "not sim"`` is a fast lane. An unmarked test that builds a simulated world in this
process fails, naming the marker it lacks. A test marked ``slow`` (seconds of property search or
of learning, or spent waiting on other processes: a local Ray instance, a sweep killed and
resumed) leaves the fast lane with the sim tests; plain ``pytest`` runs everything."""

from __future__ import annotations

import pytest

from cbl.sim import world as sim_world


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Give every ``slow`` test the ``sim`` lane marker before ``-m`` selects (so ``-m "not sim"``
    leaves it out and the default run keeps it)."""
    for item in items:
        if item.get_closest_marker("slow") is not None and item.get_closest_marker("sim") is None:
            item.add_marker(pytest.mark.sim)


@pytest.fixture(autouse=True)
def _simulator_needs_the_sim_marker(request, monkeypatch):
    """Refuse a PyBullet world to a test without the sim marker."""
    if request.node.get_closest_marker("sim") is None:
        def refuse(*args, **kwargs):
            raise RuntimeError(f"{request.node.nodeid} starts the simulator: mark it @pytest.mark.sim")

        monkeypatch.setattr(sim_world.World, "__init__", refuse)
    yield
