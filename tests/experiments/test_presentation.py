"""What a learning experiment shows the robot: schedules, poses and places (no simulation)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbl.errors import UsageError
from cbl.experiments.presentation import TOWEL_ROLL, Shown, jittered, parse_schedule, pose_rpy, scene_of, shown_in
from cbl.robot.transforms import matrix_from_rpy
from cbl.experiments.vision_trials import towel_roll_scene
from cbl.vision.placement import truth_of
from cbl.world.objects import get_object


def test_places_are_seeded_and_within_the_jitter():
    """The object stands within 2 cm of its place, the same for the same (seed, experiment, trial)."""
    ps = [jittered(0, e, t) for e in range(3) for t in range(10)]
    assert all(math.dist(p, (0.53, -0.07)) <= 0.02 + 1e-12 for p in ps)
    assert jittered(0, 1, 2) == jittered(0, 1, 2) != jittered(1, 1, 2)


def test_the_standing_towel_roll_is_the_scene_of_the_section_7_3_runs():
    for e, t in ((0, 0), (2, 9)):
        xy = jittered(1, e, t)
        assert scene_of(TOWEL_ROLL[0], xy).objects == towel_roll_scene(*xy).objects


@pytest.mark.parametrize("name", ["butter_cracker_box", "towel_roll", "squirt_bottle", "detergent_bottle"])
def test_standing_puts_the_longest_dimension_up_and_lying_puts_it_along_y(name):
    spec = get_object(name)
    for pose, axis in (("standing", (0, 0, 1)), ("lying", (0, 1, 0))):
        truth = truth_of(spec, (0, 0, 0), matrix_from_rpy(*pose_rpy(Shown(name, pose))))
        assert abs(float(np.dot(truth.major_axis, axis))) == pytest.approx(1.0)
        scene = scene_of(Shown(name, pose), (0.5, -0.1))
        z = scene.objects[0].position_m[2]
        assert z == pytest.approx(0.75 + 0.001 + spec.half_height(matrix_from_rpy(*pose_rpy(Shown(name, pose)))))


def test_the_cracker_box_rests_on_its_faces():
    lying = scene_of(Shown("butter_cracker_box", "lying"), (0.5, 0.0)).objects[0].position_m[2]
    standing = scene_of(Shown("butter_cracker_box", "standing"), (0.5, 0.0)).objects[0].position_m[2]
    assert lying == pytest.approx(0.75 + 0.035 + 0.001) and standing == pytest.approx(0.75 + 0.135 + 0.001)


def test_a_schedule_shows_its_entries_in_turn():
    schedule = parse_schedule("butter_cracker_box:lying,butter_cracker_box:standing")
    assert [str(shown_in(schedule, t)) for t in range(3)] == [
        "butter_cracker_box:lying", "butter_cracker_box:standing", "butter_cracker_box:lying"]
    assert parse_schedule("towel_roll") == TOWEL_ROLL


@pytest.mark.parametrize("text, message", [
    ("towel_rol", "no library object .towel_rol.; did you mean towel_roll"),
    ("towel_roll:upside", "pose 'upside'"),
    ("plastic_ball:lying", "a sphere has one pose"),
    (" , ", "name at least one object"),
])
def test_a_bad_schedule_is_a_usage_error(text, message):
    with pytest.raises(UsageError, match=message):
        parse_schedule(text)
