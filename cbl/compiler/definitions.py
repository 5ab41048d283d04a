"""Definitions checked where they are declared, not only where they are called.

A definition is a macro over resource lists (Appendix A writes them with ``≡``), and its
resource-list parameters carry no declared kind. So the body is typed with each representative
argument: each resource alone, and the first two and three of every declared kind (for a hat list also the bar's
list plus the gravity resource, as ``pi_g|T^S`` is used). A body that types for none of them can
never be called correctly, and that is an error at the definition, even while unused. A body
that types for some is checked again at each call, where an error names the call and notes the
definition (``Ctx.report``).

Reference parameters are bound to a wildcard value that fits any kind and shape, and errors
about references (``reference-mismatch``, ``type``) do not count against the definition, since
a real argument may make them go away.
"""

from __future__ import annotations

from cbl.compiler import ast
from cbl.compiler.diagnostics import Label, error
from cbl.compiler.expand import expand

WILDCARD = "\x00any"  # a reference parameter's stand-in: no user name can spell it
_REFERENCE_CODES = {"reference-mismatch", "type", "non-finite"}


def check_definition_bodies(module, ctx, result) -> None:
    """The definition-site pass: report each of this file's definitions that cannot type-check."""
    if not ctx.diags_ok():
        return  # names or syntax are already wrong; the body check would repeat them
    for d in module.statements:
        if isinstance(d, ast.DefDecl) and ctx.scope.defs.get(d.name) is d and d.bar is not None:
            failure = _never_types(d, ctx)
            if failure is not None:
                ctx.diags.append(failure)


def _never_types(d: ast.DefDecl, ctx):
    first_failure = None
    tried = []
    for bar, hat in _argument_lists(d, ctx.scope):
        call = _call(d, bar, hat)
        scratch: list = []
        sub = type(ctx)(ctx.scope, scratch, ctx.user_files | {"\x00definition-check"})
        sub.constants = ctx.constants
        sub.wildcards = {WILDCARD}
        expanded = expand(call, ctx.scope, scratch)
        if expanded is not None:
            sub.controller(expanded)
        errors = [x for x in scratch if x.is_error and (not d.params or x.code not in _REFERENCE_CODES)]
        tried.append(_describe(d, bar, hat))
        if not errors:
            return None
        if first_failure is None:
            first_failure = (errors[0], tried[-1])
    if first_failure is None:
        return None
    cause, example = first_failure
    inner = next((lb.span for lb in cause.labels), d.body.span)
    message = cause.message.split(" (in the expansion of")[0]
    shown = ", ".join(tried[:4]) + (f" and {len(tried) - 4} more" if len(tried) > 4 else "")
    return error(cause.code, f"{_signature(d)} cannot type-check for any resource list: with {example}, "
                 f"{message}", d.span, cause.hint,
                 labels=(Label(inner, "fails here for every argument tried"),),
                 notes=(f"tried {shown}",))


def _argument_lists(d: ast.DefDecl, scope):
    """(bar, hat) resource lists to try: 1-3 resources of each kind; a hat also bar + gravity."""
    by_kind: dict[str, list[str]] = {}
    for r in scope.resources.values():
        if not r.is_virtual:
            by_kind.setdefault(r.kind, []).append(r.name)
    sensor_only = scope.sensor_only_kinds()
    lists = []
    for kind, names in by_kind.items():
        if kind in sensor_only:
            continue
        lists += [(n,) for n in names]  # each one alone: joint groups differ in size
        lists += [tuple(names[:n]) for n in (2, 3) if len(names) >= n]
    gravity = next((names[0] for k, names in by_kind.items() if k in sensor_only), None)
    for bar in lists:
        if d.hat is None:
            yield bar, None
            continue
        hats = [bar] + ([bar + (gravity,)] if gravity else []) + [h for h in lists if h != bar]
        for hat in hats:
            yield bar, hat


def _call(d: ast.DefDecl, bar, hat) -> ast.Call:
    span = d.span

    def group(names):
        return ast.ResourceGroup(tuple(ast.ResourceName(n, span) for n in names), True, span)

    refs = tuple(ast.Name(WILDCARD, span) for _ in d.params)
    return ast.Call(d.name, group(bar), group(hat) if hat is not None else None, refs, span)


def _describe(d: ast.DefDecl, bar, hat) -> str:
    text = f"{d.bar} = ({', '.join(bar)})"
    if hat is not None and d.hat:
        text += f", {d.hat} = ({', '.join(hat)})"
    return text


def _signature(d: ast.DefDecl) -> str:
    return f"{d.name}|{d.bar}" + (f"^{d.hat}" if d.hat else "")

