"""Ground-truth fingertip contacts from PyBullet's contact manifold (for tests and diagnostics).

Controllers must not use these: Dexter located contacts from its load cells
(:mod:`cbl.sim.loadcell`); this module exists so that estimate can be measured.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cbl.robot.resources import CONTACTS, contact_frame


@dataclass(frozen=True)
class TrueContact:
    """One PyBullet contact point on a fingertip.

    Attributes:
        point_on_tip: contact point on the fingertip surface [m], world frame.
        point_on_other: contact point on the touched body [m], world frame.
        normal_into_tip: unit normal from the touched body towards the tip (the touched
            surface's outward normal), world frame.
        normal_force_n: normal force magnitude [N].
        other_body: PyBullet id of the touched body.
        penetration_m: signed distance (negative when penetrating) [m].
    """

    point_on_tip: np.ndarray
    point_on_other: np.ndarray
    normal_into_tip: np.ndarray
    normal_force_n: float
    other_body: int
    penetration_m: float


def tip_contacts(world, contact: str) -> list[TrueContact]:
    """All contact points PyBullet reports on fingertip ``contact`` (``l1`` .. ``r3``)."""
    link = world.link_index[contact_frame(contact)]
    pts = world.pb.getContactPoints(bodyA=world.robot_id, linkIndexA=link,
                                    physicsClientId=world.cid)
    return [TrueContact(np.array(p[5]), np.array(p[6]), np.array(p[7]), float(p[9]), p[2],
                        float(p[8])) for p in pts]


def merged_contact(contacts: list[TrueContact]) -> tuple[np.ndarray, np.ndarray, float] | None:
    """Normal-force weighted mean point on the tip, mean normal (unit) and total normal force
    [N] of a fingertip's contacts, or None if there is no pushing contact."""
    total = sum(c.normal_force_n for c in contacts)
    if total <= 0:
        return None
    point = sum(c.normal_force_n * c.point_on_tip for c in contacts) / total
    normal = sum(c.normal_force_n * c.normal_into_tip for c in contacts)
    return point, normal / np.linalg.norm(normal), total


__all__ = ["CONTACTS", "TrueContact", "merged_contact", "tip_contacts"]
