"""Cost of the simulated Dexter's basic operations (a benchmark, not a timed test).

Prints: one physics step (no servo), one servo + physics step, one full sensor read (all six
load cells with contact estimation), one stereo render at the vision resolution, and the
real-time factor of the towel-roll scene with both arms servoing along a trajectory.

Run: .venv/bin/python benchmarks/sim_bench.py
"""

from __future__ import annotations

import math
import time
from pathlib import Path

from cbl.sim.camera import StereoHead
from cbl.sim.loadcell import LoadCells
from cbl.sim.scene_world import SceneWorld
from cbl.world.scene import load_scene
from timing import per_call  # benchmarks/timing.py, next to this script

SCENE = Path(__file__).resolve().parents[1] / "scenes" / "towel_roll.json"


def main() -> None:
    sw = SceneWorld(load_scene(SCENE))
    world, servo = sw.world, sw.servo
    stepped = per_call(lambda: world.step(1), 2000)
    servo_only = per_call(servo._apply, 2000)
    sw.reset()
    physics = stepped - servo_only
    cells = LoadCells(world)
    sensors = per_call(cells.read_all, 2000)
    head = StereoHead(world)
    stereo = per_call(head.render_stereo, 30)
    single = per_call(lambda: head.render("cam_l"), 30)

    sw.reset()
    start = {d: servo.target[d] for d in servo.target}
    arm = [d for d in start if d.startswith(("left_j", "right_j"))]
    duration_s, period = 3.0, 10
    t = time.perf_counter()
    for k in range(int(duration_s / world.timestep_s / period)):
        phase = 2 * math.pi * k * period * world.timestep_s / duration_s
        servo.command({d: start[d] + 0.15 * math.sin(phase) for d in arm})
        world.step(period)
    wall = time.perf_counter() - t
    print(f"physics step (stepSimulation)          {1e3 * physics:7.3f} ms")
    print(f"servo control law (PD + gravity comp)  {1e3 * servo_only:7.3f} ms")
    print(f"servo + physics step (1 ms sim)        {1e3 * stepped:7.3f} ms")
    print(f"full sensor read (6 load cells)        {1e3 * sensors:7.3f} ms")
    print(f"stereo render {head.width_px}x{head.height_px} (both cameras)  "
          f"{1e3 * stereo:7.3f} ms  (one camera {1e3 * single:.1f} ms)")
    print(f"real-time factor, both arms servoing   {duration_s / wall:7.2f} x")
    sw.close()


if __name__ == "__main__":
    main()
