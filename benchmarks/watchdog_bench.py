"""Per-step cost of the physics watchdog (a benchmark, not a timed test).

Builds the towel-roll scene with the right hand's three fingertips pressing the roll (so the
watchdog reads a realistic contact list), then times blocks of physics steps with the watchdog's
check and without it, interleaved (ABAB...) so that load from other processes falls on both
alike. Prints the median per-step cost of each, the difference and the watchdog's share.

Run: .venv/bin/python benchmarks/watchdog_bench.py [--blocks 40] [--steps 100]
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
    ap.add_argument("--blocks", type=int, default=40)
    ap.add_argument("--steps", type=int, default=100)
    args = ap.parse_args()
    sw = SceneWorld(load_scene(SCENE))
    world, servo = sw.world, sw.servo
    # Close the right hand so the scene has robot, object and table contacts to scan.
    servo.command({f"right_{f}": 1.6 for f in ("f1", "f2", "f3")})
    world.settle(1.0)
    check = world.watchdog.check
    times: dict[str, list[float]] = {"with": [], "without": []}
    contacts = len(world.pb.getContactPoints(physicsClientId=world.cid))
    for b in range(2 * args.blocks):
        key = "with" if b % 2 == 0 else "without"
        world.watchdog.check = check if key == "with" else (lambda t: None)
        t0 = time.perf_counter()
        world.step(args.steps)
        times[key].append((time.perf_counter() - t0) / args.steps)
    world.watchdog.check = check
    med = {k: statistics.median(v) * 1e6 for k, v in times.items()}
    print(f"{contacts} contact points; per physics step (servo included), median of "
          f"{args.blocks} interleaved blocks of {args.steps}: with watchdog {med['with']:.0f} us, "
          f"without {med['without']:.0f} us; watchdog {med['with'] - med['without']:.0f} us "
          f"({(med['with'] - med['without']) / med['without']:.1%})")
    sw.close()


if __name__ == "__main__":
    main()
