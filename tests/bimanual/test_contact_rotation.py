"""The ball's rotation from the displacement of its held contacts (section 5.5.3)."""

import math

import numpy as np
import pytest

from cbl.bimanual.contact_rotation import ContactView, contact_rotation_deg
from cbl.bimanual.mdp import ACTIONS

R = 0.18


def _at(centre, angle_deg):
    """A contact on the ball at ``angle_deg`` in the frontal plane (counter-clockwise about +x
    from +y), with the fingertip normal pointing at the centre."""
    a = math.radians(angle_deg)
    u = np.array([0.0, math.cos(a), math.sin(a)])
    return tuple(np.asarray(centre) + R * u), tuple(-u)


def test_held_hands_turn_with_the_ball_and_a_sliding_hand_is_ignored():
    c0, c1 = (0.5, 0.0, 1.25), (0.52, 0.01, 1.24)  # the ball also moves a little
    before = ContactView({"left": (_at(c0, -90),), "right": (_at(c0, 0), _at(c0, 10))})
    after = ContactView({"left": (_at(c1, -60),), "right": (_at(c1, 90), _at(c1, 100))})
    assert contact_rotation_deg(before, after, ["left"], R) == pytest.approx(30.0)
    assert contact_rotation_deg(before, after, ["left", "right"], R) == pytest.approx(60.0)
    np.testing.assert_allclose(after.centre_m(R), c1, atol=1e-12)


def test_no_held_contact_is_no_measurement_and_angles_wrap():
    c = (0.0, 0.0, 0.0)
    before = ContactView({"left": (_at(c, 170),), "right": ()})
    after = ContactView({"left": (_at(c, -170),), "right": (_at(c, 0),)})
    assert contact_rotation_deg(before, after, ["right"], R) is None
    assert contact_rotation_deg(before, after, ["left"], R) == pytest.approx(20.0)


def test_every_slide_names_the_hand_it_slides():
    for a in ACTIONS:
        slides = "slide" in a.name or "grasp" in a.name
        assert bool(a.slides) == slides and set(a.held) | set(a.slides) == {"left", "right"}
