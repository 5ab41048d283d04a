"""Abstract states: which classes of controllers are converged (section 6.5.2, eq. 6.18-6.22).

An abstract state is held as an ``int`` whose bit ``i`` is ``p'(R_{i+1})``, the convergence of the
schema's ``i``-th class (classes in bit order). Printed as the thesis prints it (eq. 6.21), the
last class first: ``b'(s') = p'(R_|R|) ... p'(R_1)``, so for S_lrg (eq. 7.21) ``00011`` means track
and reach converged.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from typing import NamedTuple


class ClassSignature(NamedTuple):
    """What a class's convergence depends on (eq. 6.18).

    Attributes:
        paired: (potential, sensor transform) pairs ``phi_i^sigma_j`` written in the class; each
            must be converged with low error.
        unpaired: potentials written without a sensor (``phi_i^Xi*``); each must be converged with
            low error for some sensor transform.
    """

    paired: frozenset[tuple[str, str]] = frozenset()
    unpaired: frozenset[str] = frozenset()


def class_converged(signature: ClassSignature, converged: Collection[tuple[str, str]]) -> bool:
    """p'(R_k) of eq. 6.18: every pair of the class converged, every unpaired potential converged
    for some sensor transform. ``converged`` is the underlying state s: the converged pairs.

    Example:
        >>> sig = ClassSignature(frozenset({("phi_fr", "sigma_fr")}), frozenset({"phi_mr"}))
        >>> class_converged(sig, {("phi_fr", "sigma_fr"), ("phi_mr", "sigma_mrx")})
        True
        >>> class_converged(sig, {("phi_fr", "sigma_fr")})
        False
    """
    potentials = {phi for phi, _ in converged}
    return signature.paired <= set(converged) and all(phi in potentials for phi in signature.unpaired)


def abstract_state(signatures: Sequence[ClassSignature], converged: Collection[tuple[str, str]]) -> int:
    """f_R(s) of eq. 6.22 as the bit vector of eq. 6.21: bit i set when class i is converged.

    Example:
        >>> track = ClassSignature(frozenset({("phi_p", "sigma_p_head")}))
        >>> reach = ClassSignature(frozenset({("phi_p", "sigma_p_hand")}))
        >>> abstract_state([track, reach], {("phi_p", "sigma_p_head")})
        1
    """
    return from_bits(class_converged(sig, converged) for sig in signatures)


def from_bits(bits: Iterable[bool]) -> int:
    """The state whose bit i is the i-th truth value (eq. 6.19: the set of converged classes)."""
    return sum(1 << i for i, b in enumerate(bits) if b)


def parse_bit_string(text: str, width: int) -> int:
    """The state a bit string denotes; raises ``ValueError`` unless it is ``width`` 0s and 1s."""
    if len(text) != width or set(text) - {"0", "1"}:
        raise ValueError(f"{text!r} is not a state of {width} bits (0s and 1s, the last class first)")
    return int(text, 2)


def class_bit(index: int) -> int:
    """The state bit of the class at ``index`` in bit order."""
    return 1 << index


class UnderlyingState(NamedTuple):
    """The state s the learner conditions on: the abstract bits and the actions that converged.

    The control basis state is the set of converged controllers (section 3.4.2); a parameterised
    controller converges to its reference, so the reach's parameters are part of the state the
    grasp starts from. ``path`` is the trial's successful actions so far, in order: it is what
    T_s(s, a) (eq. 6.13) appends to, and what lets k-NN tell a grasp after one reach from a grasp
    after another.
    """

    abstract: int
    path: tuple = ()
