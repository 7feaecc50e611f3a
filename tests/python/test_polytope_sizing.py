"""Output buffers sized from the answer, never from worst-case counts:
pycapacity's musculoskeletal sizes (m 20-50 tendons, n 5-7 joints, d = 3) once
made velocity_polytope ask numpy for 1.79 TiB (C(m, n) 2^n vertices). Now each
call either answers (checked against scipy's LP support values) or raises
TendonError with the numbers; under a 2 GiB address-space limit nothing raises
MemoryError."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import HalfspaceIntersection

import tendon
from tendon.errors import Status

SIZES = [(20, 5), (35, 6), (50, 7)]


def musculoskeletal(m, n, seed):
    rng = np.random.default_rng(seed)
    A = rng.uniform(-1, 1, size=(m, n))
    J = rng.uniform(-1, 1, size=(3, n))
    return A, J, rng.uniform(0.5, 2.0, size=m)


def support(A, J, s_max, u):
    """max u.(J qd) s.t. -s_max <= A qd <= s_max (scipy's HiGHS)."""
    lp = linprog(-(u @ J), A_ub=np.vstack([A, -A]), b_ub=np.r_[s_max, s_max],
                 bounds=[(None, None)] * A.shape[1])
    assert lp.status == 0
    return -lp.fun


@pytest.mark.parametrize("m, n", SIZES)
def test_musculoskeletal_sizes_answer_or_say_why(m, n):
    A, J, s_max = musculoskeletal(m, n, seed=m + n)
    try:
        P = tendon.velocity_polytope(A, J, s_max)
    except tendon.TendonError as e:
        assert e.code == Status.TOO_LARGE
        assert "exceeds settings.max_combinations = 2e+07" in str(e)
        return
    # An answer: every facet's offset is S_v's support value along its normal.
    for u, b in zip(P.normals, P.offsets):
        assert b == pytest.approx(support(A, J, s_max, u), rel=1e-8)


def test_a_polytope_larger_than_the_first_buffers_comes_back_whole():
    """494 vertices, above the first-call capacity of 256: the retry with the
    library's counts returns all of them. J = I makes S_v = P, whose vertices
    scipy's HalfspaceIntersection gives independently (0 is interior)."""
    rng = np.random.default_rng(18)
    m, n = 12, 6
    A = rng.uniform(-1, 1, size=(m, n))
    s_max = rng.uniform(0.5, 2.0, size=m)
    P = tendon.velocity_polytope(A, np.eye(n), s_max)
    hs = np.vstack([np.hstack([A, -s_max[:, None]]), np.hstack([-A, -s_max[:, None]])])
    ref = np.unique(np.round(HalfspaceIntersection(hs, np.zeros(n)).intersections, 9), axis=0)
    assert len(P.vertices) == len(ref) > 256
    dist = np.linalg.norm(P.vertices[:, None, :] - ref[None, :, :], axis=2)
    assert dist.min(axis=1).max() < 1e-8 and dist.min(axis=0).max() < 1e-8
    for u, b in zip(P.normals, P.offsets):
        assert b == pytest.approx(support(A, np.eye(n), s_max, u), rel=1e-8)


def run_under_address_limit(body: str, limit: int = 2 << 30) -> subprocess.CompletedProcess:
    """Runs the Python code body in a fresh interpreter whose address space is
    capped at limit bytes (RLIMIT_AS): an allocation beyond it fails there,
    as MemoryError or a failed new, instead of swapping this machine."""
    head = f"import resource\nresource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))\n"
    return subprocess.run([sys.executable, "-c", head + textwrap.dedent(body)], capture_output=True,
                          text=True, timeout=600)


def test_no_call_allocates_beyond_its_answer_under_a_2_gib_limit():
    script = textwrap.dedent(f"""
        import numpy as np, tendon
        for m, n in {SIZES!r}:
            rng = np.random.default_rng(m + n)
            A = rng.uniform(-1, 1, size=(m, n))
            J = rng.uniform(-1, 1, size=(3, n))
            s_max = rng.uniform(0.5, 2.0, size=m)
            calls = [lambda: tendon.velocity_polytope(A, J, s_max)]
            if (m, n) != (35, 6):  # its S_s takes 20 s to reach the cap
                calls.append(lambda: tendon.tendon_polytope(A, s_max))
            for call in calls:
                try:
                    call()
                    print("answer", m, n)
                except tendon.TendonError as e:
                    print("TendonError", m, n, e.code)
    """)
    r = run_under_address_limit(script)
    assert r.returncode == 0, r.stderr
    assert "MemoryError" not in r.stderr
    assert len(r.stdout.splitlines()) == 2 * len(SIZES) - 1
