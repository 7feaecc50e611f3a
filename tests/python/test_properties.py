"""Property tests on seeded random controllable designs, compared with an
independent computation: scipy's HalfspaceIntersection for the joint-velocity
polytope P and scipy's ConvexHull for S_v = J P."""

from __future__ import annotations

import os

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection

import tendon

SEED = int(os.environ.get("TENDON_TEST_SEED", "20261214"))


def random_design(rng: np.random.Generator, n: int, m: int, asymmetric: bool):
    """A random A with a known strictly positive null vector t (A^T t = 0)."""
    t = rng.uniform(0.5, 2.0, m)
    A0 = rng.normal(size=(m, n))
    A = A0 - np.outer(t, t @ A0) / (t @ t)
    hi = rng.uniform(0.5, 2.0, m)
    lo = -rng.uniform(0.5, 2.0, m) if asymmetric else -hi
    return A, lo, hi, t


def interior_point(A, lo, hi):
    """Chebyshev centre of {lo <= A x <= hi} by LP (independent of libtendon)."""
    G = np.vstack([A, -A])
    h = np.concatenate([hi, -lo])
    norms = np.linalg.norm(G, axis=1)
    n = A.shape[1]
    res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.c_[G, norms], b_ub=h,
                  bounds=[(None, None)] * n + [(0, None)])
    assert res.status == 0
    return res.x[:n]


def joint_vertices_scipy(A, lo, hi):
    G = np.vstack([A, -A])
    h = np.concatenate([hi, -lo])
    hs = HalfspaceIntersection(np.c_[G, -h], interior_point(A, lo, hi))
    return hs.intersections


def hull_facets(points):
    """Unique facet planes (unit normal, offset) of scipy's hull."""
    hull = ConvexHull(points)
    scale = np.abs(points).max()
    key = np.c_[hull.equations[:, :-1], hull.equations[:, -1] / scale]
    _, first = np.unique(np.round(key, 7), axis=0, return_index=True)
    eq = hull.equations[np.sort(first)]
    return hull, eq[:, :-1], -eq[:, -1]


def same_point_sets(a, b, tol):
    d = np.abs(a[:, None, :] - b[None, :, :]).max(axis=2)
    return a.shape == b.shape and d.min(axis=1).max() < tol and d.min(axis=0).max() < tol


CASES = [(n, m, asym) for n in (2, 3, 4) for m in (n + 1, n + 2, n + 3) for asym in (False, True)]


@pytest.mark.parametrize("n,m,asymmetric", CASES)
def test_square_jacobian_against_scipy(n, m, asymmetric):
    rng = np.random.default_rng([SEED, n, m, asymmetric])
    for _ in range(4):
        A, lo, hi, t = random_design(rng, n, m, asymmetric)
        J = rng.normal(size=(n, n))
        rep = tendon.structure_report(A)
        assert rep.rank == n and rep.tension_vector is not None
        np.testing.assert_allclose(A.T @ rep.tension_vector, 0, atol=1e-9)
        assert rep.tension_vector.min() == pytest.approx(1.0)

        P = tendon.velocity_polytope(A, J, hi, lo)
        # independent: S_v = J P via scipy
        W = joint_vertices_scipy(A, lo, hi) @ J.T
        hull, normals, offsets = hull_facets(W)
        expected = W[hull.vertices]
        scale = np.abs(expected).max()
        assert same_point_sets(P.vertices, expected, 1e-7 * scale)
        assert len(P.offsets) == len(offsets)
        assert P.v_a == pytest.approx(offsets.min(), rel=1e-7)
        assert P.v_max == pytest.approx(np.linalg.norm(expected, axis=1).max(), rel=1e-9)

        # every vertex satisfies every tendon limit: s = A J^-1 v
        s = P.vertices @ np.linalg.solve(J, np.eye(n)).T @ A.T
        assert np.all(s <= hi + 1e-9) and np.all(s >= lo - 1e-9)
        # each vertex is extreme: it lies on facets whose normals span R^n
        for i in range(len(P.vertices)):
            on = [f for f, vs in enumerate(P.facet_vertices) if i in vs]
            assert np.linalg.matrix_rank(P.normals[on]) == n
        # the ball of radius v_a fits, and touches the nearest facet
        assert np.all(P.offsets >= P.v_a - 1e-12)
        f = int(np.argmin(P.offsets))
        touch = P.v_a * P.normals[f]
        assert P.contains(touch, 1e-9)
        assert tendon.dexterous_velocity(A, J, hi, lo) == pytest.approx(P.v_a, rel=1e-12)


@pytest.mark.parametrize("m", [5, 6, 7])
def test_four_joint_finger_projection_against_scipy(m):
    """A 4-joint finger moving its tip in 3-D: S_v = J P with J 3 x 4."""
    rng = np.random.default_rng([SEED, 4, m])
    dh = np.array([[2, np.pi / 2, 0, 0], [40, 0, 0, 0], [25, 0, 0, 0], [18, 0, 0, 0]], float)
    for _ in range(3):
        A, lo, hi, _ = random_design(rng, 4, m, asymmetric=True)
        q = rng.uniform([-0.3, 0.1, 0.1, 0.1], [0.3, 1.4, 1.5, 1.2])
        J = tendon.dh_jacobian(dh, q)
        assert J.shape == (3, 4)
        P = tendon.velocity_polytope(A, J, hi, lo)
        W = joint_vertices_scipy(A, lo, hi) @ J.T
        hull, normals, offsets = hull_facets(W)
        scale = np.abs(W).max()
        assert same_point_sets(P.vertices, W[hull.vertices], 1e-7 * scale)
        assert len(P.offsets) == len(offsets)
        assert P.v_a == pytest.approx(offsets.min(), rel=1e-7)
        assert not P.flat and P.dim == 3


def test_finger4_design_file_against_scipy():
    from tendon.cli import resolve_design
    from tendon.design_file import load_design

    d = load_design(resolve_design("finger4"))
    J = tendon.jacobian(d.kinematics, d.q)
    P = tendon.velocity_polytope(d.A, J, d.s_max, d.s_min)
    W = joint_vertices_scipy(d.A, d.s_min, d.s_max) @ J.T
    hull, _, offsets = hull_facets(W)
    assert same_point_sets(P.vertices, W[hull.vertices], 1e-7 * np.abs(W).max())
    assert P.v_a == pytest.approx(offsets.min(), rel=1e-7)


def test_singular_configuration_is_flat(ex1):
    """theta2 = 0: the planar arm is stretched, S_v collapses to a segment."""
    J = tendon.planar_jacobian(ex1["lengths"], [0.4, 0.0])
    P = tendon.velocity_polytope(ex1["A_k1"], J, [1, 1, 1])
    assert P.flat and P.affine_dim == 1 and P.v_a == 0.0 and len(P.offsets) == 0
    assert P.vertices.shape == (2, 2)
    # independent: the extreme points of J P along the arm's tangent
    W = joint_vertices_scipy(ex1["A_k1"], -np.ones(3), np.ones(3)) @ J.T
    u = J[:, 0] / np.linalg.norm(J[:, 0])
    proj = W @ u
    expected = np.array([W[proj.argmin()], W[proj.argmax()]])
    assert same_point_sets(P.vertices, expected, 1e-9)
    assert np.all(np.isfinite(P.vertices))
    e = tendon.velocity_ellipsoid(ex1["A_k1"], J)
    assert e.rank == 1 and e.volume == 0.0 and e.condition == np.inf and e.matrix is None
    assert tendon.dexterous_velocity(ex1["A_k1"], J, [1, 1, 1]) == 0.0


def test_positive_tension_for_m_greater_than_n_plus_1():
    """m = 5, n = 2: a positive null vector exists while the SVD's null basis
    vectors are mixed-sign; the LP must still find it."""
    rng = np.random.default_rng(SEED)
    found_mixed_basis = False
    for _ in range(20):
        A, _, _, t = random_design(rng, 2, 5, False)
        U = np.linalg.svd(A)[0][:, 2:]
        mixed = all((U[:, k] > 0).any() and (U[:, k] < 0).any() for k in range(U.shape[1]))
        found_mixed_basis |= mixed
        rep = tendon.structure_report(A)
        assert rep.tension_vector is not None
        assert rep.tension_vector.min() == pytest.approx(1.0)
        np.testing.assert_allclose(A.T @ rep.tension_vector, 0, atol=1e-9)
        # margin is the LP optimum: check against scipy's linprog on the same LP
        m = A.shape[0]
        res = linprog(np.r_[np.zeros(m), -1.0],
                      A_ub=np.c_[-np.eye(m), np.ones(m)], b_ub=np.zeros(m),
                      A_eq=np.r_[np.c_[A.T, np.zeros(2)], [np.r_[np.ones(m), 0]]],
                      b_eq=np.r_[np.zeros(2), 1.0], bounds=[(None, None)] * (m + 1))
        assert res.status == 0
        assert rep.tension_margin == pytest.approx(m * res.x[-1], rel=1e-8)
    assert found_mixed_basis


def test_coordination_relation_holds():
    rng = np.random.default_rng(SEED + 1)
    for m in (4, 5, 6):
        A, _, _, _ = random_design(rng, 3, m, False)
        B = tendon.coordination(A)
        qd = rng.normal(size=3)
        s = A @ qd
        np.testing.assert_allclose(s[list(B.dependent)], B @ s[list(B.independent)], atol=1e-10)
        # explicit choice
        B2 = tendon.coordination(A, independent=[m - 1, 0, 1])
        assert B2.independent == (m - 1, 0, 1)
        np.testing.assert_allclose(s[list(B2.dependent)], B2 @ s[list(B2.independent)], atol=1e-10)


def test_fast_va_on_numerically_singular_jacobian_is_zero_not_inf():
    """Found by fuzzing the merged map kernel: rows of 1e-300 next to 10.6 make
    J numerically rank 1; v_a must be 0 (flat), as the polytope says, not inf."""
    A = np.array([[17.75, 17.75, -15.75, 0], [17.75, 17.75, 31.75, 17.75],
                  [17.75, 17.75, 17.75, 31.75], [31.75, -19.0, 31.75, 31.75],
                  [31.75, 31.75, -1e-300, -1e-300], [-1e-300, -16, -16, -16]])
    J = np.full((4, 4), -1e-300)
    J[0, 0] = 10.625
    lo, hi = np.full(6, -1e-300), np.zeros(6)
    P = tendon.velocity_polytope(A, J, hi, lo)
    assert P.flat and P.v_a == 0.0
    assert tendon.dexterous_velocity(A, J, hi, lo) == 0.0
    m = tendon.dexterity_map(("dh", [[0, 0, 0, 0]] * 4), A, np.ones(6), np.zeros((1, 4)))
    assert np.all(np.isfinite(m.v_a))
