"""The ball's rotation measured as the thesis measured it (section 5.5.3): "by tracking the net
displacement of the contacts on the surface of the ball", not from its true pose.

At the end of every step the load cells locate each touching fingertip's contact (point and
the fingertip's outward normal, which points into the ball). The ball's centre is then each
contact pushed one ball radius along that normal, averaged. A hand that holds the ball while an
action runs (is not slid over it) stays where it is on the ball's surface, so its contacts turn
about the centre with the ball: the action's rotation about world x (the axis perpendicular to
Dexter's frontal plane) is the angle, in the frontal plane, through which those hands' contact
centroids turned about the centre, averaged over the hands. A hand the action slides (the
slides and the sliding grasps of the macro actions) says nothing about the ball, and an action
with no held hand touching before and after it has no measurement.

The measurement assumes what the thesis did: a held contact does not slip or roll on the ball.
:mod:`cbl.bimanual.mdp` reports it beside the true pose's rotation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np


@dataclass(frozen=True)
class ContactView:
    """The located contacts at one instant: per hand, the (point, outward fingertip normal)
    pairs of its touching fingertips [m], world frame."""

    contacts: dict[str, tuple[tuple[tuple[float, ...], tuple[float, ...]], ...]]

    def centre_m(self, radius_m: float) -> np.ndarray | None:
        """The ball's centre: every contact point moved ``radius_m`` along its normal, averaged;
        None without a contact."""
        found = [np.asarray(p) + radius_m * np.asarray(n) for pairs in self.contacts.values() for p, n in pairs]
        return np.mean(found, axis=0) if found else None

    def hand_point_m(self, side: str) -> np.ndarray | None:
        """The centroid of a hand's located contacts, None if none touches."""
        pairs = self.contacts.get(side, ())
        return np.mean([np.asarray(p) for p, _ in pairs], axis=0) if pairs else None


def view_of(cycle, hands: dict[str, Sequence[str]]) -> ContactView:
    """The located contacts of each hand's fingertips (``hands``: side -> contact names)."""
    out = {}
    for side, tips in hands.items():
        pairs = []
        for c in tips:
            est = cycle.readings[c].estimate
            if est is not None:
                pairs.append((tuple(float(v) for v in est.point_world), tuple(float(v) for v in est.normal_world)))
        out[side] = tuple(pairs)
    return ContactView(out)


def frontal_angle_deg(offset: np.ndarray) -> float:
    """Angle [deg] of an offset in the frontal (y, z) plane, counter-clockwise about +x."""
    return math.degrees(math.atan2(float(offset[2]), float(offset[1])))


def _wrap(deg: float) -> float:
    return (deg + 180.0) % 360.0 - 180.0


def contact_rotation_deg(before: ContactView, after: ContactView, held: Sequence[str],
                         radius_m: float) -> float | None:
    """The ball's rotation about world x [deg] between two views, from the contacts of the
    ``held`` hands (those the action did not slide over the ball): the mean angle their
    contact centroids turned about the estimated centre. None if no held hand touched in both.

    >>> r = 0.18
    >>> below = ContactView({"left": (((0.0, 0.0, -r), (0.0, 0.0, 1.0)),)})
    >>> beside = ContactView({"left": (((0.0, r, 0.0), (0.0, -1.0, 0.0)),)})
    >>> contact_rotation_deg(below, beside, ["left"], r)
    90.0
    """
    c0, c1 = before.centre_m(radius_m), after.centre_m(radius_m)
    if c0 is None or c1 is None:
        return None
    turns = []
    for side in held:
        p0, p1 = before.hand_point_m(side), after.hand_point_m(side)
        if p0 is not None and p1 is not None:
            turns.append(_wrap(frontal_angle_deg(p1 - c1) - frontal_angle_deg(p0 - c0)))
    return float(np.mean(turns)) if turns else None
