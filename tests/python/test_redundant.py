"""The fast v_a of redundant fingers (d < n) against scipy: P's vertices from
scipy's HalfspaceIntersection, S_v = J P as scipy's ConvexHull of their
images, v_a = its smallest facet offset; and the finger4 and planar 3R maps
bit for bit against the per-configuration calls."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection

import tendon

PLANAR3R_A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]


def _scipy_va(A, J, lo, hi):
    A, J = np.asarray(A, float), np.asarray(J, float)
    hs = np.vstack([np.hstack([A, -hi[:, None]]), np.hstack([-A, lo[:, None]])])
    # Chebyshev centre of P: a strictly interior point (0 can lie on a facet).
    norms = np.linalg.norm(hs[:, :-1], axis=1)
    n = A.shape[1]
    c = np.zeros(n + 1)
    c[-1] = -1
    res = linprog(c, A_ub=np.hstack([hs[:, :-1], norms[:, None]]), b_ub=-hs[:, -1],
                  bounds=[(None, None)] * n + [(0, None)])
    V = HalfspaceIntersection(hs, res.x[:-1]).intersections
    hull = ConvexHull(V @ J.T)
    return max(0.0, float(np.min(-hull.equations[:, -1]))), float(np.max(np.linalg.norm(V @ J.T, axis=1)))


def _design(rng, n):
    m = n + int(rng.integers(1, 4))
    A = rng.uniform(-1, 1, size=(m, n))
    hi = rng.uniform(0.3, 2.0, size=m)
    lo = np.where(rng.uniform(size=m) < 0.2, 0.0, -rng.uniform(0.3, 2.0, size=m))
    return A, lo, hi


def _random_cases(rng, count):
    """(t, A, lo, hi, J) for n 3-5, d 2-3 with d < n."""
    for t in range(count):
        n = 3 + t % 3
        d = 2 + (t // 3) % 2
        if d < n:
            A, lo, hi = _design(rng, n)
            yield t, A, lo, hi, rng.uniform(-2, 2, size=(d, n))


def test_fast_va_matches_scipy_hull_on_random_designs():
    rng = np.random.default_rng(20261215)
    compared = 0
    for t, A, lo, hi, J in _random_cases(rng, 120):
        ref, vmax = _scipy_va(A, J, lo, hi)
        va = tendon.dexterous_velocity(A, J, hi, lo)
        # 1e-12 relative; a one-way tendon can put 0 on a facet, where both
        # sides carry rounding of ~1e-16 of the polytope's size.
        assert va == pytest.approx(ref, rel=1e-12, abs=1e-14 * vmax), t
        compared += 1
    assert compared > 80


def test_singular_and_nearly_singular_jacobians():
    rng = np.random.default_rng(5)
    for _, A, lo, hi, J in _random_cases(rng, 40):
        J[-1] = 0.7 * J[0]
        assert tendon.dexterous_velocity(A, J, hi, lo) == 0.0
        assert tendon.velocity_polytope(A, J, hi, lo).flat
        # 1e-12 from singular: S_v a sliver; the polytope decides (same call).
        J[-1, -1] += 1e-12
        P = tendon.velocity_polytope(A, J, hi, lo)
        assert tendon.dexterous_velocity(A, J, hi, lo) == P.inscribed_radius


@pytest.mark.parametrize("which", ["finger4", "planar3r", "dh7-support"])
def test_redundant_maps_equal_calls_and_scipy(which):
    """dh7-support: a 7-joint DH arm with 10 tendons, past the candidate cap
    (v_a from support queries in the map and the calls alike)."""
    rng = np.random.default_rng(11)
    if which == "dh7-support":
        kin = ("dh", [[30.0 - 3 * i, np.pi / 2 if i % 2 == 0 else -np.pi / 2, 0, 0] for i in range(7)])
        A = rng.uniform(-1, 1, size=(10, 7))
        hi, lo = rng.uniform(0.5, 2.0, size=10), -rng.uniform(0.3, 2.5, size=10)
        Q = rng.uniform(-1.2, 1.2, size=(5, 7))
    elif which == "finger4":
        table = [[2, np.pi / 2, 0, 0], [40, 0, 0, 0], [25, 0, 0, 0], [18, 0, 0, 0]]
        kin = ("dh", table)
        A = np.array([[6, 0, 0, 0], [-4, 7, 0, 0], [-4, -5, 5, 0], [-4, -5, -4, 4], [-4, -5, -4, -4]], float)
        lo = np.array([-40, -40, -40, -40, -30.0])
        hi = np.array([40, 40, 40, 40, 60.0])
        Q = rng.uniform([-0.35, 0, 0, 0], [0.35, 1.57, 1.75, 1.4], size=(40, 4))
    else:
        kin = ("planar", [40, 30, 20])
        A = np.array(PLANAR3R_A, float)
        lo, hi = -np.ones(4), np.ones(4)
        Q = rng.uniform(0, 1.6, size=(40, 3))
    model = tendon.Model(kin)
    va = tendon.dexterity_map(model, A, hi, Q, s_min=lo, measures=("v_a",)).v_a
    for i, q in enumerate(Q):
        J = model.jacobian(q)
        assert va[i] == tendon.dexterous_velocity(A, J, hi, lo), i
        ref, vmax = _scipy_va(A, J, lo, hi)
        assert va[i] == pytest.approx(ref, rel=1e-12, abs=1e-14 * vmax), i


def test_best_radii_of_a_redundant_planar_finger_does_not_abort():
    """Once 'convex hull of 13 points in 2 dimensions is numerically degenerate'
    from one evaluation stopped the whole NLopt search; v_a of d < n no longer
    builds a hull on this path."""
    r = tendon.best_radii(("planar", [40, 30, 20]), [[1, 0, 0], [-1, 1, 0], [-1, -1, 1], [-1, -1, -1]],
                          2, 8, [40] * 4, np.radians([[0, 100, 80]]))
    assert r.feasible and r.v_a > 0
    A = np.asarray(r.A)
    J = tendon.Model(("planar", [40, 30, 20])).jacobian(np.radians([0, 100, 80]))
    ref, _ = _scipy_va(A, J, -40 * np.ones(4), 40 * np.ones(4))
    assert r.v_a == pytest.approx(ref, rel=1e-9)


def test_long_sliver_hull_has_a_consistent_face_lattice():
    """S_v 8e8 long and 24.5 wide (J with an entry of 5e9 beside 16-32): a
    short edge of 2.4 beside edges of 6.6e8 put a vertex 0.16 from the line of
    its neighbours, within vertex_tol times the size, and the subset
    enumeration once returned a facet through a single vertex. The result must
    be scipy's octagon, every facet through 2 vertices, v_a its inradius."""
    A = np.array([[-16, 17.75, 17.75, 17.75],
                  [17.75, 17.75, 31.75, -30.000000000381],
                  [31.750000000403226] * 3 + [31.750000000200028],
                  [31.750000000403226, 31.750000000403226, 31.749999999819025, 17.75]])
    J = np.array([[17.75, 31.75, 2.3094010767585034, 0], [4959401049.0124788, 15.25, 0, -16]])
    hi = np.array([0.5, 0.5, 4, 0.5])
    lo = -hi
    W = np.array([np.linalg.solve(A, np.where(np.array(s) > 0, hi, lo))
                  for s in np.ndindex(2, 2, 2, 2)]) @ J.T
    ref = ConvexHull(W)
    P = tendon.velocity_polytope(A, J, hi, lo)
    assert not P.flat and len(P.vertices) == len(ref.vertices) == 8
    assert all(len(f) == 2 for f in P.facet_vertices)
    gap = np.linalg.norm(P.vertices[:, None, :] - W[ref.vertices][None, :, :], axis=2).min(axis=1)
    assert gap.max() <= 1e-12 * np.abs(W).max()
    ref_va = float(np.min(-ref.equations[:, -1]))
    assert P.inscribed_radius == pytest.approx(ref_va, rel=1e-9)
    assert tendon.dexterous_velocity(A, J, hi, lo) == pytest.approx(ref_va, rel=1e-9)


@pytest.mark.parametrize("m, n", [(8, 5), (9, 7), (10, 7)])
def test_v_a_by_support_queries_where_candidates_are_many_matches_scipy(m, n):
    """Designs whose candidate normals per configuration (C(ne, 2) pairs of
    edge directions, ne = C(m, n-1)) exceed what support queries cost take v_a
    from support queries: pycapacity's random moment arms at (10, 7, 3),
    4 seeds, and smaller ones. Against scipy alone (P's vertices by half-space
    intersection, the hull of J V), and the ball of radius v_a touching S_v
    (HiGHS support values along scipy's facet normals)."""
    for seed in range(4):
        rng = np.random.default_rng(1000 * m + 10 * n + seed)
        J = rng.uniform(-1, 1, size=(3, n))
        A = -rng.uniform(-1, 1, size=(n, m)).T
        hi, lo = np.ones(m), -np.ones(m)
        ref, vmax = _scipy_va(A, J, lo, hi)
        va = tendon.dexterous_velocity(A, J, hi, lo)
        assert va == pytest.approx(ref, rel=1e-12, abs=1e-14 * vmax), seed
        assert va == pytest.approx(tendon.velocity_polytope(A, J, hi, lo).v_a, rel=1e-12, abs=1e-14 * vmax)
        hs = np.vstack([np.hstack([A, -hi[:, None]]), np.hstack([-A, lo[:, None]])])
        V = HalfspaceIntersection(hs, np.zeros(n)).intersections
        H = ConvexHull(V @ J.T)
        u = H.equations[np.argmin(-H.equations[:, -1]), :-1]
        lp = linprog(-(u @ J), A_ub=np.vstack([A, -A]), b_ub=np.r_[hi, -lo], bounds=[(None, None)] * n,
                     method="highs")
        assert -lp.fun == pytest.approx(va, rel=1e-9), seed

