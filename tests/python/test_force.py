"""Force polytope, dexterous force and force ellipsoid, against independent
computations: scipy's linprog support function on the definition of F,
pycapacity's human.force_polytope, exact rational (fractions) hulls and closed
forms. Never against the library itself."""

from __future__ import annotations

from fractions import Fraction as Fr
from itertools import product
from math import sqrt

import numpy as np
import pytest
from scipy.optimize import linprog

import tendon
from tendon import TendonError

S2, S3, S6 = sqrt(2), sqrt(3), sqrt(6)
EX2_A = np.array([[3 * S6 / 4, 0, 0], [-S6 / 4, S3, 0], [-S6 / 4, -S3 / 2, 1.5],
                  [-S6 / 4, -S3 / 2, -1.5]])
EX2_J = -(10 / S2) * np.eye(3)


# ---- independent references --------------------------------------------------

def lp_support(A, J, lo, hi, u):
    """max u.f s.t. J^T f = A^T t, lo <= t <= hi (variables f free, t boxed):
    None when infeasible, inf when unbounded."""
    m, n = A.shape
    d = J.shape[0]
    c = np.concatenate([-np.asarray(u, float), np.zeros(m)])
    A_eq = np.hstack([J.T, -A.T])
    bounds = [(None, None)] * d + list(zip(lo, hi))
    r = linprog(c, A_eq=A_eq, b_eq=np.zeros(n), bounds=bounds, method="highs")
    if r.status == 2:
        return None
    if r.status == 3:
        return np.inf
    assert r.status == 0, r.message
    return -r.fun


def check_against_lp(P, A, J, lo, hi, rng, directions=16):
    d = J.shape[0]
    scale = np.abs(A).sum() * hi.max() * (1 + np.abs(np.linalg.pinv(J.T)).max())
    if P.empty:
        assert lp_support(A, J, lo, hi, np.ones(d)) is None
        return
    us = [rng.normal(size=d) for _ in range(directions)] + list(P.normals)
    for u in us:
        h = lp_support(A, J, lo, hi, u)
        assert h is not None
        if not P.bounded:
            continue
        assert P.vertices @ u == pytest.approx(P.vertices @ u)  # shape check
        assert np.max(P.vertices @ u) == pytest.approx(h, abs=1e-7 * scale)
    # Facet planes support F: h(normal) = offset.
    for nrm, off in zip(P.normals, P.offsets):
        assert lp_support(A, J, lo, hi, nrm) == pytest.approx(off, abs=1e-7 * scale)
    check_vertices(P, A, J, lo, hi)


def check_vertices(P, A, J, lo, hi):
    scale = np.abs(A).sum() * hi.max()
    for f, t in zip(P.vertices, P.tensions):
        assert np.all(t >= lo) and np.all(t <= hi)
        assert np.abs(A.T @ t - J.T @ f).max() <= 1e-9 * scale
    for f in P.vertices:  # every constraint of the H-representation
        assert np.all(P.normals @ f <= P.offsets + 1e-9 * max(1.0, np.abs(f).max()))
    for k, idx in enumerate(P.facet_vertices):
        assert len(idx) >= P.dim
        assert np.allclose(P.vertices[idx] @ P.normals[k], P.offsets[k], atol=1e-9 * scale)


def exact_hull_2d(points):
    """Andrew's monotone chain on Fractions, collinear points dropped."""
    pts = sorted(set(points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def exact_zonotope_2d(A, lo, hi):
    """Vertices of A^T [lo, hi] (J = I) by exact corners and hull."""
    corners = []
    for s in product(*zip(lo, hi)):
        corners.append(tuple(sum(Fr(a[c]) * t for a, t in zip(A, s)) for c in range(2)))
    return exact_hull_2d(corners)


def same_point_sets(V, exact):
    got = sorted(tuple(np.round(v, 9)) for v in V)
    want = sorted(tuple(round(float(x), 9) for x in p) for p in exact)
    assert got == want


# ---- Example 2: closed form ---------------------------------------------------

def test_example2_closed_form():
    """t in [1, 10] N: Z = 4.5 sum_i [-1, 1] a_i (sum a_i = 0), the rhombic
    dodecahedron of the regular tetrahedron's four generators |a_i| = 3 sqrt6/4:
    facet distance 13.5 N mm, vertices 9|a| (8, pattern one-against-three) and
    18|a|/sqrt3 (6, two-against-two); f = -(sqrt2/10) tau."""
    P = tendon.force_polytope(EX2_A, EX2_J, np.full(4, 10.0), np.ones(4))
    assert P.bounded and not P.empty and not P.flat and P.origin == "interior"
    assert len(P.vertices) == 14 and len(P.offsets) == 12
    assert P.f_a == pytest.approx(27 * S2 / 20, rel=1e-14)
    assert P.capacity_margin == pytest.approx(27 * S2 / 20, rel=1e-14)
    assert P.f_max == pytest.approx(2.7, rel=1e-14)
    norms = np.sort(np.linalg.norm(P.vertices, axis=1))
    assert np.allclose(norms[:8], 27 * S3 / 20) and np.allclose(norms[8:], 2.7)
    assert np.allclose(P.offsets, 27 * S2 / 20)
    assert all(len(f) == 4 for f in P.facet_vertices)  # rhombi
    for t in P.tensions:  # each vertex's tensions are at the limits
        assert set(t.tolist()) <= {1.0, 10.0}
    assert tendon.dexterous_force(EX2_A, EX2_J, np.full(4, 10.0), np.ones(4)) == pytest.approx(
        27 * S2 / 20, rel=1e-14)
    check_against_lp(P, EX2_A, EX2_J, np.ones(4), np.full(4, 10.0), np.random.default_rng(0))


def test_example2_against_pycapacity_asymmetric():
    """pycapacity's P_f = {f : J^T f = N F}; with N = A^T it is F. Asymmetric
    limits (N = -A^T would give the mirrored set, which symmetric limits hide)."""
    human = pytest.importorskip("pycapacity.human")
    lo, hi = np.array([1.0, 0.5, 2.0, 0.0]), np.array([10.0, 4.0, 7.0, 3.0])
    P = tendon.force_polytope(EX2_A, EX2_J, hi, lo)
    ref = human.force_polytope(EX2_J, EX2_A.T, lo, hi, 1e-9)
    V = np.asarray(ref.vertices).T
    rng = np.random.default_rng(1)
    for u in list(rng.normal(size=(40, 3))) + list(P.normals):
        assert np.max(P.vertices @ u) == pytest.approx(np.max(V @ u), abs=1e-6)
    mirrored = human.force_polytope(EX2_J, -EX2_A.T, lo, hi, 1e-9)
    Vm = np.asarray(mirrored.vertices).T
    assert max(abs(np.max(P.vertices @ u) - np.max(Vm @ u)) for u in P.normals) > 0.1
    check_vertices(P, EX2_A, EX2_J, lo, hi)


# ---- exact degenerate cases -----------------------------------------------------

def test_d1_interval():
    A = np.array([[1.0], [-1.0]])
    P = tendon.force_polytope(A, np.array([[2.0]]), np.array([1.0, 3.0]))
    # tau = t1 - t2 in [-3, 1], f = tau / 2
    assert sorted(P.vertices[:, 0]) == [-1.5, 0.5]
    assert P.f_a == 0.5 and P.f_max == 1.5 and P.capacity_margin == 0.5
    assert P.origin == "interior"
    check_vertices(P, A, np.array([[2.0]]), np.zeros(2), np.array([1.0, 3.0]))


def test_origin_on_facet_with_zero_floor():
    A = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    hi = [1, 2, 3]
    P = tendon.force_polytope(A, np.eye(2), np.array(hi, float))
    same_point_sets(P.vertices, exact_zonotope_2d(A.astype(int).tolist(), [0, 0, 0], hi))
    assert P.origin == "boundary" and P.f_a == 0.0 and P.capacity_margin == 0.0
    assert tendon.dexterous_force(A, np.eye(2), np.array(hi, float)) == 0.0


def test_origin_outside_signed_margin():
    A = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]])
    lo, hi = [2, 0, 0], [3, 1, 1]
    P = tendon.force_polytope(A, np.eye(2), np.array(hi, float), np.array(lo, float))
    same_point_sets(P.vertices, exact_zonotope_2d(A.astype(int).tolist(), lo, hi))
    # Facet offsets h(nu) = sum max(nu.a lo, nu.a hi), by hand with Fractions:
    # nu = (-1, 0): -2 + 1 = -1; (1,0): 3; (0,1): 1; (0,-1): 1; (1,-1)/s2: 3/s2; (-1,1)/s2: -1/s2
    want = sorted([-1, 3, 1, 1, 3 / S2, -1 / S2])
    assert np.allclose(sorted(P.offsets), want)
    assert P.origin == "exterior" and P.capacity_margin == pytest.approx(-1.0) and P.f_a == 0.0


def test_singular_jacobian_unbounded():
    A = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]])
    J = np.array([[1.0, 0.0], [1.0, 0.0]])  # rank 1 < d = 2
    P = tendon.force_polytope(A, J, np.full(3, 2.0), np.full(3, 0.5))
    assert not P.bounded and not P.empty and P.f_max == np.inf and len(P.vertices) == 0
    assert not np.isnan([P.f_a, P.f_max, P.capacity_margin]).any()
    # Along null(J^T) = (1, -1) the LP is unbounded: F contains that line.
    assert lp_support(A, J, np.full(3, 0.5), np.full(3, 2.0), [1.0, -1.0]) == np.inf


def test_empty_slice_and_its_nonempty_neighbour():
    A = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]])
    J = np.array([[1.0, 0.0]])  # d = 1 < n = 2: tau_2 = t2 - t3 must be 0
    P = tendon.force_polytope(A, J, np.array([1.0, 3.0, 1.0]), np.array([0.0, 2.0, 0.0]))
    assert P.empty and P.origin == "exterior" and len(P.vertices) == 0
    assert P.capacity_margin == -np.inf and P.f_a == 0.0
    assert lp_support(A, J, [0, 2, 0], [1, 3, 1], [1.0]) is None
    # t3 up to 2.5: t2 = t3 in [2, 2.5], f = t1 - t3 in [-2.5, -1] exactly
    hi = np.array([1.0, 3.0, 2.5])
    P = tendon.force_polytope(A, J, hi, np.array([0.0, 2.0, 0.0]))
    assert sorted(P.vertices[:, 0]) == pytest.approx([Fr(-5, 2), Fr(-1)])
    assert P.capacity_margin == pytest.approx(-1.0) and P.origin == "exterior"
    check_vertices(P, A, J, np.array([0.0, 2.0, 0.0]), hi)


def test_two_parallel_tendons():
    A = np.array([[1, 0], [2, 0], [0, 1], [-1, -1]])
    lo, hi = [0, 1, 0, 1], [2, 3, 1, 2]
    P = tendon.force_polytope(A.astype(float), np.eye(2), np.array(hi, float), np.array(lo, float))
    same_point_sets(P.vertices, exact_zonotope_2d(A.tolist(), lo, hi))
    assert len(P.offsets) == 6  # three generator directions, the parallel two merged
    check_vertices(P, A.astype(float), np.eye(2), np.array(lo, float), np.array(hi, float))


def test_many_parallel_tendons_merge_facets():
    """Nine generator directions in R^4, each driven by two parallel tendons
    (the second 2.5x the first, another tension range): Z has 2 C(9, 3) = 168
    facets (general position), more than the linear scan's 64 pairs, so the
    bucketed parallel test decides which of the C(18, 3) subsets repeat one."""
    rng = np.random.default_rng(11)
    base = rng.normal(size=(9, 4))
    A = np.vstack([base, 2.5 * base])
    lo = rng.uniform(0.0, 1.0, 18)
    hi = lo + rng.uniform(0.5, 3.0, 18)
    J = rng.normal(size=(4, 4))
    P = tendon.force_polytope(A, J, hi, lo)
    assert len(P.offsets) == 168
    check_against_lp(P, A, J, lo, hi, rng)
    J2 = rng.normal(size=(2, 4))
    P2 = tendon.force_polytope(A, J2, hi, lo)
    check_against_lp(P2, A, J2, lo, hi, rng)
    assert tendon.dexterous_force(A, J2, hi, lo) == P2.f_a


# ---- seeded random designs against linprog ---------------------------------------

def random_design(rng, n, m, d):
    while True:
        A = rng.normal(size=(m, n))
        if np.linalg.matrix_rank(A) == n:
            break
    J = rng.normal(size=(d, n))
    lo = rng.uniform(0, 1, m) * (rng.uniform() < 0.7)
    hi = lo + rng.uniform(0.5, 5, m)
    return A, J, lo, hi


@pytest.mark.parametrize("seed", range(30))
def test_random_designs_against_linprog(seed):
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(2, 5))
    m = int(rng.integers(n + 1, n + 4))
    d = int(rng.integers(1, n + 1))
    A, J, lo, hi = random_design(rng, n, m, d)
    P = tendon.force_polytope(A, J, hi, lo)
    check_against_lp(P, A, J, lo, hi, rng)
    if not P.empty:
        fa = tendon.dexterous_force(A, J, hi, lo)
        assert fa == P.f_a
        if P.origin == "interior":
            assert P.capacity_margin == pytest.approx(P.f_a)


@pytest.mark.parametrize("seed", range(8))
def test_many_rows_slice_against_linprog(seed):
    """d = 3 < n = 4 with 2 C(m, 3) = 70 or 112 rows of Z (m = 7, 8): past 5000
    bases the slice is taken as the polar of a point hull when the origin is
    well inside (even seeds: A^T p = 0 for a positive p within the limits, so
    the finger can hold zero force), by bases otherwise; either way it must
    match linprog's support values, and f_a the formula's."""
    rng = np.random.default_rng(300 + seed)
    m = 7 + seed % 4 // 2
    A = rng.normal(size=(m, 4))
    p = rng.uniform(0.5, 1.5, m)
    if seed % 2 == 0:
        A -= np.outer(p, p @ A) / (p @ p)
    lo = p * rng.uniform(0.0, 0.5, m)
    hi = p + rng.uniform(1.0, 3.0, m)
    J = rng.normal(size=(3, 4))
    P = tendon.force_polytope(A, J, hi, lo)
    if seed % 2 == 0:
        assert P.origin == "interior"
    check_against_lp(P, A, J, lo, hi, rng)
    assert tendon.dexterous_force(A, J, hi, lo) == P.f_a
    if P.origin == "interior":
        assert P.capacity_margin == pytest.approx(P.f_a, rel=1e-12)


@pytest.mark.parametrize("parallel", [False, True])
def test_square_many_tendons_against_hull_of_all_corners(parallel):
    """d = n = 4 with 14 tendons: the vertices are the extreme points among all
    2^14 tension corners mapped to forces, found here by scipy's hull of all of
    them. libtendon visits only the corners of Z's facets (2^3 per facet, 2912
    in all) when each facet holds n-1 generators; with tendons in parallel
    pairs (facets of 6 generators) it visits every corner."""
    from scipy.spatial import ConvexHull

    rng = np.random.default_rng(21)
    A = rng.normal(size=(7, 4)) if parallel else rng.normal(size=(14, 4))
    if parallel:
        A = np.vstack([A, 1.5 * A])
    lo = rng.uniform(0.0, 1.0, 14)
    hi = lo + rng.uniform(0.5, 3.0, 14)
    J = rng.normal(size=(4, 4))
    P = tendon.force_polytope(A, J, hi, lo)
    corners = np.array(list(product(*zip(lo, hi))))
    forces = np.linalg.solve(J.T, A.T @ corners.T).T
    hull = ConvexHull(forces)
    extreme = forces[hull.vertices]
    assert len(P.vertices) == len(extreme)
    scale = np.abs(forces).max()
    for v in P.vertices:
        assert np.abs(extreme - v).max(axis=1).min() <= 1e-9 * scale
    check_vertices(P, A, J, lo, hi)
    check_against_lp(P, A, J, lo, hi, rng, directions=8)


@pytest.mark.parametrize("m, n", [(12, 5), (20, 5)])
def test_large_slice_by_polar_hull_against_linprog(m, n):
    """d = 3 < n with 2 C(m, n-1) = 990 and 9690 rows of Z, C(K, 3) bases far above
    the cap: F comes from the polar hull of the rows (qhull), checked against
    linprog at every facet normal and along random directions."""
    rng = np.random.default_rng(40 + m)
    A = rng.normal(size=(m, n))
    p = rng.uniform(0.5, 1.5, m)
    A -= np.outer(p, p @ A) / (p @ p)
    lo = p * rng.uniform(0.0, 0.5, m)
    hi = p + rng.uniform(1.0, 3.0, m)
    J = rng.normal(size=(3, n))
    P = tendon.force_polytope(A, J, hi, lo)
    assert P.origin == "interior" and P.bounded and not P.flat
    check_against_lp(P, A, J, lo, hi, rng, directions=20)
    assert tendon.dexterous_force(A, J, hi, lo) == pytest.approx(P.capacity_margin, rel=1e-12)


def test_planar_3r_with_4_tendons():
    rng = np.random.default_rng(7)
    A = np.array([[1.0, 1.0, 1.0], [-1.0, 1.0, 1.0], [0.0, -1.0, 1.0], [0.0, 0.0, -1.0]]) * 0.8
    J = tendon.planar_jacobian([4.0, 3.0, 2.0], [0.3, 0.6, 0.4])
    lo, hi = np.full(4, 0.5), np.array([10.0, 8.0, 6.0, 9.0])
    P = tendon.force_polytope(A, J, hi, lo)
    assert P.dim == 2 and P.bounded
    check_against_lp(P, A, J, lo, hi, rng)


def test_dh_finger_4_joints_d3():
    rng = np.random.default_rng(8)
    dh = [[0.0, np.pi / 2, 0.0, 0.0], [4.0, 0.0, 0.0, 0.0], [3.0, 0.0, 0.0, 0.0],
          [2.0, 0.0, 0.0, 0.0]]
    J = tendon.dh_jacobian(dh, [0.2, 0.5, 0.7, 0.3])
    A = np.array([[1.0, 1.0, 1.0, 1.0], [-1.0, 1.0, 1.0, 1.0], [0.0, -1.0, 1.0, 1.0],
                  [0.0, 0.0, -1.0, 1.0], [0.0, 0.0, 0.0, -1.0], [1.0, -1.0, -1.0, -1.0]])
    lo, hi = np.full(6, 1.0), np.full(6, 20.0)
    P = tendon.force_polytope(A, J, hi, lo)
    assert P.dim == 3
    check_against_lp(P, A, J, lo, hi, rng)


# ---- ellipsoid ----------------------------------------------------------------

def test_force_ellipsoid_example2_and_weights():
    E = tendon.force_ellipsoid(EX2_A, EX2_J)
    # A^T A = (9/2) I for the tetrahedron; S = J (A^T A)^-1 J^T = 50 * 2/9 I
    assert np.allclose(E.radii, 1 / np.sqrt(100 / 9)) and E.rank == 3
    w = np.array([1.0, 2.0, 0.5, 3.0])
    E = tendon.force_ellipsoid(EX2_A, EX2_J, w)
    S = EX2_J @ np.linalg.inv(EX2_A.T @ np.diag(w**2) @ EX2_A) @ EX2_J.T
    assert np.allclose(E.shape, S)
    assert np.allclose(np.sort(E.radii), np.sort(1 / np.sqrt(np.linalg.eigvalsh(S))))
    # f on the boundary along each axis: f^T S f = 1
    for k in range(3):
        f = E.radii[k] * E.axes[:, k]
        assert f @ S @ f == pytest.approx(1.0)


def test_force_ellipsoid_singular_is_unbounded():
    E = tendon.force_ellipsoid(EX2_A, np.diag([1.0, 1.0, 0.0]))
    assert E.radii[0] == np.inf and E.rank == 2 and E.volume == np.inf


# ---- bad input -------------------------------------------------------------------

@pytest.mark.parametrize("kw,match,code", [
    (dict(t_min=[-1.0, 0, 0, 0]), r"t_min\[0\] = -1 must be >= 0", -104),
    (dict(t_min=[0, 0, 10.0, 0]), r"t_min\[2\] = 10 must be < t_max\[2\] = 10", -104),
    (dict(t_min=[0, np.nan, 0, 0]), r"t_min\[1\]", -103),
])
def test_bad_limits(kw, match, code):
    with pytest.raises(TendonError, match=match) as info:
        tendon.force_polytope(EX2_A, EX2_J, np.full(4, 10.0), **kw)
    assert info.value.code == code


def test_bad_sizes_and_weights():
    with pytest.raises(TendonError) as info:
        tendon.force_polytope(EX2_A, EX2_J, np.full(3, 10.0))
    assert "t_max" in str(info.value)
    with pytest.raises(TendonError, match=r"weights\[1\] = -1"):
        tendon.force_ellipsoid(EX2_A, EX2_J, [1.0, -1.0, 1.0, 1.0])
    with pytest.raises(TendonError):
        tendon.dexterous_force(EX2_A, np.eye(4), np.full(4, 10.0))


def test_forces_below_the_double_range_are_refused_not_zero():
    """F = J^-T A^T [0, t]: with A = (1e-300, -16), t_max = (3, 1e-300) and
    J = 1e300 the force scale max|A| max(t) / J is 5e-299 (in range) but F is
    [-1.6e-599, 3e-600], below it: a clear error, never F = {0} and f_a = 0.
    The same finger with J = 1 has F = [-1.6e-299, 3e-300], in range."""
    A, t_max = np.array([[1e-300], [-16.0]]), np.array([3.0, 1e-300])
    for call in (tendon.force_polytope, tendon.dexterous_force):
        with pytest.raises(TendonError, match="fall below the double range") as info:
            call(A, [[1e300]], t_max, np.zeros(2))
        assert info.value.code == -201
    F = tendon.force_polytope(A, [[1.0]], t_max, np.zeros(2))
    assert sorted(F.vertices[:, 0]) == pytest.approx([-1.6e-299, 3e-300], rel=1e-15)


def test_repr_one_line():
    r = repr(tendon.force_polytope(EX2_A, EX2_J, np.full(4, 10.0), np.ones(4)))
    assert "\n" not in r and "14 vertices" in r and "origin interior" in r
