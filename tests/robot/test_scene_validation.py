"""Scenes the validator must refuse before anything is simulated: interpenetrating objects, an
object under the table top, an absurd mass; each named with its reason."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cbl.world.scene import MAX_MASS_KG, validate_scene_text

ROOT = Path(__file__).resolve().parents[2]


def scene(*objects) -> str:
    """Scene JSON text holding ``objects``."""
    return json.dumps({"schema_version": 1, "objects": list(objects), "robot": {"pose": "ready"}})


ROLL = {"name": "towel_roll", "id": "roll", "position_m": [0.5, -0.15, 0.85]}


def messages(text: str) -> list[tuple[str, str]]:
    """(field, message) of every issue the validator finds in ``text``."""
    scene_, issues = validate_scene_text(text)
    assert (scene_ is None) == bool(issues)
    return [(i.field, i.message) for i in issues]


@pytest.mark.sim
def test_interpenetrating_objects_are_refused_by_name():
    """Two rolls 6 cm apart (radius 5 cm) interpenetrate by 4 cm: refused, naming both."""
    other = {"name": "towel_roll", "id": "roll2", "position_m": [0.56, -0.15, 0.85]}
    found = messages(scene(ROLL, other))
    assert len(found) == 1
    field, message = found[0]
    assert field == "objects[1].position_m"
    assert "roll2 interpenetrates roll" in message and "40.0 mm" in message


@pytest.mark.sim
def test_objects_whose_bounding_spheres_overlap_but_shapes_do_not_pass():
    """Two upright rolls 11 cm apart: their bounding spheres overlap, the cylinders do not."""
    other = {"name": "towel_roll", "id": "roll2", "position_m": [0.61, -0.15, 0.85]}
    assert messages(scene(ROLL, other)) == []


def test_an_object_under_the_table_top_is_refused():
    """A roll standing in the space under the table top is refused with where to put it."""
    under = dict(ROLL, position_m=[0.5, -0.15, 0.4])
    (field, message), = messages(scene(under))
    assert field == "objects[0].position_m"
    assert "roll is under the table top" in message and "z >= 0.850" in message


def test_an_absurd_mass_is_refused():
    """A mass of 1e30 kg is refused naming the object and the largest allowed mass."""
    heavy = dict(ROLL, mass_kg=1e30)
    (field, message), = messages(scene(heavy))
    assert field == "objects[0].mass_kg"
    assert "roll is too heavy" in message and f"at most {MAX_MASS_KG:g} kg" in message


def test_a_heavy_but_possible_mass_passes():
    """A 2 kg roll is a valid scene."""
    assert messages(scene(dict(ROLL, mass_kg=2.0))) == []


@pytest.mark.sim
def test_every_shipped_scene_still_validates():
    """The shipped scenes (groceries with many objects included) pass the new checks."""
    for path in sorted((ROOT / "scenes").glob("*.json")):
        assert messages(path.read_text()) == [], path.name
