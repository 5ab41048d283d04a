"""The Unicode spellings of the thesis's notation and the ASCII tokens they stand for.

The parser, the syntax-error messages, the layout and the class patterns all compare names in
their ASCII form, so ``φ_p`` and ``phi_p`` are the same name everywhere.
"""

from __future__ import annotations

import re

GREEK = {"φ": "phi", "ϕ": "phi", "σ": "sigma", "τ": "tau", "π": "pi", "θ": "theta",
         "κ": "kappa", "Ξ": "Xi", "γ": "gamma"}
_GREEK_RE = re.compile("|".join(GREEK))


def normalize_name(name: str) -> str:
    """``φ_p`` -> ``phi_p``, ``π_gθ`` -> ``pi_gtheta``; ASCII names are returned unchanged.

    >>> normalize_name("σ_cent2")
    'sigma_cent2'
    """
    name = str(name)
    if name.isascii():
        return name
    return _GREEK_RE.sub(lambda m: GREEK[m.group(0)], name)
