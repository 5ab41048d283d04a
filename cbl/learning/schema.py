"""The abstract schema S = <S', A', pi', T'> (eq. 6.1) that schema structured learning searches.

This is the data model a checked ``schema`` declaration of the language lowers into: the classes
in bit order (A'_R = R, eq. 6.16; bit i of a state is class i, eq. 6.21), the abstract policy
pi' from abstract state to class (eq. 6.2, 7.22), the absorbing states, the context read once the
first action has converged (section 7.2.3), and the instantiations of each class (g^{-1}, eq. 6.6).
T' is the one default of eq. 7.24 for every schema: an action sets its class's bit and keeps every
bit already converged, T'(s', a') = s' | bit(a'), which satisfies eq. 6.23 (a' in T'(s', a')).

Example:
    >>> lrg = AbstractSchema(name="S_lrg", classes=("track", "reach", "grasp"),
    ...     policy={"000": "track", "001": "reach", "011": "grasp"}, absorbing=("111",),
    ...     instantiations={"track": (Instantiation(key="pi_t"),),
    ...                     "reach": (Instantiation(key="pi_r"),), "grasp": (Instantiation(key="pi_g"),)})
    >>> lrg.bits(lrg.transition(0b001, "reach"))
    '011'
    >>> [lrg.bits(s) for s in lrg.chain()]
    ['000', '001', '011', '111']
"""

from __future__ import annotations

import math
from functools import cached_property

from pydantic import BaseModel, ConfigDict, model_validator

from cbl.learning.errors import SchemaError
from cbl.learning.instantiation import Instantiation
from cbl.learning.state import class_bit, parse_bit_string
from cbl.runtime.abstract_state import bit_string

SCHEMA_VERSION = 1


class ContextFeature(BaseModel):
    """One entry of the context c: a sensor transform read once the first action has converged.

    Attributes:
        name: the feature's name in records and plots (``centroid``, ``eccentricity``).
        sensor: the sensor transform as written in cbl (``sigma_cent3(cam_l, cam_r)``).
        size: how many numbers it yields (3 for a position).
        scale: a difference of ``scale`` (in ``unit``) counts as distance 1 in the Euclidean
            metric of section 7.2.3.
        unit: the unit of its numbers.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    sensor: str
    size: int = 1
    scale: float = 1.0
    unit: str = ""


class AbstractSchema(BaseModel):
    """An action schema over classes of controllers (eq. 6.1, 7.25, 7.26); validated on creation.

    Attributes:
        name: the schema's name (``S_lrg``).
        classes: the class names in bit order (eq. 6.21, 7.21: ``track`` is bit 0).
        policy: pi' (eq. 6.2): abstract state, printed as eq. 6.21 prints it, to class.
        absorbing: the absorbing abstract states (``00111`` for S_lrg).
        start: the state trials start in; every bit clear unless given.
        context: the context features, in the order their numbers appear in c.
        instantiations: per class, its templates (g^{-1} of eq. 6.6).
        graded: classes whose outcome is graded by their error at convergence (the grasp,
            section 7.2.3), each with the error e0 [the controller's error unit] at which the
            outcome is one half (:func:`cbl.learning.outcome.graded_outcome`).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    schema_version: int = SCHEMA_VERSION
    name: str
    classes: tuple[str, ...]
    policy: dict[str, str]
    absorbing: tuple[str, ...]
    start: str | None = None
    context: tuple[ContextFeature, ...] = ()
    instantiations: dict[str, tuple[Instantiation, ...]]
    graded: dict[str, float] = {}

    @model_validator(mode="after")
    def _check(self) -> "AbstractSchema":
        problems = _problems(self)
        if problems:
            raise SchemaError(problems)
        return self

    @property
    def width(self) -> int:
        """Bits in an abstract state: one per class."""
        return len(self.classes)

    def bits(self, state: int) -> str:
        """A state printed as eq. 6.21 prints it."""
        return bit_string(state, self.width)

    def state(self, text: str) -> int:
        """The state a bit string denotes."""
        return parse_bit_string(text, self.width)

    @property
    def start_state(self) -> int:
        """The state every trial starts in."""
        return self.state(self.start) if self.start else 0

    @cached_property
    def _absorbing_states(self) -> frozenset[int]:
        return frozenset(self.state(b) for b in self.absorbing)

    @cached_property
    def _policy_by_state(self) -> dict[int, str]:
        return {self.state(b): cls for b, cls in self.policy.items()}

    def is_absorbing(self, state: int) -> bool:
        """Whether ``state`` ends a trial (Table 6.2, step 10)."""
        return state in self._absorbing_states

    def abstract_action(self, state: int) -> str | None:
        """pi'(f(s)): the class the policy takes in ``state``, None where it has no entry."""
        return self._policy_by_state.get(state)

    def transition(self, state: int, cls: str) -> int:
        """T'(s', a') of eq. 7.24: set the class's bit and keep every bit already converged."""
        return state | class_bit(self.classes.index(cls))

    def chain(self) -> list[int]:
        """The states pi' and T' visit from the start to an absorbing state (or to where the policy
        has no entry), the start first."""
        return _walk(self)[0]

    def template(self, cls: str, key: str) -> Instantiation:
        """The instantiation of ``cls`` named ``key``."""
        for t in self.instantiations.get(cls, ()):
            if t.key == key:
                return t
        raise KeyError(f"class {cls} has no instantiation {key}")

    def class_state(self, cls: str) -> int:
        """The state in which the policy takes ``cls`` (the first on the chain)."""
        for s in self.chain():
            if self.abstract_action(s) == cls:
                return s
        raise KeyError(f"the policy of {self.name} never takes class {cls}")

    def unreachable_entries(self) -> list[str]:
        """Policy entries that pi' and T' never reach from the start: warnings, not errors."""
        seen = {self.bits(s) for s in self.chain()}
        return sorted(k for k in self.policy if k not in seen)

    @property
    def context_size(self) -> int:
        """How many numbers the context c has."""
        return sum(f.size for f in self.context)


def _walk(schema: AbstractSchema) -> tuple[list[int], list[str]]:
    """Follow pi' and T' from the start; returns the states and the problems on the way."""
    state, states, problems = schema.start_state, [], []
    while True:
        states.append(state)
        if schema.is_absorbing(state):
            return states, problems
        cls = schema.abstract_action(state)
        if cls is None:
            problems.append(f"state {schema.bits(state)} is reached from the start by pi' and T' but has "
                            "no policy entry and is not absorbing")
            return states, problems
        nxt = schema.transition(state, cls)
        if nxt == state:
            problems.append(f"the policy takes class {cls} in state {schema.bits(state)}, whose bit is "
                            "already set: T' leaves the state unchanged and the trial never ends")
            return states, problems
        state = nxt


def _problems(s: AbstractSchema) -> list[str]:
    """Every broken rule of a schema, in a fixed order (the rules ``cbl check`` will report)."""
    out: list[str] = []
    if not s.classes:
        return ["a schema needs at least one class"]
    dup = sorted({c for c in s.classes if s.classes.count(c) > 1})
    out += [f"class {c} is listed twice in the bit order" for c in dup]
    width = len(s.classes)

    def bad_state(text: str, what: str) -> bool:
        try:
            parse_bit_string(text, width)
            return False
        except ValueError:
            out.append(f"{what} {text!r} is not a state of {width} bits (one per class, the last class first)")
            return True

    for key, cls in s.policy.items():
        bad_state(key, "policy state")
        if cls not in s.classes:
            out.append(f"the policy takes {cls!r} in state {key}, which is not a class of the schema")
    if not s.absorbing:
        out.append("a schema needs at least one absorbing state")
    for a in s.absorbing:
        bad_state(a, "absorbing state")
        if a in s.policy:
            out.append(f"absorbing state {a} has a policy entry")
    if s.start is not None:
        bad_state(s.start, "start state")
    for cls in s.instantiations:
        if cls not in s.classes:
            out.append(f"instantiations are listed under {cls!r}, which is not a class of the schema")
    for cls in sorted(set(s.policy.values()) & set(s.classes)):
        if not s.instantiations.get(cls):
            out.append(f"the policy uses class {cls}, which has no instantiation")
    keys = [t.key for ts in s.instantiations.values() for t in ts]
    out += [f"instantiation key {k} is used twice" for k in sorted({k for k in keys if keys.count(k) > 1})]
    for cls, e0 in s.graded.items():
        if cls not in s.classes:
            out.append(f"graded class {cls!r} is not a class of the schema")
        if not (math.isfinite(e0) and e0 > 0):
            out.append(f"graded class {cls}: e0 must be finite and positive, not {e0}")
    for f in s.context:
        if f.size < 1 or not (math.isfinite(f.scale) and f.scale > 0):
            out.append(f"context feature {f.name}: size must be at least 1 and scale finite and positive")
    if not out:
        out += _walk(s)[1]
    return out
