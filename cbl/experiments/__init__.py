"""Experiments of the thesis run on the simulated Dexter (``cbl experiment``)."""
