"""The ellipsoid's semi-axes (the singular values of M = J R^-1) for d = 2 and 3
against LAPACK's SVD (numpy) and against a 60-digit Jacobi eigen-solver on
T T^T (decimal, T's entries taken exactly), on random, graded, ill-conditioned,
singular, repeated and extreme-scale inputs.

With A = I (n x n) the structure factor R is a power of two times I, so M is
J up to an exact power of two and the radii are the singular values of J: J
is chosen directly. A lower triangular square J reaches the library as the
upper triangular T = J^T itself; a full or wide J goes through its QR first.
"""

from decimal import Decimal, localcontext

import numpy as np
import pytest

import tendon

EPS = np.finfo(float).eps


def radii_of(J):
    J = np.asarray(J, dtype=float)
    return tendon.velocity_ellipsoid(np.eye(J.shape[1]), J)


def reference_singular_values(T):
    """Singular values of T, descending, to ~50 digits: cyclic Jacobi on T T^T in
    60-digit decimal arithmetic (T's doubles converted exactly, so squaring the
    condition number costs nothing at this precision)."""
    with localcontext() as ctx:
        ctx.prec = 60
        rows = [[Decimal(float(x)) for x in row] for row in np.asarray(T)]
        d = len(rows)
        S = [[sum(rows[i][k] * rows[j][k] for k in range(len(rows[i]))) for j in range(d)] for i in range(d)]
        tiny = Decimal(10) ** -58
        for _ in range(60):
            off = sum(S[i][j] * S[i][j] for i in range(d) for j in range(d) if i != j)
            scale = sum(S[i][i] * S[i][i] for i in range(d))
            if off <= tiny * tiny * scale:
                break
            for p in range(d - 1):
                for q in range(p + 1, d):
                    if S[p][q] == 0:
                        continue
                    theta = (S[q][q] - S[p][p]) / (2 * S[p][q])
                    sign = 1 if theta >= 0 else -1
                    t = sign / (abs(theta) + (theta * theta + 1).sqrt())
                    c = 1 / (t * t + 1).sqrt()
                    s = t * c
                    for k in range(d):  # S <- S G (columns p, q)
                        skp, skq = S[k][p], S[k][q]
                        S[k][p], S[k][q] = c * skp - s * skq, s * skp + c * skq
                    for k in range(d):  # S <- G^T S (rows p, q)
                        spk, sqk = S[p][k], S[q][k]
                        S[p][k], S[q][k] = c * spk - s * sqk, s * spk + c * sqk
        ev = sorted((max(S[i][i], Decimal(0)) for i in range(d)), reverse=True)
        return np.array([float(e.sqrt()) for e in ev])


def random_orthogonal(rng, d):
    Q, R = np.linalg.qr(rng.standard_normal((d, d)))
    return Q * np.sign(np.diag(R))


@pytest.mark.parametrize("d", [2, 3])
def test_random_triangular_and_full_match_lapack(d):
    rng = np.random.default_rng(20261215 + d)
    for trial in range(200):
        X = rng.uniform(-2.0, 2.0, (d, d))
        J = np.tril(X) if trial % 2 else X  # triangular T = J^T, or a general one
        ref = np.linalg.svd(J, compute_uv=False)
        got = radii_of(J).radii
        assert got[0] == pytest.approx(ref[0], rel=1e-12, abs=0)
        if ref[-1] > 1e-3 * ref[0]:
            assert got[-1] == pytest.approx(ref[-1], rel=1e-12, abs=0)
        # Every value within the SVD's own backward error bound, O(eps sigma_1).
        assert np.all(np.abs(got - ref) <= 64 * EPS * ref[0])


@pytest.mark.parametrize("d,n", [(2, 3), (2, 4), (3, 4), (3, 5)])
def test_wide_jacobians_match_lapack(d, n):
    rng = np.random.default_rng(7 * d + n)
    for _ in range(100):
        J = rng.standard_normal((d, n))
        ref = np.linalg.svd(J, compute_uv=False)
        e = radii_of(J)
        assert e.radii[0] == pytest.approx(ref[0], rel=1e-12, abs=0)
        assert e.radii[-1] == pytest.approx(ref[-1], rel=1e-11, abs=0)
        assert e.condition == pytest.approx(ref[0] / ref[-1], rel=1e-11, abs=0)
        ball = {2: np.pi, 3: 4.0 * np.pi / 3.0}[d]
        assert e.volume == pytest.approx(ball * np.prod(ref), rel=1e-11, abs=0)


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("cond_exp", [3, 6, 9, 12])
def test_graded_and_ill_conditioned(d, cond_exp):
    rng = np.random.default_rng(100 * d + cond_exp)
    for _ in range(40):
        s = np.logspace(0, -cond_exp, d)
        X = random_orthogonal(rng, d) @ np.diag(s) @ random_orthogonal(rng, d).T
        for J in (X, np.linalg.qr(X.T)[1].T):  # general, and lower triangular (T upper)
            ref = reference_singular_values(J)
            got = radii_of(J).radii
            assert got[0] == pytest.approx(ref[0], rel=1e-13, abs=0)
            # sigma_i to the SVD's accuracy, O(eps sigma_1) absolute ...
            assert np.all(np.abs(got - ref) <= 32 * EPS * ref[0])
            # ... so the well-conditioned smallest one to 1e-12 relative.
            if cond_exp <= 3:
                assert got[-1] == pytest.approx(ref[-1], rel=1e-12, abs=0)
    # A graded triangular T (entries falling by 1e-4 per row): each value relative.
    T = np.array([[1.0, 0.3, -0.7], [0.0, 2e-4, 0.5e-4], [0.0, 0.0, 3e-8]])[:d, :d]
    ref = reference_singular_values(T)
    got = radii_of(T.T).radii
    assert np.all(np.abs(got - ref) <= 32 * EPS * ref[0])


def test_repeated_singular_values():
    rng = np.random.default_rng(3)
    for _ in range(100):
        U, V = random_orthogonal(rng, 3), random_orthogonal(rng, 3)
        for s in ([2.0, 2.0, 2.0], [1.0, 1.0, 0.25], [3.0, 0.5, 0.5], [1.0, 1.0 - 1e-9, 0.1]):
            J = U @ np.diag(s) @ V.T
            ref = reference_singular_values(J)
            e = radii_of(J)
            assert np.all(np.abs(e.radii - ref) <= 16 * EPS * ref[0])
            assert e.radii[0] == pytest.approx(ref[0], rel=1e-14, abs=0)
    # Exactly isotropic, diagonal: the axes' lengths come out exact.
    e = radii_of(np.diag([0.1, 0.1, 0.1]))
    assert list(e.radii) == [0.1, 0.1, 0.1] and e.condition == 1.0
    for d in (2, 3):
        r = np.eye(d)[::-1] * 1.5  # a permutation: singular values all 1.5
        assert list(radii_of(r).radii) == [1.5] * d


def test_two_largest_close_on_both_sides_of_the_branch_point():
    """sigma_1 and sigma_2 from 0.5 down to 1e-12 apart: the 3x3 eigenvalue
    solve takes its closed form for the wider gaps and deflates the closest
    ones (det(B) / 2 below -0.99); on both sides the largest is accurate to a
    few ulps and every value to the SVD's O(eps sigma_1)."""
    rng = np.random.default_rng(23)
    for gap in np.logspace(np.log10(0.5), -12, 28):
        for s3 in (0.5 * (1.0 - gap), 1e-2, 1e-6):
            U, V = random_orthogonal(rng, 3), random_orthogonal(rng, 3)
            J = U @ np.diag([1.0, 1.0 - gap, s3]) @ V.T
            ref = reference_singular_values(J)
            e = radii_of(J)
            assert e.radii[0] == pytest.approx(ref[0], rel=8 * EPS, abs=0), gap
            assert np.all(np.abs(e.radii - ref) <= 16 * EPS * ref[0]), gap
            assert e.condition == pytest.approx(ref[0] / ref[2], rel=1e-9), gap


@pytest.mark.parametrize("d", [2, 3])
def test_singular_and_nearly_singular(d):
    rng = np.random.default_rng(11 + d)
    U, V = random_orthogonal(rng, d), random_orthogonal(rng, d)
    s = np.linspace(1.0, 0.5, d)
    s[-1] = 0.0
    # Exactly singular: a zero diagonal entry of the triangular T.
    T = np.triu(rng.uniform(-1, 1, (d, d)))
    T[d - 1, d - 1] = 0.0
    e = radii_of(T.T)
    assert e.rank == d - 1 and e.volume == 0.0 and e.condition == np.inf
    # 1e-12 from singular: still rank d at rank_tol 1e-13, condition ~ 1e12.
    s[-1] = 1e-12
    J = U @ np.diag(s) @ V.T
    ref = reference_singular_values(J)
    e = radii_of(J)
    assert e.rank == d
    assert np.all(np.abs(e.radii - ref) <= 32 * EPS * ref[0])
    assert e.condition == pytest.approx(ref[0] / ref[-1], rel=1e-3)


@pytest.mark.parametrize("scale", [1e-150, 1e150])
@pytest.mark.parametrize("d,n", [(2, 2), (3, 3), (2, 3), (3, 4)])
def test_tiny_and_huge_scales(scale, d, n):
    rng = np.random.default_rng(5)
    for _ in range(20):
        J = rng.uniform(-1, 1, (d, n)) * scale
        ref = np.linalg.svd(J, compute_uv=False)
        e = radii_of(J)
        assert e.radii[0] == pytest.approx(ref[0], rel=1e-12, abs=0)
        assert np.all(np.abs(e.radii - ref) <= 64 * EPS * ref[0])
        assert e.condition == pytest.approx(ref[0] / ref[-1], rel=1e-9)


@pytest.mark.parametrize("d", [2, 3])
def test_volume_is_the_ball_times_the_determinant(d):
    rng = np.random.default_rng(17)
    ball = {2: np.pi, 3: 4.0 * np.pi / 3.0}[d]
    for _ in range(50):
        J = rng.uniform(-1, 1, (d, d))
        e = radii_of(J)
        assert e.volume == pytest.approx(ball * abs(np.linalg.det(J)), rel=1e-12)


def test_exactly_isotropic_stays_exact():
    # J^T J = 4 I = c^2 A^T A with A = I: residual exactly 0, c exactly 2,
    # and the ellipsoid a sphere of radius 2 (condition exactly 1).
    for d in (2, 3):
        J = 2.0 * np.eye(d)
        iso = tendon.isotropy(np.eye(d), J)
        assert iso.residual == 0.0 and iso.c == 2.0 and iso.isotropic
        e = radii_of(J)
        assert list(e.radii) == [2.0] * d and e.condition == 1.0
        assert e.volume == pytest.approx({2: np.pi, 3: 4.0 * np.pi / 3.0}[d] * 2.0**d, rel=1e-15)
