"""Per-step cost of the physics watchdog (a benchmark, not a timed test).

Builds the towel-roll scene with the right hand closed (so the watchdog reads a contact list),
then times control periods as the runtime runs them (read the joints, then five 1 ms physics
steps with the servo) with the watchdog's check and without it, alternating period by period so
that load from other processes falls on both alike. Medians, not means: on a shared machine a
few periods in a thousand are preempted for milliseconds and would dominate a mean. Without the
watchdog the servo and the runtime read the joint states themselves; with it, the watchdog's read
serves them. Also prints the median cost of the check alone (its own joint read included).

Run: .venv/bin/python benchmarks/watchdog_bench.py [--periods 2000]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import load_scene

SCENE = Path(__file__).resolve().parents[1] / "scenes" / "towel_roll.json"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--periods", type=int, default=2000)
    args = ap.parse_args()
    sw = SceneWorld(load_scene(SCENE))
    world, servo = sw.world, sw.servo
    servo.command({f"right_{f}": 1.6 for f in ("f1", "f2", "f3")})
    world.settle(1.0)
    check = world.watchdog.check
    off = lambda t: None  # noqa: E731
    times: dict[str, list[float]] = {"with": [], "without": [], "check": []}
    contacts = len(world.pb.getContactPoints(physicsClientId=world.cid))
    for i in range(2 * args.periods):
        key = "with" if i % 2 == 0 else "without"
        world.watchdog.check = check if key == "with" else off
        t0 = time.perf_counter()
        world.joint_state()
        world.step(5)
        times[key].append((time.perf_counter() - t0) / 5)
    world.watchdog.check = check
    for _ in range(args.periods):
        world.step(1)
        world._joints = None  # as right after a physics step
        t0 = time.perf_counter()
        check(world.time_s)
        times["check"].append(time.perf_counter() - t0)
    med = {k: statistics.median(v) * 1e6 for k, v in times.items()}
    print(f"{contacts} contact points; per physics step, median over {args.periods} alternating "
          f"5-step control periods (servo included): with watchdog {med['with']:.0f} us, without "
          f"{med['without']:.0f} us, difference {med['with'] - med['without']:.1f} us "
          f"({(med['with'] - med['without']) / med['without']:.1%}); the check alone "
          f"{med['check']:.0f} us")
    sw.close()


if __name__ == "__main__":
    main()
