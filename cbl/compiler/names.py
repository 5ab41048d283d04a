"""Names in scope: the vocabulary (prelude and robot files) plus a file's own declarations.

The checker hard-codes no transform: every potential, transform, space, resource kind and
resource comes from declarations read here.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.compiler.types import Space

BUILTIN_CONSTANTS = {"pi": math.pi}
BUILTIN_FUNCTIONS = ("unit", "norm", "line", "plane", "cone")


@dataclass(frozen=True)
class Resource:
    """A control resource (section 3.1): a contact, a virtual contact, gravity, a camera, a
    joint group, or the head.

    Attributes:
        dim: joints in a joint group, degrees of freedom of the head; None otherwise.
        members: the resources a virtual contact averages (eq. 4.32); empty otherwise.
    """

    name: str
    kind: str
    dim: int | None = None
    members: tuple[str, ...] = ()

    @property
    def is_virtual(self) -> bool:
        return bool(self.members)


@dataclass
class Scope:
    """Everything declared, by category. ``where`` remembers each declaration's span."""

    kinds: dict[str, tuple[str, ...]] = field(default_factory=dict)
    spaces: dict[str, Space] = field(default_factory=dict)
    resources: dict[str, Resource] = field(default_factory=dict)
    sets: dict[str, tuple[str, ...]] = field(default_factory=dict)
    potentials: dict[str, tuple[str, ...]] = field(default_factory=dict)
    sensors: dict[str, list[ast.SensorDecl]] = field(default_factory=dict)
    effectors: dict[str, list[ast.EffectorDecl]] = field(default_factory=dict)
    defs: dict[str, ast.DefDecl] = field(default_factory=dict)
    consts: dict[str, ast.ConstDecl] = field(default_factory=dict)
    classes: dict[str, ast.ClassDecl] = field(default_factory=dict)
    objectives: dict[str, ast.ObjectiveDecl] = field(default_factory=dict)
    where: dict[str, ast.Span] = field(default_factory=dict)
    used: tuple[str, ...] = ()

    def child(self) -> "Scope":
        """A copy a file can add to without touching the cached vocabulary scope."""
        return Scope(dict(self.kinds), dict(self.spaces), dict(self.resources), dict(self.sets),
                     dict(self.potentials), {k: list(v) for k, v in self.sensors.items()},
                     {k: list(v) for k, v in self.effectors.items()}, dict(self.defs),
                     dict(self.consts), dict(self.classes), dict(self.objectives), dict(self.where),
                     self.used)

    def value_names(self) -> list[str]:
        return list(self.consts) + list(BUILTIN_CONSTANTS)

    def sensor_only_kinds(self) -> set[str]:
        return {k for k, flags in self.kinds.items() if "sensor_only" in flags}


def did_you_mean(name: str, candidates) -> str | None:
    """A "did you mean" hint drawn only from names really in scope, closest first.

    Closeness is the edit distance with transpositions (``r32`` is one step from ``r23``),
    ignoring case (``LEFT`` finds ``left``), ties broken by difflib's similarity.

    >>> did_you_mean("r32", ["r2", "r3", "r23", "l1"])
    "did you mean 'r23' or 'r2' or 'r3'?"
    >>> did_you_mean("LEFT", ["left", "right"])
    "did you mean 'left'?"
    >>> did_you_mean("Q", ["A", "C", "H"]) is None and did_you_mean("a", ["A", "C"])
    "did you mean 'A'?"
    """
    candidates = [c for c in dict.fromkeys(candidates) if c != name]
    if not candidates or not name:
        return None
    low = name.lower()
    scored = []
    for c in candidates:
        d = _edit_distance(low, c.lower())
        ratio = difflib.SequenceMatcher(None, low, c.lower()).ratio()
        prefix = min(len(low), len(c)) >= 3 and (c.lower().startswith(low) or low.startswith(c.lower()))
        # a one-letter name is one edit from every other one-letter name: only a case change counts
        close = d <= max(1, len(name) // 3) and d < max(len(low), len(c))
        if close or ratio >= 0.7 or prefix:
            scored.append((d, abs(len(c) - len(name)), -ratio, c))
    if not scored:
        return None
    scored.sort()
    best = scored[0][0]
    matches = [c for d, _, _, c in scored if d == best][:3]
    return "did you mean " + " or ".join(f"'{m}'" for m in matches) + "?"


def _edit_distance(a: str, b: str) -> int:
    """Optimal string alignment distance: insertions, deletions, substitutions, transpositions."""
    prev2, prev = None, list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = a[i - 1] != b[j - 1]
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if prev2 is not None and i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
    return prev[len(b)]


def declare(module: ast.Module, scope: Scope, diags: list[Diagnostic]) -> None:
    """Add a module's declarations to ``scope`` in order, reporting duplicates and bad vocabulary."""
    for st in module.statements:
        _DECLARE.get(type(st), _skip)(st, scope, diags)


def _skip(st, scope, diags):
    pass


def _claim(name: str, span: ast.Span, scope: Scope, diags: list[Diagnostic], namespace: str = "") -> bool:
    """Record a declaration; kinds and spaces have namespaces of their own (``kind head`` and the
    joint group ``head`` coexist)."""
    key = f"{namespace}:{name}" if namespace else name
    if key in scope.where:
        prev = scope.where[key]

        diags.append(error("duplicate", f"'{name}' is already declared", span,
                           "choose another name", labels=(Label(prev, "first declared here"),)))
        return False
    scope.where[key] = span
    return True


def _kind(st: ast.KindDecl, scope, diags):
    if _claim(st.name, st.span, scope, diags, "kind"):
        scope.kinds[st.name] = st.flags


def _space(st: ast.SpaceDecl, scope, diags):
    if st.tangent_of is not None and st.tangent_of not in scope.spaces:
        diags.append(error("vocabulary", f"space {st.name} is tangent to undeclared space {st.tangent_of}",
                           st.span, did_you_mean(st.tangent_of, scope.spaces)))
    if isinstance(st.dim, str) and st.dim not in scope.kinds:
        diags.append(error("vocabulary", f"space {st.name} takes its dimension from undeclared kind {st.dim}",
                           st.span, did_you_mean(st.dim, scope.kinds)))
    if _claim(st.name, st.span, scope, diags, "space"):
        dim = st.dim if isinstance(st.dim, int) else None
        scope.spaces[st.name] = Space(st.name, dim, st.actuator, st.tangent_of)


def _resource(st: ast.ResourceDecl, scope, diags):
    if st.kind not in scope.kinds:
        diags.append(error("vocabulary", f"unknown resource kind '{st.kind}'", st.span,
                           did_you_mean(st.kind, scope.kinds) or "declare it with 'kind NAME'"))
        return
    for name, dim in zip(st.names, st.dims):
        if _claim(name, st.span, scope, diags):
            scope.resources[name] = Resource(name, st.kind, dim)


def _contact(st: ast.ContactDecl, scope, diags):
    members = []
    for m in st.members:
        if isinstance(m, ast.VirtualContact):
            diags.append(error("virtual-contact", "a named virtual contact lists resources by name",
                               m.span, "declare the inner virtual contact with its own 'contact' line"))
            return
        if m.name not in scope.resources:
            diags.append(error("unknown-name", f"unknown resource '{m.name}'", m.span,
                               did_you_mean(m.name, scope.resources)))
            return
        members.append(scope.resources[m.name])
    kinds = {r.kind for r in members}
    if len(kinds) > 1:
        diags.append(error("virtual-contact",
                           f"virtual contact {st.name} mixes resource kinds {', '.join(sorted(kinds))}",
                           st.span, "a virtual contact's members are all of one kind (eq. 4.32)"))
        return
    if _claim(st.name, st.span, scope, diags):
        scope.resources[st.name] = Resource(st.name, members[0].kind, None, tuple(r.name for r in members))


def _set(st: ast.SetDecl, scope, diags):
    names = []
    for m in st.members:
        if isinstance(m, ast.ResourceName) and m.name not in scope.resources:
            diags.append(error("unknown-name", f"unknown resource '{m.name}'", m.span,
                               did_you_mean(m.name, scope.resources)))
        elif isinstance(m, ast.ResourceName):
            names.append(m.name)
    if _claim(st.name, st.span, scope, diags):
        scope.sets[st.name] = tuple(names)


def _potential(st: ast.PotentialDecl, scope, diags):
    for d in st.domains:
        if d not in scope.spaces:
            diags.append(error("vocabulary", f"potential {st.name} is declared over unknown space {d}",
                               st.span, did_you_mean(d, scope.spaces)))
            return
    if _claim(st.name, st.span, scope, diags):
        scope.potentials[st.name] = st.domains


def takes_sensors(decl: ast.SensorDecl, scope) -> bool:
    """Whether a sensor's parameters name spaces, i.e. it takes sensor transforms as arguments
    (``sensor sigma_tri(ImagePosition, ImagePosition) -> Position``, eq. 7.2)."""
    return all(k in scope.spaces and k not in scope.kinds for p in decl.params for k in p.kinds)


def _check_signature(st, spaces: list[ast.SpaceRef], scope, diags) -> bool:
    if isinstance(st, ast.SensorDecl) and takes_sensors(st, scope):
        if any(p.quantifier for p in st.params):
            diags.append(error("vocabulary", f"{st.name} takes sensor values: each parameter is one sensor, "
                               "without a quantifier", st.span))
            return False
        return _spaces_known(st, spaces, scope, diags)
    for p in st.params:
        for k in p.kinds:
            if k not in scope.kinds:
                hint = (f"{k} is a space: a sensor over sensors names only spaces ({st.name}(ImagePosition, "
                        "ImagePosition)), never resource kinds" if k in scope.spaces
                        else did_you_mean(k, scope.kinds))
                diags.append(error("vocabulary", f"{st.name} takes unknown resource kind '{k}'", st.span, hint))
                return False
    return _spaces_known(st, spaces, scope, diags)


def _spaces_known(st, spaces: list[ast.SpaceRef], scope, diags) -> bool:
    for s in spaces:
        if s.name not in scope.spaces:
            diags.append(error("vocabulary", f"{st.name} refers to unknown space {s.name}", st.span,
                               did_you_mean(s.name, scope.spaces)))
            return False
    return True


def _sensor(st: ast.SensorDecl, scope, diags):
    if _check_signature(st, [st.range], scope, diags):
        # Overloads by resource kind share one name (sigma_p(r1) and sigma_p(pan_tilt)).
        scope.sensors.setdefault(st.name, []).append(st)
        scope.where.setdefault(st.name, st.span)


def _effector(st: ast.EffectorDecl, scope, diags):
    if not _check_signature(st, [st.rows, st.output], scope, diags):
        return
    sensor_only = scope.sensor_only_kinds()
    for p in st.params:
        bad = sensor_only.intersection(p.kinds)
        if bad:
            diags.append(error("vocabulary", f"effector {st.name} accepts sensor-only kind {sorted(bad)[0]}",
                               st.span, "gravity is an uncontrolled resource: only sensor transforms take it"))
            return
    scope.effectors.setdefault(st.name, []).append(st)
    scope.where.setdefault(st.name, st.span)


def _def(st: ast.DefDecl, scope, diags):
    if _claim(st.name, st.span, scope, diags):
        scope.defs[st.name] = st


def _const(st: ast.ConstDecl, scope, diags):
    if st.name in BUILTIN_CONSTANTS:
        diags.append(error("duplicate", f"'{st.name}' is a built-in constant", st.span, "choose another name"))
        return
    if _claim(st.name, st.span, scope, diags):
        scope.consts[st.name] = st


def _class(st: ast.ClassDecl, scope, diags):
    if _claim(st.name, st.span, scope, diags):
        scope.classes[st.name] = st


def _objective(st: ast.ObjectiveDecl, scope, diags):
    if _claim(st.name, st.span, scope, diags):
        scope.objectives[st.name] = st


_DECLARE = {
    ast.KindDecl: _kind, ast.SpaceDecl: _space, ast.ResourceDecl: _resource,
    ast.ContactDecl: _contact, ast.SetDecl: _set, ast.PotentialDecl: _potential,
    ast.SensorDecl: _sensor, ast.EffectorDecl: _effector, ast.DefDecl: _def,
    ast.ConstDecl: _const, ast.ClassDecl: _class, ast.ObjectiveDecl: _objective,
}
