"""Quadratic potentials phi = 1/2 K |e|^2 (eq. 3.11, 3.18, 3.25, 4.1, 4.2)."""

from __future__ import annotations

import numpy as np

from cbl.runtime.linalg import matrix_to_rotvec, rotvec_to_matrix
from cbl.runtime.potentials.base import Potential


class Quadratic(Potential):
    """phi = 1/2 K |e|^2; gradient K e."""

    def value(self, e: np.ndarray, gain: float) -> float:
        return 0.5 * gain * float(e @ e)

    def gradient(self, e: np.ndarray, gain: float) -> np.ndarray:
        return gain * e


class PositionPotential(Quadratic):
    name, domains, equation = "phi_p", ("Position", "ImagePosition"), "3.11"


class ForcePotential(Quadratic):
    name, domains, equation = "phi_f", ("Force",), "3.18"


class MomentPotential(Quadratic):
    name, domains, equation = "phi_m", ("Moment",), "3.18"


class PosturePotential(Quadratic):
    """Without a reference the posture potential servos to the middle of the joint ranges,
    the configuration farthest from the limits (eq. 3.24); the sensor supplies it."""

    name, domains, equation = "phi_k", ("Posture",), "3.25"


class ForceResidualPotential(Quadratic):
    name, domains, equation = "phi_fr", ("Force",), "4.1"


class MomentResidualPotential(Quadratic):
    name, domains, equation = "phi_mr", ("Moment",), "4.2"


class OrientationPotential(Quadratic):
    """Orientations are axis-angle vectors, one per resource; e is the rotation vector of
    R_ref R^T (world axes), so the error is the angle between them."""

    name, domains, equation = "phi_r", ("Orientation",), "3.11"

    def difference(self, reference: np.ndarray, value: np.ndarray) -> np.ndarray:
        out = np.empty_like(value)
        for i in range(0, len(value), 3):
            r_ref = rotvec_to_matrix(reference[i:i + 3])
            r = rotvec_to_matrix(value[i:i + 3])
            out[i:i + 3] = matrix_to_rotvec(r_ref @ r.T)
        return out

    def retract(self, value: np.ndarray, displacement: np.ndarray) -> np.ndarray:
        out = np.empty_like(value)
        for i in range(0, len(value), 3):
            r = rotvec_to_matrix(displacement[i:i + 3]) @ rotvec_to_matrix(value[i:i + 3])
            out[i:i + 3] = matrix_to_rotvec(r)
        return out


POTENTIALS = (PositionPotential, OrientationPotential, ForcePotential, MomentPotential,
              PosturePotential, ForceResidualPotential, MomentResidualPotential)
