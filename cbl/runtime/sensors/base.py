"""The abstract sensor transform.

A sensor is called as ``read(cycle, resources) -> np.ndarray``: the :class:`cbl.runtime.state.Cycle`
of this control cycle and the resolved resources (:class:`cbl.runtime.resources.BoundResource`),
returning the flat value (items one after the other, ``count * dim`` numbers). That is the whole
interface a new sensor (``cbl.vision``) has to implement; register it with
:func:`cbl.runtime.implements.implements`. A sensor over sensors (:class:`SensorOfSensors`)
implements ``combine(cycle, inputs)`` instead.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from cbl.runtime.resources import BoundResource


class Sensor(ABC):
    """A sensor transform serving the resource kinds in ``kinds``."""

    name: ClassVar[str]
    kinds: ClassVar[frozenset[str]]
    equation: ClassVar[str] = ""

    def check(self, resources: tuple[BoundResource, ...], context) -> None:
        """Plan-time check (before any simulation); raise :class:`RuntimeFailure` to refuse.

        ``context`` is the :class:`cbl.runtime.plan.PlanContext` (scene, settings)."""

    @abstractmethod
    def read(self, cycle, resources: tuple[BoundResource, ...]) -> np.ndarray:
        """The sensor value now (flat)."""

    def neutral(self, resources: tuple[BoundResource, ...], robot) -> np.ndarray | None:
        """The reference a potential uses when none is written, or None for zero."""
        return None

    def has_value(self, cycle, resources: tuple[BoundResource, ...]) -> bool:
        """Whether the sensor has a value now (a residual over a contact that touches nothing
        has none); the objective's error is then NaN."""
        return True

    per_member: ClassVar[bool] = False  # values per physical resource: ``leaf(cycle, name)``


class SensorOfSensors(Sensor):
    """A sensor transform over other sensor transforms' values, as sigma_tri combines two image
    positions (eq. 7.2). ``kinds`` names the spaces its arguments yield; the plan binds the
    argument sensors and calls :meth:`combine` with them instead of :meth:`read`."""

    def read(self, cycle, resources):
        raise TypeError(f"{self.name} reads the sensors it is applied to: call combine()")

    @abstractmethod
    def combine(self, cycle, inputs) -> np.ndarray:
        """The value now from the bound argument sensors (``inputs[i].read(cycle)`` is one
        argument's value; ``inputs[i].resources`` what it senses)."""


class EachSensor(Sensor):
    """One item per resource; a virtual contact's item is the weighted average of its
    members' items (eq. 4.32)."""

    per_member = True

    @abstractmethod
    def leaf(self, cycle, name: str) -> np.ndarray:
        """The item of one physical resource."""

    def item(self, cycle, r: BoundResource) -> np.ndarray:
        if len(r.leaves) == 1:
            return self.leaf(cycle, r.leaves[0][0])
        return sum(w * self.leaf(cycle, name) for name, w in r.leaves)

    def read(self, cycle, resources):
        if len(resources) == 1:
            return np.array(self.item(cycle, resources[0]), float)  # a copy, as concatenate makes
        return np.concatenate([self.item(cycle, r) for r in resources])
