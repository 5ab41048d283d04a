"""Expansion of defined controllers: ``pi_sgx|(r1, r23)`` -> its body with the parameters bound.

Definitions are macros (Appendix A writes them with ``≡``). The expanded tree keeps each call as
an ``Expansion`` node around its body, so diagnostics inside a body can point back at the call
the user wrote, and the canonical token sequence used by patterns sees only the body.
"""

from __future__ import annotations

import contextvars
import dataclasses
from dataclasses import dataclass

from cbl.compiler import ast
from cbl.compiler.depth import LIMIT
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.compiler.memo import IdentityMemo
from cbl.compiler.names import Scope, did_you_mean
from cbl.errors import CblError


@dataclass(frozen=True)
class Expansion:
    """A defined-controller call and the body it stands for."""

    call: ast.Call
    definition: ast.DefDecl
    body: "ast.Expr"

    @property
    def span(self) -> ast.Span:
        return self.call.span


_CHECK_ARGUMENTS: contextvars.ContextVar[bool] = contextvars.ContextVar("check_arguments", default=False)


class ExpansionFailed(CblError):
    """A call could not be expanded; the reason is already in the diagnostics."""


def expand(expr, scope: Scope, diags: list[Diagnostic], _stack: tuple[str, ...] = (), *,
           check_arguments: bool = False):
    """Replace every defined-controller call in ``expr`` by an ``Expansion``.

    Returns None when a call cannot be expanded; the reason is appended to ``diags``. Nesting
    is bounded: a definition used inside another's reference adds its body's depth, so the
    expanded tree is measured (without recursion) against ``depth.LIMIT``. With
    ``check_arguments`` (a program's own calls, not the placeholder calls of class patterns),
    unknown resources in a call's lists are reported at the names before the body is expanded.
    """
    token = _CHECK_ARGUMENTS.set(check_arguments)
    try:
        result = _expand(expr, scope, diags, _stack, 0)
    except _TooDeep:
        diags.append(_too_deep(expr))
        return None
    except ExpansionFailed:
        return None
    finally:
        _CHECK_ARGUMENTS.reset(token)
    if result is not expr and tree_depth(result) > LIMIT:  # unexpanded, the parser bounded it
        diags.append(_too_deep(expr))
        return None
    return result


class _TooDeep(ExpansionFailed):
    """The expansion went deeper than ``LIMIT``; reported at the expression the user wrote."""


def _too_deep(node) -> Diagnostic:
    return error("too-deep", f"with its definitions expanded, this expression is nested too deeply "
                 f"(limit {LIMIT} levels)", node.span,
                 "definitions used inside one another's references add up their nesting: flatten some")


def tree_depth(node, _shared: bool = True) -> int:
    """How many AST nodes deep ``node`` nests (spans and tuples do not count), iteratively.

    The definition and body of an expansion are measured once (:func:`_shared_depth`): the
    expansion memo shares them between every call of a definition."""
    deepest, stack = 0, [(node, 1)]
    while stack:
        x, level = stack.pop()
        if isinstance(x, tuple):
            stack.extend((y, level) for y in x)
            continue
        if _shared and type(x) is Expansion:
            deepest = max(deepest, level, level + _shared_depth(x.definition), level + _shared_depth(x.body))
            stack.append((x.call, level + 1))
            continue
        names = _child_fields(type(x))
        if names is not None:
            deepest = max(deepest, level)
            stack.extend((getattr(x, n), level + 1) for n in names)
    return deepest


# ``tree_depth`` of a definition or an expansion body, by identity: the expansion memo shares them
# between every call of a definition. Computed without the lookup inside, so measuring never recurses.
_shared_depth = IdentityMemo(lambda node: tree_depth(node, _shared=False), limit=4096)


_FIELDS: dict[type, tuple[str, ...] | None] = {}


def _child_fields(cls: type) -> tuple[str, ...] | None:
    """The field names of an AST node class that can hold nodes (not its span), or None for a
    value that is no node (a span, a name, a number). Looked up once per class: the walks below
    visit every node of every step, and ``dataclasses.fields`` per node dominated checking a
    large file."""
    try:
        return _FIELDS[cls]
    except KeyError:
        names = None
        if dataclasses.is_dataclass(cls) and not issubclass(cls, ast.Span):
            names = tuple(f.name for f in dataclasses.fields(cls) if f.name != "span")
        _FIELDS[cls] = names
        return names


def _expand(node, scope, diags, stack, level):
    """Expand calls inside ``node``; nodes without calls are returned as they are."""
    if level > LIMIT:
        raise _TooDeep
    t = type(node)
    down = level + 1
    if t is ast.Call:
        return _expand_call(_spread_call(node, scope), scope, diags, stack, level)
    if t is ast.Primitive:
        node = _spread_primitive(node, scope)
        refs = _expand_all(node.references, scope, diags, stack, down)
        return node if refs is node.references else dataclasses.replace(node, references=refs)
    if t is ast.Transform and node.is_sensor:
        return _spread_transform(node, scope)  # a sensor used as a reference
    if t is ast.SubjectTo or t is ast.Conj:
        terms = _expand_all(node.terms, scope, diags, stack, down)
        return node if terms is node.terms else dataclasses.replace(node, terms=terms)
    if t is ast.BinOp:
        left, right = _expand(node.left, scope, diags, stack, down), _expand(node.right, scope, diags, stack, down)
        return node if (left is node.left and right is node.right) else dataclasses.replace(node, left=left, right=right)
    if t is ast.PlusMinus:
        c, o = _expand(node.center, scope, diags, stack, down), _expand(node.offset, scope, diags, stack, down)
        return node if (c is node.center and o is node.offset) else dataclasses.replace(node, center=c, offset=o)
    if t is ast.Neg:
        x = _expand(node.operand, scope, diags, stack, down)
        return node if x is node.operand else dataclasses.replace(node, operand=x)
    if t is ast.Vector:
        items = _expand_all(node.items, scope, diags, stack, down)
        return node if items is node.items else dataclasses.replace(node, items=items)
    if t is ast.RefSet:
        items = _expand_all(node.members, scope, diags, stack, down)
        return node if items is node.members else dataclasses.replace(node, members=items)
    if t is ast.Func:
        items = _expand_all(node.args, scope, diags, stack, down)
        return node if items is node.args else dataclasses.replace(node, args=items)
    return node  # Number, Name, Transform, Expansion: nothing to expand


# A set declared in the program (``set fingers = {r1, r23}``) names a list of resources: in a
# resource list it stands for its members in order, so ``sigma_fr(fingers)`` is
# ``sigma_fr(r1, r23)``. An experiment binds a set to choose the resources of one program
# (cbl.compiler.bind).
def _spread(items: tuple, scope: Scope) -> tuple:
    if not scope.sets or not any(type(r) is ast.ResourceName and r.name in scope.sets for r in items):
        return items
    out = []
    for r in items:
        if type(r) is ast.ResourceName and r.name in scope.sets:
            out.extend(ast.ResourceName(m, r.span) for m in scope.sets[r.name])
        else:
            out.append(r)
    return tuple(out)


def _spread_transform(t: ast.Transform | None, scope: Scope) -> ast.Transform | None:
    if t is None:
        return None
    resources = _spread(t.resources, scope)
    inputs = tuple(_spread_transform(x, scope) for x in t.inputs)
    if resources is t.resources and all(a is b for a, b in zip(inputs, t.inputs)):
        return t
    return dataclasses.replace(t, resources=resources, inputs=inputs)


def _spread_primitive(p: ast.Primitive, scope: Scope) -> ast.Primitive:
    effector, sensor = _spread_transform(p.effector, scope), _spread_transform(p.sensor, scope)
    if effector is p.effector and sensor is p.sensor:
        return p
    return dataclasses.replace(p, effector=effector, sensor=sensor)


def _spread_call(call: ast.Call, scope: Scope) -> ast.Call:
    groups = []
    for g in (call.bar, call.hat):
        items = _spread(g.items, scope) if g is not None else ()
        groups.append(g if g is None or items is g.items
                      else ast.ResourceGroup(items, True if len(items) != 1 else g.parenthesized, g.span))
    if groups[0] is call.bar and groups[1] is call.hat:
        return call
    return dataclasses.replace(call, bar=groups[0], hat=groups[1])


def _expand_all(items: tuple, scope, diags, stack, level) -> tuple:
    out = tuple(_expand(x, scope, diags, stack, level) for x in items)
    return items if all(a is b for a, b in zip(out, items)) else out


def _expand_call(call: ast.Call, scope: Scope, diags, stack, level):
    if not call.references and _plain_resources(call, scope):
        # A call without references, over declared resources named plainly, expands to the same
        # body wherever it appears (any error in it is reported at the definition or relocated
        # to the call), so expand it once per scope.
        memo = scope.__dict__.setdefault("_expansions", {})
        key = (call, stack)
        hit = memo.get(key)
        if hit is not None:
            return Expansion(call, hit.definition, hit.body)
        result = _expand_call_uncached(call, scope, diags, stack, level)
        memo[key] = result
        return result
    return _expand_call_uncached(call, scope, diags, stack, level)


def _plain_resources(call: ast.Call, scope: Scope) -> bool:
    for g in (call.bar, call.hat):
        if g is not None and not all(type(r) is ast.ResourceName and r.name in scope.resources for r in g.items):
            return False
    return True


def _expand_call_uncached(call: ast.Call, scope: Scope, diags, stack, level):
    d = scope.defs.get(call.name)
    if d is None:
        diags.append(error("unknown-name", f"unknown defined controller '{call.name}'", call.span,
                           did_you_mean(call.name, scope.defs)))
        raise ExpansionFailed
    if call.name in stack:
        diags.append(error("recursive", f"definition {call.name} refers to itself", call.span,
                           "a definition cannot use itself, directly or through others"))
        raise ExpansionFailed
    if _CHECK_ARGUMENTS.get():
        _check_arguments(call, scope, diags)
    resources = _bind_resources(call, d, diags)
    refs = _bind_references(call, d, diags)
    # Arguments belong to the caller: expand them in the caller's context first.
    refs = {k: _expand(v, scope, diags, stack, level + 1) for k, v in refs.items()}
    body = _substitute(d.body, resources, refs)
    body = _expand(body, scope, diags, stack + (call.name,), level + 1)
    return Expansion(call, d, body)


def _check_arguments(call: ast.Call, scope: Scope, diags) -> None:
    """Unknown resources in a call's lists are the caller's mistake: report each once, at the
    name, before the body repeats it."""
    seen: set[str] = set()
    for g in (call.bar, call.hat):
        for r in _names(g.items if g is not None else ()):
            if r.name not in scope.resources and r.name not in seen:
                seen.add(r.name)
                diags.append(error("unknown-name", f"unknown resource '{r.name}'", r.span,
                                   did_you_mean(r.name, scope.resources)))
    if seen:
        raise ExpansionFailed


def _names(items):
    for r in items:
        if type(r) is ast.ResourceName:
            yield r
        elif type(r) is ast.VirtualContact:
            yield from _names(r.members)


def _signature(d: ast.DefDecl) -> str:
    text = d.name
    if d.bar:
        text += f"|{d.bar}"
    if d.hat:
        text += f"^{d.hat}"
    if d.params:
        text += "(" + ", ".join(d.params) + ")"
    return text


def _bind_resources(call: ast.Call, d: ast.DefDecl, diags) -> dict[str, tuple]:
    def where():
        return (Label(d.span, f"{_signature(d)} is defined here"),)

    bound: dict[str, tuple] = {}
    if d.bar is None and (call.bar is not None or call.hat is not None):
        diags.append(error("arity", f"{call.name} takes no resource lists", call.span,
                           f"write it as {_signature(d)}", labels=where()))
        raise ExpansionFailed
    if d.bar is not None:
        if call.bar is None:
            diags.append(error("arity", f"{call.name} needs a resource list after '|'", call.span,
                               f"write it as {_signature(d)}, e.g. {call.name}|(r1, r23)", labels=where()))
            raise ExpansionFailed
        bound[d.bar] = call.bar.items
    if call.hat is not None and d.hat is None:
        diags.append(error("arity", f"{call.name} takes one resource list, not two", call.hat.span,
                           f"write it as {_signature(d)}", labels=where()))
        raise ExpansionFailed
    if d.hat is not None:
        bound[d.hat] = (call.hat or call.bar).items
    return bound


def _bind_references(call: ast.Call, d: ast.DefDecl, diags) -> dict[str, object]:
    n, got = len(d.params), len(call.references)
    if n == 0 and got:
        diags.append(error("arity", f"{call.name} takes no reference, {got} given", call.references[0].span,
                           f"write it as {_signature(d)}", labels=(Label(d.span, "defined here"),)))
        raise ExpansionFailed
    if n and got == 0:
        diags.append(error("arity", f"{call.name} needs {n} reference{'s' if n > 1 else ''} "
                           f"({', '.join(d.params)})", call.span, f"write it as {_signature(d)}",
                           labels=(Label(d.span, "defined here"),)))
        raise ExpansionFailed
    if n == 1:
        # One reference parameter takes every item: one value per resource (eq. 3.13).
        items = call.references
        return {d.params[0]: items[0] if len(items) == 1 else _Items(items)}
    if got != n:
        diags.append(error("arity", f"{call.name} takes {n} references ({', '.join(d.params)}), {got} given",
                           call.span, f"write it as {_signature(d)}", labels=(Label(d.span, "defined here"),)))
        raise ExpansionFailed
    return dict(zip(d.params, call.references))


@dataclass(frozen=True)
class _Items:
    """Several per-resource items bound to one reference parameter."""

    items: tuple


def _substitute(node, resources: dict[str, tuple], refs: dict[str, object]):
    """Bind resource-list and reference parameters in a definition body."""
    t = type(node)
    if t is ast.Name:
        value = refs.get(node.name, node)
        return ast.Vector(value.items, node.span) if isinstance(value, _Items) else value
    if t is ast.Transform:
        return dataclasses.replace(node, resources=_resources(node.resources, resources),
                                   inputs=tuple(_substitute(x, resources, refs) for x in node.inputs))
    if t is ast.Primitive:
        return dataclasses.replace(
            node, effector=_substitute(node.effector, resources, refs) if node.effector else None,
            sensor=_substitute(node.sensor, resources, refs) if node.sensor else None,
            references=_values(node.references, resources, refs))
    if t is ast.Call:
        return dataclasses.replace(node, bar=_group(node.bar, resources), hat=_group(node.hat, resources),
                                   references=_values(node.references, resources, refs))
    if t is ast.SubjectTo or t is ast.Conj:
        return dataclasses.replace(node, terms=_values(node.terms, resources, refs))
    if t is ast.BinOp:
        return dataclasses.replace(node, left=_substitute(node.left, resources, refs),
                                   right=_substitute(node.right, resources, refs))
    if t is ast.PlusMinus:
        return dataclasses.replace(node, center=_substitute(node.center, resources, refs),
                                   offset=_substitute(node.offset, resources, refs))
    if t is ast.Neg:
        return dataclasses.replace(node, operand=_substitute(node.operand, resources, refs))
    if t is ast.Vector:
        return dataclasses.replace(node, items=_values(node.items, resources, refs))
    if t is ast.RefSet:
        return dataclasses.replace(node, members=_values(node.members, resources, refs))
    if t is ast.Func:
        return dataclasses.replace(node, args=_values(node.args, resources, refs))
    return node


def _values(items: tuple, resources, refs) -> tuple:
    out = []
    for x in items:
        if type(x) is ast.Name and isinstance(refs.get(x.name), _Items):
            out.extend(refs[x.name].items)  # phi_p|...(x) with x = (a, b) -> phi_p|...(a, b)
        else:
            out.append(_substitute(x, resources, refs))
    return tuple(out)


def _resources(items: tuple, resources: dict[str, tuple]) -> tuple:
    out = []
    for r in items:
        if type(r) is ast.ResourceName and r.name in resources:
            out.extend(resources[r.name])  # tau_p(T) with T = (r1, r23) -> tau_p(r1, r23)
        elif type(r) is ast.VirtualContact:
            out.append(dataclasses.replace(r, members=_resources(r.members, resources)))
        else:
            out.append(r)
    return tuple(out)


def _group(g: ast.ResourceGroup | None, resources) -> ast.ResourceGroup | None:
    if g is None:
        return None
    items = _resources(g.items, resources)
    return ast.ResourceGroup(items, True if len(items) != 1 else g.parenthesized, g.span)


def call_graph_cycles(scope: Scope, names) -> list[tuple[str, ...]]:
    """Cycles among the definitions in ``names`` (rule 6: definitions are not recursive)."""
    graph = {n: sorted(_calls_in(scope.defs[n].body)) for n in names if n in scope.defs}
    cycles, state = [], {}

    def visit(n, path):
        state[n] = 1
        for m in graph.get(n, ()):
            if state.get(m) == 1:
                cycles.append(tuple(path[path.index(m):]) + (m,))
            elif m in graph and state.get(m) is None:
                visit(m, path + [m])
        state[n] = 2

    for n in graph:
        if state.get(n) is None:
            visit(n, [n])
    return cycles


def walk(node):
    """Every AST node below ``node`` (itself included), depth first."""
    if isinstance(node, tuple):
        for x in node:
            yield from walk(x)
    else:
        names = _child_fields(type(node))
        if names is not None:
            yield node
            for n in names:
                yield from walk(getattr(node, n))


def _calls_in(node) -> set[str]:
    return {n.name for n in walk(node) if isinstance(n, ast.Call)}


def names_in(node) -> set[str]:
    """Every reference name and resource name a definition body uses."""
    return {n.name for n in walk(node) if isinstance(n, (ast.Name, ast.ResourceName))}
