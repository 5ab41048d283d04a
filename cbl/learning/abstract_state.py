"""f(s) of eq. 6.22 for a checked schema: the abstract state from a run's objective convergence.

A class R_k of a schema is converged, p'(R_k) of eq. 6.18, when every (potential, sensor)
pair of one of its members is converged with low error. The members f looks at are the class's
instantiations (g^-1(R_k), eq. 6.6), each through the objectives of its last step
(``TypedInstantiation.objectives``: every primitive of the step without its effector, as
canonical cbl text, e.g. ``phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))``). The classes' patterns
name resources with sets (``A*``) and references with ``_``, so the pattern alone does not say
which objective's convergence counts; the instantiations do. The reference is part of each
objective because convergence is convergence to a reference: the grasp force controller's
``phi_f^sigma_f(T)(sigma_c(T))`` and the sliding grasp's ``phi_f^sigma_f(T)(kappa_f *
sigma_n(T))`` share their pair but not their objective.

Pure functions: the runtime evaluates these objectives every control cycle (through the same
state machinery as a program's objectives, with the action's parameters bound) and calls
:meth:`StateFunction.__call__` with the ones that hold. This module runs nothing.

Example:
    >>> from cbl.compiler.api import check_file
    >>> f = StateFunction(check_file("schemas/localize_reach_grasp.cbl").schemas["S_lrg"])
    >>> f.bits(f({"phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))"}))
    '001'
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

from cbl.compiler.typed_schema import TypedSchema
from cbl.learning.state import from_bits
from cbl.runtime.abstract_state import bit_string


class StateFunction:
    """f_R of eq. 6.22 over one checked schema's classes (bit order as the schema lists them).

    Attributes:
        classes: the class names in bit order.
        members: per class, one set of objectives per instantiation, in the schema's order.
    """

    def __init__(self, schema: TypedSchema):
        self.classes = schema.classes
        self.members: dict[str, tuple[frozenset[str], ...]] = {
            cls: tuple(t.objectives for t in schema.instantiations.get(cls, ())) for cls in schema.classes}

    def objectives(self) -> frozenset[str]:
        """Every objective f reads: what the runtime must evaluate each cycle."""
        return frozenset(o for ms in self.members.values() for m in ms for o in m)

    def class_converged(self, cls: str, converged: Collection[str]) -> bool:
        """p'(R_k) of eq. 6.18: every objective of some instantiation of ``cls`` converged. A class
        without instantiations is never converged."""
        held = set(converged)
        return any(m and m <= held for m in self.members[cls])

    def __call__(self, converged: Collection[str]) -> int:
        """f(s) as the bit vector of eq. 6.21: bit i set when class i is converged."""
        held = set(converged)
        return from_bits(self.class_converged(cls, held) for cls in self.classes)

    def bits(self, state: int) -> str:
        """A state printed as eq. 6.21 prints it (the last class first)."""
        return bit_string(state, len(self.classes))


def converged_objectives(bits: Mapping[str, bool]) -> frozenset[str]:
    """The objectives whose convergence bit is set, from a run's per-objective bits of one cycle."""
    return frozenset(o for o, on in bits.items() if on)


def action_succeeded(expected: int, after: int) -> bool:
    """eq. 6.9 with the default T' (eq. 7.24): the action succeeded when the state after it is
    the state T' wants: its class's bit set, every earlier bit still converged, no other bit."""
    return after == expected
