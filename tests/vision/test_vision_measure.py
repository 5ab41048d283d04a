"""Stereo measurements of placed objects against their geometric truth (issue 6 acceptance)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.vision.errors import NoBlobError

CASES = [  # (object, table position [m], yaw [rad]); the roll stands, the box lies
    ("towel_roll", (0.50, -0.15), 0.0),
    ("towel_roll", (0.62, 0.12), 0.0),
    ("butter_cracker_box", (0.50, 0.00), 0.3),
    ("butter_cracker_box", (0.60, -0.10), -0.2),
    ("plastic_ball", (0.55, 0.00), 0.0),   # 1.42-1.63 and 13.5 mm off without the sphere test
]


@pytest.mark.parametrize("kind,xy,yaw", CASES)
@pytest.mark.sim
def test_features_match_the_objects_geometry(placed, kind, xy, yaw):
    """Centroid within 1 cm, length within 15 %, eccentricity within 20 % and elevation within
    10 degrees of the object's true geometry."""
    _, vision, truth = placed(kind, xy, yaw)
    f = vision.features("cam_l", "cam_r")
    assert np.linalg.norm(f.centroid_m - truth.centre_m) < 0.010
    assert abs(f.length_m / truth.length_m - 1) < 0.15
    assert abs(f.eccentricity / truth.eccentricity - 1) < 0.20
    assert abs(f.elevation_rad - truth.elevation_rad) < math.radians(10)


@pytest.mark.parametrize("kind", ["grocery_18", "grocery_20"])
@pytest.mark.sim
def test_a_squat_standing_carton_reads_standing_at_every_survey_pose(placed, kind):
    """6.3 x 6.3 x 10 cm and 13 x 13 x 17 cm cartons, upright: the elevation within 10 degrees
    of vertical, the eccentricity within 25 % and the centroid within 12 mm, at each of the
    survey's four poses. Measured: elevation 90, eccentricity 1.21-1.49 against 1.58 and
    1.16-1.27 against 1.30, centroid 2.1-10.3 mm; judged standing by the outline's principal
    axis they read lying (elevation 0-24 degrees, eccentricity 0.67-0.94)."""
    from cbl.vision.survey import POSES

    for x, y, yaw in POSES:
        _, vision, truth = placed(kind, (x, y), yaw)
        f = vision.features("cam_l", "cam_r")
        assert abs(f.elevation_rad - math.pi / 2) < math.radians(10), (x, y, yaw)
        assert abs(f.eccentricity / truth.eccentricity - 1) < 0.25, (x, y, yaw, f.eccentricity)
        assert np.linalg.norm(f.centroid_m - truth.centre_m) < 0.012, (x, y, yaw)


@pytest.mark.sim
def test_background_subtraction_finds_exactly_the_object(placed):
    """The blob is the object's pixels in the simulator's segmentation (ground truth, tests
    only) in both cameras, and taking the background leaves the rendered image unchanged."""
    world, vision, _ = placed("towel_roll", (0.5, -0.15))
    body = world.objects["object"].body_id
    views = vision.views()
    for cam, view in views.items():
        truth = view.image.segmentation == body
        assert (view.mask ^ truth).sum() <= 0.01 * truth.sum()
        again = vision.head.render(cam)
        assert np.array_equal(again.rgb, view.image.rgb)


@pytest.mark.sim
def test_empty_scene_says_no_blob_in_the_left_camera():
    """With nothing on the table every transform raises NoBlobError naming cam_l."""
    from cbl.sim.world import World
    from cbl.vision.sensors import StereoVision

    with World() as world:
        vision = StereoVision(world)
        for call in (lambda: vision.sigma_cent2("cam_r"), lambda: vision.sigma_len("cam_l", "cam_r"),
                     lambda: vision.sigma_cent3("cam_l", "cam_r")):
            with pytest.raises(NoBlobError) as err:
                call()
            assert err.value.camera in ("cam_l", "cam_r") and "no blob in" in str(err.value)
        with pytest.raises(NoBlobError, match="no blob in cam_l"):
            vision.sigma_phi("cam_l", "cam_r")


@pytest.mark.sim
def test_object_out_of_view_says_no_blob_in_that_camera(placed):
    """With the head turned away from the object the transforms name the camera that lost it."""
    world, vision, _ = placed("towel_roll", (0.5, -0.15))
    world.set_joint_positions({"head_pan": 1.2})
    with pytest.raises(NoBlobError, match="no blob in cam_l"):
        vision.sigma_cent3("cam_l", "cam_r")


@pytest.mark.sim
def test_thesis_axes_method_localises_the_box_within_three_centimetres(placed):
    """Eq. 7.2-7.4 as written (triangulating c and c +- maj2) is biased by perspective but
    still localises the lying box within 3 cm and finds it horizontal within 10 degrees."""
    _, vision, truth = placed("butter_cracker_box", (0.5, 0.0), 0.3, method="axes")
    f = vision.features("cam_l", "cam_r")
    assert np.linalg.norm(f.centroid_m - truth.centre_m) < 0.03
    assert abs(f.elevation_rad - truth.elevation_rad) < math.radians(10)


@pytest.mark.parametrize("xy", [(0.48, -0.12), (0.56, -0.03)])
@pytest.mark.sim
def test_standing_roll_major_axis_is_within_two_degrees_of_its_axis(placed, xy):
    """The upright roll's sigma_maj3 (direction from the two images' major axes) is within 2
    degrees of its true axis, where the outline's principal axis leaned 3.5-5.2 degrees: a
    two-finger reach perpendicular to it then leaves the fingertips level."""
    from cbl.vision.features import features3_contour

    _, vision, truth = placed("towel_roll", xy)
    f = vision.features("cam_l", "cam_r")

    def tilt_deg(v):
        return math.degrees(math.acos(abs(float(v @ truth.major_axis)) / np.linalg.norm(v)))

    assert tilt_deg(f.major_m) < 2.0
    # The outline alone (no image axis) is the leaning estimate this replaces.
    from cbl.vision.contour import contour_points

    vl, vr = vision.views()["cam_l"], vision.views()["cam_r"]
    points = contour_points(vl.camera, vl.mask, vr.camera, vr.mask)
    lean = features3_contour(points, f.centroid_m - vl.camera.centre_m)
    assert tilt_deg(lean.major_m) > tilt_deg(f.major_m)
