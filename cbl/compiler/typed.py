"""The checked tree: fully expanded controllers with their resources resolved and every value
typed. This is what the runtime compiles from (eq. 3.5, 3.29, 3.30).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cbl.compiler.ast import Span
from cbl.compiler.names import Resource
from cbl.compiler.types import ValueType


@dataclass(frozen=True)
class TypedTransform:
    """A sensor or effector transform bound to resolved resources.

    ``type`` is the sensor's range or the effector's row space; ``output`` the effector's
    output (column) space, None for sensors. A sensor over sensors (``inputs``) has the
    resources of its inputs, in order.
    """

    name: str
    resources: tuple[Resource, ...]
    type: ValueType
    output: ValueType | None = None
    span: Span = field(default_factory=Span.none, compare=False)
    inputs: tuple["TypedTransform", ...] = ()  # the argument sensors of sigma_tri(...) (eq. 7.2)

    @property
    def text(self) -> str:
        """``sigma_p(r1, r23)``; ``sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))``."""
        if self.inputs:
            return f"{self.name}({', '.join(x.text for x in self.inputs)})"
        return f"{self.name}({', '.join(r.name for r in self.resources)})"


@dataclass(frozen=True)
class TypedRef:
    """A typed reference value.

    ``op`` is one of: const (``value`` holds the numbers), sensor (``transform``), controller
    (``controller``), name (a constant, ``value`` holds it), neg, +, -, *, /, stack (one item
    per resource), pm (two-member set, eq. 7.8), set, unit, norm, line, plane, cone.
    """

    op: str
    type: ValueType
    args: tuple["TypedRef", ...] = ()
    value: tuple[float, ...] | None = None
    transform: TypedTransform | None = None
    controller: "TypedController | None" = None
    span: Span = field(default_factory=Span.none, compare=False)
    # For a value in a point space (one with a tangent space: Position, ImagePosition,
    # Orientation), the sum of the weights of the points combined into it: 1 for a point,
    # 2 for p + q, None when a weight is not a constant. Only a weight of 1 is a point.
    weight: float | None = field(default=1.0, compare=False)


@dataclass(frozen=True)
class TypedPrimitive:
    """``phi|tau^sigma(ref)``; without an effector it is an objective (section 3.4.2)."""

    potential: str
    sensor: TypedTransform
    effector: TypedTransform | None
    reference: TypedRef | None
    domain: ValueType
    span: Span = field(default_factory=Span.none, compare=False)

    @property
    def output(self) -> ValueType | None:
        return self.effector.output if self.effector else None


@dataclass(frozen=True)
class TypedSubjectTo:
    """Terms as written: highest priority last (eq. 3.32)."""

    terms: tuple["TypedController", ...]
    output: ValueType
    span: Span = field(default_factory=Span.none, compare=False)


@dataclass(frozen=True)
class TypedCall:
    """A defined controller and its checked body."""

    name: str
    body: "TypedController"
    span: Span = field(default_factory=Span.none, compare=False)

    @property
    def output(self) -> ValueType | None:
        return self.body.output


@dataclass(frozen=True)
class TypedConj:
    """A conjunction of objectives (``&``)."""

    terms: tuple["TypedController", ...]
    span: Span = field(default_factory=Span.none, compare=False)

    @property
    def output(self) -> None:
        return None


TypedController = TypedPrimitive | TypedSubjectTo | TypedCall | TypedConj


def is_executable(controller, spaces) -> bool:
    """True when the controller's output is an actuator space, so it can run on its own."""
    out = controller.output
    return out is not None and spaces[out.kind].actuator


def objectives(controller) -> list[TypedPrimitive]:
    """Every (potential, sensor) pair in a controller, in order, including nested references
    (the set M of section 3.4.2 a controller contributes)."""
    found: list[TypedPrimitive] = []

    def walk(node):
        if isinstance(node, TypedPrimitive):
            found.append(node)
            if node.reference is not None:
                walk_ref(node.reference)
        elif isinstance(node, (TypedSubjectTo, TypedConj)):
            for t in node.terms:
                walk(t)
        elif isinstance(node, TypedCall):
            walk(node.body)

    def walk_ref(ref: TypedRef):
        if ref.controller is not None:
            walk(ref.controller)
        for a in ref.args:
            walk_ref(a)

    walk(controller)
    return found
