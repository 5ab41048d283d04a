"""Quadratic potentials phi = 1/2 K |e|^2 (eq. 3.11, 3.18, 3.25, 4.1, 4.2)."""

from __future__ import annotations

import numpy as np

from cbl.runtime.implements import implements
from cbl.runtime.linalg import matrix_to_rotvec, rotvec_to_matrix
from cbl.runtime.potentials.base import Potential


class Quadratic(Potential):
    """phi = 1/2 K |e|^2; gradient K e."""

    def value(self, e: np.ndarray, gain: float) -> float:
        return 0.5 * gain * float(e @ e)

    def gradient(self, e: np.ndarray, gain: float) -> np.ndarray:
        return gain * e


@implements("phi_p", "3.11")
class PositionPotential(Quadratic):
    domains = ("Position", "ImagePosition")


@implements("phi_f", "3.18")
class ForcePotential(Quadratic):
    domains = ("Force",)


@implements("phi_m", "3.18")
class MomentPotential(Quadratic):
    domains = ("Moment",)


@implements("phi_k", "3.25")
class PosturePotential(Quadratic):
    """Without a reference the posture potential servos to the middle of the joint ranges,
    the configuration farthest from the limits (eq. 3.24); the sensor supplies it."""

    domains = ("Posture",)


@implements("phi_fr", "4.1")
class ForceResidualPotential(Quadratic):
    domains = ("Force",)


@implements("phi_mr", "4.2")
class MomentResidualPotential(Quadratic):
    domains = ("Moment",)


@implements("phi_r", "3.11")
class OrientationPotential(Quadratic):
    """Orientations are axis-angle vectors, one per resource; e is the rotation vector of
    R_ref R^T (world axes), so the error is the angle between them."""

    domains = ("Orientation",)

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
