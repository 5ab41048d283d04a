"""The state of the bimanual MDP (Table 5.6): eleven objectives, written as the thesis writes
them, the first (CONTACT LEFT) as the rightmost bit.

Every ``programs/bimanual_*.cbl`` declares the eleven objectives under these names; a
conjunction (the grasp bits, phi_fr & phi_mr) is one bit, set when every term holds (eq. 3.37).
"""

from __future__ import annotations

# Table 5.6, bit 00000000001 first.
BITS: tuple[tuple[str, str], ...] = (
    ("contact_left", "CONTACT LEFT"),
    ("contact_right", "CONTACT RIGHT"),
    ("grasp_lr", "GRASP LEFT/RIGHT"),
    ("grasp_lg", "GRASP LEFT/GRAV"),
    ("grasp_rg", "GRASP RIGHT/GRAV"),
    ("perp_left", "LEFT PERPENDICULAR GRAV"),
    ("perp_right", "RIGHT PERPENDICULAR GRAV"),
    ("at_left", "LEFT POSITION x_l"),
    ("at_right", "RIGHT POSITION x_r"),
    ("at_obj", "OBJECT POSITION x_obj"),
    ("held", "LEFT/RIGHT HOLD"),
)
NAMES: tuple[str, ...] = tuple(name for name, _ in BITS)
START = "10000001111"  # held left/right, left/gravity grasp, both hands touching (section 5.5.3)


def bits_of(holding: set[str]) -> str:
    """The 11-bit string of the objectives named in ``holding``.

    >>> bits_of({"contact_left", "contact_right", "grasp_lr", "grasp_lg", "held"}) == START
    True
    """
    return "".join("1" if name in holding else "0" for name in reversed(NAMES))


def holding_of(bits: str) -> set[str]:
    """The objective names set in an 11-bit string (the inverse of :func:`bits_of`).

    >>> sorted(holding_of("00000010011"))
    ['contact_left', 'contact_right', 'grasp_rg']
    """
    if len(bits) != len(NAMES) or set(bits) - {"0", "1"}:
        raise ValueError(f"a Table 5.6 state is {len(NAMES)} bits of 0 and 1, not {bits!r}")
    return {name for name, b in zip(NAMES, reversed(bits)) if b == "1"}


def read_state(executor) -> str:
    """The Table 5.6 state of a running program's ``executor``: a bit is set when every term of
    its objective is converged with low error (p = 1, eq. 3.37)."""
    return bits_of({name for name in NAMES if all(t.holds for t in executor.objective(name))})
