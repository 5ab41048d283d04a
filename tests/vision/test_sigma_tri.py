"""The triangulation sensor sigma_tri (section 7.1.1) on the simulated stereo head: eq. 7.2 written
in cbl, ``sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))``, against ``sigma_cent3`` on every
object of the library."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from cbl.compiler import check_expr
from cbl.compiler.vocabulary import load_scope
from cbl.runtime.plan import PlanContext, lower_objective
from cbl.runtime.state import Robot
from cbl.vision.features import features3
from cbl.vision.placement import place_object
from cbl.vision.sensors import StereoVision, ellipse
from cbl.vision.survey import POSES
from cbl.world.objects import library

EQ_7_2 = "phi_p^sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))"
CENT3 = "phi_p^sigma_cent3(cam_l, cam_r)"
# |sigma_tri(sigma_cent2 ...) - true centre| [m]: the image centroid of a blob is not the image
# of the object's centre (perspective of its top face; a ball's near side), which the outline
# method corrects. Measured 4.5-47.3 mm over the 31 library objects at the first survey pose;
# sigma_cent3 lies 5.7-51.3 mm from it (the beach ball's the largest).
BOUND_M = 0.05


def sensor(text: str):
    """The bound sensor of an objective's one primitive, lowered as the runtime lowers it."""
    scope = load_scope(("dexter",))
    typed = check_expr(text, uses=("dexter",))
    assert typed.ok, typed.diagnostics
    (primitive,) = lower_objective(typed.typed, PlanContext(scope))
    return primitive.sensor


def read_both(kind: str):
    """(sigma_tri of the image centroids, sigma_cent3, the true centre) [m] of ``kind`` at the
    first survey pose."""
    x, y, yaw = POSES[0]
    world, servo, truth = place_object(kind, (x, y), yaw)
    try:
        robot = Robot(SimpleNamespace(world=world, servo=servo))
        cycle = robot.sense()
        return sensor(EQ_7_2).read(cycle), sensor(CENT3).read(cycle), truth.centre_m
    finally:
        world.close()


@pytest.mark.sim
def test_eq_7_2_in_cbl_stays_near_the_true_centre_on_the_object_library():
    """For every library object, sigma_tri over the two image centroids lies within 5 cm of the
    object's true centre, and differs from sigma_cent3 (the two are different methods, not one
    value twice)."""
    errors, gaps = {}, {}
    for kind in library():
        tri, cent3, centre = read_both(kind)
        assert tri.shape == (3,) and np.all(np.isfinite(tri))
        errors[kind] = float(np.linalg.norm(tri - centre))
        gaps[kind] = float(np.linalg.norm(tri - cent3))
    worst = max(errors, key=errors.get)
    assert errors[worst] < BOUND_M, f"{worst}: {1e3 * errors[worst]:.1f} mm"
    assert min(gaps.values()) > 0.0


@pytest.mark.sim
def test_eq_7_2_in_cbl_is_the_surveys_literal_centroid():
    """sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) read through the runtime is, to the bit,
    the centroid the survey's eq. 7.2 column triangulates (``features3`` of the two blobs)."""
    x, y, yaw = POSES[0]
    world, servo, _ = place_object("towel_roll", (x, y), yaw)
    try:
        tri = sensor(EQ_7_2).read(Robot(SimpleNamespace(world=world, servo=servo)).sense())
        views = StereoVision(world).views()
        vl, vr = views["cam_l"], views["cam_r"]
        literal = features3(vl.camera, ellipse(vl), vr.camera, ellipse(vr)).centroid_m
    finally:
        world.close()
    assert np.array_equal(tri, literal)
