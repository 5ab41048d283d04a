"""The grasp effectors' gradients against finite differences of the residuals they descend
(section 4.1.4), on stub load-cell readings (no simulator).

Under Coelho's assumptions a contact moving over the surface turns its normal as on a unit sphere
(eq. 4.3-4.5) and moves its lever arm as on the tangent plane (eq. 4.6-4.8). So on a unit sphere
tau_fr / tau_frx must predict the change of the force residual exactly, and on flat faces tau_mr /
tau_mrx the change of the moment residual; on other convex shapes at least the sign (the thesis:
"the same sign as it would if the object were a sphere"). The controller moves each contact by
minus the transpose of its block times the potential's gradient (eq. 4.13, 4.17): that must lower
the residual.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from cbl.runtime.effectors.grasp import (ForceResidualCartesian, ForceResidualRotation, ForceResidualSurface,
                                         MomentResidualCartesian, MomentResidualRotation, MomentResidualSurface)
from cbl.runtime.linalg import skew, tangent_basis
from cbl.runtime.resources import BoundResource
from cbl.runtime.sensors.residual import ForceResidual, MomentResidual

NAMES = ("r1", "r2", "r3")
RES = tuple(BoundResource(n, "contact", None, ((n, 1.0),)) for n in NAMES)
H = 1e-6


def _cycle(points, normals):
    """Readings of touching contacts at ``points`` pushing along ``normals`` (into the surface)."""
    readings = {n: SimpleNamespace(rotation=np.eye(3), force_n=-np.asarray(nv), moment_nm=np.zeros(3),
                                   estimate=SimpleNamespace(point_world=np.asarray(p, float),
                                                            normal_world=np.asarray(nv, float)),
                                   centre_world=np.asarray(p, float))
                for n, p, nv in zip(NAMES, points, normals)}
    robot = SimpleNamespace(settings=SimpleNamespace(contact_memory_s=0.5))
    return SimpleNamespace(readings=readings, robot=robot, time_s=0.0)


def _sphere(dirs, radius=1.0):
    """Contacts on a sphere at unit directions ``dirs``: points and inward normals."""
    u = [np.asarray(d, float) / np.linalg.norm(d) for d in dirs]
    return [radius * v for v in u], [-v for v in u]


def _on_sphere(point, t, h, radius):
    """Move a contact on the sphere by arc length h along the unit tangent t."""
    u = point / radius
    a = h / radius
    u2 = math.cos(a) * u + math.sin(a) * t
    return radius * u2, -u2


def _eps_fr(points, normals):
    rho = ForceResidual().read(_cycle(points, normals), RES)
    return float(rho @ rho)  # eq. 4.1


def _eps_mr(points, normals, origin):
    """eq. 4.2 about a fixed origin (eq. 4.8 differentiates with the object frame held still)."""
    m = np.sum([np.cross(p - origin, n) for p, n in zip(points, normals)], axis=0)
    return float(m @ m)


def _central(f) -> float:
    """d f(h) / dh at h = 0 by central differences."""
    return (f(H) - f(-H)) / (2 * H)


def _tangents(normals):
    """(contact i, tangent j, unit tangent t) for both tangent-plane directions of every contact."""
    for i, n in enumerate(normals):
        for j, t in enumerate(tangent_basis(n).T):
            yield i, j, t


def _random_dirs(rng, k=3):
    return [rng.normal(size=3) for _ in range(k)]


@pytest.mark.parametrize("seed", range(5))
def test_force_residual_gradient_matches_eq_4_5_on_a_unit_sphere(seed):
    """d eps_fr / d(tangent displacement of contact i) = 2 rho^T block_i (eq. 4.5, 4.12, 4.28),
    by central differences of the sphere's true normals."""
    rng = np.random.default_rng(seed)
    points, normals = _sphere(_random_dirs(rng))
    c = _cycle(points, normals)
    rho = ForceResidual().read(c, RES)
    cart = ForceResidualCartesian().blocks(c, RES)
    surf = ForceResidualSurface().blocks(c, RES)
    for i, j, t in _tangents(normals):

        def eps(h, i=i, t=t):
            p, n = list(points), list(normals)
            p[i], n[i] = _on_sphere(points[i], t, h, 1.0)
            return _eps_fr(p, n)

        numeric = _central(eps)
        assert 2 * rho @ cart[i] @ t == pytest.approx(numeric, abs=1e-6)
        assert 2 * rho @ surf[i][:, j] == pytest.approx(numeric, abs=1e-6)  # surface coordinates


def test_force_residual_gradient_sign_on_a_small_sphere_and_a_cylinder():
    """Off the unit-sphere assumption the prediction keeps its sign (section 4.1.4): a 5 cm
    sphere, and contacts on a vertical 5 cm cylinder's side (normals turn only about its axis)."""
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(20):
        points, normals = _sphere(_random_dirs(rng), radius=0.05)
        c = _cycle(points, normals)
        rho, cart = ForceResidual().read(c, RES), ForceResidualCartesian().blocks(c, RES)
        for i, _, t in _tangents(normals):
            p, n = list(points), list(normals)
            p[i], n[i] = _on_sphere(points[i], t, 1e-5, 0.05)
            change = _eps_fr(p, n) - _eps_fr(points, normals)
            predicted = 2 * rho @ cart[i] @ t
            if abs(predicted) > 1e-3:
                assert np.sign(change) == np.sign(predicted)
                checked += 1
    for _ in range(20):
        angles = rng.uniform(-math.pi, math.pi, 3)
        heights = rng.uniform(0.0, 0.2, 3)
        points = [np.array([0.05 * math.cos(a), 0.05 * math.sin(a), z]) for a, z in zip(angles, heights)]
        normals = [-np.array([math.cos(a), math.sin(a), 0.0]) for a in angles]
        c = _cycle(points, normals)
        rho, cart = ForceResidual().read(c, RES), ForceResidualCartesian().blocks(c, RES)
        for i in range(3):
            t = np.array([-math.sin(angles[i]), math.cos(angles[i]), 0.0])  # around the axis
            a = angles[i] + 1e-5 / 0.05
            n = list(normals)
            n[i] = -np.array([math.cos(a), math.sin(a), 0.0])
            change = _eps_fr(points, n) - _eps_fr(points, normals)
            predicted = 2 * rho @ cart[i] @ t
            if abs(predicted) > 1e-3:
                assert np.sign(change) == np.sign(predicted)
                checked += 1
    assert checked > 100


@pytest.mark.parametrize("seed", range(5))
def test_moment_residual_gradient_matches_eq_4_8_on_flat_faces(seed):
    """Contacts on the faces of a box (their normals do not turn as they slide, the planar
    assumption): d eps_mr / d(tangent displacement) = 2 m^T block_i (eq. 4.8, 4.16, 4.29)."""
    rng = np.random.default_rng(seed)
    faces = [np.array([0, 0, -1.0]), np.array([0, 0, 1.0]), np.array([-1.0, 0, 0])]  # inward normals
    points = [np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0.05]),
              np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), -0.05]),
              np.array([0.05, rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)])]
    origin = np.mean(points, axis=0)
    c = _cycle(points, faces)
    m = np.sum([np.cross(p - origin, n) for p, n in zip(points, faces)], axis=0)
    cart = MomentResidualCartesian().blocks(c, RES)
    surf = MomentResidualSurface().blocks(c, RES)
    for i, j, t in _tangents(faces):

        def eps(h, i=i, t=t):
            p = list(points)
            p[i] = points[i] + h * t
            return _eps_mr(p, faces, origin)

        numeric = _central(eps)
        assert 2 * m @ cart[i] @ t == pytest.approx(numeric, abs=1e-8)
        assert 2 * m @ surf[i][:, j] == pytest.approx(numeric, abs=1e-8)


def test_descending_the_blocks_lowers_both_residuals():
    """One small step of each contact along -block_i^T grad (eq. 4.13, 4.17: the transpose) lowers
    eps_fr on a unit sphere and eps_mr on a box's faces."""
    rng = np.random.default_rng(3)
    for _ in range(10):
        points, normals = _sphere(_random_dirs(rng))
        c = _cycle(points, normals)
        rho, cart = ForceResidual().read(c, RES), ForceResidualCartesian().blocks(c, RES)
        p, n = list(points), list(normals)
        for i in range(3):
            d = -cart[i].T @ (2 * rho)
            if np.linalg.norm(d) > 1e-12:
                p[i], n[i] = _on_sphere(points[i], d / np.linalg.norm(d), 1e-3 * np.linalg.norm(d), 1.0)
        assert _eps_fr(p, n) < _eps_fr(points, normals)
    faces = [np.array([0, 0, -1.0]), np.array([0, 0, 1.0])]
    for _ in range(10):
        points = [np.array([*rng.uniform(-0.05, 0.05, 2), 0.05]), np.array([*rng.uniform(-0.05, 0.05, 2), -0.05])]
        points.append(points[0])
        normals = faces + [faces[0]]
        origin = np.mean(points, axis=0)
        c = _cycle(points, normals)
        m = MomentResidual().read(c, RES)
        cart = MomentResidualCartesian().blocks(c, RES)
        p = [x - 1e-3 * cart[i].T @ (2 * m) for i, x in enumerate(points)]
        assert _eps_mr(p, normals, origin) < _eps_mr(points, normals, origin)


def test_rotation_blocks_match_a_rigid_turn_of_the_contacts():
    """tau_frr / tau_mrr (eq. 4.38-4.39): turning the contacts by a small w about their centroid
    changes the residuals by block w."""
    rng = np.random.default_rng(5)
    # contacts on no particular shape (on a sphere the moment about the centroid is always zero)
    points = [np.array([0.4, -0.1, 0.9]) + rng.uniform(-0.05, 0.05, 3) for _ in range(3)]
    normals = [d / np.linalg.norm(d) for d in _random_dirs(rng)]
    c = _cycle(points, normals)
    centre = np.mean(points, axis=0)
    fr, mr = ForceResidual().read(c, RES), MomentResidual().read(c, RES)
    bf = ForceResidualRotation().blocks(c, RES)[0]
    bm = MomentResidualRotation().blocks(c, RES)[0]
    for w in np.eye(3):
        def turned(ang):
            k = skew(w)
            rot = np.eye(3) + math.sin(ang) * k + (1 - math.cos(ang)) * k @ k
            p = [centre + rot @ (x - centre) for x in points]
            n = [rot @ v for v in normals]
            cc = _cycle(p, n)
            return ForceResidual().read(cc, RES), MomentResidual().read(cc, RES)
        (f1, m1), (f0, m0) = turned(H), turned(-H)
        assert np.allclose((f1 - f0) / (2 * H), bf @ w, atol=1e-6)
        # a rigid turn turns every moment about the centroid: dm = w x m (eq. 4.39)
        assert np.allclose((m1 - m0) / (2 * H), bm @ w, atol=1e-6)
    assert np.linalg.norm(fr) > 0.1 and np.linalg.norm(mr) > 1e-3  # a configuration with something to turn


def test_blocks_and_residuals_are_the_same_with_the_cycle_cache():
    """A cycle's cache shares each resource's normal and tangent basis among the grasp
    effectors, and the residual sensors sum in order instead of through np.sum: the same bits
    as the uncached cycle (the test's stand-in has no cache) and as np.sum / np.mean, for two
    and three contacts and a virtual contact."""
    rng = np.random.default_rng(11)
    virtual = (RES[0], BoundResource("r23", "contact", None, (("r2", 0.5), ("r3", 0.5))))
    effectors = (ForceResidualSurface(), MomentResidualSurface(), ForceResidualCartesian(),
                 MomentResidualCartesian(), ForceResidualRotation(), MomentResidualRotation())
    for _ in range(200):
        points, normals = _sphere(rng.normal(size=(3, 3)), radius=float(rng.uniform(0.02, 0.2)))
        bare = _cycle(points, normals)
        cached = _cycle(points, normals)
        cached.cache = {}
        for resources in (RES[:2], RES, virtual):
            for eff in effectors:
                want = eff.jacobian(bare, resources)
                assert np.array_equal(eff.jacobian(cached, resources), want)
                assert np.array_equal(eff.jacobian(cached, resources), want)  # from the cache
        for resources in (RES[:2], RES):
            n = [np.asarray(v, float) for v in normals[:len(resources)]]
            p = [np.asarray(v, float) for v in points[:len(resources)]]
            assert np.array_equal(ForceResidual().read(bare, resources), np.sum(n, axis=0))
            c = np.mean(p, axis=0)
            assert np.array_equal(MomentResidual().read(bare, resources),
                                  np.sum([np.cross(a - c, b) for a, b in zip(p, n)], axis=0))
