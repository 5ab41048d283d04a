"""The physics watchdog: after every physics step, is the simulation still in its valid regime?

Three checks, each a :class:`cbl.errors.PhysicsFault` when it fails:

* ``speed``: the linear speed of an object (its centre of mass) or of a fingertip link over
  :attr:`WatchdogBounds.speed_m_s`. Fingertips stand for the robot's links: they end every
  finger chain, so a joint of the arm or hand that is thrown shows there first, and reading six
  link states costs a fifth of reading all 46;
* ``penetration``: a contact point deeper than :attr:`WatchdogBounds.penetration_m` (PyBullet's
  signed contact distance, negative inside);
* ``non-finite``: a NaN or infinity in an object's pose or velocity or a fingertip's state
  (any non-finite joint of an arm or hand reaches its fingertips).

The bounds are :data:`DEFAULT_BOUNDS`, fixed from data (at least three times the largest value
seen over the normal trials of the grasp experiments; README, "Simulated Dexter") and never
tuned per run. A fault latches: every later step raises it again until the world is restored
from a snapshot, so a step after a blow-up cannot run on a broken state and report a control
outcome. :attr:`Watchdog.peaks` keeps the largest figures since the last reset, which is how the
bounds were measured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cbl.errors import PhysicsFault
from cbl.robot import names


@dataclass(frozen=True)
class WatchdogBounds:
    """What the watchdog accepts.

    Attributes:
        speed_m_s: largest linear speed of an object or a fingertip [m/s].
        penetration_m: deepest contact penetration [m] (a positive depth).
    """

    speed_m_s: float
    penetration_m: float


DEFAULT_BOUNDS = WatchdogBounds(speed_m_s=10.0, penetration_m=0.02)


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
        self.peaks = {"speed": Peak(), "penetration": Peak()}
        self._tips: list[int] = []
        self._tip_names: list[str] = []

    def watch_robot(self) -> None:
        """Start watching the fingertips of the loaded robot."""
        w = self.world
        self._tip_names = [names.tip_link(s, f) for s in names.SIDES for f in names.FINGERS]
        self._tips = [w.link_index[n] for n in self._tip_names]

    def reset(self) -> None:
        """Clear a latched fault and the peaks (the world was restored)."""
        self.fault = None
        self.peaks = {"speed": Peak(), "penetration": Peak()}

    def raise_latched(self) -> None:
        """Raise the fault seen earlier, if any."""
        if self.fault is not None:
            raise self.fault

    def check(self, time_s: float) -> None:
        """Check the state after a step; raises (and latches) :class:`PhysicsFault`."""
        w = self.world
        pb, cid = w.pb, w.cid
        top = 0.0
        top_body = ""
        for inst, handle in w.objects.items():
            pos, orn = pb.getBasePositionAndOrientation(handle.body_id, physicsClientId=cid)
            v, om = pb.getBaseVelocity(handle.body_id, physicsClientId=cid)
            if not math.isfinite(sum(pos) + sum(orn) + sum(v) + sum(om)):
                self._fault(inst, "non-finite", math.nan, math.nan, time_s)
            speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            if speed > top:
                top, top_body = speed, inst
        if self._tips:
            states = pb.getLinkStates(w.robot_id, self._tips, computeLinkVelocity=1,
                                      physicsClientId=cid)
            for name, st in zip(self._tip_names, states):
                v = st[6]
                if not math.isfinite(sum(st[0]) + sum(v) + sum(st[7])):
                    self._fault(name, "non-finite", math.nan, math.nan, time_s)
                speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
                if speed > top:
                    top, top_body = speed, name
        self._record("speed", top, top_body)
        if top > self.bounds.speed_m_s:
            self._fault(top_body, "speed", top, self.bounds.speed_m_s, time_s)
        points = pb.getContactPoints(physicsClientId=cid)
        if points:
            deepest = min(points, key=lambda p: p[8])
            depth = -deepest[8]
            if not math.isfinite(depth):
                self._fault(self._pair(deepest), "non-finite", math.nan, math.nan, time_s)
            if depth > self.peaks["penetration"].value:
                self._record("penetration", depth, self._pair(deepest))
            if depth > self.bounds.penetration_m:
                self._fault(self._pair(deepest), "penetration", depth, self.bounds.penetration_m,
                            time_s)

    def peak_values(self) -> dict[str, float]:
        """Largest speed [m/s] and penetration [m] since the last reset."""
        return {"speed_m_s": self.peaks["speed"].value,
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
        if body_id == getattr(w, "floor_id", None):
            return "floor"
        return next((inst for inst, h in w.objects.items() if h.body_id == body_id),
                    f"body {body_id}")
