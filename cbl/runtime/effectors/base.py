"""The abstract effector transform: a Jacobian whose rows are the potential's domain and whose
columns are the output space (the 26 actuated DOFs for Joint outputs, eq. 3.4).

Each effector says how its gradient is mapped by default (``inverse``: the damped
pseudo-inverse of eq. 3.9 or the transpose of eq. 3.8, 3.16) and which null space it leaves to
the controllers subject to it (``null_space``, see :mod:`cbl.runtime.compose`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from cbl.runtime.resources import BoundResource


class Effector(ABC):
    """An effector transform serving the resource kinds in ``kinds``."""

    name: ClassVar[str]
    kinds: ClassVar[frozenset[str]]
    equation: ClassVar[str] = ""
    inverse: ClassVar[str] = "pinv"
    null_space: ClassVar[str] = "task"
    actuated: ClassVar[bool] = True  # columns are the actuated DOFs
    constant: ClassVar[bool] = False  # the Jacobian never changes (its inverse is kept)

    def check(self, resources: tuple[BoundResource, ...], context) -> None:
        """Plan-time check; raise :class:`cbl.errors.RuntimeFailure` to refuse."""

    @abstractmethod
    def jacobian(self, cycle, resources: tuple[BoundResource, ...]) -> np.ndarray:
        """rows (count * dim of the domain) x columns (output space)."""

    def masked_jacobian(self, cycle, resources: tuple[BoundResource, ...], mask: np.ndarray) -> np.ndarray:
        """The Jacobian with the DOFs where ``mask`` is 0 locked: the free one's columns zeroed.
        An effector whose rows depend on which DOFs may move overrides it."""
        return self.jacobian(cycle, resources) * mask

    def member_blocks(self, cycle, resources: tuple[BoundResource, ...]) -> list | None:
        """Per resource, the block of each physical member (a virtual contact's members each
        get their share of a force, :meth:`cbl.runtime.compose.Evaluator.member_shares`); None
        if the effector has no per-member blocks."""
        return None

    def member_jacobians(self, cycle, resources: tuple[BoundResource, ...]) -> list | None:
        """Per resource, the kinematic Jacobian of each physical member, for the ``direction``
        null space; None to use :meth:`constraint_jacobian`."""
        return None

    def constraint_jacobian(self, cycle, resources: tuple[BoundResource, ...]) -> np.ndarray:
        """How the controlled items move per output unit, for the ``direction`` null space
        (:mod:`cbl.runtime.compose`); the effector's own Jacobian unless it is scaled."""
        return self.jacobian(cycle, resources)


def kinematic_members(effector: Effector, cycle, resources: tuple[BoundResource, ...]) -> list:
    """Per resource, the kinematic Jacobian (3 x n) of each physical member: the effector's
    :meth:`~Effector.member_jacobians`, or its :meth:`~Effector.constraint_jacobian` cut into one
    3-row block per resource."""
    blocks = effector.member_jacobians(cycle, resources)
    if blocks is None:
        kin = np.asarray(effector.constraint_jacobian(cycle, resources), float)
        blocks = [[kin[3 * i:3 * i + 3]] for i in range(kin.shape[0] // 3)]
    return blocks


class EachEffector(Effector):
    """Rows stacked one block per resource; a virtual contact's block is the weighted average
    of its members' blocks (eq. 4.33-4.34)."""

    @abstractmethod
    def leaf(self, cycle, name: str) -> np.ndarray:
        """The block of one physical resource."""

    def block(self, cycle, r: BoundResource) -> np.ndarray:
        if len(r.leaves) == 1:
            return self.leaf(cycle, r.leaves[0][0])
        return sum(w * self.leaf(cycle, name) for name, w in r.leaves)

    def jacobian(self, cycle, resources):
        blocks = [self.block(cycle, r) for r in resources]
        return blocks[0] if len(blocks) == 1 else np.concatenate(blocks)  # np.vstack of 2-D blocks
