"""The abstract state f(s) of a schema (eq. 6.18-6.22), computed every control cycle of a run.

The underlying state s is the set of (potential, sensor) pairs converged with low error (eq.
3.38): the program's tracked objectives that hold (:mod:`cbl.runtime.convergence`). A class R_k
of the schema is converged, p'(R_k) = 1 (eq. 6.18), when every objective of a controller of
L(R_k) holds. The controllers f looks at are the ones the program runs: each step's controller is
in at most one of the schema's classes (the classes are disjoint, eq. 6.15; membership is the
compiler's pattern test, eq. 6.17), and its objectives are the step's primitives, which the
runtime tracks every cycle, running or not. A class none of whose members the program runs is
never converged. f(s) is the bit vector of eq. 6.21 over the classes in bit order: the class
listed first is the rightmost bit.

Each cycle costs one ``holds`` read per objective of the classes' members (tracks resolved once
per run); the state is recorded only when it changes.

Example:
    >>> bit_string(0b011, 3)
    '011'
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

from cbl.compiler.patterns import class_of
from cbl.compiler.typed_schema import TypedSchema


class SchemaOfRun(NamedTuple):
    """A checked schema and the class patterns of the file that declared it."""

    schema: TypedSchema
    patterns: Mapping[str, object]


class StateChange(NamedTuple):
    """f(s) took the value ``bits`` at simulated time ``time_s`` [s], during step ``step`` (from 1)."""

    time_s: float
    step: int
    bits: str


def bit_string(state: int, width: int) -> str:
    """The thesis's printing of a state (eq. 6.21): the last class's bit first.

    Example:
        >>> bit_string(0b011, 5)
        '00011'
    """
    if state < 0 or state >> width:
        raise ValueError(f"state {state} does not fit in {width} bits")
    return format(state, f"0{width}b")


class AbstractState:
    """f(s) over one schema's classes for the steps of one program.

    Args:
        source: the schema and its file's class patterns.
        steps: per step of the program, its expanded controller and the idents of its primitives'
            objectives (the tracks the runtime keeps for them).
    """

    def __init__(self, source: SchemaOfRun, steps: Sequence[tuple[object, Sequence[str]]]):
        schema = source.schema
        self.name, self.classes = schema.name, schema.classes
        patterns = {c: source.patterns[c] for c in schema.classes if c in source.patterns}
        self.step_classes: list[str | None] = []
        self.members: list[list[tuple[str, ...]]] = [[] for _ in schema.classes]
        for expanded, idents in steps:
            found = class_of(expanded, patterns) if expanded is not None else []
            cls = found[0] if found else None
            self.step_classes.append(cls)
            if cls is not None and tuple(idents) not in self.members[schema.classes.index(cls)]:
                self.members[schema.classes.index(cls)].append(tuple(idents))
        self.state = 0
        self.changes: list[StateChange] = []
        self._tracks: list[list[tuple]] = []

    def bind(self, tracks: Mapping[str, object]) -> None:
        """A new run: resolve the members' objectives to the run's tracks (ident -> Track)."""
        self._tracks = [[tuple(tracks[i] for i in m) for m in ms] for ms in self.members]
        self.state, self.changes = 0, []

    def update(self, time_s: float, step: int) -> int:
        """f(s) now (eq. 6.22): bit k set when every objective of some member of class k holds."""
        state = 0
        for k, members in enumerate(self._tracks):
            for m in members:
                if all(t.holds for t in m):
                    state |= 1 << k
                    break
        if state != self.state or not self.changes:
            self.state = state
            self.changes.append(StateChange(round(time_s, 6), step, self.bits(state)))
        return state

    def bits(self, state: int | None = None) -> str:
        """``state`` (default: the current one) as eq. 6.21 prints it."""
        return bit_string(self.state if state is None else state, len(self.classes))
