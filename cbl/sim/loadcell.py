"""Fingertip load cells: six-axis force/torque per fingertip and intrinsic contact sensing.

Each fingertip is a link on a fixed joint whose origin is the centre c of the hemispherical cap
(see :mod:`cbl.robot.urdf`). PyBullet's force/torque sensor on that joint, read in the joint
frame, is minus the external wrench on the tip about c, minus the tip's weight (measured:
with no contact it reads -m g). So the external wrench is f = -F_read - m g, m = -M_read (the
tip's centre of mass is c, so its weight has no moment about c).

From (f, m) the contact point p = c + p' (|p'| = R) and normal follow by the intrinsic contact
sensing formula of Bicchi, Salisbury and Brock (shared/DEXTER.md): see :func:`estimate_contact`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.robot import names
from cbl.robot.resources import CONTACTS
from cbl.robot.transforms import cross3, norm


@dataclass(frozen=True)
class ContactEstimate:
    """A contact located from a load-cell reading.

    Attributes:
        point_local: contact point relative to the sphere centre [m], fingertip frame.
        normal_local: outward fingertip surface normal at the contact (unit), fingertip frame;
            the touched surface's normal is its negative.
        point_world: contact point [m], world frame.
        normal_world: outward fingertip normal, world frame.
        force_world: external force on the fingertip [N], world frame.
        torsion_nm: moment about the normal [N m].
    """

    point_local: np.ndarray
    normal_local: np.ndarray
    point_world: np.ndarray
    normal_world: np.ndarray
    force_world: np.ndarray
    torsion_nm: float


@dataclass(frozen=True)
class LoadCellReading:
    """One fingertip's reading.

    Attributes:
        contact: resource name, e.g. ``r1``.
        force_n: external force on the tip [N], fingertip frame, weight removed.
        moment_nm: external moment on the tip about the sphere centre [N m], fingertip frame.
        centre_world: sphere centre [m], world frame.
        rotation: fingertip frame to world rotation.
        estimate: the located contact, or None (force under threshold, or the point falls off
            the hemispherical cap).
    """

    contact: str
    force_n: np.ndarray
    moment_nm: np.ndarray
    centre_world: np.ndarray
    rotation: np.ndarray
    estimate: ContactEstimate | None

    @property
    def in_contact(self) -> bool:
        """Whether a contact was located."""
        return self.estimate is not None


def estimate_contact(force: np.ndarray, moment: np.ndarray, radius_m: float,
                     ) -> tuple[np.ndarray, float]:
    """Contact point p' [m] on a sphere of radius R from the external force f [N] and the
    moment m [N m] about the centre, assuming one contact with torsion s R about the normal:
    m = p' x f + s p'.

    With b = |m|^2 - R^2 |f|^2,
    s = -sgn(f.m) / (sqrt(2) R) sqrt(b + sqrt(b^2 + 4 R^2 (f.m)^2)) and
    p' = (s^2 m + s (f x m) + (f.m) f) / (s (s^2 + |f|^2)); without torsion
    p' = x0 - f sqrt(R^2 - |x0|^2) / |f| with x0 = (f x m) / |f|^2, the root where f pushes into
    the surface.

    Returns:
        (p', torsion [N m]).

    >>> p, s = estimate_contact(np.array([0.0, 0, -2.0]), np.zeros(3), 0.01)
    >>> (np.round(p, 6) + 0.0).tolist(), s
    ([0.0, 0.0, 0.01], 0.0)
    """
    f = np.asarray(force, float)
    m = np.asarray(moment, float)
    r = radius_m
    ff = float(f @ f)
    fm = float(f @ m)
    b = float(m @ m) - r * r * ff
    s = -math.copysign(1.0, fm) / (math.sqrt(2) * r) * math.sqrt(
        max(0.0, b + math.sqrt(b * b + 4 * r * r * fm * fm)))
    fxm = cross3(f, m)  # np.cross's products and differences, without its axis handling
    if abs(s) < 1e-7 * math.sqrt(ff):
        x0 = fxm / ff
        p = x0 - f * math.sqrt(max(0.0, r * r - float(x0 @ x0))) / math.sqrt(ff)
        return p, 0.0
    p = (s * s * m + s * fxm + fm * f) / (s * (s * s + ff))
    return p, s * r


class LoadCells:
    """The six fingertip load cells of a :class:`~cbl.sim.world.World`.

    Args:
        world: the world.
        threshold_n: forces below this are not contacts [N].
        cap_margin: accept points down to ``-cap_margin * R`` behind the cap's equator.
        noise_n: standard deviation of Gaussian force noise [N] (0: none; drawn from
            ``world.rng`` so runs repeat under a seed), moment noise scaled by R.
    """

    def __init__(self, world, *, threshold_n: float = 0.1, cap_margin: float = 0.15,
                 noise_n: float = 0.0):
        self.world = world
        self.threshold_n = threshold_n
        self.cap_margin = cap_margin
        self.noise_n = noise_n
        self.radius_m = world.params.hand.tip_radius_m
        self.tip_mass_kg = world.params.hand.tip_mass_kg
        self._joints = {c: world.joint_index[names.loadcell_joint(*CONTACTS[c])]
                        for c in CONTACTS}
        self._order = tuple(CONTACTS)

    def read(self, contact: str) -> LoadCellReading:
        """Read one load cell (``l1`` .. ``r3``)."""
        pb, w = self.world.pb, self.world
        state = pb.getJointState(w.robot_id, self._joints[contact], physicsClientId=w.cid)
        link = pb.getLinkState(w.robot_id, self._joints[contact], computeForwardKinematics=True,
                               physicsClientId=w.cid)
        return self._reading(contact, state[2], link[4], link[5])

    def read_all(self) -> dict[str, LoadCellReading]:
        """Read all six load cells (one PyBullet call for states, one for poses)."""
        pb, w = self.world.pb, self.world
        idx = [self._joints[c] for c in self._order]
        states = pb.getJointStates(w.robot_id, idx, physicsClientId=w.cid)
        links = pb.getLinkStates(w.robot_id, idx, computeForwardKinematics=True,
                                 physicsClientId=w.cid)
        return {c: self._reading(c, st[2], ln[4], ln[5])
                for c, st, ln in zip(self._order, states, links)}

    def _reading(self, contact, raw, position, orientation) -> LoadCellReading:
        rot = np.array(self.world.pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        weight = self.tip_mass_kg * (rot.T @ self.world.gravity)
        force = -np.asarray(raw[:3]) - weight
        moment = -np.asarray(raw[3:])
        if self.noise_n > 0:
            force = force + self.world.rng.normal(0, self.noise_n, 3)
            moment = moment + self.world.rng.normal(0, self.noise_n * self.radius_m, 3)
        centre = np.array(position)
        estimate = None
        if norm(force) >= self.threshold_n:
            p, torsion = estimate_contact(force, moment, self.radius_m)
            if p[2] >= -self.cap_margin * self.radius_m:
                n = p / self.radius_m
                estimate = ContactEstimate(p, n, centre + rot @ p, rot @ n, rot @ force, torsion)
        return LoadCellReading(contact, force, moment, centre, rot, estimate)
