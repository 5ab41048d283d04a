"""Measure library objects at a few table poses against truth and Appendix B (section 7.5).

Each object is placed alone on the table, the head looks at it (by geometry), and both
methods measure it: the outline method the sensors use and eq. 7.2-7.4 as written.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from importlib import resources

import numpy as np

from cbl.errors import PhysicsFault
from cbl.vision.errors import VisionError
from cbl.vision.features import features3
from cbl.vision.placement import place_object, truth_of
from cbl.vision.sensors import StereoVision, ellipse
from cbl.world.objects import get_object

# Table x, y [m], yaw [rad]. Between the hands (fingertips hang at x 0.45, y +-0.25, 6 cm
# above the table in the ready pose), where no hand or forearm hides the object from the head.
POSES: tuple[tuple[float, float, float], ...] = (
    (0.55, 0.0, 0.0), (0.65, 0.08, 0.5), (0.50, -0.08, -0.4), (0.70, -0.05, 1.2))


@dataclass(frozen=True)
class Measurement:
    """One object at one pose: measured features, truth, and Appendix B's listing.

    Lengths [m], angles [rad]; ``error`` holds the vision error message if it failed.
    Appendix B fields are None except for the grocery items; ``appendix_length_m`` is the
    listed length doubled (the listing is read as the half axis, see cbl.world.objects).
    """

    object: str
    x_m: float
    y_m: float
    yaw_rad: float
    centroid_error_m: float | None
    axes_centroid_error_m: float | None
    elevation_rad: float | None
    eccentricity: float | None
    length_m: float | None
    true_elevation_rad: float
    true_eccentricity: float
    true_length_m: float
    appendix_elevation_rad: float | None = None
    appendix_eccentricity: float | None = None
    appendix_length_m: float | None = None
    error: str | None = None

    def to_dict(self) -> dict:
        """Plain dictionary for JSON."""
        return asdict(self)


def appendix_b() -> dict[str, tuple[float, float, float]]:
    """grocery_NN -> (elevation [rad], eccentricity, listed length doubled [m])."""
    text = resources.files("cbl.world").joinpath("data/appendix_b_objects.csv").read_text()
    rows = csv.DictReader(line for line in text.splitlines() if not line.startswith("#"))
    return {f"grocery_{int(r['object']):02d}": (float(r["elevation_rad"]),
                                                 float(r["eccentricity"]),
                                                 2 * float(r["length_cm"]) / 100)
            for r in rows}


def measure_object(kind: str, pose: tuple[float, float, float]) -> Measurement:
    """Place ``kind`` at ``pose`` and measure it with both methods. A pose where the object
    cannot rest (a physics fault while it settles: the 36 cm beach ball between the hands
    presses into the right palm) is a failed measurement with the fault as its error."""
    x, y, yaw = pose
    book = appendix_b().get(kind, (None, None, None))
    base = dict(object=kind, x_m=x, y_m=y, yaw_rad=yaw, appendix_elevation_rad=book[0],
                appendix_eccentricity=book[1], appendix_length_m=book[2])
    failed = dict(centroid_error_m=None, axes_centroid_error_m=None, elevation_rad=None,
                  eccentricity=None, length_m=None)
    try:
        world, _, truth = place_object(kind, (x, y), yaw)
    except PhysicsFault as exc:
        t = truth_of(get_object(kind), (x, y, 0.0), np.eye(3))
        return Measurement(**failed, true_elevation_rad=t.elevation_rad, true_eccentricity=t.eccentricity,
                           true_length_m=t.length_m, error=f"physics fault while the object settled: {exc}", **base)
    base.update(true_elevation_rad=truth.elevation_rad, true_eccentricity=truth.eccentricity,
                true_length_m=truth.length_m)
    try:
        vision = StereoVision(world)
        f = vision.features("cam_l", "cam_r")
        vl, vr = vision.views()["cam_l"], vision.views()["cam_r"]
        g = features3(vl.camera, ellipse(vl), vr.camera, ellipse(vr))
        return Measurement(
            centroid_error_m=float(np.linalg.norm(f.centroid_m - truth.centre_m)),
            axes_centroid_error_m=float(np.linalg.norm(g.centroid_m - truth.centre_m)),
            elevation_rad=f.elevation_rad, eccentricity=f.eccentricity, length_m=f.length_m,
            **base)
    except (VisionError, PhysicsFault) as exc:
        return Measurement(**failed, error=str(exc), **base)
    finally:
        world.close()


def survey(kinds: Sequence[str], poses: Sequence[tuple[float, float, float]] = POSES,
           progress: Callable[[str], None] | None = None) -> list[Measurement]:
    """Measure every object at every pose."""
    out = []
    for i, kind in enumerate(kinds):
        for pose in poses:
            out.append(measure_object(kind, pose))
        if progress:
            progress(f"[{i + 1}/{len(kinds)}] {kind}")
    return out


def degrees(rad: float | None) -> float:
    """Radians to degrees (NaN for None)."""
    return math.nan if rad is None else math.degrees(rad)
