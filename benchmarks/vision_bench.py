"""Cost of the vision layer's stages on the towel roll (a benchmark, not a timed test).

Prints the time of one head-camera render, a background render pair (cached afterwards), and
per camera pair: segmentation + moments (sigma_cent2/maj2/min2), the outline stereo points,
the 3-D features (sigma_cent3 ... sigma_len), and the eq. 7.2-7.4 axes method; then the whole
sensor read from a fresh world state, and the pan-tilt image Jacobian.

Run: .venv/bin/python benchmarks/vision_bench.py
"""

from __future__ import annotations

import time

from cbl.vision.contour import contour_points
from cbl.vision.features import features3, features3_contour
from cbl.vision.head import head_axes, image_jacobian
from cbl.vision.placement import place_object
from cbl.vision.sensors import StereoVision, measure_view
from timing import per_call  # benchmarks/timing.py, next to this script


def main() -> None:
    world, _, _ = place_object("towel_roll", (0.5, -0.15))
    vision = StereoVision(world)
    head, bg = vision.head, vision.background
    render = per_call(lambda: head.render("cam_l"), 10)
    t = time.perf_counter()
    bg.image("cam_l")
    background = time.perf_counter() - t
    imgs = {c: head.render(c) for c in ("cam_l", "cam_r")}
    seg = per_call(lambda: [measure_view(c, imgs[c], bg.image(c)) for c in imgs], 20) / 2
    views = {c: measure_view(c, imgs[c], bg.image(c)) for c in imgs}
    vl, vr = views["cam_l"], views["cam_r"]
    outline = per_call(lambda: contour_points(vl.camera, vl.mask, vr.camera, vr.mask), 20)
    pts = contour_points(vl.camera, vl.mask, vr.camera, vr.mask)
    feats = per_call(lambda: features3_contour(pts, [1.0, 0.0, -1.0]), 20)
    axes = per_call(lambda: features3(vl.camera, vl.blob, vr.camera, vr.blob), 200)

    def fresh():
        vision._key = None
        return vision.sigma_cent3("cam_l", "cam_r")

    full = per_call(fresh, 5)
    jac = per_call(lambda: image_jacobian(vl.camera, [0.5, -0.15, 0.85], head_axes(world)), 200)
    cached = per_call(lambda: vision.sigma_len("cam_l", "cam_r"), 20)
    world.close()
    print(f"one head camera render (TinyRenderer, 320x240)     {1e3 * render:7.2f} ms")
    print(f"background pair, first use per head pose            {1e3 * background:7.2f} ms")
    print(f"segment + moments, one image (sigma_*2)             {1e3 * seg:7.2f} ms")
    print(f"outline stereo points ({len(pts):3d} pts)                {1e3 * outline:7.2f} ms")
    print(f"3-D features from the outline (sigma_*3, ecc..)     {1e3 * feats:7.2f} ms")
    print(f"3-D features, eq. 7.2-7.4 axes method               {1e3 * axes:7.3f} ms")
    print(f"sigma_cent3, new world state (2 renders + all)      {1e3 * full:7.2f} ms")
    print(f"any sigma in the same state (cached)                {1e3 * cached:7.3f} ms")
    print(f"pan-tilt image Jacobian (tau_p(head))               {1e3 * jac:7.3f} ms")


if __name__ == "__main__":
    main()
