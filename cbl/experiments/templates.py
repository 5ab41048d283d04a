"""The experiments' programs: checked ``.cbl`` templates in ``cbl/experiments/programs/`` whose
parameters are named constants and sets, bound per trial through the compiler (:func:`cbl.compiler.bind.bind`)."""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from cbl.compiler.bind import Value, bind, load_template
from cbl.compiler.check import CheckResult
from cbl.runtime.program import Program

PROGRAMS = Path(__file__).resolve().parent / "programs"


@functools.cache
def template(name: str) -> CheckResult:
    """The checked template ``programs/NAME.cbl`` (checked once per process)."""
    return load_template(PROGRAMS / f"{name}.cbl")


def program(name: str, values: Mapping[str, Value], settings, scene, without: Sequence[str] = ()) -> Program:
    """Template ``name`` with ``values`` bound to its constants and sets and the steps named in
    ``without`` left out, lowered for ``scene``."""
    return Program(bind(template(name), values, without), settings, scene)


def points(prefix: str, names, positions) -> dict[str, tuple[float, ...]]:
    """``{prefix_NAME: position}`` per resource name, rounded to 0.1 mm (the set-up's targets
    are written to that precision, so a trial's program prints as it runs).

    >>> points("gm", ("r1",), [np.array([0.123456, -0.2, 0.9])])
    {'gm_r1': (0.1235, -0.2, 0.9)}
    """
    return {f"{prefix}_{n}": tuple(round(float(v), 4) for v in p) for n, p in zip(names, positions)}
