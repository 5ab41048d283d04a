"""One-sided force potential: the contact bits of Table 5.6.

Table 5.6 writes the contact bit as phi_f^sigma_f(gamma)(kappa_gm hat sigma_f) and the text
says it is asserted when the virtual contact "experience[s] a force greater than kappa_gm". The
two-sided phi_f with that reference has the error | |f| - kappa_gm |, which is large while the
ball is squeezed with several newtons, so the bit would drop exactly when the hand holds the
ball (Table 5.7 keeps it set in every state). ``phi_fmin`` reads the text: zero error once the
force's magnitude reaches the reference's, else the shortfall. Only the reference's magnitude
counts, so the bimanual programs give it a constant (``kappa_contact``): the thesis's
kappa_gm hat sigma_f is the zero vector when there is no force, and a zero reference asks for
nothing.
"""

from __future__ import annotations

import numpy as np

from cbl.runtime.implements import implements
from cbl.runtime.potentials.quadratic import Quadratic


@implements("phi_fmin", "5.13")
class ForceAtLeastPotential(Quadratic):
    """phi = 1/2 K |e|^2 with e = max(0, |r| - |f|) r / |r| per contact (reference r, force f):
    no error once each contact presses at least as hard as its reference asks, in any direction
    (eq. 5.13's kappa_gm, Table 5.6's contact bits).

    >>> p = ForceAtLeastPotential()
    >>> p.difference(np.array([0.0, 0.0, 0.5]), np.array([0.0, 3.0, 0.0])).tolist()
    [0.0, 0.0, 0.0]
    >>> p.difference(np.array([0.0, 0.0, 0.5]), np.array([0.0, 0.2, 0.0])).round(6).tolist()
    [0.0, 0.0, 0.3]
    >>> p.difference(np.array([0.0, 0.0, 0.5]), np.zeros(3)).tolist()
    [0.0, 0.0, 0.5]
    """

    domains = ("Force",)

    def difference(self, reference: np.ndarray, value: np.ndarray) -> np.ndarray:
        out = np.zeros_like(np.asarray(value, float))
        for i in range(0, len(value), 3):
            r, f = reference[i:i + 3], value[i:i + 3]
            nr = float(np.linalg.norm(r))
            if nr > 1e-12:
                out[i:i + 3] = max(0.0, nr - float(np.linalg.norm(f))) * r / nr
        return out
