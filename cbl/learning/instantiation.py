"""Instantiations of an abstract action, g^{-1}(a') of eq. 6.6, and the actions drawn from them.

An :class:`Instantiation` is a candidate controller (or a macro action of several program steps,
section 5.5.3) named by the key of its template in the program that runs it, with real-valued
parameters over finite ranges (section 7.2.3: ``pi_rmaj3(theta) <| pi_pmaj(kappa)``, theta in
[0, pi/2], kappa in [0, 1]). An :class:`Action` is one member of g^{-1}(a'): a template and one
value per parameter, in the template's parameter order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict, model_validator


class ParameterRange(BaseModel):
    """A real parameter of an instantiation and its closed range [low, high] (finite, non-empty)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    low: float
    high: float
    unit: str = ""

    @model_validator(mode="after")
    def _finite_non_empty(self) -> "ParameterRange":
        if not (math.isfinite(self.low) and math.isfinite(self.high)):
            raise ValueError(f"parameter {self.name}: range [{self.low}, {self.high}] is not finite")
        if self.low > self.high:
            raise ValueError(f"parameter {self.name}: range [{self.low}, {self.high}] is empty (low > high)")
        return self

    @property
    def width(self) -> float:
        """high - low, in the parameter's unit."""
        return self.high - self.low


class Instantiation(BaseModel):
    """One template of an abstract action's instantiations.

    Attributes:
        key: the template's name in the program that runs it (a ``def``, or a macro's name);
            unique in its schema, and the identity k-NN compares actions by.
        steps: the program steps it runs in order; more than one makes it a macro action counted
            as one action (section 5.5.3). Empty means the one step ``key``.
        parameters: its real parameters, each with a finite non-empty range.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    key: str
    steps: tuple[str, ...] = ()
    parameters: tuple[ParameterRange, ...] = ()

    @model_validator(mode="after")
    def _well_formed(self) -> "Instantiation":
        if not self.key:
            raise ValueError("an instantiation needs a key (its template's name)")
        names = [p.name for p in self.parameters]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"instantiation {self.key}: parameter {dup[0]} is declared twice")
        return self

    @property
    def step_names(self) -> tuple[str, ...]:
        """The program steps this instantiation runs (``(key,)`` for a single controller)."""
        return self.steps or (self.key,)

    @property
    def is_macro(self) -> bool:
        """True for a macro action of more than one step."""
        return len(self.step_names) > 1

    def clip(self, values: Sequence[float]) -> tuple[float, ...]:
        """``values`` clipped into the parameter ranges."""
        return tuple(float(min(max(v, p.low), p.high)) for v, p in zip(values, self.parameters))


class Action(NamedTuple):
    """One underlying action a in g^{-1}(a') (eq. 6.6): a class, a template key and its values.

    Hashable, so P* can memoise on it.
    """

    cls: str
    key: str
    values: tuple[float, ...] = ()

    def parameters(self, template: Instantiation) -> dict[str, float]:
        """The values by parameter name."""
        return {p.name: v for p, v in zip(template.parameters, self.values)}


def draw_uniform(cls: str, templates: Sequence[Instantiation], rng: np.random.Generator) -> Action:
    """A uniform draw from g^{-1}(a'): a template uniformly, then each parameter uniformly in its
    range (the "uniform prior" the sample set D starts from, section 6.4; chapter 8's random
    exploration)."""
    template = templates[int(rng.integers(len(templates)))]
    values = tuple(float(rng.uniform(p.low, p.high)) for p in template.parameters)
    return Action(cls, template.key, values)
