"""Lowering: a checked controller becomes a plan of numeric nodes bound by name to registered
implementations (``cbl check --dump plan`` prints it).

* :class:`PlanPrimitive` computes eq. 3.5: nabla_y phi = tau^+ nabla_x phi(x_ref - sigma), tau^+
  the transpose or the damped pseudo-inverse.
* :class:`PlanSubjectTo` composes terms by priority (eq. 3.30-3.31); nested subject-to lists
  and defined controllers are flattened into one priority list (highest first).
* References are lowered by :func:`lower_ref` (:mod:`cbl.runtime.references`).

Lowering needs no simulator: plan-time checks (a declared transform not implemented yet, a
controller that cannot run, gravity without an object) happen here, before any simulation.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np

from cbl.compiler import typed as T
from cbl.compiler.format import number_text
from cbl.compiler.vocabulary import load_scope
from cbl.errors import RuntimeFailure
from cbl.robot import names
from cbl.robot.coupling import actuated_dofs
from cbl.robot.params import default_params
from cbl.runtime import references as R
from cbl.runtime.effectors.base import EachEffector, Effector
from cbl.runtime.registry import Registry, default_registry
from cbl.runtime.resources import BoundResource, bind_resource
from cbl.runtime.sensors.base import EachSensor, Sensor
from cbl.runtime.settings import Settings


@dataclass
class PlanContext:
    """What lowering needs: the scope (resources, spaces), registry, settings and scene."""

    scope: object
    registry: Registry = field(default_factory=default_registry)
    settings: Settings = field(default_factory=Settings)
    scene: object | None = None


@dataclass(frozen=True, eq=False)
class BoundSensor:
    """A sensor implementation bound to resources."""

    name: str
    impl: object
    resources: tuple[BoundResource, ...]
    kind: str
    text: str
    inputs: tuple["BoundSensor", ...] = ()  # the argument sensors of a sensor over sensors (eq. 7.2)

    def __post_init__(self):
        object.__setattr__(self, "_key", ("sensor", self.text))
        object.__setattr__(self, "has_value_key", ("has_value", self.text))
        # a sensor that keeps Sensor's has_value always has one: no per-cycle test
        object.__setattr__(self, "always_has_value", type(self.impl).has_value is Sensor.has_value)
        # one physical resource of a per-resource sensor: its leaf is the whole value
        object.__setattr__(self, "_leaf", _single_leaf(self.impl, EachSensor, "read", self.resources))

    def read(self, cycle) -> np.ndarray:
        """The value this cycle, read at most once per cycle (terms share sensors)."""
        value = cycle.cache.get(self._key)
        if value is None:
            if self._leaf is not None:  # EachSensor.read's copy of its one item
                value = cycle.cache[self._key] = np.array(self.impl.leaf(cycle, self._leaf), float)
                return value
            raw = self.impl.combine(cycle, self.inputs) if self.inputs else self.impl.read(cycle, self.resources)
            value = cycle.cache[self._key] = np.asarray(raw, float)
        return value


def _single_leaf(impl, base: type, method: str, resources) -> str | None:
    """The one physical resource's name when ``impl`` keeps ``base``'s stacking ``method`` and
    is bound to a single resource with a single member; else None."""
    if not isinstance(impl, base) or getattr(type(impl), method) is not getattr(base, method):
        return None
    if len(resources) != 1 or len(resources[0].leaves) != 1:
        return None
    return resources[0].leaves[0][0]


@dataclass(frozen=True, eq=False)
class BoundEffector:
    """An effector implementation bound to resources."""

    name: str
    impl: object
    resources: tuple[BoundResource, ...]
    output_kind: str
    text: str

    def __post_init__(self):
        object.__setattr__(self, "_key", ("effector", self.text))
        object.__setattr__(self, "_leaf", _single_leaf(self.impl, EachEffector, "jacobian", self.resources))
        # an effector that makes its own rows for locked DOFs (else: the cached free rows times the mask)
        object.__setattr__(self, "_own_mask", type(self.impl).masked_jacobian is not Effector.masked_jacobian)

    def jacobian(self, cycle) -> np.ndarray:
        """The Jacobian this cycle, computed at most once per cycle (terms share effectors), or
        once for good if the effector's is constant."""
        if self.impl.constant:
            value = self.__dict__.get("_constant")
            if value is None:
                value = np.asarray(self.impl.jacobian(cycle, self.resources), float)
                object.__setattr__(self, "_constant", value)
            return value
        value = cycle.cache.get(self._key)
        if value is None:
            raw = self.impl.leaf(cycle, self._leaf) if self._leaf is not None else self.impl.jacobian(cycle, self.resources)
            value = cycle.cache[self._key] = np.asarray(raw, float)
        return value

    def masked_jacobian(self, cycle, mask: np.ndarray) -> np.ndarray:
        """The Jacobian with the DOFs where ``mask`` is 0 locked: the free one's columns zeroed,
        or, for an effector whose rows depend on which DOFs move, its own."""
        if self._own_mask:
            return np.asarray(self.impl.masked_jacobian(cycle, self.resources, mask), float)
        return self.jacobian(cycle) * mask


@dataclass(frozen=True, eq=False)
class PlanPrimitive:
    """phi|tau^sigma(ref), lowered. Without an effector it is an objective probe.

    Attributes:
        neutral: reference used when none is written (zeros, or the posture potential's
            middle of the joint ranges, eq. 3.24).
        inverse: ``transpose`` or ``pinv`` for this primitive.
        null_space: what this term leaves to terms subject to it: ``gradient``, ``task`` or ``direction`` (see :mod:`cbl.runtime.compose`).
        low_error: threshold on |e| for "converged with low error" (eq. 3.37).
        tolerance: gradient magnitude under which it counts as converged.
        ident: the objective, ``potential^sensor(reference)``: the (phi, sigma) pair of eq. 3.37
            with its reference; the same for a running primitive and a probe of it.
        key: ``potential|effector^sensor``, its readable form without the reference.
        text: readable form with the reference.
    """

    ident: str
    potential: object
    sensor: BoundSensor
    effector: BoundEffector | None
    reference: object | None
    neutral: tuple[float, ...] | None
    gain: float
    inverse: str
    null_space: str
    low_error: float
    tolerance: float
    key: str
    text: str
    domain: str
    span: object
    calls: tuple[str, ...] = ()

    @property
    def actuated(self) -> bool:
        return self.effector is not None and self.effector.impl.actuated

    @functools.cached_property
    def shares_members(self) -> bool:
        """Whether a force is shared among a virtual contact's members
        (:meth:`cbl.runtime.compose.Evaluator.member_shares`): a per-member sensor, the
        transpose, and a resource with several members; decided once per plan."""
        return bool(self.effector is not None and self.sensor.impl.per_member and self.inverse == "transpose"
                    and any(len(r.leaves) > 1 for r in self.effector.resources))


@dataclass(frozen=True, eq=False)
class PlanSubjectTo:
    """Terms in priority order, highest first (the reverse of how they are written, eq. 3.32)."""

    terms: tuple
    span: object
    calls: tuple[str, ...] = ()

    @property
    def actuated(self) -> bool:
        return self.terms[0].actuated


PlanNode = PlanPrimitive | PlanSubjectTo


def lower(controller, ctx: PlanContext, names: tuple[str, ...] = ()) -> PlanNode:
    """Lower a checked controller (:mod:`cbl.compiler.typed`); ``names`` are the defined
    controllers it sits in, outermost first (they key its settings overrides)."""
    if isinstance(controller, T.TypedCall):
        node = lower(controller.body, ctx, names + (controller.name,))
        return dataclasses.replace(node, calls=(controller.name,) + node.calls)
    if isinstance(controller, T.TypedSubjectTo):
        terms: list = []
        for t in reversed(controller.terms):
            node = lower(t, ctx, names)
            terms += list(node.terms) if isinstance(node, PlanSubjectTo) else [node]
        return PlanSubjectTo(tuple(terms), controller.span)
    if isinstance(controller, T.TypedPrimitive):
        return lower_primitive(controller, ctx, names=names)
    raise RuntimeFailure(f"cannot lower {type(controller).__name__}", getattr(controller, "span", None))


def objective_terms(objective) -> list[T.TypedPrimitive]:
    """The (potential, sensor) pairs an objective names: a conjunction's terms, a primitive
    itself, or every primitive of a controller used as an objective."""
    if isinstance(objective, T.TypedConj):
        return [p for t in objective.terms for p in objective_terms(t)]
    if isinstance(objective, T.TypedPrimitive):
        return [objective]
    return T.objectives(objective)


def lower_objective(objective, ctx: PlanContext, name: str | None = None) -> list[PlanPrimitive]:
    """An objective's primitives lowered as probes (no effector); ``name``, the objective's,
    keys their settings overrides."""
    return [lower_primitive(p, ctx, probe=True, names=(name,) if name else ()) for p in objective_terms(objective)]


def bind_transform(t: T.TypedTransform, role: str, ctx: PlanContext, span):
    resources = tuple(bind_resource(r, ctx.scope.resources) for r in t.resources)
    inputs = tuple(bind_transform(x, "sensor", ctx, span) for x in t.inputs)
    # A sensor over sensors is chosen by the spaces its arguments yield, as the checker chose it.
    kinds = {x.type.kind for x in t.inputs} if inputs else {r.kind for r in t.resources}
    impl = (ctx.registry.sensor if role == "sensor" else ctx.registry.effector)(t.name, kinds)
    text = t.text
    if impl is None:
        raise RuntimeFailure(f"no implementation of {role} {t.name} for {'|'.join(sorted(kinds))} resources",
                             span, code="vocabulary")
    try:
        impl.check(resources, ctx)
    except RuntimeFailure as exc:
        exc.span = exc.span or span
        raise
    if role == "sensor":
        return BoundSensor(t.name, impl, resources, t.type.kind, text, inputs)
    return BoundEffector(t.name, impl, resources, t.output.kind, text)


def lower_primitive(p: T.TypedPrimitive, ctx: PlanContext, probe: bool = False,
                    names: tuple[str, ...] = ()) -> PlanPrimitive:
    s = ctx.settings
    potential = ctx.registry.potentials.get(p.potential)
    if potential is None:
        raise RuntimeFailure(f"no implementation of potential {p.potential}", p.span, code="vocabulary")
    sensor = bind_transform(p.sensor, "sensor", ctx, p.span)
    effector = None if probe or p.effector is None else bind_transform(p.effector, "effector", ctx, p.span)
    key = f"{p.potential}|{effector.text}^{sensor.text}" if effector else f"{p.potential}^{sensor.text}"
    override = s.override(p.potential, names)
    inverse, null_space = "transpose", "gradient"
    if effector is not None:
        inverse = override.inverse or (s.inverse if s.inverse != "auto" else effector.impl.inverse)
        inverse = effector.impl.inverse if inverse == "auto" else inverse
        null_space = override.null_space or (s.null_space if s.null_space != "auto" else effector.impl.null_space)
        null_space = effector.impl.null_space if null_space == "auto" else null_space
    neutral = sensor.impl.neutral(sensor.resources, _LimitsOnly(ctx)) if p.reference is None else None
    reference = lower_ref(p.reference, ctx, names) if p.reference is not None else None
    out_kind = effector.output_kind if effector else p.domain.kind
    ref_text = f"({describe_ref(p.reference)})" if p.reference is not None else ""
    return PlanPrimitive(f"{p.potential}^{sensor.text}{ref_text}", potential, sensor, effector, reference,
                         tuple(neutral.tolist()) if neutral is not None else None,
                         s.gain(p.potential, override), inverse, null_space,
                         override.low_error or s.low_error(p.potential, p.domain.kind), s.tolerance(out_kind),
                         key, key + ref_text,
                         p.domain.kind, p.span)


class _LimitsOnly:
    """Joint limits and DOF order for sensors' neutral references, without a simulator."""

    def __init__(self, ctx):
        p = default_params()
        self.dofs = actuated_dofs()
        self.dof_index = {d: i for i, d in enumerate(self.dofs)}
        lim = _actuated_limits(p)
        self.lower = np.array([lim[d][0] for d in self.dofs])
        self.upper = np.array([lim[d][1] for d in self.dofs])


def _actuated_limits(p) -> dict[str, tuple[float, float]]:
    """Actuated DOF limits from the parameter table (what JointServo clips to)."""
    lim: dict[str, tuple[float, float]] = {}
    for side in names.SIDES:
        for i, jl in enumerate(p.wam.limits):
            lim[names.arm_joint(side, i + 1)] = (jl.lower_rad, jl.upper_rad)
        lim[f"{side}_spread"] = (p.hand.spread_limit.lower_rad, p.hand.spread_limit.upper_rad)
        for f in names.FINGERS:
            lim[f"{side}_{f}"] = (0.0, p.hand.distal_limit.upper_rad / p.hand.distal_per_proximal)
    for joint, jl in (("head_pan", p.head.pan_limit), ("head_tilt", p.head.tilt_limit),
                      ("cam_l_verge", p.head.vergence_limit), ("cam_r_verge", p.head.vergence_limit)):
        lim[joint] = (jl.lower_rad, jl.upper_rad)
    return lim


def lower_ref(ref: T.TypedRef, ctx: PlanContext, names: tuple[str, ...] = ()):
    op = ref.op
    if op in ("const", "name"):
        return R.RefConst(tuple(ref.value))
    if ref.value is not None and op not in ("set", "pm"):
        return R.RefConst(tuple(ref.value))
    if op == "sensor":
        return R.RefSensor(bind_transform(ref.transform, "sensor", ctx, ref.span))
    if op == "controller":
        return R.RefController(lower(ref.controller, ctx, names))
    args = tuple(lower_ref(a, ctx, names) for a in ref.args)
    if op == "set":
        return R.RefSet(args)
    if op == "pm":
        c, d = args
        return R.RefSet((R.RefOp("+", (c, d)), R.RefOp("-", (c, d))))
    if op == "cone":
        return R.RefCone(*args)
    if op in ("line", "plane"):
        return R.RefFlat(op, *args)
    if op in ("neg", "+", "-", "*", "/", "unit", "norm", "stack"):
        return R.RefOp(op, args)
    raise RuntimeFailure(f"reference operation {op!r} has no runtime implementation", ref.span)


# ---- readable forms ----------------------------------------------------------------------------

_PRECEDENCE = {"pm": 1, "+": 2, "-": 2, "*": 3, "/": 3, "neg": 4}  # as cbl/grammar.lark binds them
_ATOM = 5


def describe_ref(ref: T.TypedRef) -> str:
    """A short readable form of a checked reference (parenthesised where the grammar needs it)."""
    return _describe_ref(ref)[0]


def _describe_ref(ref: T.TypedRef) -> tuple[str, int]:
    op = ref.op
    if ref.value is not None and op not in ("set", "pm"):
        vals = [number_text(v) for v in ref.value]
        return (vals[0] if len(vals) == 1 else "[" + ", ".join(vals) + "]"), _ATOM
    if op == "sensor":
        return ref.transform.text, _ATOM
    if op == "controller":
        return describe_controller(ref.controller), _ATOM
    parts = [_describe_ref(x) for x in ref.args]
    if op in _PRECEDENCE:
        mine = _PRECEDENCE[op]

        def wrap(i: int, tighter: bool) -> str:
            text, prec = parts[i]
            return f"({text})" if prec < mine or (tighter and prec == mine) else text

        if op == "neg":
            return f"-{wrap(0, False)}", mine
        return f"{wrap(0, False)} {'+-' if op == 'pm' else op} {wrap(1, True)}", mine
    a = [text for text, _ in parts]
    if op == "set":
        return "{" + ", ".join(a) + "}", _ATOM
    if op == "stack":
        return "(" + ", ".join(a) + ")", _ATOM
    return f"{op}({', '.join(a)})", _ATOM


def describe_controller(c) -> str:
    """A readable form of a checked controller (expanded)."""
    if isinstance(c, T.TypedCall):
        return describe_controller(c.body)
    if isinstance(c, (T.TypedSubjectTo, T.TypedConj)):
        sep = " <| " if isinstance(c, T.TypedSubjectTo) else " & "
        return sep.join(describe_controller(t) for t in c.terms)
    eff = f"|{c.effector.name}({', '.join(r.name for r in c.effector.resources)})" if c.effector else ""
    sen = c.sensor.text
    ref = f"({describe_ref(c.reference)})" if c.reference is not None else ""
    return f"{c.potential}{eff}^{sen}{ref}"


def describe_plan(node, indent: str = "") -> str:
    """The plan as indented text (``cbl check --dump plan``)."""
    lines: list[str] = []
    via = f"  [from {' -> '.join(node.calls)}]" if node.calls else ""
    if isinstance(node, PlanSubjectTo):
        lines.append(f"{indent}subject-to, highest priority first (eq. 3.30-3.31){via}")
        for i, t in enumerate(node.terms):
            sub = describe_plan(t, indent + "  ").splitlines()
            mode = f"  -> leaves the {t.null_space if isinstance(t, PlanPrimitive) else 'gradient'} null space" \
                if i < len(node.terms) - 1 else ""
            lines.append(sub[0] + mode)
            lines += sub[1:]
        return "\n".join(lines)
    p = node
    lines.append(f"{indent}primitive {p.key}{via}")
    lines.append(f"{indent}  potential {type(p.potential).__name__} (eq. {p.potential.equation}), "
                 f"gain {p.gain:g}/s, low error |e| < {p.low_error:g} ({p.domain})")
    lines.append(f"{indent}  sensor    {p.sensor.text} -> {p.domain}: {type(p.sensor.impl).__name__}")
    if p.effector is not None:
        inv = "transpose" if p.inverse == "transpose" else "damped pseudo-inverse"
        lines.append(f"{indent}  effector  {p.effector.text} -> {p.effector.output_kind}: "
                     f"{type(p.effector.impl).__name__}, {inv}")
    lines.append(f"{indent}  reference {_ref_text(p.reference, p.neutral, indent + '  ')}")
    return "\n".join(lines)


def _ref_text(ref, neutral, indent) -> str:
    if ref is None:
        return "zero" if neutral is None else "middle of the joint ranges (eq. 3.24)"
    if isinstance(ref, R.RefConst):
        return "constant [" + ", ".join(f"{v:g}" for v in ref.value) + "]"
    if isinstance(ref, R.RefSensor):
        return f"sensor {ref.sensor.text}, re-read every cycle (eq. 3.27)"
    if isinstance(ref, R.RefController):
        return "nested controller (eq. 3.29): sensor value + its output displacement\n" + \
            describe_plan(ref.node, indent + "  ")
    if isinstance(ref, R.RefSet):
        return f"set of {len(ref.members)}, nearest member each cycle (eq. 3.5)"
    if isinstance(ref, R.RefFlat):
        cone = " on a cone" if isinstance(ref.direction, R.RefCone) else ""
        return f"{ref.shape} through a point, directions{cone}, nearest member each cycle (eq. 7.9-7.13)"
    return f"computed ({ref.op})"


def check_executable(step, ctx: PlanContext) -> None:
    """The runtime's own guard: a step's controller must output an actuator space."""
    out = step.controller.output
    spaces = ctx.scope.spaces
    if out is None or not spaces[out.kind].actuator:
        what = "is an objective (no effector)" if out is None else f"outputs {out.describe()}, not joint commands"
        raise RuntimeFailure(f"{describe_controller(step.controller)} {what}; it cannot run on its own",
                             step.source.span, code="not-executable",
                             hint="use it as the reference of a controller that outputs joint commands, "
                             "e.g. pi_s|T(...) (eq. 3.29)")


def dump_plan(typed) -> str:
    """``cbl check --dump plan``: the lowered plan of a checked controller (Dexter vocabulary),
    or the reason it cannot be lowered."""
    try:
        return describe_plan(lower(typed, PlanContext(load_scope(("dexter",)))))
    except RuntimeFailure as exc:
        return f"plan: error[{exc.code}]: {exc}"
