"""The paper's two examples, reproduced through the Python package and compared
with the printed values (1e-3) and with exact arithmetic (1e-9)."""

from __future__ import annotations

import numpy as np
import pytest

import tendon

# Exact values for Example 2's structure matrix (the paper's section 3), derived by
# hand: v_a = 40/(3 sqrt 3) (facet |s_i| = 2 at distance 2/|row_i(A J^-1)|) and
# v_max = sqrt(800/3).
EXACT_VA = 40 / (3 * np.sqrt(3))
EXACT_VMAX = np.sqrt(800 / 3)


def test_example1_jtj_is_50_identity(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    np.testing.assert_allclose(J.T @ J, 50 * np.eye(2), atol=1e-12)
    # true for any theta1 with theta2 = 135 deg
    J = tendon.planar_jacobian(ex1["lengths"], [1.234, np.radians(135)])
    np.testing.assert_allclose(J.T @ J, 50 * np.eye(2), atol=1e-12)


def test_example1_isotropy(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    k1 = tendon.isotropy(ex1["A_k1"], J)
    assert k1.isotropic and k1.c == pytest.approx(2.5, abs=1e-12)
    np.testing.assert_allclose(ex1["A_k1"].T @ ex1["A_k1"], 8 * np.eye(2), atol=1e-12)
    k2 = tendon.isotropy(ex1["A_k2"], J)
    assert not k2.isotropic and k2.residual > 0.05
    e = tendon.velocity_ellipsoid(ex1["A_k1"], J)
    np.testing.assert_allclose(e.radii, [2.5, 2.5], atol=1e-12)


def _tendon_speeds_round_circle(A, J, k=3600):
    """s = A J^-1 v for v once round the unit circle (figure 3), as a k x m array."""
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    v = np.stack([np.cos(t), np.sin(t)])
    return (A @ np.linalg.solve(J, v)).T


def test_example1_figure3_claims(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    s1 = _tendon_speeds_round_circle(ex1["A_k1"], J)
    s2 = _tendon_speeds_round_circle(ex1["A_k2"], J)
    amp1 = np.abs(s1).max(axis=0)
    # A_k1: three sinusoids of one amplitude (4/sqrt3)/sqrt50 ~ 0.3266
    np.testing.assert_allclose(amp1, (4 / np.sqrt(3)) / np.sqrt(50), rtol=1e-5)
    amp2 = np.abs(s2).max(axis=0)
    assert amp2.max() - amp2.min() > 0.05  # unequal amplitudes
    assert np.abs(s1).max() < np.abs(s2).max()


def test_example2_jacobian_and_structure(ex2):
    J = tendon.finger3_jacobian(ex2["lengths"], ex2["q"])
    np.testing.assert_allclose(J, -(10 / np.sqrt(2)) * np.eye(3), atol=1e-12)
    np.testing.assert_allclose(J, ex2["J"], atol=1e-9)
    rep = tendon.structure_report(ex2["A"])
    assert rep.controllable and rep.pseudo_triangular and rep.rank == 3 and rep.reasons == ()
    np.testing.assert_allclose(rep.tension_vector, [1, 1, 1, 1], atol=1e-12)
    B = tendon.coordination(ex2["A"])
    assert B.independent == (0, 1, 2) and B.dependent == (3,)
    np.testing.assert_allclose(B, [[-1, -1, -1]], atol=1e-12)


def test_example2_vertices_match_figure6(ex2):
    J = tendon.finger3_jacobian(ex2["lengths"], ex2["q"])
    P = tendon.velocity_polytope(ex2["A"], J, ex2["s_max"])
    assert P.vertices.shape == (12, 3) and len(P.offsets) == 8 and not P.flat
    printed = ex2["printed"]
    scale = np.abs(printed).max()
    d = np.abs(printed[:, None, :] - P.vertices[None, :, :]).max(axis=2)
    match = d.argmin(axis=1)
    assert sorted(match) == list(range(12)), "each printed vertex matches a distinct computed one"
    assert d.min(axis=1).max() <= 1e-3 * scale
    assert P.v_a == pytest.approx(ex2["printed_v_a"], rel=1e-3)
    assert P.v_max == pytest.approx(ex2["printed_v_max"], rel=1e-3)
    assert P.v_a == pytest.approx(EXACT_VA, abs=1e-9)
    assert P.v_max == pytest.approx(EXACT_VMAX, abs=1e-9)
    assert tendon.dexterous_velocity(ex2["A"], J, ex2["s_max"]) == pytest.approx(EXACT_VA, abs=1e-9)


def test_example2_tendon_polytope_figure4(ex2):
    S = tendon.tendon_polytope(ex2["A"], ex2["s_max"])
    assert S.independent == (0, 1, 2)
    assert S.vertices.shape == (12, 3) and len(S.offsets) == 8
    # every vertex inside the box and between the two cutting planes |s1+s2+s3| <= 4
    assert np.all(np.abs(S.vertices) <= 2 + 1e-12)
    assert np.all(np.abs(S.vertices.sum(axis=1)) <= 4 + 1e-12)
    sums = np.sort(np.abs(S.vertices.sum(axis=1)))
    np.testing.assert_allclose(sums, [2] * 6 + [4] * 6, atol=1e-12)
    # S_v is the image of S_s under v = J A_I^-1 s_I (eq. 15)
    J = tendon.finger3_jacobian(ex2["lengths"], ex2["q"])
    mapped = S.vertices @ (J @ np.linalg.inv(ex2["A"][:3])).T
    P = tendon.velocity_polytope(ex2["A"], J, ex2["s_max"])
    d = np.abs(mapped[:, None, :] - P.vertices[None]).max(axis=2)
    assert d.min(axis=1).max() < 1e-9


def test_example2_is_isotropic_too(ex2):
    """Beyond the paper: A^T A = 4.5 I, so Example 2 is isotropic at its configuration."""
    np.testing.assert_allclose(ex2["A"].T @ ex2["A"], 4.5 * np.eye(3), atol=1e-12)
    J = tendon.finger3_jacobian(ex2["lengths"], ex2["q"])
    iso = tendon.isotropy(ex2["A"], J)
    assert iso.isotropic and iso.c == pytest.approx(np.sqrt(50 / 4.5), abs=1e-12)
