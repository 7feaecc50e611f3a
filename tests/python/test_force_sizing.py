"""Force polytope buffers sized from the answer, never from worst-case counts:
for large designs (m 20-40 tendons, d = 3) force_polytope asked numpy for 2^m
vertices for d = n, and for d < n for 4 C(m, n-1) vertices times 2 C(m, n-1)
facets as incidences (3 GB for m = 40, n = 4). Now each call either answers
(checked against scipy's LP support values) or raises TendonError with the
numbers; under a 2 GiB address-space limit nothing raises MemoryError. (m = 35,
n = 6 and m = 50, n = 7 take the C core minutes before it refuses them, so
the sizes here are ones it judges at once.)"""

from __future__ import annotations

import itertools
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import tendon
from tendon.errors import Status

SIZES = [(20, 5), (40, 3), (40, 4)]  # d = 3: d < n, d = n, d < n


def musculoskeletal(m, n, seed):
    rng = np.random.default_rng(seed)
    A = rng.uniform(-1, 1, size=(m, n))
    J = rng.uniform(-1, 1, size=(3, n))
    t_min = rng.uniform(0.0, 0.5, size=m)
    return A, J, t_min + rng.uniform(0.5, 2.0, size=m), t_min


def support(A, J, t_max, t_min, u):
    """max u.f s.t. J^T f = A^T t, t_min <= t <= t_max (scipy's HiGHS, variables (f, t))."""
    d, m = J.shape[0], A.shape[0]
    lp = linprog(np.r_[-u, np.zeros(m)], A_eq=np.hstack([J.T, -A.T]), b_eq=np.zeros(A.shape[1]),
                 bounds=[(None, None)] * d + list(zip(t_min, t_max)))
    assert lp.status == 0
    return -lp.fun


def check_facets(F, A, J, t_max, t_min):
    for u, b in zip(F.normals, F.offsets):
        assert b == pytest.approx(support(A, J, t_max, t_min, u), rel=1e-8, abs=1e-9)
    assert np.allclose(F.tensions @ A, F.vertices @ J, atol=1e-9)
    assert np.all(F.tensions >= t_min - 1e-9) and np.all(F.tensions <= t_max + 1e-9)


@pytest.mark.parametrize("m, n", SIZES)
def test_musculoskeletal_sizes_answer_or_say_why(m, n):
    A, J, t_max, t_min = musculoskeletal(m, n, seed=m + n)
    try:
        F = tendon.force_polytope(A, J, t_max, t_min)
    except tendon.TendonError as e:
        assert e.code == Status.TOO_LARGE
        assert "exceed settings.max_combinations = 2e+07" in str(e)
        return
    check_facets(F, A, J, t_max, t_min)


def test_a_square_force_polytope_larger_than_the_first_buffers_comes_back_whole():
    """d = n = 4, m = 10: the zonotope J^-T A^T [t_min, t_max] has
    2 (C(9,0) + C(9,1) + C(9,2) + C(9,3)) = 260 vertices, above the first-call
    capacity of 256. scipy's ConvexHull of all 2^10 tension corners' forces
    gives them independently."""
    rng = np.random.default_rng(7)
    m, n = 10, 4
    A = rng.uniform(-1, 1, size=(m, n))
    J = rng.uniform(-1, 1, size=(n, n)) + 2 * np.eye(n)
    t_min = rng.uniform(0.0, 0.5, size=m)
    t_max = t_min + rng.uniform(0.5, 2.0, size=m)
    F = tendon.force_polytope(A, J, t_max, t_min)
    corners = np.array([np.where(c, t_max, t_min) for c in itertools.product([0, 1], repeat=m)])
    points = np.linalg.solve(J.T, (corners @ A).T).T
    ref = points[ConvexHull(points).vertices]
    assert len(F.vertices) == len(ref) == 260
    dist = np.linalg.norm(F.vertices[:, None, :] - ref[None, :, :], axis=2)
    assert dist.min(axis=1).max() < 1e-9 and dist.min(axis=0).max() < 1e-9
    check_facets(F, A, J, t_max, t_min)


def test_no_call_allocates_beyond_its_answer_under_a_2_gib_limit():
    script = textwrap.dedent(f"""
        import resource, numpy as np, tendon
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
        for m, n in {SIZES!r}:
            rng = np.random.default_rng(m + n)
            A = rng.uniform(-1, 1, size=(m, n))
            J = rng.uniform(-1, 1, size=(3, n))
            t_min = rng.uniform(0.0, 0.5, size=m)
            t_max = t_min + rng.uniform(0.5, 2.0, size=m)
            try:
                tendon.force_polytope(A, J, t_max, t_min)
                print("answer", m, n)
            except tendon.TendonError as e:
                print("TendonError", m, n, e.code)
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "MemoryError" not in r.stderr
    assert len(r.stdout.splitlines()) == len(SIZES), r.stdout
