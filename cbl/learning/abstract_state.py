"""f(s) of eq. 6.22 for a checked schema: the abstract state from the converged pairs of a run.

The runtime knows, every control cycle, which (potential, sensor transform) pairs are converged
with low error (the control basis state, section 3.4.2). A class R_k of a schema is converged,
p'(R_k) of eq. 6.18, when every pair of one of its members is converged. The members f looks at
are the class's instantiations (g^-1(R_k), eq. 6.6), each through its last step's pairs
(``TypedInstantiation.pairs``): the classes' patterns name resources with sets (``A*``), so the
pattern alone does not say which sensor's convergence counts; the instantiations do. A pair is
(potential, canonical sensor text): ``("phi_p", "sigma_p(pan_tilt)")``.

Pure functions: the runtime calls :meth:`StateFunction.__call__` each cycle with the pairs it
finds converged. This module does not run anything.

Example:
    >>> from cbl.compiler.api import check_file
    >>> f = StateFunction(check_file("schemas/localize_reach_grasp.cbl").schemas["S_lrg"])
    >>> f.bits(f({("phi_p", "sigma_p(pan_tilt)")}))
    '001'
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

from cbl.compiler.typed_schema import TypedSchema
from cbl.learning.state import ClassSignature, bit_string, class_converged, from_bits

Pair = tuple[str, str]


class StateFunction:
    """f_R of eq. 6.22 over one checked schema's classes (bit order as the schema lists them).

    Attributes:
        classes: the class names in bit order.
        members: per class, one signature (the pairs that must be converged) per instantiation.
    """

    def __init__(self, schema: TypedSchema):
        self.classes = schema.classes
        self.members: dict[str, tuple[ClassSignature, ...]] = {
            cls: tuple(ClassSignature(paired=t.pairs) for t in schema.instantiations.get(cls, ()))
            for cls in schema.classes}

    def class_converged(self, cls: str, converged: Collection[Pair]) -> bool:
        """p'(R_k) of eq. 6.18: every pair of some instantiation of ``cls`` converged. A class
        without instantiations is never converged."""
        pairs = set(converged)
        return any(class_converged(sig, pairs) for sig in self.members[cls])

    def __call__(self, converged: Collection[Pair]) -> int:
        """f(s) as the bit vector of eq. 6.21: bit i set when class i is converged."""
        pairs = set(converged)
        return from_bits(self.class_converged(cls, pairs) for cls in self.classes)

    def bits(self, state: int) -> str:
        """A state printed as eq. 6.21 prints it (the last class first)."""
        return bit_string(state, len(self.classes))


def converged_pairs(bits: Mapping[Pair, bool]) -> frozenset[Pair]:
    """The pairs whose convergence bit is set, from a run's per-pair bits of one cycle."""
    return frozenset(p for p, on in bits.items() if on)


def action_succeeded(expected: int, after: int) -> bool:
    """eq. 6.9 with the default T' (eq. 7.24): the action succeeded when the state after it is
    the state T' wants: its class's bit set and every earlier bit still converged, no other bit."""
    return after == expected
