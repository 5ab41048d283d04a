"""``cbl scene check SCENE`` and ``cbl scene render SCENE --out FILE.png``.

``check`` validates a scene file (exit 0 OK, 1 with one ``file: field: message`` line per
problem). ``render`` builds the scene in the simulator, lets it settle, and writes a PNG from a
head camera or an outside overview camera. PyBullet is imported only when rendering.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from cbl.errors import SceneError
from cbl.world.scene import load_scene
import io
from cbl.cli.common import write_atomic
from cbl.errors import UsageError
from cbl.sim.camera import StereoHead, overview_pose, render_view
from cbl.sim.scene_world import SceneWorld


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="scene_command", metavar="ACTION")
    check = sub.add_parser("check", help="validate scene files")
    check.add_argument("scenes", nargs="+", metavar="SCENE")
    render = sub.add_parser("render", help="render a scene to a PNG")
    render.add_argument("scene", metavar="SCENE")
    render.add_argument("--out", required=True, metavar="FILE.png")
    render.add_argument("--camera", choices=("cam_l", "cam_r", "overview"), default="overview")
    render.add_argument("--width", type=int, default=640)
    render.add_argument("--height", type=int, default=480)


def _load(path: str):
    try:
        return load_scene(path)
    except SceneError as exc:
        print(str(exc), file=sys.stderr)
        return None


def write_png(image, out: Path) -> None:
    """Write an (H, W, 3) uint8 image as PNG atomically (temp file, then rename)."""
    import matplotlib  # matplotlib is imported where a figure is drawn: its import cost

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt


    out.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    plt.imsave(buf, image, format="png")
    write_atomic(out, buf.getvalue())


def _render(args) -> int:
    if args.width < 16 or args.height < 16 or args.width > 4096 or args.height > 4096:
        raise UsageError("--width and --height must be between 16 and 4096 pixels")
    scene = _load(args.scene)
    if scene is None:
        return 1

    sw = SceneWorld(scene, settle_s=0.5)
    try:
        if args.camera == "overview":
            image = render_view(sw.world, overview_pose(), args.width, args.height, 50.0)
        else:
            image = StereoHead(sw.world, args.width, args.height).render(args.camera)
    finally:
        sw.close()
    write_png(image.rgb, Path(args.out))
    print(f"{args.out}: {args.camera} view of {args.scene} ({args.width}x{args.height})")
    return 0


def run(args) -> int:
    if args.scene_command == "check":
        failed = 0
        for path in args.scenes:
            if _load(path) is None:
                failed += 1
            else:
                print(f"{path}: OK")
        return 1 if failed else 0
    if args.scene_command == "render":
        return _render(args)
    print("cbl scene: error: expected an action: check or render", file=sys.stderr)
    return 2
