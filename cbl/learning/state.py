"""Abstract states as bit vectors (section 6.5.2, eq. 6.19-6.21), and the state the learner
conditions on. f(s) itself, which classes are converged, is computed by the runtime every control
cycle (:mod:`cbl.runtime.abstract_state`) and from a schema's instantiations
(:mod:`cbl.learning.abstract_state`).

An abstract state is held as an ``int`` whose bit ``i`` is ``p'(R_{i+1})``, the convergence of the
schema's ``i``-th class (classes in bit order). Printed as the thesis prints it (eq. 6.21), the
last class first: ``b'(s') = p'(R_|R|) ... p'(R_1)``, so for S_lrg (eq. 7.21) ``00011`` means track
and reach converged.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple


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
