"""A memo keyed by object identity, for values computed from frozen AST nodes that are shared
between calls (a definition's body, the vocabulary's declarations, the editor's unchanged
statements). AST nodes compare without their spans, so equality would be the wrong key."""

from __future__ import annotations

from collections.abc import Callable
from typing import Generic, TypeVar

V = TypeVar("V")


class IdentityMemo(Generic[V]):
    """``compute(node)``, remembered per node object. Each entry holds its node, so the id stays
    the node's own; the memo empties itself once it holds ``limit`` entries."""

    def __init__(self, compute: Callable[[object], V], limit: int):
        self._compute, self._limit = compute, limit
        self._entries: dict[int, tuple[object, V]] = {}

    def __call__(self, node) -> V:
        hit = self._entries.get(id(node))
        if hit is not None and hit[0] is node:
            return hit[1]
        value = self._compute(node)
        if len(self._entries) >= self._limit:
            self._entries.clear()
        self._entries[id(node)] = (node, value)
        return value
