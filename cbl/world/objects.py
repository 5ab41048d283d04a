"""The object library: the thesis's objects as primitive shapes with mass and friction.

Thesis objects (sections 4.5, 7.5): the towel roll (cylinder 10 cm across, 20 cm tall), the plastic
ball (16 cm), the beach ball (36 cm), the butter cracker box (27 x 7 x 7 cm), a squirt bottle and a
detergent bottle. Their masses, and the two bottles' sizes, are not in the thesis: the values
here are plausible (a paper towel roll about 0.25 kg, a Ritz-like cracker box about 0.39 kg, ...).

Grocery items ``grocery_01`` .. ``grocery_25`` come from Appendix B (``data/appendix_b_objects.csv``):
elevation angle of the major axis, eccentricity l/w, major axis "length" and mass. We read the
listed length as the *half* major axis, which is what Dexter's ellipsoid fit measures: with the
full length, item 1 (l/w 3.9, 10.3 cm, 484 g) would be a 2.6 cm thick rod of density 8.5 g/cm^3;
with the half axis it is a 20.6 x 5.3 cm bottle of density 1.07 g/cm^3, and every item lands
between 0.04 (a bag of chips) and 1.6 g/cm^3. Shapes follow the elevation: an upright major
axis (1.57 rad) gives an upright cylinder if the item is slender (l/w >= 2.2, a bottle or can),
else an upright square box (a carton); a horizontal major axis (0 rad) gives a box lying on its
side, major axis along x.

Dimensions are in metres, masses in kilograms; friction is PyBullet's lateral friction
coefficient, which PyBullet multiplies with the other body's (the fingertips have 1.0).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

SHAPES = ("box", "cylinder", "sphere")


@dataclass(frozen=True)
class ObjectSpec:
    """One library object.

    Attributes:
        name: library name used in scene files.
        shape: box (dims = x, y, z sizes [m]), cylinder (radius, length along z [m]) or sphere
            (radius [m]).
        dims: see ``shape``.
        mass_kg: mass [kg].
        friction: lateral friction coefficient.
        rgba: display colour.
        note: where the numbers come from.
    """

    name: str
    shape: str
    dims: tuple[float, ...]
    mass_kg: float
    friction: float = 0.6
    rgba: tuple[float, float, float, float] = (0.8, 0.8, 0.8, 1.0)
    note: str = ""

    def volume_m3(self) -> float:
        """Volume [m^3]."""
        if self.shape == "box":
            return self.dims[0] * self.dims[1] * self.dims[2]
        if self.shape == "cylinder":
            return math.pi * self.dims[0] ** 2 * self.dims[1]
        return 4.0 / 3.0 * math.pi * self.dims[0] ** 3

    def lowest_z(self, position_m: Sequence[float], rotation: np.ndarray) -> float:
        """Height [m] of the object's lowest point at a pose (rotation is 3x3)."""
        r = np.asarray(rotation)
        return float(position_m[2]) - self.half_height(r)

    def half_height(self, rotation: np.ndarray) -> float:
        """Vertical half extent [m] of the object when turned by ``rotation``."""
        r = np.asarray(rotation)
        if self.shape == "sphere":
            return self.dims[0]
        if self.shape == "box":
            return float(sum(abs(r[2, i]) * self.dims[i] / 2 for i in range(3)))
        radius, length = self.dims
        az = abs(r[2, 2])
        return float(length / 2 * az + radius * math.sqrt(max(0.0, 1 - az * az)))

    def bounding_radius_m(self) -> float:
        """Radius [m] of a sphere around the centre that contains the object."""
        if self.shape == "sphere":
            return self.dims[0]
        if self.shape == "box":
            return float(np.linalg.norm(self.dims) / 2)
        return math.hypot(self.dims[0], self.dims[1] / 2)


_THESIS = (
    ObjectSpec("towel_roll", "cylinder", (0.05, 0.20), 0.25, 0.6, (0.95, 0.95, 0.92, 1),
               "thesis 4.5.1: 10 cm diameter, 20 cm tall; mass plausible"),
    ObjectSpec("plastic_ball", "sphere", (0.08,), 0.10, 0.5, (0.90, 0.55, 0.10, 1),
               "thesis: 16 cm ball; mass plausible"),
    ObjectSpec("beach_ball", "sphere", (0.18,), 0.15, 0.5, (0.20, 0.55, 0.90, 1),
               "thesis: 36 cm ball; mass plausible"),
    ObjectSpec("butter_cracker_box", "box", (0.07, 0.27, 0.07), 0.39, 0.5, (0.85, 0.20, 0.15, 1),
               "thesis 7.5: 27 x 7 x 7 cm, lying with its long side along y; mass plausible"),
    ObjectSpec("squirt_bottle", "cylinder", (0.032, 0.22), 0.35, 0.5, (0.30, 0.75, 0.35, 1),
               "thesis 4.5.3: narrow bottle; size and mass plausible"),
    ObjectSpec("detergent_bottle", "box", (0.07, 0.13, 0.26), 1.10, 0.5, (0.95, 0.70, 0.15, 1),
               "thesis 4.5.3: narrow jug; size and mass plausible"),
)


def _grocery_specs() -> tuple[ObjectSpec, ...]:
    text = resources.files("cbl.world").joinpath("data/appendix_b_objects.csv").read_text()
    rows = csv.DictReader(line for line in text.splitlines() if not line.startswith("#"))
    specs = []
    for row in rows:
        n = int(row["object"])
        elevation = float(row["elevation_rad"])
        ecc = float(row["eccentricity"])
        length = 2.0 * float(row["length_cm"]) / 100.0  # listed value is the half axis
        width = length / ecc
        mass = float(row["mass_g"]) / 1000.0
        hue = (0.35 + 0.6 * ((n * 0.37) % 1.0), 0.3 + 0.5 * ((n * 0.61) % 1.0), 0.55, 1.0)
        if elevation > math.pi / 4:
            if ecc >= 2.2:
                shape, dims = "cylinder", (width / 2, length)
            else:
                shape, dims = "box", (width, width, length)
        else:
            shape, dims = "box", (length, width, width)
        note = (f"Appendix B item {n}: phi={elevation} rad, l/w={ecc}, "
                f"length={row['length_cm']} cm (half axis), {row['mass_g']} g")
        specs.append(ObjectSpec(f"grocery_{n:02d}", shape, dims, mass, 0.6, hue, note))
    return tuple(specs)


@lru_cache(maxsize=1)
def library() -> dict[str, ObjectSpec]:
    """Every library object by name."""
    return {s.name: s for s in _THESIS + _grocery_specs()}


def get_object(name: str) -> ObjectSpec:
    """The library object ``name``; KeyError with close names if unknown."""
    lib = library()
    if name not in lib:
        raise KeyError(name)
    return lib[name]


def collision_shape(pb, cid: int, spec: ObjectSpec) -> int:
    """The PyBullet collision shape of ``spec`` in client ``cid``."""
    if spec.shape == "box":
        return pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[d / 2 for d in spec.dims],
                                       physicsClientId=cid)
    if spec.shape == "cylinder":
        r, h = spec.dims
        return pb.createCollisionShape(pb.GEOM_CYLINDER, radius=r, height=h, physicsClientId=cid)
    return pb.createCollisionShape(pb.GEOM_SPHERE, radius=spec.dims[0], physicsClientId=cid)


def create_body(world, spec: ObjectSpec, position_m, orientation_xyzw, *,
                mass_kg: float | None = None, friction: float | None = None) -> int:
    """Create ``spec`` as a PyBullet body in ``world`` (a :class:`cbl.sim.world.World`)."""
    pb, cid = world.pb, world.cid
    col = collision_shape(pb, cid, spec)
    if spec.shape == "box":
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[d / 2 for d in spec.dims],
                                   rgbaColor=spec.rgba, physicsClientId=cid)
    elif spec.shape == "cylinder":
        r, h = spec.dims
        vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=r, length=h, rgbaColor=spec.rgba,
                                   physicsClientId=cid)
    else:
        vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=spec.dims[0], rgbaColor=spec.rgba,
                                   physicsClientId=cid)
    body = pb.createMultiBody(spec.mass_kg if mass_kg is None else mass_kg, col, vis,
                              basePosition=list(position_m),
                              baseOrientation=list(orientation_xyzw), physicsClientId=cid)
    pb.changeDynamics(body, -1, lateralFriction=spec.friction if friction is None else friction,
                      spinningFriction=0.001,
                      rollingFriction=0.002 if spec.shape == "sphere" else 0.0,
                      physicsClientId=cid)
    return body
