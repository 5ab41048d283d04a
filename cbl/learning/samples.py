"""The sample D of each abstract action's instantiations (section 6.4, Table 6.2 steps 3 and 8).

D starts as ``size`` uniform draws from g^{-1}(a') and is re-drawn after each action of its class
toward the maxima of P*: the best ``keep`` fraction by P*(a | s, c) stays, and each of the others
is replaced, with probability ``uniform``, by a fresh uniform draw (so the sample never loses the
whole range) and otherwise by a kept action, chosen with probability proportional to its P*,
with each parameter moved by a normal step of ``spread`` times its range width (clipped into the
range). A class whose templates have no parameters has a finite g^{-1}: D is all of it and is
never re-drawn. One D per class serves every context: the trial's context enters through P*,
which ranks D afresh in each trial (the thesis's D_{s,c} indexed by a real-valued c is this one
sample ranked per context).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cbl.learning.instantiation import Action, draw_uniform
from cbl.learning.schema import AbstractSchema


class SampleConfig(BaseModel):
    """The size of D and how it is re-drawn.

    Attributes:
        size: actions in D per class.
        keep: fraction of D kept (the best by P*) at a re-draw.
        uniform: probability that a replaced action is a fresh uniform draw.
        spread: standard deviation of a perturbation, as a fraction of each range's width.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    size: int = Field(24, ge=1)
    keep: float = Field(0.5, gt=0.0, le=1.0)
    uniform: float = Field(0.25, ge=0.0, le=1.0)
    spread: float = Field(0.15, ge=0.0)


def is_finite_class(schema: AbstractSchema, cls: str) -> bool:
    """Whether g^{-1} of ``cls`` is finite (no template has a parameter)."""
    return all(not t.parameters for t in schema.instantiations[cls])


def initial_samples(schema: AbstractSchema, config: SampleConfig, rng: np.random.Generator) -> dict[str, tuple[Action, ...]]:
    """D for every class that has instantiations: all of a finite class, else uniform draws."""
    out = {}
    for cls in schema.classes:
        templates = schema.instantiations.get(cls, ())
        if not templates:
            continue
        if is_finite_class(schema, cls):
            out[cls] = tuple(Action(cls, t.key) for t in templates)
        else:
            out[cls] = tuple(draw_uniform(cls, templates, rng) for _ in range(config.size))
    return out


def redraw(schema: AbstractSchema, cls: str, samples: Sequence[Action], values: Sequence[float],
           config: SampleConfig, rng: np.random.Generator) -> tuple[Action, ...]:
    """D re-drawn toward the maxima of P* (Table 6.2 step 8); ``values`` are P* of ``samples``."""
    if is_finite_class(schema, cls):
        return tuple(samples)
    order = np.argsort(-np.asarray(values, float), kind="stable")
    n_keep = max(1, int(round(config.keep * len(samples))))
    kept = [samples[i] for i in order[:n_keep]]
    weights = np.asarray([values[i] for i in order[:n_keep]], float)
    weights = weights / weights.sum() if weights.sum() > 0 else np.full(n_keep, 1.0 / n_keep)
    templates = schema.instantiations[cls]
    out = list(kept)
    while len(out) < len(samples):
        if rng.random() < config.uniform:
            out.append(draw_uniform(cls, templates, rng))
            continue
        parent = kept[int(rng.choice(n_keep, p=weights))]
        t = schema.template(cls, parent.key)
        moved = [v + rng.normal(0.0, config.spread * p.width) for v, p in zip(parent.values, t.parameters)]
        out.append(Action(cls, parent.key, t.clip(moved)))
    return tuple(out)
