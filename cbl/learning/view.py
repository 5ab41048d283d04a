"""What was learned: estimated success over two parameters of one template, in one context.

From a run folder (``learner.json`` and ``experience.jsonl``), read without changing either:
the estimate at each point of a grid over two of a template's parameters, drawn as a contour plot
(as the thesis's Fig. 7.7b and 7.9) with the experienced actions of that template as dots, and as a
text table; or along one parameter as a curve (Fig. 7.7a). The estimate is either ``pstar``, P*(a | s, c) of eq. 6.14 (the estimated probability
that the whole trial succeeds after taking a, which is what Fig. 7.7 and 7.9 show for the reach),
or ``p_success``, P(success | s, c, a) of the action alone. The state s is the one the greedy
policy reaches the template's class in.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Literal, NamedTuple

import numpy as np

from cbl.learning.errors import ExperienceError
from cbl.learning.experience import EXPERIENCE_FILE, read_experience
from cbl.fileio import write_atomic
from cbl.learning.instantiation import Action
from cbl.learning.learner import RUN_FILE, RunHeader, SchemaLearner
from cbl.learning.state import UnderlyingState


class SuccessGrid(NamedTuple):
    """Estimates over a grid: ``values[i, j]`` at ``y = ys[i]``, ``x = xs[j]``.

    Attributes:
        key: the template.
        x, y: the two parameters.
        xs, ys: grid values, in the parameters' units.
        values: the estimates.
        context: the context c they are conditioned on.
        quantity: ``pstar`` or ``p_success``.
        trials: trials of experience behind them (physics-fault trials not counted).
        points: (x, y, value) of each experienced action of the template: for ``pstar`` the
            product of the outcomes of it and the actions after it in its trial (what the trial
            achieved from there), for ``p_success`` its own outcome.
    """

    key: str
    x: str
    y: str
    xs: np.ndarray
    ys: np.ndarray
    values: np.ndarray
    context: tuple[float, ...] | None
    quantity: str
    trials: int
    points: list[tuple[float, float, float]]


def load_learner(out_dir: Path) -> SchemaLearner:
    """The learner of a run folder as it was after its last complete trial (nothing is written;
    a damaged last line is warned about and left out)."""
    out_dir = Path(out_dir)
    if not (out_dir / RUN_FILE).exists():
        raise ExperienceError("no learner.json: not a learning run", str(out_dir))
    header = RunHeader.model_validate_json((out_dir / RUN_FILE).read_text(encoding="utf-8"))
    learner = SchemaLearner(header.action_schema, header.config)
    learner.restore(read_experience(out_dir / EXPERIENCE_FILE).records)
    return learner


def success_grid(learner: SchemaLearner, key: str, x: str, y: str, context: Sequence[float] | None,
                 fixed: Mapping[str, float] | None = None, n: int = 21,
                 quantity: Literal["pstar", "p_success"] = "pstar") -> SuccessGrid:
    """The estimate over an n x n grid of parameters ``x`` and ``y`` of template ``key``; its
    other parameters at ``fixed`` (default: their ranges' middles)."""
    q = _Query(learner, key, (x, y), context, fixed, quantity)
    xs, ys = q.axis(x, n), q.axis(y, n)
    values = np.array(q.estimates([{x: float(xv), y: float(yv)} for yv in ys for xv in xs])).reshape(len(ys), len(xs))
    points = [(p[x], p[y], v) for p, v in q.points()]
    return SuccessGrid(key, x, y, xs, ys, values, q.context, quantity, q.trials, points)


class SuccessCurve(NamedTuple):
    """Estimates along one parameter (as the thesis's Fig. 7.7a): ``values[j]`` at ``xs[j]``;
    the other fields as :class:`SuccessGrid`'s, ``points`` as (x, value)."""

    key: str
    x: str
    xs: np.ndarray
    values: np.ndarray
    context: tuple[float, ...] | None
    quantity: str
    trials: int
    points: list[tuple[float, float]]


def success_curve(learner: SchemaLearner, key: str, x: str, context: Sequence[float] | None,
                  fixed: Mapping[str, float] | None = None, n: int = 41,
                  quantity: Literal["pstar", "p_success"] = "pstar") -> SuccessCurve:
    """The estimate at n values of parameter ``x`` of template ``key`` (others at ``fixed``)."""
    q = _Query(learner, key, (x,), context, fixed, quantity)
    xs = q.axis(x, n)
    values = np.array(q.estimates([{x: float(v)} for v in xs]))
    return SuccessCurve(key, x, xs, values, q.context, quantity, q.trials, [(p[x], v) for p, v in q.points()])


class _Query:
    """What a grid or a curve evaluates: one template at the greedy policy's state for its class."""

    def __init__(self, learner, key, axes, context, fixed, quantity):
        schema = learner.schema
        cls = next((c for c, ts in schema.instantiations.items() if any(t.key == key for t in ts)), None)
        if cls is None:
            raise ValueError(f"no instantiation {key} in schema {schema.name}")
        self.template = schema.template(cls, key)
        self.names = [p.name for p in self.template.parameters]
        for name in axes:
            if name not in self.names:
                raise ValueError(f"{key} has no parameter {name}; it has {', '.join(self.names) or 'none'}")
        self.learner, self.cls, self.key, self.quantity = learner, cls, key, quantity
        self.context = None if context is None else tuple(float(v) for v in context)
        self.pstar = learner.pstar(self.context)
        self.state = _state_of(learner, cls, self.context)
        self.base = {p.name: (p.low + p.high) / 2 for p in self.template.parameters} | dict(fixed or {})
        self.trials = sum(rec.physics_fault is None for rec in learner.records)

    def axis(self, name: str, n: int) -> np.ndarray:
        p = next(p for p in self.template.parameters if p.name == name)
        return np.linspace(p.low, p.high, n)

    def estimates(self, points: Sequence[Mapping[str, float]]) -> list[float]:
        """The estimate at each point (parameter values; the others at ``base``), in one batch."""
        actions = [Action(self.cls, self.key, tuple((self.base | dict(v))[name] for name in self.names)) for v in points]
        if self.quantity == "pstar":
            return self.pstar.values(self.state, actions)
        return [float(p) for p in self.learner.estimator.estimates(self.context, [(self.state, a) for a in actions])]

    def points(self) -> list[tuple[dict[str, float], float]]:
        """Each experienced action of the template: its parameters and, for ``pstar``, the product
        of its outcome and those after it in its trial (what the trial achieved from there)."""
        out = []
        for rec in self.learner.records:
            if rec.physics_fault is not None:
                continue
            outcomes = [r.outcome for r in rec.actions]
            for i, r in enumerate(rec.actions):
                if r.key == self.key:
                    out.append((r.parameters, float(np.prod(outcomes[i:])) if self.quantity == "pstar" else r.outcome))
        return out


def _state_of(learner: SchemaLearner, cls: str, context) -> UnderlyingState:
    """The state the greedy policy reaches ``cls``'s state in: the path of greedy choices."""
    schema = learner.schema
    target = schema.class_state(cls)
    state = UnderlyingState(schema.start_state)
    pstar = learner.pstar(context)
    while state.abstract != target:
        action, _ = pstar.best(state)
        state = UnderlyingState(schema.transition(state.abstract, action.cls), state.path + (action,))
    return state


def format_success_table(grid: SuccessGrid, every: int = 1) -> str:
    """The grid as text: one row per y value (largest first), one column per x value."""
    label = "P*(a | s, c)" if grid.quantity == "pstar" else "P(success | s, c, a)"
    xs, rows = grid.xs[::every], list(range(len(grid.ys)))[::every][::-1]
    corner = f"{grid.y} / {grid.x}"
    lines = [f"{label} of {grid.key}, context {_ctx(grid.context)}, {grid.trials} trials",
             f"{corner:>14s} " + " ".join(f"{v:6.3f}" for v in xs)]
    for i in rows:
        lines.append(f"{grid.ys[i]:14.3f} " + " ".join(f"{v:6.3f}" for v in grid.values[i, ::every]))
    return "\n".join(lines)


def plot_success_contour(grid: SuccessGrid, path: Path) -> None:
    """A filled contour plot of the grid with the experienced actions as dots (coloured by
    outcome), written atomically as PNG."""
    # A bare Figure renders with the Agg canvas and leaves pyplot's global state alone.
    from matplotlib.figure import Figure  # imported where a figure is drawn (its import cost)

    fig = Figure(figsize=(6.4, 4.8))
    ax = fig.subplots()
    levels = np.linspace(0.0, 1.0, 11)
    cs = ax.contourf(grid.xs, grid.ys, grid.values, levels=levels, cmap="viridis", vmin=0, vmax=1)
    fig.colorbar(cs, ax=ax, label="estimated P*" if grid.quantity == "pstar" else "estimated P(success)")
    if grid.points:
        px, py, po = zip(*grid.points)
        ax.scatter(px, py, c=po, cmap="viridis", vmin=0, vmax=1, edgecolors="white", s=22, linewidths=0.8)
    ax.set_xlabel(grid.x)
    ax.set_ylabel(grid.y)
    ax.set_title(f"{grid.key}: context {_ctx(grid.context)}, {grid.trials} trials")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    write_atomic(Path(path), buf.getvalue())


def _ctx(context) -> str:
    return "none" if context is None else "(" + ", ".join(f"{v:.3g}" for v in context) + ")"


def format_success_curve(curve: SuccessCurve, every: int = 1) -> str:
    """The curve as text: one line per parameter value."""
    label = "P*(a | s, c)" if curve.quantity == "pstar" else "P(success | s, c, a)"
    lines = [f"{label} of {curve.key}, context {_ctx(curve.context)}, {curve.trials} trials",
             f"{curve.x:>10s} estimate"]
    lines += [f"{x:10.3f} {v:8.3f}" for x, v in zip(curve.xs[::every], curve.values[::every])]
    return "\n".join(lines)


def plot_success_curve(curve: SuccessCurve, path: Path) -> None:
    """The estimate against the parameter, experienced actions as dots, written atomically as PNG."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.0))
    ax = fig.subplots()
    ax.plot(curve.xs, curve.values, color="C0")
    if curve.points:
        px, pv = zip(*curve.points)
        ax.scatter(px, pv, color="k", s=14, zorder=3)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(curve.x)
    ax.set_ylabel("estimated P*" if curve.quantity == "pstar" else "estimated P(success)")
    ax.set_title(f"{curve.key}: context {_ctx(curve.context)}, {curve.trials} trials")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    write_atomic(Path(path), buf.getvalue())
