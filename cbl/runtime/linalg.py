"""The linear algebra of eq. 3.5 and 3.30-3.31: damped pseudo-inverses and null-space projectors.

Projectors are N = I - V_r V_r^T over the right singular vectors of the rows whose singular
values exceed the threshold, so they are exactly symmetric and idempotent; damping is used only
where a command is computed (J^#), never in a projector. The control loop takes both from the
small Gram matrix J J^T (a solve, an eigendecomposition: k x k for k rows, where an SVD of the
k x 26 rows costs three times as much): :func:`damped_solve` and :func:`project_out`.
"""

from __future__ import annotations

import bisect
import math

import numpy as np

from cbl.robot.transforms import cross3, norm

try:
    # numpy's own LAPACK gufuncs, called without np.linalg's argument checks and error-state
    # context (4.6 of a 3 x 3 solve's 6.4 us, 3.5 of a 6 x 6 eigendecomposition's 8.2): the same
    # routines, so the same bits. A non-finite result goes through np.linalg, which raises as it
    # always did.
    from numpy.linalg import _umath_linalg as _lapack

    _lapack.solve1, _lapack.solve, _lapack.eigh_lo  # noqa: B018 - all present, or the public functions
except (ImportError, AttributeError):  # pragma: no cover - another numpy's layout
    _lapack = None


def solve_pd(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a^-1 b for a positive definite float matrix (a damped Gram matrix, never singular) and
    a vector or matrix b, as ``np.linalg.solve`` computes it.

    >>> solve_pd(np.array([[2.0, 0.0], [0.0, 4.0]]), np.array([1.0, 1.0])).tolist()
    [0.5, 0.25]
    """
    if _lapack is not None:
        x = (_lapack.solve1 if b.ndim == 1 else _lapack.solve)(a, b, signature="dd->d")
        if math.isfinite(float(np.add.reduce(x, axis=None))):
            return x
    return np.linalg.solve(a, b)


def eigh(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (ascending) and eigenvectors of a symmetric float matrix, as
    ``np.linalg.eigh`` computes them (from its lower triangle).

    >>> eigh(np.array([[2.0, 0.0], [0.0, 1.0]]))[0].tolist()
    [1.0, 2.0]
    """
    if _lapack is not None:
        w, v = _lapack.eigh_lo(a, signature="d->dd")
        if math.isfinite(float(w[0]) + float(w[-1])):  # a NaN anywhere is NaN everywhere
            return w, v
    return np.linalg.eigh(a)


def damped_pinv(j: np.ndarray, damping: float, threshold: float) -> np.ndarray:
    """J^# = V diag(s / (s^2 + lambda^2)) U^T, singular values under ``threshold`` dropped.

    >>> damped_pinv(np.array([[2.0, 0.0]]), 0.0, 1e-9).round(3).tolist()
    [[0.5], [0.0]]
    """
    if j.size == 0:
        return np.zeros((j.shape[1], j.shape[0]))
    u, s, vt = np.linalg.svd(j, full_matrices=False)
    keep = s > threshold
    inv = np.zeros_like(s)
    inv[keep] = s[keep] / (s[keep] ** 2 + damping ** 2)
    return (vt.T * inv) @ u.T


def damped_solve(j: np.ndarray, g: np.ndarray, damping: float, threshold: float) -> np.ndarray:
    """J^# g = J^T (J J^T + lambda^2 I)^-1 g (eq. 3.9), the damped least-squares command.

    With damping it is the SVD form of :func:`damped_pinv` without dropping singular values
    under ``threshold`` (there they add at most threshold / lambda^2 of g, 0.025 at Settings'
    defaults); without damping it is :func:`damped_pinv` itself.

    >>> damped_solve(np.array([[2.0, 0.0]]), np.array([1.0]), 0.0, 1e-9).tolist()
    [0.5, 0.0]
    """
    if damping <= 0 or j.size == 0:
        return damped_pinv(j, damping, threshold) @ g
    gram = j @ j.T
    gram.flat[::gram.shape[0] + 1] += damping * damping
    return j.T @ solve_pd(gram, g)


def row_space(rows: np.ndarray, threshold: float) -> np.ndarray:
    """Orthonormal basis (columns) of the row space of ``rows``."""
    if rows.size == 0:
        return np.zeros((rows.shape[1] if rows.ndim == 2 else 0, 0))
    _, s, vt = np.linalg.svd(rows, full_matrices=False)
    scale = max(1.0, float(s[0])) if s.size else 1.0
    return vt[s > threshold * scale].T


def null_space_projector(rows: np.ndarray, n: int, threshold: float) -> np.ndarray:
    """N(R) = I - R^# R (eq. 3.31) for stacked rows R (k x n); the identity when R is empty."""
    if rows.size == 0:
        return np.eye(n)
    v = row_space(rows, threshold)
    return np.eye(n) - v @ v.T


def project_out(rows: np.ndarray, x: np.ndarray, threshold: float) -> np.ndarray:
    """N(R) x (eq. 3.31) without forming N: x minus its component in the row space of R.

    The row space is that of :func:`row_space` (singular values over ``threshold`` times
    max(1, the largest)), found from the eigendecomposition of R R^T: an eigenvalue w is a
    squared singular value, and R^T u / sqrt(w) the right singular vector of its eigenvector u.

    >>> project_out(np.array([[1.0, 0.0, 0.0]]), np.array([1.0, 2.0, 3.0]), 1e-9).tolist()
    [0.0, 2.0, 3.0]
    """
    if rows.size == 0:
        return x
    w, u = eigh(rows @ rows.T)
    values = w.tolist()
    floor = threshold * max(1.0, math.sqrt(max(values[-1], 0.0)))
    floor2 = floor * floor
    if math.isfinite(sum(values)):
        # LAPACK's eigenvalues ascend, so the kept ones are the last: u's columns from the
        # first kept on, copied into the Fortran-ordered array that the boolean selection
        # u[:, w > floor2] makes (the same products, so the same bits), at less cost
        first = bisect.bisect_right(values, floor2)
        if first == len(values):
            return x
        u, kept = np.asfortranarray(u[:, first:]), w[first:]
    else:
        keep = w > floor2
        if not keep.any():
            return x
        u, kept = u[:, keep], w[keep]
    return x - rows.T @ (u @ ((u.T @ (rows @ x)) / kept))


def skew(v: np.ndarray) -> np.ndarray:
    """[v]x with [v]x w = v x w."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def rotvec_to_matrix(w: np.ndarray) -> np.ndarray:
    """Rodrigues: exp([w]x)."""
    angle = float(np.linalg.norm(w))
    if angle < 1e-12:
        return np.eye(3) + skew(w)
    k = skew(w / angle)
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


def matrix_to_rotvec(r: np.ndarray) -> np.ndarray:
    """log of a rotation matrix as an axis-angle vector [rad]."""
    c = np.clip((np.trace(r) - 1) / 2, -1.0, 1.0)
    angle = float(np.arccos(c))
    v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if angle < 1e-9:
        return v / 2
    if np.pi - angle < 1e-6:  # near pi: axis from the symmetric part
        m = (r + np.eye(3)) / 2
        axis = m[int(np.argmax(np.diag(m)))]
        axis = axis / np.linalg.norm(axis)
        return axis * angle
    return v * angle / (2 * np.sin(angle))


def tangent_basis(n: np.ndarray) -> np.ndarray:
    """3 x 2 orthonormal basis (r_theta, r_phi) of the plane normal to unit ``n`` (eq. 4.27),
    chosen deterministically; zeros when ``n`` is zero (no contact)."""
    size = norm(n)
    if size < 1e-9:
        return np.zeros((3, 2))
    n = n / size
    helper = _Z if abs(n[2]) < 0.9 else _X
    a = cross3(helper, n)
    a /= norm(a)
    return column_pair(a, cross3(n, a))


def column_pair(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The 3 x 2 matrix [a b] of two 3-vectors: ``np.column_stack``'s result without its
    argument handling (grasp blocks and tangent bases, every control cycle)."""
    out = np.empty((3, 2))
    out[:, 0], out[:, 1] = a, b
    return out


_Z, _X = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
