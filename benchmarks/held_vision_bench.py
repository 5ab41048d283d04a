"""Cost of one held stereo frame (what the runtime's vision sensors read at 10 Hz) with windows
around the last blobs against whole-image renders, on the towel roll while the right arm moves
(the robot's pixels change every frame). A benchmark, not a timed test.

    .venv/bin/python benchmarks/held_vision_bench.py

Both run in the same process on the same world states, interleaved frame by frame; printed: the
median CPU time of a frame each way, the speed-up, the renders taken, and the largest
difference of sigma_cent3 between the two.
"""

from __future__ import annotations

import os
import statistics
import time

import numpy as np

from cbl.vision.held import HeldStereoVision
from cbl.vision.placement import place_object

FRAMES = 12


def main() -> None:
    world, servo, _ = place_object("towel_roll", (0.5, -0.15))
    whole = HeldStereoVision(world, window_margin_px=None)
    windowed = HeldStereoVision(world)
    cost: dict[str, list[float]] = {"whole": [], "window": []}
    worst = 0.0
    for i in range(FRAMES):
        servo.command({"right_j1": servo.target["right_j1"] + 0.01, "right_j4": servo.target["right_j4"] - 0.01})
        world.step(100)  # 0.1 s: a new frame for both
        values = {}
        for name, v in (("whole", whole), ("window", windowed)):
            t = time.process_time()
            values[name] = v.sigma_cent3("cam_l", "cam_r")
            if i > 0:  # the first frame of each renders whole images
                cost[name].append(time.process_time() - t)
        worst = max(worst, float(np.max(np.abs(values["whole"] - values["window"]))))
    world.close()
    a, b = statistics.median(cost["whole"]), statistics.median(cost["window"])
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {FRAMES - 1} frames each, interleaved")
    print(f"held stereo frame, whole images   {1e3 * a:7.1f} ms CPU ({whole.background.renders} background renders)")
    print(f"held stereo frame, blob windows   {1e3 * b:7.1f} ms CPU ({windowed.background.renders} background renders)")
    print(f"speed-up {a / b:.1f}x; largest sigma_cent3 difference {1e3 * worst:.3f} mm")


if __name__ == "__main__":
    main()
