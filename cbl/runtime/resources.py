"""Resources as transforms see them: a name, a kind and the physical members it averages.

A virtual contact stands for the average of its members (eq. 4.32, 4.34); members may be
virtual themselves (``{r1, r23}``), so each resource is resolved once, at plan time, into
weighted physical leaves: ``{r1, r23}`` -> r1 1/2, r2 1/4, r3 1/4.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class BoundResource:
    """A resolved resource.

    Attributes:
        name: canonical spelling (``r23``, ``{r1, r2}``).
        kind: resource kind (contact, gravity, camera, head, joints).
        dim: joints in a joint group, head DOFs; None otherwise.
        leaves: (physical resource, weight) pairs; weights sum to one.
    """

    name: str
    kind: str
    dim: int | None
    leaves: tuple[tuple[str, float], ...]


def bind_resource(resource, table: dict) -> BoundResource:
    """Resolve a :class:`cbl.compiler.names.Resource` against the scope's resource table."""

    def leaves(name: str, weight: float) -> list[tuple[str, float]]:
        r = table.get(name)
        if r is None or not r.members:
            return [(name, weight)]
        out: list[tuple[str, float]] = []
        for m in r.members:
            out += leaves(m, weight / len(r.members))
        return out

    if resource.members:
        found: list[tuple[str, float]] = []
        for m in resource.members:
            found += leaves(m, 1.0 / len(resource.members))
    else:
        found = leaves(resource.name, 1.0)
    merged: dict[str, float] = {}
    for name, w in found:
        merged[name] = merged.get(name, 0.0) + w
    return BoundResource(resource.name, resource.kind, resource.dim, tuple(merged.items()))
