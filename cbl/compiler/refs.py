"""Typing of references (section 3.2): constants, sensor transforms, arithmetic, reference sets
and the line / plane / cone sets of the reach controllers (eq. 7.9-7.13).

Controller references (eq. 3.29) are typed by ``check.check_controller``; this module calls back
into it through ``ctx.controller``.
"""

from __future__ import annotations

import math

from cbl.compiler import ast
from cbl.compiler.expand import Expansion
from cbl.compiler.names import BUILTIN_CONSTANTS, BUILTIN_FUNCTIONS, did_you_mean
from cbl.compiler.typed import TypedRef
from cbl.compiler.types import DIRECTION, GENERIC, ValueType, scalar


def infer(expr, ctx) -> TypedRef | None:
    """The type of a reference expression, or None after reporting why it has none.

    Points follow the affine rules: a value in a point space must have weight 1 where it is
    used (``_partial`` lets ``p + q`` exist inside ``0.5 * (p + q)``).
    """
    t = _partial(expr, ctx)
    if t is None or t.weight == 1 or _tangent(t.type.kind, ctx.scope) is None:
        return t
    what = "a sum of points" if t.weight is not None and t.weight > 1 else "a scaled point"
    tangent = _tangent(t.type.kind, ctx.scope)
    ctx.report("type", f"{ctx.fmt(expr)} is not a {t.type.kind}: it is {what} (the weights of its "
               f"{t.type.kind}s add up to {_weight_text(t.weight)}, not 1)", expr.span,
               f"a {t.type.kind} minus a {t.type.kind} is a {tangent}, a {t.type.kind} plus a {tangent} is a "
               f"{t.type.kind}; an average of points is fine, e.g. 0.5 * (p + q) or p + 0.5 * (q - p)")
    return None


def _weight_text(w) -> str:
    return "a non-constant amount" if w is None else f"{w:g}"


def _tangent(kind: str, scope) -> str | None:
    """The tangent space of a point space (Position -> Displacement), or None."""
    for s in scope.spaces.values():
        if s.tangent_of == kind:
            return s.name
    return None


def _partial(expr, ctx) -> TypedRef | None:
    """``infer`` without the affine check on the result (the operands of + - * / and -x)."""
    fn = _RULES.get(type(expr))
    if fn is None:
        if isinstance(expr, (ast.Primitive, ast.SubjectTo, Expansion)):
            return _controller_ref(expr, ctx)
        ctx.report("type", f"{ctx.fmt(expr)} cannot be a reference", expr.span)
        return None
    return fn(expr, ctx)


def _number(e: ast.Number, ctx):
    if not math.isfinite(e.value):
        ctx.report("non-finite", "this number is not a finite number: it overflows double precision",
                   e.span, "write a number below about 1.8e308")
        return None
    return TypedRef("const", scalar(), value=(e.value,), span=e.span)


def _vector(e: ast.Vector, ctx):
    if not e.items:
        ctx.report("type", "an empty vector is not a reference", e.span, "write at least one number")
        return None
    items = [infer(x, ctx) for x in e.items]
    if any(t is None for t in items):
        return None
    if all(t.type.is_scalar for t in items):
        value = _const_value(items)
        return TypedRef("const" if value else "stack", ValueType(GENERIC, 1, len(items)), tuple(items),
                        value=value, span=e.span)
    return stack(items, e, ctx)


def stack(items: list[TypedRef], node, ctx) -> TypedRef | None:
    """One item per resource: ``([..], [..])`` or ``[[..], [..]]`` (eq. 3.13)."""
    first = items[0].type
    kind = first.kind
    for t, x in zip(items, getattr(node, "items", None) or getattr(node, "references", ())):
        if t.type.is_set:
            ctx.report("type", f"{ctx.fmt(x)} is a set; a set cannot be one item of a per-resource list",
                       x.span, "give the set as the whole reference")
            return None
        if t.type.dim != first.dim:
            ctx.report("type", f"items of one reference differ in size: {first.describe()} and "
                       f"{t.type.describe()}", x.span, "give each resource the same number of values")
            return None
        if t.type.kind != kind:
            kind = kind if t.type.kind == GENERIC else (t.type.kind if kind == GENERIC else None)
            if kind is None:
                ctx.report("type", f"items of one reference have different kinds: {first.describe()} "
                           f"and {t.type.describe()}", x.span)
                return None
    counts = [t.type.count for t in items]
    count = None if None in counts else sum(counts)
    resources = None
    if all(t.type.resources for t in items):
        resources = tuple(r for t in items for r in t.type.resources)
    value = _const_value(items)
    return TypedRef("const" if value else "stack", ValueType(kind, count, first.dim, resources),
                    tuple(items), value=value, span=node.span)


def _const_value(items: list[TypedRef]) -> tuple[float, ...] | None:
    if all(t.value is not None for t in items):
        return tuple(v for t in items for v in t.value)
    return None


def _refset(e: ast.RefSet, ctx):
    items = [infer(x, ctx) for x in e.members]
    if any(t is None for t in items):
        return None
    first = items[0].type.element()
    for t, x in zip(items[1:], e.members[1:]):
        joined = join_kinds(first, t.type.element(), ctx.scope)
        if joined is None or t.type.dim != first.dim or t.type.count != first.count:
            ctx.report("type", f"members of a reference set differ: {first.describe()} and {t.type.describe()}",
                       x.span, "every member of a set has the type of the reference")
            return None
        first = joined
    return TypedRef("set", first.as_set(), tuple(items), span=e.span)


def _name(e: ast.Name, ctx):
    if e.name in ctx.wildcards:  # a reference parameter while a definition is checked alone
        return TypedRef("name", ValueType(GENERIC, None, None), span=e.span)
    if e.name in ctx.constants:
        value, vtype = ctx.constants[e.name]
        return TypedRef("name", vtype, value=value, span=e.span)
    if e.name in BUILTIN_CONSTANTS:
        return TypedRef("name", scalar(), value=(BUILTIN_CONSTANTS[e.name],), span=e.span)
    if e.name in ctx.scope.consts:  # declared but its value failed to check; already reported
        return None
    if e.name in ctx.scope.resources:
        ctx.report("type", f"resource {e.name} is not a reference value", e.span,
                   f"to servo to where {e.name} is, use a sensor transform, e.g. sigma_p({e.name})")
        return None
    ctx.report("unknown-name", f"unknown name '{e.name}'", e.span,
               did_you_mean(e.name, ctx.scope.value_names()) or ctx.use_hint(e.name))
    return None


def _neg(e: ast.Neg, ctx):
    t = _partial(e.operand, ctx)
    if t is None:
        return None
    value = tuple(-v for v in t.value) if t.value is not None else None
    return TypedRef("neg", t.type, (t,), value=value, span=e.span, weight=_scale(t.weight, -1.0))


def _scale(w, k):
    return None if w is None or k is None else w * k


def _point_weight(t: TypedRef, scope) -> float | None:
    """The point weight an operand contributes: its own in a point space, 0 otherwise."""
    return t.weight if _tangent(t.type.kind, scope) is not None else 0.0


def _affine(e: ast.BinOp, a: TypedRef, b: TypedRef, ctx):
    """``a + b`` / ``a - b`` when one side is in a point space: (type, weight), or None."""
    scope = ctx.scope
    point = a.type.kind if _tangent(a.type.kind, scope) else b.type.kind
    tangent = _tangent(point, scope)
    for t in (a, b):
        if t.type.kind not in (point, tangent, GENERIC) or t.type.is_set or t.type.dim != a.type.dim:
            return None
        if t.type.count is not None and a.type.count is not None and t.type.count != a.type.count:
            return None
    wa, wb = _point_weight(a, scope), _point_weight(b, scope)
    if a.type.kind == GENERIC and e.op == "-" and b.type.kind == point:
        wa = 1.0  # [x, y, z] - p: the constant is a point, the result the displacement from p to it
    w = None if wa is None or wb is None else (wa + wb if e.op == "+" else wa - wb)
    base = a.type if a.type.kind == point else b.type
    kind = tangent if w == 0 else point
    return ValueType(kind, base.count, base.dim, base.resources, False), (1.0 if w == 0 else w)


def _binop(e: ast.BinOp, ctx):
    a, b = _partial(e.left, ctx), _partial(e.right, ctx)
    if a is None or b is None:
        return None
    weight = 1.0
    if e.op in "*/":
        if e.op == "*" and a.type.is_scalar and not b.type.is_scalar:
            result = _scaled(b.type)
        elif b.type.is_scalar:
            result = _scaled(a.type) if not a.type.is_scalar else _scalar_result(a.type, b.type)
        else:
            ctx.report("type", f"cannot {'multiply' if e.op == '*' else 'divide'} {a.type.describe()} "
                       f"by {b.type.describe()}", e.span, "one side of '*' (the right side of '/') is a scalar")
            return None
        if e.op == "/" and b.value is not None and any(v == 0 for v in b.value):
            ctx.report("non-finite", "division by zero", e.right.span)
            return None
        # Scaling a point scales its weight (0.5 * (p + q) is a point again); by a
        # non-constant factor the weight is unknown.
        scalar_side, other = (a, b) if (e.op == "*" and a.type.is_scalar and not b.type.is_scalar) else (b, a)
        k = scalar_side.value[0] if scalar_side.value is not None and len(scalar_side.value) == 1 else None
        if k is not None and e.op == "/":
            k = 1.0 / k
        weight = _scale(_point_weight(other, ctx.scope), k) if _tangent(other.type.kind, ctx.scope) else 1.0
    elif _tangent(a.type.kind, ctx.scope) or _tangent(b.type.kind, ctx.scope):
        affine = _affine(e, a, b, ctx)
        if affine is None:
            ctx.report("type", f"cannot {'add' if e.op == '+' else 'subtract'} {b.type.describe()} "
                       f"{'to' if e.op == '+' else 'from'} {a.type.describe()}", e.span,
                       "both sides need the same kind and shape, or a position and a displacement")
            return None
        result, weight = affine
    else:
        result = add_types(a.type, b.type, ctx.scope)
        if result is None:
            ctx.report("type", f"cannot {'add' if e.op == '+' else 'subtract'} {b.type.describe()} "
                       f"{'to' if e.op == '+' else 'from'} {a.type.describe()}", e.span,
                       "both sides need the same kind and shape, or a position and a displacement")
            return None
    value = _fold(e.op, a.value, b.value)
    if value is not None and not all(math.isfinite(v) for v in value):
        ctx.report("non-finite", f"{ctx.fmt(e)} is not finite", e.span)
        return None
    return TypedRef(e.op, result, (a, b), value=value, span=e.span, weight=weight)


def _scaled(t: ValueType) -> ValueType:
    # A unit vector scaled by a gain takes the kind of whatever it is compared with:
    # kappa_f * sigma_n(T) is the force reference of eq. 4.24.
    kind = GENERIC if t.kind == DIRECTION else t.kind
    return ValueType(kind, t.count, t.dim, t.resources, t.is_set)


def _scalar_result(a: ValueType, b: ValueType) -> ValueType:
    return a if a.kind != GENERIC else b


def _fold(op, a, b):
    if a is None or b is None:
        return None
    if len(b) == 1:
        b = b * len(a)
    elif len(a) == 1:
        a = a * len(b)
    if len(a) != len(b):
        return None
    try:
        if op == "+":
            return tuple(x + y for x, y in zip(a, b))
        if op == "-":
            return tuple(x - y for x, y in zip(a, b))
        if op == "*":
            return tuple(x * y for x, y in zip(a, b))
        return tuple(x / y for x, y in zip(a, b))
    except (ZeroDivisionError, OverflowError):
        return (math.inf,)


def join_kinds(a: ValueType, b: ValueType, scope) -> ValueType | None:
    if a.kind == b.kind or b.kind == GENERIC:
        return a
    if a.kind == GENERIC:
        return ValueType(b.kind, a.count, a.dim, b.resources, a.is_set)
    return None


def add_types(a: ValueType, b: ValueType, scope) -> ValueType | None:
    """``a + b``: same kind and shape, or a point plus a displacement tangent to it."""
    if a.is_set or b.is_set or a.dim != b.dim:
        return None
    if a.count is not None and b.count is not None and a.count != b.count:
        return None
    joined = join_kinds(a, b, scope)
    if joined is not None:
        return joined
    sa, sb = scope.spaces.get(a.kind), scope.spaces.get(b.kind)
    if sb is not None and sb.tangent_of == a.kind:
        return a
    if sa is not None and sa.tangent_of == b.kind:
        return b
    return None


def _plus_minus(e: ast.PlusMinus, ctx):
    c, d = infer(e.center, ctx), infer(e.offset, ctx)
    if c is None or d is None:
        return None
    t = add_types(c.type, d.type, ctx.scope)
    if t is None:
        ctx.report("type", f"cannot form {c.type.describe()} +- {d.type.describe()}", e.span,
                   "the offset must have the kind and shape of the centre, or be a displacement of it")
        return None
    return TypedRef("pm", t.as_set(), (c, d), span=e.span)


def _func(e: ast.Func, ctx):
    rule = _FUNCS.get(e.name)
    if rule is None:
        ctx.report("unknown-name", f"unknown function '{e.name}'", e.span,
                   did_you_mean(e.name, BUILTIN_FUNCTIONS) or
                   f"the reference functions are {', '.join(BUILTIN_FUNCTIONS)}")
        return None
    arity = rule[0]
    if len(e.args) != arity:
        ctx.report("arity", f"{e.name} takes {arity} argument{'s' if arity > 1 else ''}, "
                   f"{len(e.args)} given", e.span)
        return None
    args = [infer(a, ctx) for a in e.args]
    if any(a is None for a in args):
        return None
    result = rule[1](e, args, ctx)
    return None if result is None else TypedRef(e.name, result, tuple(args), span=e.span)


def _unit(e, args, ctx):
    t = args[0].type
    if t.is_set or t.dim != 3:
        ctx.report("type", f"unit() takes a 3-vector, not {t.describe()}", e.args[0].span)
        return None
    return ValueType(DIRECTION, t.count, 3, t.resources)


def _norm(e, args, ctx):
    t = args[0].type
    if t.is_set:
        ctx.report("type", f"norm() takes a vector, not {t.describe()}", e.args[0].span)
        return None
    return ValueType(GENERIC, t.count, 1, t.resources)


def _cone(e, args, ctx):
    axis, angle = args[0].type, args[1].type
    if axis.kind != DIRECTION or axis.is_set or axis.count != 1:
        ctx.report("type", f"cone() takes a unit axis first, not {axis.describe()}", e.args[0].span,
                   "normalise the axis with unit(...)")
        return None
    if not angle.is_scalar:
        ctx.report("type", f"cone() takes a scalar angle [rad], not {angle.describe()}", e.args[1].span)
        return None
    return ValueType(DIRECTION, 1, 3, None, True)


def _line_or_plane(e, args, ctx):
    point, direction = args[0].type, args[1].type
    if point.is_set or point.dim != 3 or point.count != 1 or point.kind not in ("Position", GENERIC):
        ctx.report("type", f"{e.name}() takes a point (Position[1]) first, not {point.describe()}", e.args[0].span,
                   "the centroid of the contacts is sigma_p({G}) for a resource list G")
        return None
    if direction.kind != DIRECTION or direction.dim != 3 or direction.count != 1:
        ctx.report("type", f"{e.name}() takes a unit direction or a cone of them, not {direction.describe()}",
                   e.args[1].span)
        return None
    # Each resource's position on the line or plane: fits a position over any number of resources.
    return ValueType("Position", None, 3, None, True)


_FUNCS = {"unit": (1, _unit), "norm": (1, _norm), "cone": (2, _cone),
          "line": (2, _line_or_plane), "plane": (2, _line_or_plane)}


def _transform(e: ast.Transform, ctx):
    if not e.is_sensor:
        ctx.report("type", f"effector transform {e.name} cannot be a reference", e.span,
                   "a reference is a constant, a sensor transform (sigma_*) or a controller")
        return None
    t = ctx.transform(e, "sensor")
    return None if t is None else TypedRef("sensor", t.type, transform=t, span=e.span)


def _controller_ref(expr, ctx):
    typed = ctx.controller(expr)
    if typed is None:
        return None
    if typed.output is None:
        ctx.report("not-controller", f"objective {ctx.fmt(expr)} has no effector; it cannot be a reference",
                   expr.span, "a reference controller outputs a displacement (eq. 3.29)")
        return None
    return TypedRef("controller", typed.output, controller=typed, span=expr.span)


def _conj(e: ast.Conj, ctx):
    ctx.report("type", "a conjunction of objectives cannot be a reference", e.span)
    return None


_RULES = {ast.Number: _number, ast.Vector: _vector, ast.RefSet: _refset, ast.Name: _name,
          ast.Neg: _neg, ast.BinOp: _binop, ast.PlusMinus: _plus_minus, ast.Func: _func,
          ast.Transform: _transform, ast.Conj: _conj}
