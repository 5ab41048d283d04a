"""The physics watchdog: after every physics step, is the simulation still in its valid regime?

Four checks, each a :class:`cbl.errors.PhysicsFault` when it fails:

* ``speed``: the linear speed of an object's centre of mass over
  :attr:`WatchdogBounds.speed_m_s`;
* ``joint-speed``: a robot joint turning faster than :attr:`WatchdogBounds.joint_speed_rad_s`.
  The robot's links are watched through their joints: a link is thrown only by a joint that is
  (measured in a launch: the wrist roll J7 at 18 rad/s, F2's proximal joint at 15 rad/s, the
  fingertip at 7.3 m/s), and the joint states are read once per step anyway (the servo uses the
  same read), where the six fingertip link states would add 24 us to a 600 us step;
* ``penetration``: a contact point deeper than :attr:`WatchdogBounds.penetration_m` (PyBullet's
  signed contact distance, negative inside);
* ``non-finite``: a NaN or infinity in an object's velocity (a NaN pose comes from one) or a
  joint's position or velocity.

The bounds are :data:`DEFAULT_BOUNDS`, fixed from data (at least three times the largest value
seen over normal trials of the grasp experiments; README, "The simulated Dexter") and never
tuned per run. A fault latches: every later step raises it again until the world is restored
from a snapshot, so a step after a blow-up cannot run on a broken state and report a control
outcome. :attr:`Watchdog.peaks` keeps the largest figures since the last reset, which is how the
bounds were measured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.errors import PhysicsFault


@dataclass(frozen=True)
class WatchdogBounds:
    """What the watchdog accepts.

    Attributes:
        speed_m_s: largest linear speed of an object [m/s].
        joint_speed_rad_s: largest speed of a robot joint [rad/s].
        penetration_m: deepest contact penetration [m] (a positive depth).
    """

    speed_m_s: float
    joint_speed_rad_s: float
    penetration_m: float


# Three times the largest of each seen over the grasp-experiment trials listed in the README
# ("The simulated Dexter"), rounded up; none of those trials had a solver failure. The largest
# speed, 3.6 m/s, was a towel roll knocked off the table falling 0.75 m to the floor (free fall
# gives 3.8 m/s); the fastest joint, 42 rad/s, in the same trial, as the hand knocked it; a
# 1.6 rad step of a wrist target swings a distal finger joint at 66 rad/s. The deepest contact,
# 1.1 mm, was a roll rolling out of a dropped slide (Experiment 1 seed 1, trial 27).
DEFAULT_BOUNDS = WatchdogBounds(speed_m_s=11.0, joint_speed_rad_s=130.0, penetration_m=0.0035)


QUANTITIES = ("speed", "joint-speed", "penetration")


def _distance(point) -> float:
    return point[8]


@dataclass
class Peak:
    """The largest value of one quantity since the last reset, and the body it was on."""

    value: float = 0.0
    body: str = ""


class Watchdog:
    """Checks a :class:`cbl.sim.world.World` after each physics step (see the module docstring).

    Args:
        world: the world; objects it adds later are watched too.
        bounds: the bounds (default :data:`DEFAULT_BOUNDS`).
    """

    def __init__(self, world, bounds: WatchdogBounds = DEFAULT_BOUNDS):
        self.world = world
        self.bounds = bounds
        self.fault: PhysicsFault | None = None
        self.peaks = {q: Peak() for q in QUANTITIES}

    def reset(self) -> None:
        """Clear a latched fault and the peaks (the world was restored)."""
        self.fault = None
        self.peaks = {q: Peak() for q in QUANTITIES}

    def raise_latched(self) -> None:
        """Raise the fault seen earlier, if any."""
        if self.fault is not None:
            raise self.fault

    def check(self, time_s: float) -> None:
        """Check the state after a step; raises (and latches) :class:`PhysicsFault`."""
        w, b = self.world, self.bounds
        pb, cid = w.pb, w.cid
        for inst, handle in w.objects.items():
            v, om = pb.getBaseVelocity(handle.body_id, physicsClientId=cid)
            speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            if not math.isfinite(speed + om[0] + om[1] + om[2]):
                self._fault(inst, "non-finite", math.nan, math.nan, time_s)
            if speed > self.peaks["speed"].value:
                self._record("speed", speed, inst)
            if speed > b.speed_m_s:
                self._fault(inst, "speed", speed, b.speed_m_s, time_s)
        q, dq = w.joint_arrays()
        fastest = float(np.abs(dq).max())
        if not math.isfinite(fastest + float(q.sum())):
            bad = int(np.flatnonzero(~(np.isfinite(q) & np.isfinite(dq)))[0])
            self._fault(w.movable_joints[bad], "non-finite", math.nan, math.nan, time_s)
        if fastest > self.peaks["joint-speed"].value:
            self._record("joint-speed", fastest, w.movable_joints[int(np.argmax(np.abs(dq)))])
        if fastest > b.joint_speed_rad_s:
            self._fault(self.peaks["joint-speed"].body, "joint-speed", fastest, b.joint_speed_rad_s,
                        time_s)
        points = pb.getContactPoints(physicsClientId=cid)
        if points:
            deepest = min(points, key=_distance)
            depth = -deepest[8]
            if not math.isfinite(depth):
                self._fault(self._pair(deepest), "non-finite", math.nan, math.nan, time_s)
            if depth > self.peaks["penetration"].value:
                self._record("penetration", depth, self._pair(deepest))
            if depth > b.penetration_m:
                self._fault(self._pair(deepest), "penetration", depth, b.penetration_m, time_s)

    def peak_values(self) -> dict[str, float]:
        """Largest object speed [m/s], joint speed [rad/s] and penetration [m] since the last
        reset."""
        return {"speed_m_s": self.peaks["speed"].value,
                "joint_speed_rad_s": self.peaks["joint-speed"].value,
                "penetration_m": self.peaks["penetration"].value}

    # -- helpers -------------------------------------------------------------------------------
    def _record(self, quantity: str, value: float, body: str) -> None:
        peak = self.peaks[quantity]
        if value > peak.value:
            peak.value, peak.body = float(value), body

    def _fault(self, body: str, quantity: str, value: float, bound: float, time_s: float):
        self.fault = PhysicsFault(body, quantity, float(value), float(bound), float(time_s))
        raise self.fault

    def _pair(self, point) -> str:
        return f"{self.body_name(point[1], point[3])} / {self.body_name(point[2], point[4])}"

    def body_name(self, body_id: int, link: int = -1) -> str:
        """A readable name for a PyBullet body (and robot link)."""
        w = self.world
        if body_id == w.robot_id:
            return next((n for n, i in w.link_index.items() if i == link), f"robot link {link}")
        if body_id == w.table_id:
            return "table"
        if body_id in (getattr(w, "floor_id", None), getattr(w, "robot_floor_id", None)):
            return "floor"
        return next((inst for inst, h in w.objects.items() if h.body_id == body_id),
                    f"body {body_id}")
