"""Shared fixtures of the compiler tests (its helpers, strategies.py and thesis_controllers.py, are imported as tests.compiler modules)."""
