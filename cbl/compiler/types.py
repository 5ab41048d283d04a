"""Feature-carrying types (end of section 3.4.1): the kind of space and its dimension.

A value's type is a ``ValueType``: the space kind (Position, ImagePosition, Force, Surface, ...,
or ``Generic`` for numeric constants, which agree with any kind of the same shape), how many
items it has (one per resource for per-resource transforms, eq. 3.10), how many numbers per
item, and the resources it is about. Spaces are declared in vocabulary files, not here.
"""

from __future__ import annotations

from dataclasses import dataclass

GENERIC = "Generic"
DIRECTION = "Direction"
SCALAR = "Scalar"


@dataclass(frozen=True)
class Space:
    """A declared space kind: ``space Displacement(3) tangent Position``.

    Attributes:
        dim: numbers per item, or None when the dimension comes from the resources
            (joint groups: ``space Posture(joints)``).
        actuator: the space is the robot's configuration space; a controller whose output is
            an actuator space can run on its own.
        tangent_of: a controller that outputs this space can be the reference of a potential
            over ``tangent_of`` (a displacement of positions, eq. 3.29 and 4.31).
    """

    name: str
    dim: int | None
    actuator: bool = False
    tangent_of: str | None = None


@dataclass(frozen=True)
class ValueType:
    """The type of a sensor range, effector row or output space, or a reference value.

    Attributes:
        kind: space name, or ``Generic`` for constants (matched by shape only).
        count: number of items; None for sets that fit any number of resources (line, plane).
        dim: numbers per item; None for actuator spaces (the whole configuration space).
        resources: the resources the value is about, in canonical spelling, when known.
        is_set: a set of references; the controller servos to the nearest member (eq. 3.5).
    """

    kind: str
    count: int | None
    dim: int | None
    resources: tuple[str, ...] | None = None
    is_set: bool = False

    def describe(self) -> str:
        """``Position[2]``, ``Force[1]``, ``3 numbers``, ``set of Position``."""
        if self.kind == GENERIC:
            if self.count in (None, 1):
                base = f"{self.dim} number{'s' if self.dim != 1 else ''}"
            else:
                base = f"{self.count} x {self.dim} numbers"
        elif self.count is None or self.dim is None:
            base = self.kind
        else:
            base = f"{self.kind}[{self.count}]"
        return f"a set of {base}" if self.is_set else base

    def element(self) -> "ValueType":
        return ValueType(self.kind, self.count, self.dim, self.resources, False)

    def as_set(self) -> "ValueType":
        return ValueType(self.kind, self.count, self.dim, self.resources, True)

    @property
    def is_scalar(self) -> bool:
        return self.count in (1, None) and self.dim == 1 and not self.is_set

    @property
    def size(self) -> int | None:
        if self.count is None or self.dim is None:
            return None
        return self.count * self.dim


def scalar() -> ValueType:
    return ValueType(GENERIC, 1, 1)


def kinds_agree(value_kind: str, wanted_kinds: tuple[str, ...]) -> bool:
    return value_kind == GENERIC or value_kind in wanted_kinds


def shapes_agree(value: ValueType, wanted: ValueType) -> bool:
    """Counts and dimensions agree; a count of None (line, plane sets) fits any count."""
    if value.count is not None and wanted.count is not None and value.count != wanted.count:
        return False
    if value.dim is not None and wanted.dim is not None and value.dim != wanted.dim:
        return False
    return True
