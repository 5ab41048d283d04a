"""Expansion of defined controllers: ``pi_sgx|(r1, r23)`` -> its body with the parameters bound.

Definitions are macros (Appendix A writes them with ``≡``). The expanded tree keeps each call as
an ``Expansion`` node around its body, so diagnostics inside a body can point back at the call
the user wrote, and the canonical token sequence used by patterns sees only the body.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.compiler.names import Scope, did_you_mean


@dataclass(frozen=True)
class Expansion:
    """A defined-controller call and the body it stands for."""

    call: ast.Call
    definition: ast.DefDecl
    body: "ast.Expr"

    @property
    def span(self) -> ast.Span:
        return self.call.span


class ExpansionFailed(Exception):
    pass


def expand(expr, scope: Scope, diags: list[Diagnostic], _stack: tuple[str, ...] = ()):
    """Replace every defined-controller call in ``expr`` by an ``Expansion``.

    Returns None when a call cannot be expanded; the reason is appended to ``diags``.
    """
    try:
        return _expand(expr, scope, diags, _stack)
    except ExpansionFailed:
        return None


def _expand(node, scope, diags, stack):
    if isinstance(node, ast.Call):
        return _expand_call(node, scope, diags, stack)
    if isinstance(node, tuple):
        return tuple(_expand(x, scope, diags, stack) for x in node)
    if dataclasses.is_dataclass(node) and not isinstance(node, (ast.Span, Expansion)):
        changes = {f.name: _expand(getattr(node, f.name), scope, diags, stack)
                   for f in dataclasses.fields(node) if _is_expr_field(getattr(node, f.name))}
        return dataclasses.replace(node, **changes) if changes else node
    return node


def _is_expr_field(value) -> bool:
    return isinstance(value, tuple) or (dataclasses.is_dataclass(value) and not isinstance(value, ast.Span))


def _expand_call(call: ast.Call, scope: Scope, diags, stack):
    d = scope.defs.get(call.name)
    if d is None:
        diags.append(error("unknown-name", f"unknown defined controller '{call.name}'", call.span,
                           did_you_mean(call.name, scope.defs)))
        raise ExpansionFailed
    if call.name in stack:
        diags.append(error("recursive", f"definition {call.name} refers to itself", call.span,
                           "a definition cannot use itself, directly or through others"))
        raise ExpansionFailed
    resources = _bind_resources(call, d, diags)
    refs = _bind_references(call, d, diags)
    # Arguments belong to the caller: expand them in the caller's context first.
    refs = {k: _expand(v, scope, diags, stack) for k, v in refs.items()}
    body = _substitute(d.body, resources, refs)
    body = _expand(body, scope, diags, stack + (call.name,))
    return Expansion(call, d, body)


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
    if isinstance(node, tuple):
        out = []
        for x in node:
            if isinstance(x, ast.ResourceName) and x.name in resources:
                out.extend(resources[x.name])  # tau_p(T) with T = (r1, r23) -> tau_p(r1, r23)
            elif isinstance(x, ast.Name) and isinstance(refs.get(x.name), _Items):
                out.extend(refs[x.name].items)  # phi_p|...(x) with x = (a, b) -> phi_p|...(a, b)
            else:
                out.append(_substitute(x, resources, refs))
        return tuple(out)
    if isinstance(node, ast.Name) and node.name in refs:
        value = refs[node.name]
        if isinstance(value, _Items):
            return ast.Vector(value.items, node.span)
        return value
    if isinstance(node, ast.ResourceGroup):
        items = _substitute(node.items, resources, refs)
        return ast.ResourceGroup(items, True if len(items) != 1 else node.parenthesized, node.span)
    if dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
        changes = {}
        for f in dataclasses.fields(node):
            v = getattr(node, f.name)
            if isinstance(v, tuple) or (dataclasses.is_dataclass(v) and not isinstance(v, ast.Span)):
                changes[f.name] = _substitute(v, resources, refs)
        return dataclasses.replace(node, **changes) if changes else node
    return node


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


def _calls_in(node) -> set[str]:
    found = set()
    if isinstance(node, ast.Call):
        found.add(node.name)
    if isinstance(node, tuple):
        for x in node:
            found |= _calls_in(x)
    elif dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
        for f in dataclasses.fields(node):
            found |= _calls_in(getattr(node, f.name))
    return found


def names_in(node) -> set[str]:
    """Every reference name and resource name a definition body uses."""
    found = set()
    if isinstance(node, (ast.Name, ast.ResourceName)):
        found.add(node.name)
    if isinstance(node, tuple):
        for x in node:
            found |= names_in(x)
    elif dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
        for f in dataclasses.fields(node):
            found |= names_in(getattr(node, f.name))
    return found
