"""Isotropic radius synthesis of redundant fingers (d < n): the criterion is
tendon.isotropy's J (A^T A)^-1 J^T = c^2 I_d, checked here independently with
numpy (eigenvalues of S from an explicit inverse), the radius bounds, the sign
pattern and a positive tension vector from scipy's linprog."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import linprog

import tendon
from tendon.errors import Status

A0 = np.array([[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]], dtype=float)
PATTERN3 = np.sign(A0).astype(int)


def redundant_check(res, J, pattern, r_min, r_max, margin=0.05):
    """S = J (A^T A)^-1 J^T has d equal eigenvalues c^2 (to rounding), the radii
    lie in the bounds with the routing's signs, and t > 0 with A^T t = 0 exists."""
    A, J, pattern = np.asarray(res.A), np.asarray(J), np.asarray(pattern)
    assert J.shape[0] < J.shape[1]
    assert np.array_equal(np.sign(A), pattern)
    nz = np.abs(A[pattern != 0])
    assert np.all(nz >= r_min * (1 - 1e-12)) and np.all(nz <= r_max * (1 + 1e-12))
    S = J @ np.linalg.inv(A.T @ A) @ J.T
    ev = np.linalg.eigvalsh(0.5 * (S + S.T))
    assert ev.max() - ev.min() <= 1e-8 * ev.max()
    assert np.sqrt(ev.mean()) == pytest.approx(res.c, rel=1e-8)
    m = A.shape[0]
    lp = linprog(np.r_[np.zeros(m), -1.0],
                 A_ub=np.hstack([-np.eye(m), np.ones((m, 1))]), b_ub=np.zeros(m),
                 A_eq=np.block([[A.T, np.zeros((A.shape[1], 1))], [np.ones((1, m)), np.zeros((1, 1))]]),
                 b_eq=np.r_[np.zeros(A.shape[1]), m], bounds=[(None, None)] * (m + 1))
    assert lp.status == 0 and -lp.fun >= margin - 1e-9


def test_the_reproducer_finds_its_isotropic_set():
    """Once 'no isotropic radius set' for a routing whose returned A is isotropic:
    the synthesis tested c^2 A^T A = J^T J, which a 2x3 J can never meet."""
    J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    r = tendon.isotropic_radii(J, PATTERN3, 1, 8)
    assert r.feasible, r.message
    assert r.residual <= 1e-8 and "isotropic radius set found" in r.message
    redundant_check(r, J, PATTERN3, 1, 8)
    assert tendon.isotropy(r.A, J).isotropic
    # The same finger given as kinematics and angles: the same criterion.
    rk = tendon.isotropic_radii(None, PATTERN3, 1, 8, kinematics=("planar", [40, 30, 20]),
                                q=np.radians([30, 45, 30]))
    assert rk.feasible, rk.message
    redundant_check(rk, J, PATTERN3, 1, 8)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_planar_3r_fingers(seed):
    rng = np.random.default_rng(100 + seed)
    L, q = rng.uniform(20, 50, 3), rng.uniform(0.1, 1.4, 3)
    J = tendon.planar_jacobian(L, q)
    r = tendon.isotropic_radii(J, PATTERN3, 1, 8, n_starts=3, seed=seed)
    assert r.feasible, r.message
    redundant_check(r, J, PATTERN3, 1, 8)


# Not every configuration has an isotropic set in the bounds (seed 2's has
# none with margin 0.05 in [1, 40]); these three do.
@pytest.mark.parametrize("seed", [0, 1, 3])
def test_random_configurations_of_a_4_joint_dh_finger(seed):
    """finger4: 4 joints, tip in 3-D (J is 3x4), 5 tendons."""
    design = tendon.load_design("finger4")
    pattern = np.sign(design.A).astype(int)
    rng = np.random.default_rng(200 + seed)
    q = rng.uniform(design.q_min, design.q_max)
    J = tendon.Model(design.kinematics).jacobian(q)
    assert J.shape == (3, 4)
    r = tendon.isotropic_radii(None, pattern, 1, 40, n_starts=3, seed=seed,
                               kinematics=design.kinematics, q=q)
    assert r.feasible, r.message
    redundant_check(r, J, pattern, 1, 40)


def test_free_link_lengths_of_a_planar_3r():
    """Lengths as unknowns: the returned lengths' Jacobian is the one that is isotropic."""
    q = np.radians([30, 45, 30])
    r = tendon.isotropic_radii(None, PATTERN3, 2, 8, kinematics=("planar", [40, 30, 20]), q=q,
                               length_min=[30, 20, 10], length_max=[50, 40, 30], n_starts=3)
    assert r.feasible, r.message
    assert np.all(r.lengths >= [30, 20, 10]) and np.all(r.lengths <= [50, 40, 30])
    redundant_check(r, tendon.planar_jacobian(r.lengths, q), PATTERN3, 2, 8)


def test_a_single_radius_set_that_is_not_isotropic_is_reported_as_none():
    """r_min = r_max: the only set in the bounds is A0 itself, whose ellipse
    (numpy: eigenvalues of S) is not a circle, so 'none' is the answer."""
    J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    radii = np.abs(A0[A0 != 0])
    ev = np.linalg.eigvalsh(J @ np.linalg.inv(A0.T @ A0) @ J.T)
    assert ev.max() - ev.min() > 0.1 * ev.max()
    r = tendon.isotropic_radii(J, PATTERN3, radii, radii, n_starts=2)
    assert not r.feasible
    assert "no isotropic radius set in these bounds" in r.message
    assert r.residual > 1e-8
    assert np.array_equal(np.abs(r.A[A0 != 0]), radii)


def test_a_routing_without_positive_tension_is_reported_as_none():
    """Column 0 all positive: A^T t = 0 with t > 0 has no solution for any radii."""
    J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    pattern = PATTERN3.copy()
    pattern[:, 0] = 1
    r = tendon.isotropic_radii(J, pattern, 1, 8, n_starts=2)
    assert not r.feasible
    assert "no isotropic radius set in these bounds" in r.message


def test_a_jacobian_with_more_rows_than_joints_is_refused():
    J = np.ones((4, 3))
    with pytest.raises(tendon.TendonError) as e:
        tendon.isotropic_radii(J, PATTERN3, 1, 8)
    assert e.value.code == Status.DIMENSION
    assert "J is 4x3" in str(e.value) and "cannot be isotropic" in str(e.value)


def test_cli_design_isotropic_runs_on_a_redundant_finger():
    r = subprocess.run([sys.executable, "-m", "tendon.cli", "design", "isotropic", "finger4",
                        "--r-min", "1", "--r-max", "20", "--starts", "3", "--json"],
                       capture_output=True, text=True, timeout=300)
    out = json.loads(r.stdout)
    design = tendon.load_design("finger4")
    J = tendon.Model(design.kinematics).jacobian(design.q)
    assert r.returncode == (0 if out["feasible"] else 1), r.stderr
    assert out["feasible"], out["message"]

    class Res:
        A, c = np.array(out["A"]), out["c"]
    redundant_check(Res, J, np.sign(design.A).astype(int), 1, 20)


def test_best_radii_keeps_a_redundant_finger_isotropic():
    """isotropic_at on a 2x3 J: the same criterion, checked with numpy."""
    q = np.radians([30, 45, 30])
    b = tendon.best_radii(("planar", [40, 30, 20]), PATTERN3, 1, 8, [40] * 4, q[None], isotropic_at=0)
    assert b.feasible, b.message
    assert b.isotropy_residual <= 1e-8
    J = tendon.planar_jacobian([40, 30, 20], q)
    ev = np.linalg.eigvalsh(J @ np.linalg.inv(b.A.T @ b.A) @ J.T)
    assert ev.max() - ev.min() <= 4e-8 * ev.max()


def test_a_fixed_seed_gives_one_answer_after_best_radii():
    """best_radii then isotropic_radii (square and redundant), five times in one
    process: bit-identical results every time (no state carried between calls)."""
    J2 = tendon.finger3_jacobian([10 / 2**.5, 10, 10 / 2**.5], np.radians([90, 45, 135]))
    J3 = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    runs = []
    for _ in range(5):
        b = tendon.best_radii(("planar", [40, 30, 20]), PATTERN3, 2, 8, [40] * 4,
                              np.radians([[0, 100, 80]]), global_evaluations=200, local_evaluations=100)
        out = [b.A.tobytes(), b.v_a]
        for J, lo, hi in ((J2, 0.2, 5.0), (J3, 1.0, 8.0)):
            r = tendon.isotropic_radii(J, PATTERN3, lo, hi, n_starts=3)
            assert r.feasible, r.message
            out += [r.A.tobytes(), r.residual, r.iterations, r.best_start, r.solver_status]
        runs.append(out)
    assert all(run == runs[0] for run in runs[1:])
