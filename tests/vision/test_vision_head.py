"""The pan-tilt unit: image Jacobian against finite differences, and the look-at helper."""

from __future__ import annotations

import pytest
import numpy as np

from cbl.vision.head import head_axes, image_jacobian, look_at
from cbl.vision.triangulate import PinholeCamera


def _camera(head, name):
    t = np.linalg.inv(head.camera_to_world(name))
    return PinholeCamera(name, head.intrinsics, t)


@pytest.mark.sim
def test_image_jacobian_matches_finite_differences():
    """d(u, v)/d(pan, tilt) of world points agrees with central differences of the simulated
    head's camera poses to 0.1 % at seeded random head poses."""
    from cbl.sim.camera import StereoHead
    from cbl.sim.world import World

    rng = np.random.default_rng(7)
    with World() as world:
        head = StereoHead(world)
        for _ in range(4):
            pan, tilt = rng.uniform(-0.4, 0.4), rng.uniform(0.5, 1.0)
            world.set_joint_positions({"head_pan": pan, "head_tilt": tilt})
            point = np.array([rng.uniform(0.4, 0.8), rng.uniform(-0.3, 0.3), 0.8])
            for name in ("cam_l", "cam_r"):
                jac = image_jacobian(_camera(head, name), point, head_axes(world))
                eps = 1e-3  # PyBullet link poses are float32-accurate: no smaller
                numeric = np.zeros((2, 2))
                for j, joint in enumerate(("head_pan", "head_tilt")):
                    q0 = {"head_pan": pan, "head_tilt": tilt}
                    cols = []
                    for sgn in (1, -1):
                        world.set_joint_positions({**q0, joint: q0[joint] + sgn * eps})
                        cols.append(_camera(head, name).project(point))
                    numeric[:, j] = (cols[0] - cols[1]) / (2 * eps)
                    world.set_joint_positions(q0)
                assert np.allclose(jac, numeric, rtol=1e-3, atol=0.05)


@pytest.mark.sim
def test_look_at_centres_the_point_between_the_two_images():
    """After look_at a point projects onto the image centre's row in both cameras, and
    symmetrically about the centre column."""
    from cbl.sim.camera import StereoHead
    from cbl.sim.world import World

    with World() as world:
        head = StereoHead(world)
        target = np.array([0.6, -0.2, 0.85])
        look_at(world, target)
        ul = _camera(head, "cam_l").project(target)
        ur = _camera(head, "cam_r").project(target)
        assert abs(ul[1] - 120) < 0.5 and abs(ur[1] - 120) < 0.5
        assert abs((ul[0] + ur[0]) / 2 - 160) < 0.5
