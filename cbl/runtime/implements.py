"""The one table of vocabulary implementations: each class registers itself under its thesis name,
with the equation it implements stored here once (``cbl vocab`` lists them).

Example:
    >>> from cbl.runtime.sensors.base import Sensor
    >>> @implements("sigma_example", "0.0")
    ... class Example(Sensor):
    ...     kinds = frozenset({"contact"})
    ...     def read(self, cycle, resources):
    ...         return None
    >>> Example.name, Example.equation, IMPLEMENTED[-1] is Example
    ('sigma_example', '0.0', True)
    >>> _ = IMPLEMENTED.pop()
"""

from __future__ import annotations

IMPLEMENTED: list[type] = []  # potentials, sensors and effectors, in registration order


def implements(name: str, equation: str = ""):
    """Class decorator: the class implements vocabulary entry ``name`` (eq. ``equation`` of the
    thesis, empty if the thesis gives it none) and is registered by
    :func:`cbl.runtime.registry.default_registry`."""

    def register(cls: type) -> type:
        cls.name, cls.equation = name, equation
        IMPLEMENTED.append(cls)
        return cls

    return register
