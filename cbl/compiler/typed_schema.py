"""A checked action schema (eq. 6.1): what ``cbl check`` makes of a ``schema`` declaration.

The compiler stops here. ``cbl.learning.from_cbl`` lowers a ``TypedSchema`` into the learner's
``AbstractSchema``; the compiler never imports the learning layer.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cbl.compiler import ast


@dataclass(frozen=True)
class TypedRange:
    """A real parameter of an instantiation and its closed range [low, high], evaluated."""

    name: str
    low: float
    high: float

    @property
    def representative(self) -> float:
        """The value the class membership test (eq. 6.17) binds the parameter to: the middle."""
        return 0.5 * (self.low + self.high)


@dataclass(frozen=True)
class TypedInstantiation:
    """One template of g^{-1}(R) (eq. 6.6).

    Attributes:
        key: its name: the label written before ``:``, else the canonical text of its steps.
        steps: each step as canonical ``run`` text without the keyword, parameters unbound
            (``pi_rmaj3|(r1, r2, r3)(theta) <| ... until converged timeout 10``); more than one is
            a macro action counted as one action (section 5.5.3).
        parameters: its real parameters in the order written.
        source: the entry it was checked from.
    """

    key: str
    steps: tuple[str, ...]
    parameters: tuple[TypedRange, ...]
    source: ast.SchemaInstance = field(compare=False, repr=False)


@dataclass(frozen=True)
class TypedContextFeature:
    """One feature of the context c: a sensor transform of declared resources (section 7.2.3).

    Attributes:
        name: the feature's name.
        sensor: its canonical cbl text (``sigma_cent3(cam_l, cam_r)``).
        size: how many numbers the sensor yields.
        kind: the space it yields (``Position``).
        scale: the distance that counts as 1 in the k-NN metric, None where not written.
    """

    name: str
    sensor: str
    size: int
    kind: str
    scale: float | None


@dataclass(frozen=True)
class TypedSchema:
    """A schema every rule of ``cbl.compiler.schema_check`` accepted.

    Attributes:
        name: the schema's name (``S_lrg``).
        classes: the class names in bit order (bit i is class i, eq. 6.21).
        patterns: the class patterns' text by class name (regular expressions over Xi, eq. 6.15).
        policy: pi' from bit string (the last class first) to class.
        absorbing: the absorbing states.
        start: the start state as written, None when not written (every bit clear).
        context: the context features in the order of c.
        instantiations: per class, its templates in source order.
        graded: classes whose outcome is graded by error, with e0.
        chain: the states pi' and T' visit from the start (bit strings), the start first.
    """

    name: str
    classes: tuple[str, ...]
    patterns: dict[str, str]
    policy: dict[str, str]
    absorbing: tuple[str, ...]
    start: str | None
    context: tuple[TypedContextFeature, ...]
    instantiations: dict[str, tuple[TypedInstantiation, ...]]
    graded: dict[str, float]
    chain: tuple[str, ...]
    source: ast.SchemaDecl = field(compare=False, repr=False)
