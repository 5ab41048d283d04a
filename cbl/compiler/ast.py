"""The syntax tree of a .cbl file: frozen dataclasses, every node with its source span.

Controllers and references share one expression type (``Expr``), because a reference may be
a controller (eq. 3.29) and the checker, not the grammar, decides which is which.

Equality ignores spans, so ``parse(format(x)) == x`` compares structure only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
class ResourceName:
    """A resource named directly (``r1``, ``grav``) or a resource-list parameter (``T``)."""

    name: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class VirtualContact:
    """An inline virtual contact ``{r2, r3}`` (eq. 4.32); ``{T}`` groups a list parameter."""

    members: tuple["ResourceArg", ...]
    span: Span = _span()


ResourceArg = Union[ResourceName, VirtualContact]


# ---- expressions ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Number:
    """A numeric literal; ``integer`` remembers it was written without a point (for ``cbl fmt``)."""

    value: float
    span: Span = _span()
    integer: bool = field(default=False, compare=False)


@dataclass(frozen=True, slots=True)
class Vector:
    """``[a, b, c]``: a constant vector (or a vector of scalar expressions)."""

    items: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class RefSet:
    """``{a, b}`` in reference position: a set of references, nearest member wins (eq. 3.5)."""

    members: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Name:
    """A named constant or a reference parameter of a definition."""

    name: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Func:
    """A built-in function on references: ``unit``, ``norm``, ``line``, ``plane``, ``cone``."""

    name: str
    args: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Neg:
    operand: "Expr"
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class BinOp:
    """Arithmetic on typed values: ``+ - * /``."""

    op: str
    left: "Expr"
    right: "Expr"
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class PlusMinus:
    """``c +- d``: the two-member reference set {c + d, c - d} (Appendix A, sigma_maj3)."""

    center: "Expr"
    offset: "Expr"
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Transform:
    """A sensor (``sigma_*``) or effector (``tau_*``) transform applied to resources, or a sensor
    transform applied to the values of other sensor transforms (``inputs``, eq. 7.2:
    ``sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))``; its ``resources`` are then empty)."""

    name: str
    resources: tuple[ResourceArg, ...]
    span: Span = _span()
    inputs: tuple["Transform", ...] = ()

    @property
    def is_sensor(self) -> bool:
        return self.name.startswith("sigma_")


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
class ResourceGroup:
    """The resource list on the bar or hat of a defined-controller call: ``(r1, r23)`` or ``T``."""

    items: tuple[ResourceArg, ...]
    parenthesized: bool = True
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Call:
    """A defined controller ``pi_x|bar^hat(refs)``; a missing hat equals the bar."""

    name: str
    bar: ResourceGroup | None
    hat: ResourceGroup | None
    references: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SubjectTo:
    """``pi_k <| ... <| pi_1``: terms as written, highest priority last (eq. 3.32)."""

    terms: tuple["Expr", ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class Conj:
    """``o1 & o2``: a conjunction of objectives (Table 5.6)."""

    terms: tuple["Expr", ...]
    span: Span = _span()


Expr = Union[Number, Vector, RefSet, Name, Func, Neg, BinOp, PlusMinus, Transform, Primitive,
             Call, SubjectTo, Conj]


# ---- statements -----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Use:
    name: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class UseFile:
    """``use "path.cbl"``: the declarations of another file, relative to this file's folder."""

    path: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SceneDecl:
    path: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ConstDecl:
    name: str
    value: Expr
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ContactDecl:
    """``contact r123 = {r1, r2, r3}``: a named virtual contact."""

    name: str
    members: tuple[ResourceArg, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class DefDecl:
    """``def pi_s|T(x) = body``: resource-list parameters on bar and hat, reference parameters."""

    name: str
    bar: str | None
    hat: str | None
    params: tuple[str, ...]
    body: Expr
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ClassDecl:
    """``class reach = PATTERN``; the pattern text is parsed by ``cbl.compiler.patterns``."""

    name: str
    pattern: str
    pattern_span: Span = _span()
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ObjectiveDecl:
    name: str
    objective: Expr
    span: Span = _span()


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
class KindDecl:
    name: str
    flags: tuple[str, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SpaceDecl:
    """``space Position(3)``, ``space Joint(joints) actuator``, ``space Displacement(3) tangent Position``."""

    name: str
    dim: int | str
    actuator: bool
    tangent_of: str | None
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ResourceDecl:
    """``resource contact r1 r2 r3`` or ``resource joints right_arm(7)``."""

    kind: str
    names: tuple[str, ...]
    dims: tuple[int | None, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SetDecl:
    """``set A = {l1, ..., right}``: a resource class for patterns (``A*``)."""

    name: str
    members: tuple[ResourceArg, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class PotentialDecl:
    name: str
    domains: tuple[str, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SigParam:
    """One parameter of a transform signature: accepted resource kinds and a quantifier."""

    kinds: tuple[str, ...]
    quantifier: str  # "" (exactly one), "?", "+", "*"


@dataclass(frozen=True, slots=True)
class SpaceRef:
    name: str
    each: bool


@dataclass(frozen=True, slots=True)
class SensorDecl:
    name: str
    params: tuple[SigParam, ...]
    range: SpaceRef
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class EffectorDecl:
    name: str
    params: tuple[SigParam, ...]
    rows: SpaceRef
    output: SpaceRef
    span: Span = _span()


# ---- action schemas (eq. 6.1, 6.15-6.23, 7.19-7.26) -------------------------------------------


@dataclass(frozen=True, slots=True)
class SchemaName:
    """A class named inside a schema (``reach``), with where it was written."""

    name: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class BitState:
    """An abstract state written as eq. 6.21 prints it (``011``: the last class first)."""

    bits: str
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaClasses:
    """``classes track, reach, grasp``: the classes R of the schema in bit order (eq. 6.21, 7.21)."""

    names: tuple[SchemaName, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class PolicyRule:
    """``001 -> reach``: one entry pi'(s') = R of the abstract policy (eq. 6.2, 7.22)."""

    state: BitState
    cls: SchemaName
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaPolicy:
    """``policy 000 -> track, 001 -> reach``: the abstract policy pi'."""

    rules: tuple[PolicyRule, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaAbsorbing:
    """``absorbing 111``: the states that end a trial (Table 6.2, step 10)."""

    states: tuple[BitState, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaStart:
    """``start 000``: the state a trial starts in (every bit clear when not written)."""

    state: BitState
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ContextFeatureDecl:
    """``centroid = sigma_cent3(cam_l, cam_r) scale 0.05``: one feature of the context c, a
    sensor transform read once the first action has converged (section 7.2.3)."""

    name: str
    sensor: "Expr"
    scale: float | None
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaContext:
    """``context f1 = ..., f2 = ...``: the context features in the order of c."""

    features: tuple[ContextFeatureDecl, ...]
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaGraded:
    """``graded grasp 0.002``: the class's outcome is graded by its error e at convergence,
    1 / (1 + e / e0) (section 7.2.3)."""

    cls: SchemaName
    e0: float
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class ParamRangeDecl:
    """``theta in [0, pi / 2]``: a real parameter of an instantiation and its closed range."""

    name: str
    low: "Expr"
    high: "Expr"
    span: Span = _span()


@dataclass(frozen=True, slots=True)
class SchemaInstance:
    """``reach <- [label:] step then step ... [with p in [lo, hi], ...]``: one member template of
    g^{-1}(reach) (eq. 6.6). Several steps make a macro action counted as one action (section
    5.5.3); each step is a ``run`` step without the keyword."""

    cls: SchemaName
    label: str | None
    steps: tuple[RunStep, ...]
    params: tuple[ParamRangeDecl, ...]
    span: Span = _span()


SchemaEntry = Union[SchemaClasses, SchemaPolicy, SchemaAbsorbing, SchemaStart, SchemaContext, SchemaGraded,
                    SchemaInstance]


@dataclass(frozen=True, slots=True)
class SchemaDecl:
    """``schema NAME { entries }``: an action schema S = <S', A', pi', T'> (eq. 6.1). T' is not
    written: it is the default of eq. 7.24 for every schema. Entries keep their source order."""

    name: str
    entries: tuple[SchemaEntry, ...]
    span: Span = _span()
    name_span: Span = _span()

    def of(self, kind: type) -> tuple:
        """The entries of one kind, in source order."""
        return tuple(e for e in self.entries if isinstance(e, kind))


Statement = Union[Use, UseFile, SceneDecl, ConstDecl, ContactDecl, DefDecl, ClassDecl, ObjectiveDecl,
                  RunStep, KindDecl, SpaceDecl, ResourceDecl, SetDecl, PotentialDecl, SensorDecl,
                  EffectorDecl, SchemaDecl]


@dataclass(frozen=True, slots=True)
class Module:
    """One parsed file."""

    path: str
    statements: tuple[Statement, ...]
    source: str = field(default="", compare=False, repr=False)
