"""Null-space projections and subject-to composition on seeded random samples (eq. 3.30-3.31)."""

from __future__ import annotations

import numpy as np

from cbl.runtime.linalg import damped_pinv, damped_solve, null_space_projector, project_out, row_space, tangent_basis


def compose(gradients: list[np.ndarray], threshold: float = 1e-9) -> np.ndarray:
    """eq. 3.30 with gradient null spaces, highest priority first."""
    total, rows = np.zeros_like(gradients[0]), []
    for g in gradients:
        total += project_out(np.array(rows), g, threshold) if rows else g
        rows.append(g)
    return total


def test_projector_idempotent_symmetric_and_orthogonal_to_superiors():
    """N(G) is a projector (N N = N, N = N^T) whose range is orthogonal to every stacked gradient."""
    rng = np.random.default_rng(7)
    for _ in range(50):
        n, k = int(rng.integers(3, 27)), int(rng.integers(1, 4))
        g = rng.normal(size=(k, n))
        p = null_space_projector(g, n, 1e-9)
        assert np.allclose(p @ p, p, atol=1e-12)
        assert np.allclose(p, p.T, atol=1e-12)
        assert np.abs(g @ p).max() < 1e-10
        assert np.isclose(np.trace(p), n - k)  # a projector's trace is its rank


def test_subordinate_does_not_change_superior_first_order_rate():
    """Adding a subordinate leaves the superior's rate g1 . y unchanged (eq. 3.30)."""
    rng = np.random.default_rng(11)
    for _ in range(50):
        g1, g2 = rng.normal(size=(2, 26))
        assert np.isclose(g1 @ compose([g1, g2]), g1 @ g1)


def test_three_level_chain_keeps_priorities():
    """In a three-term chain the top rate is its own and the middle one ignores the bottom term."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        g1, g2, g3 = rng.normal(size=(3, 10))
        y = compose([g1, g2, g3])
        assert np.isclose(g1 @ y, g1 @ g1)
        assert np.isclose(g2 @ y, g2 @ compose([g1, g2]))


def test_task_null_space_leaves_the_superior_task_still():
    """Projected into the null space of a Jacobian, a subordinate moves none of its rows."""
    rng = np.random.default_rng(5)
    j = rng.normal(size=(3, 26))
    v = project_out(j, rng.normal(size=26), 1e-9)
    assert np.abs(j @ v).max() < 1e-10


def test_damped_pinv_approaches_the_pseudo_inverse_and_stays_bounded_at_singularity():
    """With no damping J^# is the Moore-Penrose inverse; damping bounds it near a singularity."""
    rng = np.random.default_rng(2)
    j = rng.normal(size=(3, 7))
    assert np.allclose(damped_pinv(j, 0.0, 1e-12), np.linalg.pinv(j))
    singular = np.array([[1.0, 0.0], [0.0, 1e-8]])
    assert np.abs(damped_pinv(singular, 0.02, 1e-12)).max() < 30


def test_damped_solve_is_the_damped_pseudo_inverse_applied():
    """J^T (J J^T + lambda^2 I)^-1 g equals the SVD form V diag(s / (s^2 + lambda^2)) U^T g when no
    singular value is under the threshold, and is that form itself without damping."""
    rng = np.random.default_rng(13)
    for _ in range(50):
        k, n = int(rng.integers(1, 10)), int(rng.integers(10, 27))
        j, g = rng.normal(size=(k, n)), rng.normal(size=k)
        assert np.allclose(damped_solve(j, g, 0.02, 1e-12), damped_pinv(j, 0.02, 1e-12) @ g, atol=1e-12)
        assert np.allclose(damped_solve(j, g, 0.0, 1e-9), np.linalg.pinv(j) @ g, atol=1e-9)


def test_project_out_removes_the_row_space_that_the_svd_keeps():
    """project_out (eigenvalues of R R^T) equals x - V V^T x over the SVD's row space, also for
    rows that are dependent, zero or under the threshold."""
    rng = np.random.default_rng(17)
    for i in range(60):
        k, n = int(rng.integers(1, 7)), 26
        rows = rng.normal(size=(k, n))
        if i % 3 == 1 and k > 1:
            rows[-1] = rows[0] * 2.0  # dependent rows
        if i % 3 == 2:
            rows[0] = 1e-7 * rng.normal(size=n) if k == 1 else 0.0  # under the threshold / zero
        x = rng.normal(size=n)
        v = row_space(rows, 1e-5)
        assert np.allclose(project_out(rows, x, 1e-5), x - v @ (v.T @ x), atol=1e-9)


def test_project_out_keeps_the_svd_truncation_near_the_threshold():
    """Rows with a singular value just over or under the threshold (times the largest when that
    exceeds 1) give the SVD's projection: the eigenvalues of R R^T keep the same directions. Near
    the threshold R R^T has a condition number near 1e10, so the Gram form agrees with the SVD to
    about 1e-6, while a wrong decision would differ by the whole component along that direction
    (order 1)."""
    rng = np.random.default_rng(23)
    q, _ = np.linalg.qr(rng.normal(size=(26, 26)))
    for k in (2, 3, 6):
        for largest in (0.5, 1.0, 100.0):
            for factor in (0.5, 0.99, 1.01, 2.0, 1e3):
                s = np.full(k, largest)
                s[-1] = factor * 1e-5 * max(1.0, largest)
                u, _ = np.linalg.qr(rng.normal(size=(k, k)))
                rows = u @ (s[:, None] * q[:k])
                x = rng.normal(size=26)
                v = row_space(rows, 1e-5)
                assert v.shape[1] == (k if factor > 1 else k - 1)
                assert np.allclose(project_out(rows, x, 1e-5), x - v @ (v.T @ x), atol=1e-5)


def test_project_out_is_the_boolean_selection_form_bit_for_bit():
    """The kept eigenvectors are taken as the last columns (the eigenvalues ascend), with the
    layout of the boolean selection u[:, w > floor^2]: the same products, so the same bits as
    the form that selects them, on full-rank, dependent, zero and badly scaled rows."""
    rng = np.random.default_rng(3)
    threshold = 1e-6
    for k in range(600):
        rows = rng.normal(size=(int(rng.integers(1, 8)), 26)) * 10.0 ** int(rng.integers(-4, 3))
        if k % 3 == 0:
            rows[-1] = 2.0 * rows[0]  # a dependent row: an eigenvalue under the floor
        if k % 7 == 0:
            rows[0] = 0.0
        if k % 50 == 0:
            rows[:] = 0.0  # nothing kept
        x = rng.normal(size=26)
        w, u = np.linalg.eigh(rows @ rows.T)
        floor = threshold * max(1.0, float(np.sqrt(max(w[-1], 0.0))))
        keep = w > floor * floor
        want = x - rows.T @ (u[:, keep] @ ((u[:, keep].T @ (rows @ x)) / w[keep])) if keep.any() else x
        assert np.array_equal(project_out(rows, x, threshold), want)


def test_tangent_basis_is_the_column_stack_form_bit_for_bit():
    """The basis is filled column by column instead of by np.column_stack: the same cross
    products in the same places, on random, axis-aligned and unnormalised normals."""
    from cbl.robot.transforms import cross3, norm
    rng = np.random.default_rng(5)
    normals = [rng.normal(size=3) * 10.0 ** int(rng.integers(-3, 3)) for _ in range(2000)]
    normals += [np.array(v, float) for v in ((0, 0, 1), (0, 0, -1), (1, 0, 0), (0, 0.95, 0.3))]
    for n in normals:
        u = n / norm(n)
        a = cross3(np.array([0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.array([1.0, 0.0, 0.0]), u)
        a /= norm(a)
        assert np.array_equal(tangent_basis(n), np.column_stack([a, cross3(u, a)]))
    assert np.array_equal(tangent_basis(np.zeros(3)), np.zeros((3, 2)))
