"""P(success | s, c, a) by k nearest neighbours (section 7.2.3, section 2.4.3).

The estimate for a query (state s, context c, action a) is the mean outcome of the k experienced
actions nearest to it by Euclidean distance over scaled features, with inverse-distance weighting
as an option (the distance-weighted average of section 5.5.4). Features and their scaling:

- the abstract state's bits, each difference counting ``state_weight`` (default 1);
- the parameters of the actions that led to the state (:class:`UnderlyingState` ``path``),
  scaled as the action parameters below;
- each context number divided by its feature's ``scale`` (the schema states it per feature);
- each action parameter divided by its scale: by default the width of its range, so every
  parameter spans distance 1; ``parameter_scale`` overrides it by ``key.parameter`` name.

Only experiences of the same template (instantiation key) reached through the same templates (the
keys of the path) are neighbours: templates have different parameters, so no Euclidean distance
joins them. Where the query or an experience has no
context (the first action runs before the context is read) the context adds no distance.

With fewer than k experiences of the template the mean is over those there are; with none the
estimate is ``prior`` (default 1.0: untried actions look good, as the thesis's trial-1 estimates
do in Fig. 8.3, so greedy selection tries them).

The optimistic estimate (:meth:`KnnEstimator.p_optimistic`, for the ``optimistic`` exploration
strategy) extends that prior from untried templates to untried regions of a template's
parameters: of the k nearest, only those within ``optimistic_radius`` of the query in state, path
and action parameters count (the context is given, not chosen: a new context does not make an
action untried), and the prior counts as ``optimistic_weight`` more of them,

    P_opt = (sum of the near outcomes + w * prior) / (number near + w),

so an action far from every experience estimates the prior, one with a single poor neighbour
about two thirds of the way up to it, and one amid k poor ones close to their mean. The thesis's
estimate (:meth:`KnnEstimator.p_success`) borrows the nearest experiences however far they are:
where the outcome is flat and noisy away from a narrow optimum, every untried action then looks
as poor as the tried ones, and greedy selection stays where it first did moderately well.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Literal, NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cbl.learning.instantiation import Action
from cbl.learning.schema import AbstractSchema
from cbl.learning.state import UnderlyingState


class KnnConfig(BaseModel):
    """How P(success) is estimated from experience.

    Attributes:
        k: neighbours averaged.
        weighting: ``uniform`` (the mean of section 7.2.3) or ``inverse-distance``
            (weights 1/max(d, min_distance)).
        prior: the estimate for a template never tried.
        state_weight: distance per differing state bit.
        parameter_scale: per ``key.parameter``, the difference that counts as distance 1
            (default: the parameter's range width).
        min_distance: the floor of d in inverse-distance weights.
        optimistic_radius: in the optimistic estimate, an experience farther than this from the
            query, context left out, is not a neighbour.
        optimistic_weight: in the optimistic estimate, how many neighbours the prior counts as.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    k: int = Field(3, ge=1)
    weighting: Literal["uniform", "inverse-distance"] = "uniform"
    prior: float = Field(1.0, ge=0.0, le=1.0)
    state_weight: float = Field(1.0, gt=0.0)
    parameter_scale: dict[str, float] = {}
    min_distance: float = Field(1e-6, gt=0.0)
    optimistic_radius: float = Field(0.5, gt=0.0)
    optimistic_weight: float = Field(0.5, ge=0.0)


class Experience(NamedTuple):
    """One experienced action: where it ran, what ran, and its outcome (section 7.2.3)."""

    state: UnderlyingState
    context: tuple[float, ...] | None
    action: Action
    outcome: float


class KnnEstimator:
    """P(success | s, c, a) over a growing list of experiences; add with :meth:`add`.

    Example:
        >>> from cbl.learning.instantiation import Instantiation, ParameterRange
        >>> s = AbstractSchema(name="S", classes=("reach",), policy={"0": "reach"}, absorbing=("1",),
        ...     instantiations={"reach": (Instantiation(key="r", parameters=(
        ...         ParameterRange(name="theta", low=0.0, high=2.0),)),)})
        >>> est = KnnEstimator(s, KnnConfig(k=2))
        >>> for theta, y in [(0.0, 0.0), (1.0, 1.0), (2.0, 1.0)]:
        ...     est.add(Experience(UnderlyingState(0), None, Action("reach", "r", (theta,)), y))
        >>> est.p_success(UnderlyingState(0), None, Action("reach", "r", (0.2,)))   # neighbours 0.0 and 1.0
        0.5
    """

    def __init__(self, schema: AbstractSchema, config: KnnConfig, experiences: Iterable[Experience] = ()):
        self.schema = schema
        self.config = config
        self._context_scale = np.concatenate(
            [np.full(f.size, f.scale) for f in schema.context]) if schema.context else np.zeros(0)
        self._param_scale: dict[str, np.ndarray] = {}
        for ts in schema.instantiations.values():
            for t in ts:
                self._param_scale[t.key] = np.array(
                    [config.parameter_scale.get(f"{t.key}.{p.name}", p.width or 1.0) for p in t.parameters])
        self._rows: dict[tuple, list[np.ndarray]] = {}
        self._outcomes: dict[tuple, list[float]] = {}
        self._cache: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self._heads: dict[tuple, np.ndarray] = {}  # the state and context part of a feature vector
        self.count = 0
        for e in experiences:
            self.add(e)

    @staticmethod
    def group(state: UnderlyingState, action: Action) -> tuple:
        """Which experiences can be neighbours: the action's key and the keys of its path."""
        return (action.key, *(a.key for a in state.path))

    def features(self, state: UnderlyingState, context: Sequence[float] | None, action: Action) -> np.ndarray:
        """The scaled feature vector of (s, c, a); context numbers are NaN where c is unknown."""
        return np.concatenate([self._head(state, context), np.asarray(action.values, float) / self._param_scale[action.key]])

    def _head(self, state: UnderlyingState, context: Sequence[float] | None) -> np.ndarray:
        """The state, context and path part of a feature vector (memoised)."""
        key = (state, None if context is None else tuple(context))
        head = self._heads.get(key)
        if head is None:
            bits = np.array([(state.abstract >> i) & 1 for i in range(self.schema.width)], float)
            n = self.schema.context_size
            if context is None:
                ctx = np.full(n, np.nan)
            else:
                if len(context) != n:
                    raise ValueError(f"context has {len(context)} numbers; the schema's has {n}")
                ctx = np.asarray(context, float) / self._context_scale
            path = [np.asarray(a.values, float) / self._param_scale[a.key] for a in state.path]
            head = self._heads[key] = np.concatenate([bits * self.config.state_weight, ctx, *path])
        return head

    def add(self, e: Experience) -> None:
        """Add one experience to the data the estimates average."""
        g = self.group(e.state, e.action)
        self._rows.setdefault(g, []).append(self.features(e.state, e.context, e.action))
        self._outcomes.setdefault(g, []).append(float(e.outcome))
        self._cache.pop(g, None)
        self.count += 1

    def _data(self, group: tuple) -> tuple[np.ndarray, np.ndarray] | None:
        if group not in self._rows:
            return None
        if group not in self._cache:
            self._cache[group] = (np.vstack(self._rows[group]), np.array(self._outcomes[group]))
        return self._cache[group]

    def _queries(self, context: Sequence[float] | None, pairs: Sequence[tuple[UnderlyingState, Action]]) -> np.ndarray:
        """The feature vectors of (s, c, a) for pairs of one group, one row each."""
        return np.vstack([np.concatenate([self._head(state, context),
                                          np.asarray(action.values, float) / self._param_scale[action.key]])
                          for state, action in pairs])

    def _distances(self, group: tuple, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Euclidean distances from each query row to every experience of ``group``: over every
        feature, and over the state, the path and the action alone (the context left out)."""
        diff = self._data(group)[0][None, :, :] - queries[:, None, :]
        diff[np.isnan(diff)] = 0.0
        full = np.sqrt(np.einsum("qij,qij->qi", diff, diff))
        w = self.schema.width
        diff[:, :, w:w + self.schema.context_size] = 0.0
        return full, np.sqrt(np.einsum("qij,qij->qi", diff, diff))

    def distances(self, state: UnderlyingState, context: Sequence[float] | None, action: Action,
                  with_context: bool = True) -> np.ndarray:
        """Euclidean distance from the query to every experience of its group (over the state,
        the path and the action alone without ``with_context``)."""
        group = self.group(state, action)
        if group not in self._rows:
            return np.zeros(0)
        full, without = self._distances(group, self._queries(context, [(state, action)]))
        return (full if with_context else without)[0]

    def p_success(self, state: UnderlyingState, context: Sequence[float] | None, action: Action) -> float:
        """P(success | s, c, a): the (weighted) mean outcome of the k nearest experiences."""
        return float(self.estimates(context, [(state, action)])[0])

    def p_optimistic(self, state: UnderlyingState, context: Sequence[float] | None, action: Action) -> float:
        """P(success | s, c, a) with the prior counted among the near experiences (module docstring)."""
        return float(self.estimates(context, [(state, action)], optimistic=True)[0])

    def estimates(self, context: Sequence[float] | None, pairs: Sequence[tuple[UnderlyingState, Action]],
                  optimistic: bool = False) -> np.ndarray:
        """P(success | s, c, a) for every (s, a) of ``pairs`` at once (the optimistic estimate with
        ``optimistic``): one distance computation per group instead of one per query."""
        cfg = self.config
        radius, prior_weight = (cfg.optimistic_radius, cfg.optimistic_weight) if optimistic else (None, 0.0)
        out = np.full(len(pairs), cfg.prior)
        rows_of: dict[tuple, list[int]] = {}
        for i, (state, action) in enumerate(pairs):
            rows_of.setdefault(self.group(state, action), []).append(i)
        for group, rows in rows_of.items():
            data = self._data(group)
            if data is None:
                continue
            full, without = self._distances(group, self._queries(context, [pairs[i] for i in rows]))
            out[rows] = neighbour_mean(full, data[1], cfg.k, inverse_distance=cfg.weighting != "uniform",
                                       min_distance=cfg.min_distance, prior=cfg.prior, prior_weight=prior_weight,
                                       near=None if radius is None else without <= radius)
        return out


def neighbour_mean(d: np.ndarray, outcomes: np.ndarray, k: int, *, inverse_distance: bool, min_distance: float,
                   prior: float, prior_weight: float = 0.0, near: np.ndarray | None = None) -> np.ndarray:
    """Per row of ``d`` (queries x experiences), the weighted mean of the outcomes of the ``k``
    nearest experiences: weights 1/max(d, ``min_distance``) with ``inverse_distance``, else 1; a
    neighbour where ``near`` (same shape as ``d``) is False weighs 0; ``prior`` counts with
    ``prior_weight``; a row with no weight at all estimates ``prior``."""
    k = min(k, d.shape[1])
    # A stable sort: ties in distance go to the earlier experience, so estimates are reproducible.
    nearest = np.argsort(d, axis=1, kind="stable")[:, :k]
    dn = np.take_along_axis(d, nearest, axis=1)
    w = 1.0 / np.maximum(dn, min_distance) if inverse_distance else np.ones_like(dn)
    if near is not None:
        w = w * np.take_along_axis(near, nearest, axis=1)
    total = w.sum(axis=1) + prior_weight
    mean = ((w * outcomes[nearest]).sum(axis=1) + prior_weight * prior) / np.where(total > 0.0, total, 1.0)
    return np.where(total > 0.0, mean, prior)
