"""Degenerate polytopes checked against an independent exact enumerator.

`exact_polytope` below enumerates the vertices and facets of
{x : lo <= M x <= hi} in rational arithmetic (`fractions.Fraction`): every
basic solution of n tight rows is solved exactly, feasibility and coincidence
are exact comparisons, and a facet is an inequality whose tight vertices have
exact affine rank n-1. v_a^2 = min_f b_f^2 / |a_f|^2 is rational too, so only
the final square root is inexact.

Inputs are exactly representable doubles (small integers, dyadic
perturbations such as 2^-20 and 2^-40), so both sides see the same problem.

Tolerances (also in the README's hardening section):
  * well-conditioned cases: vertices and v_a within 1e-12 relative (the
    library normalises rows in floating point; rounding is ~1e-15);
  * the configuration 2^-40 (~1e-12) away from singular: cond(J) ~ 4e13, and
    A J^-1 carries a relative error up to cond(J) * eps ~ 1e-2 in the thin
    direction, so vertices and v_a are compared at 1e3 * cond(J) * eps relative;
  * exactly singular J and a lower limit of 0: v_a must be exactly 0.0.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction as F

import numpy as np
import pytest

import tendon


# --------------------------------------------------------------------------
# Exact rational reference
# --------------------------------------------------------------------------
def _solve(rows: list[list[F]], rhs: list[F]) -> list[F] | None:
    """Exact Gaussian elimination; None when the square system is singular."""
    n = len(rows)
    a = [list(r) + [b] for r, b in zip(rows, rhs)]
    for c in range(n):
        p = next((r for r in range(c, n) if a[r][c] != 0), None)
        if p is None:
            return None
        a[c], a[p] = a[p], a[c]
        for r in range(n):
            if r != c and a[r][c] != 0:
                f = a[r][c] / a[c][c]
                a[r] = [x - f * y for x, y in zip(a[r], a[c])]
    return [a[i][n] / a[i][i] for i in range(n)]


def _rank(rows: list[list[F]]) -> int:
    a = [list(r) for r in rows]
    rank, cols = 0, len(a[0]) if a else 0
    for c in range(cols):
        p = next((r for r in range(rank, len(a)) if a[r][c] != 0), None)
        if p is None:
            continue
        a[rank], a[p] = a[p], a[rank]
        for r in range(len(a)):
            if r != rank and a[r][c] != 0:
                f = a[r][c] / a[rank][c]
                a[r] = [x - f * y for x, y in zip(a[r], a[rank])]
        rank += 1
    return rank


def _affine_rank(points: list[tuple[F, ...]]) -> int:
    if len(points) <= 1:
        return 0
    p0 = points[0]
    return _rank([[x - y for x, y in zip(p, p0)] for p in points[1:]])


def exact_polytope(M, lo, hi):
    """Vertices (set of Fraction tuples), facets [(a, b, tight vertex set)] and
    v_a^2 of {x : lo <= M x <= hi}, M m x n with full column rank."""
    M = [[F(x) for x in row] for row in M]
    lo, hi = [F(x) for x in lo], [F(x) for x in hi]
    m, n = len(M), len(M[0])
    verts: set[tuple[F, ...]] = set()
    for rows in itertools.combinations(range(m), n):
        for sides in itertools.product((0, 1), repeat=n):
            rhs = [hi[i] if s else lo[i] for i, s in zip(rows, sides)]
            x = _solve([M[i] for i in rows], rhs)
            if x is None:
                continue
            if all(lo[i] <= sum(a * b for a, b in zip(M[i], x)) <= hi[i] for i in range(m)):
                verts.add(tuple(x))
    facets, seen = [], set()
    for i in range(m):
        for a, b in ((M[i], hi[i]), ([-x for x in M[i]], -lo[i])):
            tight = frozenset(v for v in verts if sum(p * q for p, q in zip(a, v)) == b)
            if len(tight) >= n and _affine_rank(sorted(tight)) == n - 1 and tight not in seen:
                seen.add(tight)
                facets.append((a, b, tight))
    va2 = min((b * b / sum(x * x for x in a) for a, b, _ in facets), default=F(0))
    return verts, facets, va2


def _matmul_inv(A, J):
    """Exact A J^-1 (J square) as Fractions."""
    n = len(J)
    Jt = [[F(J[c][r]) for c in range(n)] for r in range(n)]  # J^T
    out = []
    for row in A:  # solve J^T y = a^T  <=>  y^T = a J^-1
        out.append(_solve(Jt, [F(x) for x in row]))
    return out


def _match(lib_vertices: np.ndarray, exact: set, rtol: float) -> None:
    """Same number of vertices, and each exact vertex has a library vertex
    within rtol * max(1, |v|) (infinity norm)."""
    ex = np.array([[float(x) for x in v] for v in exact])
    assert lib_vertices.shape == ex.shape, (lib_vertices, ex)
    for v in ex:
        d = np.abs(lib_vertices - v).max(axis=1)
        assert d.min() <= rtol * max(1.0, np.abs(v).max()), (v, lib_vertices)


I2 = np.eye(2)
I3 = np.eye(3)


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------
def test_pyramid_apex_where_five_planes_meet():
    """Four side planes x+-z, y+-z <= 1 and a redundant x+y+2z <= 2 (tight
    along an edge, not a facet) all pass through the apex (0, 0, 1); the base
    z >= -1. The apex is a single vertex on 4 facets."""
    M = [[1, 0, 1], [-1, 0, 1], [0, 1, 1], [0, -1, 1], [0, 0, 1], [1, 1, 2]]
    lo = [-8, -8, -8, -8, -1, -16]
    hi = [1, 1, 1, 1, 3, 2]
    verts, facets, va2 = exact_polytope(M, lo, hi)
    assert (F(0), F(0), F(1)) in verts and len(verts) == 5 and len(facets) == 5
    P = tendon.velocity_polytope(np.array(M, float), I3, hi, lo)
    _match(P.vertices, verts, 1e-12)
    assert len(P.offsets) == len(facets)
    apex = int(np.argmin(np.abs(P.vertices - [0, 0, 1]).max(axis=1)))
    assert sum(apex in f for f in P.facet_vertices) == 4
    assert P.inscribed_radius == pytest.approx(float(va2) ** 0.5, rel=1e-12)
    assert tendon.dexterous_velocity(np.array(M, float), I3, hi, lo) == pytest.approx(
        float(va2) ** 0.5, rel=1e-12)


@pytest.mark.parametrize("eps", [2.0 ** -20, 2.0 ** -40])
def test_nearly_parallel_facets(eps):
    """x <= 1 and x + eps*y <= 1 meet at (1, 0) at an angle of ~eps. At
    2^-20 (~1e-6) they are two facets; at 2^-40 (~1e-12) the two planes are
    closer than vertex_tol (1e-9) times the size over the whole polytope, so the
    library merges them into one facet (documented resolution), while every
    vertex and v_a still match the exact ones."""
    M = [[1, 0], [1, eps], [0, 1], [-1, 1]]
    hi = [1, 1, 1, 1]
    lo = [-1, -1, -1, -2]
    verts, facets, va2 = exact_polytope(M, lo, hi)
    P = tendon.velocity_polytope(np.array(M), I2, hi, lo)
    _match(P.vertices, verts, 1e-12)
    assert len(P.offsets) == (len(facets) if eps > 1e-9 else len(facets) - 1)
    assert P.inscribed_radius == pytest.approx(float(va2) ** 0.5, rel=1e-12)


def test_one_way_tendon_puts_origin_on_a_facet():
    """Tendon 0 may only be pulled (s_min = 0): v_a = 0 exactly, not ~1e-17."""
    A = [[1, 0], [-1, 1], [-1, -1]]
    lo, hi = [0, -1, -1], [1, 1, 1]
    verts, facets, va2 = exact_polytope(A, lo, hi)
    assert va2 == 0
    P = tendon.velocity_polytope(np.array(A, float), I2, hi, lo)
    _match(P.vertices, verts, 1e-12)
    assert len(P.offsets) == len(facets)
    assert P.inscribed_radius == 0.0
    assert not P.flat
    va = tendon.dexterous_velocity(np.array(A, float), I2, hi, lo)
    assert va == 0.0 and math.copysign(1.0, va) == 1.0  # +0, never -0
    M = tendon.dexterity_map(("planar", [1.0, 1.0]), np.array(A, float), hi, [[0.3, 1.1]], lo,
                             measures=("v_a",))
    assert math.copysign(1.0, M.v_a[0]) == 1.0


def test_exactly_singular_configuration_is_flat():
    """J = [[1, 2], [2, 4]]: S_v = J P is the segment {t (1, 2)}; its end
    points are the images of P's vertices with extreme (1, 2) . (J x)."""
    A = [[2, 0], [-1, 1], [-1, -1]]
    hi = [1, 1, 1]
    lo = [-1, -1, -1]
    J = [[1, 2], [2, 4]]
    verts, _, _ = exact_polytope(A, lo, hi)
    t = [F(1) * x[0] + 2 * x[1] for x in verts]  # J x = (1*x0 + 2*x1) * (1, 2)
    ends = {(min(t), 2 * min(t)), (max(t), 2 * max(t))}
    P = tendon.velocity_polytope(np.array(A, float), np.array(J, float), hi, lo)
    assert P.flat and P.affine_dim == 1 and P.inscribed_radius == 0.0 and len(P.offsets) == 0
    _match(P.vertices, ends, 1e-12)
    assert tendon.dexterous_velocity(np.array(A, float), np.array(J, float), hi, lo) == 0.0


@pytest.mark.parametrize("delta", [2.0 ** -40, 2.0 ** -30])
def test_configuration_near_singular_below_resolution_is_flat(delta):
    """J[1][1] = 4 + delta. delta = 2^-40 (~1e-12 from singular):
    sigma_min/sigma_max of J = 3.6e-14 < rank_tol = 1e-13, J counts as
    singular. delta = 2^-30: J is invertible, but S_v is a sliver whose width
    (~1e-10) is below vertex_tol * v_max, so it is reported flat too. In both,
    the exact v_a is below the documented resolution vertex_tol * v_max, the
    library says flat, v_a = 0, and its end points give the exact v_max."""
    A = [[2, 0], [-1, 1], [-1, -1]]
    hi, lo = [1, 1, 1], [-1, -1, -1]
    J = [[1.0, 2.0], [2.0, 4.0 + delta]]
    verts, facets, va2 = exact_polytope(_matmul_inv(A, J), lo, hi)
    vmax = max(float(sum(x * x for x in v)) ** 0.5 for v in verts)
    assert 0 < float(va2) ** 0.5 < 1e-9 * vmax
    P = tendon.velocity_polytope(np.array(A, float), np.array(J), hi, lo)
    assert P.flat and P.affine_dim == 1 and P.inscribed_radius == 0.0 and len(P.offsets) == 0
    assert P.max_speed == pytest.approx(vmax, rel=1e-9)
    # Every exact vertex lies within the resolution of the library's segment.
    a, b = P.vertices[np.argmax(P.vertices @ [1, 2])], P.vertices[np.argmin(P.vertices @ [1, 2])]
    for v in verts:
        v = np.array([float(x) for x in v])
        t = np.clip((v - b) @ (a - b) / ((a - b) @ (a - b)), 0, 1)
        assert np.linalg.norm(b + t * (a - b) - v) <= 1e-9 * vmax
    va_fast = tendon.dexterous_velocity(np.array(A, float), np.array(J), hi, lo)
    assert va_fast <= 1e-9 * vmax  # 0, or the sliver's width from the closed form


def test_configuration_near_singular_but_resolved():
    """J[1][1] = 4 + 2^-16: invertible and resolved; compared with the exact
    S_v = {v : lo <= A J^-1 v <= hi} at 1e3 * cond(J) * eps relative (A J^-1 is
    only that accurate in floating point)."""
    A = [[2, 0], [-1, 1], [-1, -1]]
    hi, lo = [1, 1, 1], [-1, -1, -1]
    J = [[1.0, 2.0], [2.0, 4.0 + 2.0 ** -16]]
    verts, facets, va2 = exact_polytope(_matmul_inv(A, J), lo, hi)
    rtol = 1e3 * np.linalg.cond(np.array(J)) * np.finfo(float).eps
    P = tendon.velocity_polytope(np.array(A, float), np.array(J), hi, lo)
    assert not P.flat and P.affine_dim == 2
    assert len(P.offsets) == len(facets)
    _match(P.vertices, verts, rtol)
    va = float(va2) ** 0.5
    assert 0 < va < 1e-4
    assert P.inscribed_radius == pytest.approx(va, rel=rtol)
    assert tendon.dexterous_velocity(np.array(A, float), np.array(J), hi, lo) == pytest.approx(va, rel=rtol)


def test_tendon_polytope_of_a_rational_structure_matrix():
    """S_s in the coordinates of tendons (0, 1): the box cut by s_2 = B s_I."""
    A = [[2, 0], [-1, 1], [-1, -1]]
    hi, lo = [2, 1, 1], [-2, -1, -1]
    # s_2 = b . (s_0, s_1): A_2 = b A_I  =>  b = A_2 A_I^-1
    b = _matmul_inv([A[2]], [A[0], A[1]])[0]
    M = [[1, 0], [0, 1], b]
    verts, facets, va2 = exact_polytope(M, [lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]])
    P = tendon.tendon_polytope(np.array(A, float), hi, lo, independent=[0, 1])
    assert P.independent == (0, 1)
    _match(P.vertices, verts, 1e-12)
    assert len(P.offsets) == len(facets)
    assert P.inscribed_radius == pytest.approx(float(va2) ** 0.5, rel=1e-12)


def test_square_sv_from_inexact_vertices_is_refused_while_v_a_is_exact():
    """J of cond 2.2e12 (inside 1/rank_tol) and A of cond 6.6e12: A J^-1 has no
    well-conditioned basis, so S_v would be J times P's vertices, whose errors
    (about cond(A) eps) exceed S_v's thickness; that hull said v_a = 3.4e-5.
    The closed form against exact rational arithmetic, and the hull refused."""
    A = [[17.75, 17.75, -15.75, 0], [17.75, 17.75, 17.75, 19.75],
         [31.75, 31.750000000403226, 31.749999999593602, -16],
         [31.750000000374648, 31.750000000200028, -19.500000000122853, 31.750000000403226],
         [63.500000000749296, 63.500000000400057, -39.000000000245706, 63.500000000806452],
         [31.750000000403226] * 4]
    J = [[31.750000000403226, 31.750000000403226, 17.75, 17.75],
         [31.750000000403226, 31.7500000000508, -15.5, -15.5], [-15.5] * 4,
         [31.750000000403226, 31.750000000403226, 31.750000000403226, 31.749999999596778]]
    lo, hi = [-0.5, -2.5, -0.5, -1.5, -1, -0.5], [0.5, 2.5, 2.5, 2.5, 0.5, 1]
    rows = _matmul_inv(A, J)  # exact A J^-1
    exact = min(min(h, -l) / math.sqrt(float(sum(x * x for x in row)))
                for row, l, h in zip(rows, lo, hi))
    va = tendon.dexterous_velocity(np.array(A), np.array(J), hi, lo)
    assert va == pytest.approx(exact, rel=1e-5)  # cond(J) eps = 5e-4 at worst
    with pytest.raises(tendon.TendonError, match="cannot be resolved to settings.vertex_tol") as info:
        tendon.velocity_polytope(np.array(A), np.array(J), hi, lo)
    assert info.value.code == -201

