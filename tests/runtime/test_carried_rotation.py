"""tau_rc's rows (section 4.4.2): their pseudo-inverse carries the hands round the object's centre."""

import numpy as np

from cbl.runtime.effectors.carry import carried_rows
from cbl.runtime.linalg import damped_solve, skew


def _twists(palms, c):
    return np.vstack([np.vstack([-skew(p - c), np.eye(3)]) for p in palms])


def test_pseudo_inverse_of_the_rows_gives_the_carrying_motion():
    rng = np.random.default_rng(3)
    j = np.zeros((12, 26))
    j[:6, :7] = rng.normal(size=(6, 7))  # left palm: left arm
    j[6:, 7:14] = rng.normal(size=(6, 7))  # right palm: right arm
    c = np.array([0.65, 0.0, 1.35])
    a = _twists([c + [0, 0, -0.2], c + [0, -0.2, 0]], c)
    w = np.array([0.3, -0.1, 0.05])
    m = carried_rows(j, a, 0.0)
    qdot = np.linalg.pinv(m) @ w
    np.testing.assert_allclose(j @ qdot, a @ w, atol=1e-10)  # both palms move as if fixed to the object
    # the palm below moves along w x (p - c): a rotation about x takes it toward +y
    np.testing.assert_allclose((j @ qdot)[:3], np.cross(w, [0, 0, -0.2]), atol=1e-10)
    # damped as the runtime inverts it, the twist stays within a few percent
    damped = damped_solve(carried_rows(j, a, 0.02), w, 0.02, 1e-6)
    assert np.linalg.norm(j @ damped - a @ w) < 0.05 * np.linalg.norm(a @ w)


def test_turning_about_the_palm_itself_is_pure_rotation():
    rng = np.random.default_rng(4)
    j = rng.normal(size=(6, 26))
    a = _twists([np.zeros(3)], np.zeros(3))
    w = np.array([0.0, 0.2, 0.0])
    qdot = np.linalg.pinv(carried_rows(j, a, 0.0)) @ w
    np.testing.assert_allclose(j @ qdot, np.concatenate([np.zeros(3), w]), atol=1e-10)


def test_a_locked_joint_leaves_the_carrying_motion_of_the_others():
    """Rows made with a DOF locked still carry the palms (the other six joints of the arm make
    the twist); the free rows with that column zeroed do not."""
    rng = np.random.default_rng(5)
    j = np.zeros((12, 26))
    j[:6, :7] = rng.normal(size=(6, 7))
    j[6:, 7:14] = rng.normal(size=(6, 7))
    c = np.zeros(3)
    a = _twists([c + [0, 0, -0.2], c + [0, -0.2, 0]], c)
    w = np.array([0.2, 0.0, 0.0])
    mask = np.ones(26)
    mask[9] = 0.0  # the right arm's third joint at its limit
    qdot = np.linalg.pinv(carried_rows(j * mask, a, 0.0)) @ w
    assert qdot[9] == 0.0
    np.testing.assert_allclose(j @ qdot, a @ w, atol=1e-10)
    zeroed = np.linalg.pinv(carried_rows(j, a, 0.0) * mask) @ w
    assert np.linalg.norm(j @ zeroed - a @ w) > 0.1 * np.linalg.norm(a @ w)


def test_the_carrying_motion_spares_a_joint_near_its_limit():
    """Weighted by the joint-limit cost, the carrying motion still gives the palms' twists, and a
    joint near its limit moves less than without the weights: one spare motion of a 7-joint arm
    for a 6-row twist, so less, not nothing."""
    from cbl.runtime.effectors.carry import limit_weights

    rng = np.random.default_rng(6)
    j = np.zeros((6, 26))
    j[:, :7] = rng.normal(size=(6, 7))
    a = _twists([np.array([0.0, 0.0, -0.2])], np.zeros(3))
    w = np.array([0.3, 0.0, 0.0])
    lower, upper = -np.ones(26), np.ones(26)
    q = np.zeros(26)
    q[2] = 0.97  # joint 3 near its upper limit
    weights = limit_weights(q, lower, upper)
    assert weights[0] == 1.0 and weights[2] > 100
    free = np.linalg.pinv(carried_rows(j, a, 0.0)) @ w
    spared = np.linalg.pinv(carried_rows(j, a, 0.0, weights)) @ w
    np.testing.assert_allclose(j @ spared, a @ w, atol=1e-9)
    assert abs(spared[2]) < 0.9 * abs(free[2])
    assert np.sum(weights * spared ** 2) <= np.sum(weights * free ** 2)  # the weighted least norm
