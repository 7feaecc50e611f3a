"""S_v and v_a at pycapacity's musculoskeletal sizes (m 20-50 tendons, n 5-7
joints, d = 3), where P's vertex enumeration (C(m, n) 2^n bases, 1.1e10 for
(50, 7)) is out of reach and libtendon builds S_v from support queries.
Checked against scipy alone: HiGHS LPs for feasibility and support values
(the exact S_v, never enumerated), and scipy's ConvexHull of the returned
vertices for their count and the volume."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import tendon
from test_polytope_sizing import run_under_address_limit

SIZES = [(20, 5), (35, 6), (50, 7)]


def design(m, n, one_way, seed):
    """Random A, J (3 x n) and limits. One-way: s_min = 0, with each row's sign
    chosen so that a random q0 has A q0 > 0 (else P = {0}); two-way:
    asymmetric limits."""
    rng = np.random.default_rng(seed)
    A = rng.uniform(-1, 1, size=(m, n))
    J = rng.uniform(-1, 1, size=(3, n))
    s_max = rng.uniform(0.5, 2.0, size=m)
    if one_way:
        A *= np.sign(A @ rng.uniform(-1, 1, size=n))[:, None]
        return A, J, s_max, np.zeros(m)
    return A, J, s_max, -rng.uniform(0.3, 2.5, size=m)


def support(A, J, s_max, s_min, u):
    """max u . (J q) over s_min <= A q <= s_max (HiGHS)."""
    lp = linprog(-(u @ J), A_ub=np.vstack([A, -A]), b_ub=np.r_[s_max, -s_min],
                 bounds=[(None, None)] * A.shape[1], method="highs")
    assert lp.status == 0, lp.message
    return -lp.fun


def in_image(A, J, s_max, s_min, v):
    """Whether some q within the limits has J q = v (an LP feasibility problem)."""
    lp = linprog(np.zeros(A.shape[1]), A_ub=np.vstack([A, -A]), b_ub=np.r_[s_max, -s_min],
                 A_eq=J, b_eq=v, bounds=[(None, None)] * A.shape[1], method="highs")
    return lp.status == 0


def facet_volume(P):
    """Volume from the facets: sum of offset x area / 3, each facet's area from
    scipy's 2-D hull of its vertices in an orthonormal basis of its plane."""
    total = 0.0
    for u, b, idx in zip(P.normals, P.offsets, P.facet_vertices):
        basis = np.linalg.svd(u[None, :])[2][1:]
        total += b * ConvexHull(P.vertices[idx] @ basis.T).volume / 3
    return total


CASES = [(m, n, one_way) for m, n in SIZES for one_way in (False, True)]


@pytest.fixture(scope="module", params=CASES, ids=lambda c: f"m{c[0]}-n{c[1]}-{'one' if c[2] else 'two'}-way")
def solved(request):
    m, n, one_way = request.param
    A, J, s_max, s_min = design(m, n, one_way, seed=100 * m + n + one_way)
    return A, J, s_max, s_min, tendon.velocity_polytope(A, J, s_max, s_min)


def test_every_vertex_is_the_image_of_a_feasible_joint_velocity(solved):
    A, J, s_max, s_min, P = solved
    assert not P.flat and len(P.vertices) >= 4
    assert all(in_image(A, J, s_max, s_min, v) for v in P.vertices)


def test_facet_offsets_are_the_lp_support_values(solved):
    A, J, s_max, s_min, P = solved
    scale = P.v_max
    for u, b in zip(P.normals, P.offsets):
        assert abs(b - support(A, J, s_max, s_min, u)) <= 1e-9 * scale


def test_support_along_random_directions_is_attained_by_a_vertex(solved):
    A, J, s_max, s_min, P = solved
    rng = np.random.default_rng(7)
    for u in rng.normal(size=(200, 3)):
        u /= np.linalg.norm(u)
        assert abs((P.vertices @ u).max() - support(A, J, s_max, s_min, u)) <= 1e-9 * P.v_max


def test_scipy_hull_of_the_vertices_agrees(solved):
    _, _, _, _, P = solved
    H = ConvexHull(P.vertices)
    assert len(H.vertices) == len(P.vertices)
    assert facet_volume(P) == pytest.approx(H.volume, rel=1e-9)


def test_v_a_is_the_closest_facet_and_the_lp_agrees(solved):
    A, J, s_max, s_min, P = solved
    va = tendon.dexterous_velocity(A, J, s_max, s_min)
    assert va == pytest.approx(P.offsets.min(), rel=1e-12, abs=1e-12 * P.v_max)
    # The ball of radius v_a is inside (support >= v_a along every facet
    # normal), and the closest facet's normal has support v_a.
    h = np.array([support(A, J, s_max, s_min, u) for u in P.normals])
    assert (h >= va * (1 - 1e-9) - 1e-9 * P.v_max).all()
    assert h.min() <= va * (1 + 1e-9) + 1e-9 * P.v_max


def test_the_largest_size_computes_under_a_2_gib_address_limit():
    m, n = SIZES[-1]
    A, J, s_max, s_min = design(m, n, False, seed=100 * m + n)
    r = run_under_address_limit(f"""
        import numpy as np, tendon
        A = np.array({A.tolist()!r}); J = np.array({J.tolist()!r})
        P = tendon.velocity_polytope(A, J, np.array({s_max.tolist()!r}), np.array({s_min.tolist()!r}))
        print(len(P.vertices), repr(P.v_a))
    """)
    assert r.returncode == 0, r.stderr
    P = tendon.velocity_polytope(A, J, s_max, s_min)
    assert r.stdout.split() == [str(len(P.vertices)), repr(P.v_a)]


@pytest.mark.parametrize("one_way", [False, True], ids=["two-way", "one-way"])
def test_v_a_map_at_the_largest_size_equals_calls_and_the_lp(one_way):
    """The map over a 7-joint DH arm with 50 tendons takes v_a from support
    queries (closest facet first) without building S_v: equal bit for bit to
    the per-configuration calls, and the ball of radius v_a touches S_v
    (HiGHS support values along the full polytope's facet normals)."""
    rng = np.random.default_rng(20261215)
    A, _, s_max, s_min = design(50, 7, one_way, seed=5007 + one_way)
    table = [[30.0 - 3 * i, np.pi / 2 if i % 2 == 0 else -np.pi / 2, 0, 0] for i in range(7)]
    model = tendon.Model(("dh", table))
    Q = rng.uniform(-1.2, 1.2, size=(6, 7))
    va = tendon.dexterity_map(model, A, s_max, Q, s_min=s_min, measures=("v_a",)).v_a
    for i, q in enumerate(Q):
        J = model.jacobian(q)
        assert va[i] == tendon.dexterous_velocity(A, J, s_max, s_min), i
        P = tendon.velocity_polytope(A, J, s_max, s_min)
        assert va[i] == pytest.approx(P.offsets.min(), rel=1e-12, abs=1e-12 * P.v_max), i
        h = np.array([support(A, J, s_max, s_min, u) for u in P.normals])
        assert h.min() == pytest.approx(va[i], rel=1e-9, abs=1e-9 * P.v_max), i
