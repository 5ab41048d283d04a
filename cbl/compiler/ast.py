"""The syntax tree of a .cbl file: frozen dataclasses, every node with its source span.

Controllers and references share one expression type (``Expr``), because a reference may be
a controller (eq. 3.29) and the checker, not the grammar, decides which is which.

Equality ignores spans, so ``parse(format(x)) == x`` compares structure only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


@dataclass(frozen=True)
class Span:
    """A region of source text. Lines and columns are 1-based; ``end_column`` is exclusive."""

    file: str
    line: int
    column: int
    end_line: int
    end_column: int
    start: int = 0
    end: int = 0

    @staticmethod
    def none(file: str = "<none>") -> "Span":
        return Span(file, 0, 0, 0, 0)


def _span() -> Span:
    return field(default_factory=Span.none, compare=False, repr=False)


# ---- resources ------------------------------------------------------------------------------


@dataclass(frozen=True)
class ResourceName:
    """A resource named directly (``r1``, ``grav``) or a resource-list parameter (``T``)."""

    name: str
    span: Span = _span()


@dataclass(frozen=True)
class VirtualContact:
    """An inline virtual contact ``{r2, r3}`` (eq. 4.32); ``{T}`` groups a list parameter."""

    members: tuple["ResourceArg", ...]
    span: Span = _span()


ResourceArg = Union[ResourceName, VirtualContact]


# ---- expressions ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Number:
    """A numeric literal; ``integer`` remembers it was written without a point (for ``cbl fmt``)."""

    value: float
    span: Span = _span()
    integer: bool = field(default=False, compare=False)


@dataclass(frozen=True)
class Vector:
    """``[a, b, c]``: a constant vector (or a vector of scalar expressions)."""

    items: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class RefSet:
    """``{a, b}`` in reference position: a set of references, nearest member wins (eq. 3.5)."""

    members: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class Name:
    """A named constant or a reference parameter of a definition."""

    name: str
    span: Span = _span()


@dataclass(frozen=True)
class Func:
    """A built-in function on references: ``unit``, ``norm``, ``line``, ``plane``, ``cone``."""

    name: str
    args: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class Neg:
    operand: "Expr"
    span: Span = _span()


@dataclass(frozen=True)
class BinOp:
    """Arithmetic on typed values: ``+ - * /``."""

    op: str
    left: "Expr"
    right: "Expr"
    span: Span = _span()


@dataclass(frozen=True)
class PlusMinus:
    """``c +- d``: the two-member reference set {c + d, c - d} (Appendix A, sigma_maj3)."""

    center: "Expr"
    offset: "Expr"
    span: Span = _span()


@dataclass(frozen=True)
class Transform:
    """A sensor (``sigma_*``) or effector (``tau_*``) transform applied to resources."""

    name: str
    resources: tuple[ResourceArg, ...]
    span: Span = _span()

    @property
    def is_sensor(self) -> bool:
        return self.name.startswith("sigma_")


@dataclass(frozen=True)
class Primitive:
    """``phi|tau(G)^sigma(G)(refs)`` (eq. 3.6); without an effector it is an objective.

    ``references`` holds one item per resource when a reference is given for several
    resources (``([..], [..])``); it is empty for a zero reference (eq. 3.7).
    """

    potential: str
    effector: Transform | None
    sensor: Transform | None
    references: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class ResourceGroup:
    """The resource list on the bar or hat of a defined-controller call: ``(r1, r23)`` or ``T``."""

    items: tuple[ResourceArg, ...]
    parenthesized: bool = True
    span: Span = _span()


@dataclass(frozen=True)
class Call:
    """A defined controller ``pi_x|bar^hat(refs)``; a missing hat equals the bar."""

    name: str
    bar: ResourceGroup | None
    hat: ResourceGroup | None
    references: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class SubjectTo:
    """``pi_k <| ... <| pi_1``: terms as written, highest priority last (eq. 3.32)."""

    terms: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True)
class Conj:
    """``o1 & o2``: a conjunction of objectives (Table 5.6)."""

    terms: tuple["Expr", ...]
    span: Span = _span()


Expr = Union[Number, Vector, RefSet, Name, Func, Neg, BinOp, PlusMinus, Transform, Primitive,
             Call, SubjectTo, Conj]


# ---- statements -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Use:
    name: str
    span: Span = _span()


@dataclass(frozen=True)
class SceneDecl:
    path: str
    span: Span = _span()


@dataclass(frozen=True)
class ConstDecl:
    name: str
    value: Expr
    span: Span = _span()


@dataclass(frozen=True)
class ContactDecl:
    """``contact r123 = {r1, r2, r3}``: a named virtual contact."""

    name: str
    members: tuple[ResourceArg, ...]
    span: Span = _span()


@dataclass(frozen=True)
class DefDecl:
    """``def pi_s|T(x) = body``: resource-list parameters on bar and hat, reference parameters."""

    name: str
    bar: str | None
    hat: str | None
    params: tuple[str, ...]
    body: Expr
    span: Span = _span()


@dataclass(frozen=True)
class ClassDecl:
    """``class reach = PATTERN``; the pattern text is parsed by ``cbl.compiler.patterns``."""

    name: str
    pattern: str
    pattern_span: Span = _span()
    span: Span = _span()


@dataclass(frozen=True)
class ObjectiveDecl:
    name: str
    objective: Expr
    span: Span = _span()


@dataclass(frozen=True)
class RunStep:
    """``run CONTROLLER [until converged | until OBJECTIVE] [while OBJECTIVE] [timeout SECONDS |
    for SECONDS]``.

    ``holding`` (``while``) must keep a low error at every cycle of the step, or the step fails;
    ``duration_s`` (``for``) runs the step for exactly that long, without ending it on
    convergence (a hold, a squeeze)."""

    controller: Expr
    until: Expr | None
    timeout_s: float | None
    span: Span = _span()
    holding: Expr | None = None
    duration_s: float | None = None


# Vocabulary declarations


@dataclass(frozen=True)
class KindDecl:
    name: str
    flags: tuple[str, ...]
    span: Span = _span()


@dataclass(frozen=True)
class SpaceDecl:
    """``space Position(3)``, ``space Joint(joints) actuator``, ``space Displacement(3) tangent Position``."""

    name: str
    dim: int | str
    actuator: bool
    tangent_of: str | None
    span: Span = _span()


@dataclass(frozen=True)
class ResourceDecl:
    """``resource contact r1 r2 r3`` or ``resource joints right_arm(7)``."""

    kind: str
    names: tuple[str, ...]
    dims: tuple[int | None, ...]
    span: Span = _span()


@dataclass(frozen=True)
class SetDecl:
    """``set A = {l1, ..., right}``: a resource class for patterns (``A*``)."""

    name: str
    members: tuple[ResourceArg, ...]
    span: Span = _span()


@dataclass(frozen=True)
class PotentialDecl:
    name: str
    domains: tuple[str, ...]
    span: Span = _span()


@dataclass(frozen=True)
class SigParam:
    """One parameter of a transform signature: accepted resource kinds and a quantifier."""

    kinds: tuple[str, ...]
    quantifier: str  # "" (exactly one), "?", "+", "*"


@dataclass(frozen=True)
class SpaceRef:
    name: str
    each: bool


@dataclass(frozen=True)
class SensorDecl:
    name: str
    params: tuple[SigParam, ...]
    range: SpaceRef
    span: Span = _span()


@dataclass(frozen=True)
class EffectorDecl:
    name: str
    params: tuple[SigParam, ...]
    rows: SpaceRef
    output: SpaceRef
    span: Span = _span()


Statement = Union[Use, SceneDecl, ConstDecl, ContactDecl, DefDecl, ClassDecl, ObjectiveDecl,
                  RunStep, KindDecl, SpaceDecl, ResourceDecl, SetDecl, PotentialDecl, SensorDecl,
                  EffectorDecl]


@dataclass(frozen=True)
class Module:
    """One parsed file."""

    path: str
    statements: tuple[Statement, ...]
    source: str = field(default="", compare=False, repr=False)
