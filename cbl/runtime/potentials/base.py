"""The abstract artificial potential phi: X -> error (eq. 3.1) and its gradient (eq. 3.3)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np


class Potential(ABC):
    """A potential over one or more domain kinds.

    The runtime works with e = reference - sensor (eq. 3.5); ``difference`` computes it (plain
    subtraction unless the domain is curved), ``retract`` adds a displacement to a point (a
    reference controller's output added to its superior's sensor value, eq. 3.29).
    """

    name: ClassVar[str]
    domains: ClassVar[tuple[str, ...]]
    equation: ClassVar[str] = ""

    def difference(self, reference: np.ndarray, value: np.ndarray) -> np.ndarray:
        """e = reference - value."""
        return reference - value

    def retract(self, value: np.ndarray, displacement: np.ndarray) -> np.ndarray:
        """The point ``value`` moved by ``displacement``."""
        return value + displacement

    @abstractmethod
    def value(self, e: np.ndarray, gain: float) -> float:
        """phi at error e."""

    @abstractmethod
    def gradient(self, e: np.ndarray, gain: float) -> np.ndarray:
        """The descent direction in the domain, K e for a quadratic (eq. 3.11): the thesis writes
        nabla phi for the vector that moves the sensor value toward the reference."""
