"""Design tools: Ipopt isotropic radius sets (checked independently with numpy
and scipy's linprog), NLopt best configuration against a dense grid, best
radii, thread safety, and errors as TendonError."""

from __future__ import annotations

import re
import threading

import numpy as np
import pytest
from scipy.optimize import linprog

import tendon

PATTERN1 = [[1, 0], [-1, 1], [-1, -1]]
PATTERN2 = [[1, 0, 0], [-1, 1, 0], [-1, -1, 1], [-1, -1, -1]]


def independent_check(res, J, pattern, r_min, r_max, margin=0.05):
    """c^2 A^T A = J^T J to 1e-8 relative (numpy) and a positive tension vector (linprog)."""
    A, J = res.A, np.asarray(J)
    pattern = np.asarray(pattern)
    assert np.array_equal(np.sign(A), pattern)
    nz = np.abs(A[pattern != 0])
    assert np.all(nz >= r_min - 1e-12) and np.all(nz <= r_max + 1e-12)
    W, G = A.T @ A, J.T @ J
    c2 = np.sum(W * G) / np.sum(W * W)
    assert np.linalg.norm(c2 * W - G) / np.linalg.norm(G) <= 1e-8
    assert np.sqrt(c2) == pytest.approx(res.c, rel=1e-10)
    # max tau s.t. A^T t = 0, sum t = m, t >= tau: a positive vector exists iff tau > 0.
    m = A.shape[0]
    cost = np.r_[np.zeros(m), -1.0]
    A_eq = np.block([[A.T, np.zeros((A.shape[1], 1))], [np.ones((1, m)), np.zeros((1, 1))]])
    b_eq = np.r_[np.zeros(A.shape[1]), m]
    A_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    lp = linprog(cost, A_ub=A_ub, b_ub=np.zeros(m), A_eq=A_eq, b_eq=b_eq,
                 bounds=[(None, None)] * (m + 1))
    assert lp.status == 0 and -lp.fun >= margin - 1e-9
    t = res.tension_vector
    assert np.all(t >= 1 - 1e-12) and np.allclose(A.T @ t, 0, atol=1e-9)


def test_example1_isotropic_set_passes_independent_check(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    for objective in ("nominal", "min-max"):
        res = tendon.isotropic_radii(J, PATTERN1, 0.5, 5.0, objective=objective)
        assert res.feasible, res.message
        assert res.solver_status_name == "Solve_Succeeded"
        assert res.seed == 0 and res.n_starts == 8
        independent_check(res, J, PATTERN1, 0.5, 5.0)
    # The paper's A_k1 is one of the isotropic sets of this routing.
    assert tendon.isotropy(ex1["A_k1"], J).residual < 1e-12


def test_solver_status_name_comes_from_the_library(ex1):
    """The Ipopt status name is the C result's, for any status (no table in Python)."""
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    res = tendon.isotropic_radii(J, PATTERN1, 0.5, 5.0, n_starts=1, max_iter=1)
    assert res.solver_status == -1
    assert res.solver_status_name == "Maximum_Iterations_Exceeded"
    assert not hasattr(tendon.optimize, "_IPOPT_STATUS")


def test_nominal_objective_returns_nominal_when_it_is_isotropic(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    nominal = np.abs(ex1["A_k1"][ex1["A_k1"] != 0])
    res = tendon.isotropic_radii(J, PATTERN1, 0.5, 5.0, r_nominal=nominal)
    assert res.feasible
    np.testing.assert_allclose(res.radii, nominal, rtol=1e-7)


def test_example2_isotropic_set_passes_independent_check(ex2):
    J = tendon.finger3_jacobian(ex2["lengths"], ex2["q"])
    np.testing.assert_allclose(J, -(10 / np.sqrt(2)) * np.eye(3), atol=1e-12)
    res = tendon.isotropic_radii(J, PATTERN2, 0.5, 5.0)
    assert res.feasible, res.message
    independent_check(res, J, PATTERN2, 0.5, 5.0)


def test_too_tight_bounds_reported_infeasible(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    res = tendon.isotropic_radii(J, PATTERN1, 1.0, 1.1)
    assert not res.feasible
    assert "no isotropic radius set in these bounds" in res.message
    assert res.residual > 1e-3
    assert tendon.isotropy(res.A, J).residual == res.residual


def test_shared_radii_and_free_lengths(ex1):
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    res = tendon.isotropic_radii(J, PATTERN1, 0.5, 5.0, share="joint")
    assert res.feasible and res.radii.shape == (2,)
    assert res.A[0, 0] == -res.A[1, 0] == -res.A[2, 0]
    independent_check(res, J, PATTERN1, 0.5, 5.0)
    q = np.radians([30, 100])
    res = tendon.isotropic_radii(None, PATTERN1, 0.5, 5.0, kinematics=("planar", ex1["lengths"]),
                                 q=q, length_min=5, length_max=15)
    assert res.feasible, res.message
    assert np.all((res.lengths >= 5) & (res.lengths <= 15))
    independent_check(res, tendon.planar_jacobian(res.lengths, q), PATTERN1, 0.5, 5.0)


def _grid_best(kin, A, s_max, lo, hi, per_axis):
    axes = [np.linspace(a, b, per_axis) for a, b in zip(lo, hi)]
    Q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(lo))
    return tendon.dexterity_map(kin, A, s_max, Q, threads=2, measures=("v_a",)).v_a.max()


def test_best_configuration_no_worse_than_dense_grid(ex2):
    kin = ("finger3", ex2["lengths"])
    lo, hi = np.radians([45, 10, 30]), np.radians([135, 80, 150])
    best = tendon.best_configuration(kin, ex2["A"], ex2["s_max"], lo, hi)
    grid = _grid_best(kin, ex2["A"], ex2["s_max"], lo, hi, 61)
    assert best.v_a >= grid * (1 - 1e-6)  # stated tolerance: 1e-6 relative
    assert np.all(best.q >= lo) and np.all(best.q <= hi)
    assert best.algorithm == "GN_DIRECT_L + LN_SBPLX"
    assert best.evaluations > best.global_evaluations > 0
    J = tendon.finger3_jacobian(ex2["lengths"], best.q)
    assert tendon.dexterous_velocity(ex2["A"], J, ex2["s_max"]) == best.v_a


def test_best_configuration_with_the_optimum_on_a_bound():
    """DIRECT can return its best point one rounding error outside the box
    (here q2 = its upper bound, 60 + 60 deg); the polish must still start."""
    q0 = np.radians([30.0, 60.0])
    lo, hi = q0 - np.radians(60.0), q0 + np.radians(60.0)
    A = [[2, 0], [2, 2], [2, -2]]
    best = tendon.best_configuration(("planar", [10, 7]), A, [1, 1, 1], lo, hi)
    assert best.local_status > 0
    assert np.all(best.q >= lo) and np.all(best.q <= hi)
    assert best.q[1] == pytest.approx(hi[1], abs=1e-9)


@pytest.mark.parametrize("algorithm", ["DIRECT_L", "CRS2", "ISRES"])
def test_best_configuration_algorithms_and_seeds(ex1, algorithm):
    kin = ("planar", ex1["lengths"])
    lo, hi = [-1.5, 0.1], [1.5, 2.8]
    a = tendon.best_configuration(kin, ex1["A_k1"], [1, 1, 1], lo, hi, seed=5,
                                  global_algorithm=algorithm)
    b = tendon.best_configuration(kin, ex1["A_k1"], [1, 1, 1], lo, hi, seed=5,
                                  global_algorithm=algorithm)
    assert np.array_equal(a.q, b.q) and a.seed == 5  # deterministic for a fixed seed
    assert a.v_a >= _grid_best(kin, ex1["A_k1"], [1, 1, 1], lo, hi, 401) * (1 - 1e-6)


def test_best_radii_beats_paper_and_keeps_constraints(ex2):
    kin = ("finger3", ex2["lengths"])
    paper_va = tendon.dexterous_velocity(ex2["A"], ex2["J"], ex2["s_max"])
    res = tendon.best_radii(kin, PATTERN2, 0.5, 3.0, ex2["s_max"], [ex2["q"]],
                            tension_margin=0.2, isotropic_at=0)
    assert res.feasible, res.message
    assert res.v_a >= paper_va  # A_k is in the box, isotropic, margin 1
    assert tendon.isotropy(res.A, ex2["J"]).residual <= 1e-8
    assert tendon.structure_report(res.A).tension_margin >= 0.2 - 1e-12
    # Worst case over a region is at most the value at any one configuration of it.
    Q = [ex2["q"], ex2["q"] + 0.2, ex2["q"] - 0.2]
    region = tendon.best_radii(kin, PATTERN2, 0.5, 3.0, ex2["s_max"], Q, aggregate="min")
    assert region.feasible
    J = [tendon.finger3_jacobian(ex2["lengths"], q) for q in Q]
    worst = min(tendon.dexterous_velocity(region.A, j, ex2["s_max"]) for j in J)
    assert worst == pytest.approx(region.v_a, rel=1e-12)


def test_concurrent_threads_match_serial(ex1, ex2):
    J1 = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    kin = ("finger3", ex2["lengths"])
    lo, hi = np.radians([45, 10, 30]), np.radians([135, 80, 150])
    Q = np.random.default_rng(1).uniform(lo, hi, size=(500, 3))
    jobs = {
        "iso": lambda: tendon.isotropic_radii(J1, PATTERN1, 0.5, 5.0).A,
        "best": lambda: tendon.best_configuration(kin, ex2["A"], ex2["s_max"], lo, hi).q,
        "map": lambda: tendon.dexterity_map(kin, ex2["A"], ex2["s_max"], Q, threads=2).v_a,
    }
    serial = {k: f() for k, f in jobs.items()}
    out: list = []

    def run(name):
        out.append((name, jobs[name]()))

    threads = [threading.Thread(target=run, args=(name,)) for name in list(jobs) * 3]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(out) == 9
    for name, value in out:
        assert np.array_equal(value, serial[name]), name


@pytest.mark.parametrize("call, message", [
    (lambda J: tendon.isotropic_radii(J, [[1, 0], [2, 1], [-1, -1]], 0.5, 5), "pattern"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 2.0, 1.0), "r_min[0] = 2"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 1e-101, 1.0), "r_min[0] = 1e-101 must be >= 1e-100"),
    (lambda J: tendon.best_radii(("planar", [10, 7]), PATTERN1, 0.5, 1e101, [1, 1, 1], [[0.5, 2]]),
     "r_max[0] = 1e+101 must be <= 1e100"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, [0.5, 0.5], 5), "r_min has 2 entries"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 0.5, 5, objective="fast"), "objective"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 0.5, 5, share="tendon"), "share"),
    (lambda J: tendon.isotropic_radii(None, PATTERN1, 0.5, 5), "kinematics and q"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 0.5, 5, tension_margin=0), "tension_margin"),
    (lambda J: tendon.isotropic_radii(J, PATTERN1, 0.5, 5, share=[[0, 0], [0, 0], [0, 0]]),  # Ipopt
     "Not_Enough_Degrees_Of_Freedom"),
    (lambda J: tendon.best_configuration(("planar", [10, 7]), [[1, 0], [-1, 1], [-1, -1]],
                                         [1, 1, 1], [0, 1], [1, 0.5]), "q_min[1] = 1"),
    (lambda J: tendon.best_configuration(("planar", [10, 7]), [[1, 0], [-1, 1], [-1, -1]],
                                         [1, 1, 1], [0, 0], [1, 1], global_algorithm="GA"),
     "global_algorithm"),
    (lambda J: tendon.best_configuration(("planar", [10, 7]), [[1, 0], [-1, 1], [-1, -1]],
                                         [1, 1, 1], [0, 0], [1, 1], seed=-1), "seed"),
    (lambda J: tendon.best_radii(("planar", [10, 7]), PATTERN1, 0.5, 3, [1, 1, 1], [[0.5, 2]],
                                 isotropic_at=3), "isotropic_at = 3"),
    (lambda J: tendon.best_radii(("planar", [10, 7]), PATTERN1, 0.5, 3, [1, 1, 1], [[0.5, 2]],
                                 aggregate="max"), "aggregate"),
])
def test_bad_inputs_raise_tendon_error(ex1, call, message):
    """Input errors name the problem; Ipopt's failures carry its status name."""
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    with pytest.raises(tendon.TendonError, match=re.escape(message)):
        call(J)


def test_objective_failure_inside_nlopt_comes_back_as_tendon_error():
    """The trampoline: an error inside the objective stops NLopt and is reported after."""
    # 13 joints, 3-D task: v_a through the exact polytope, whose C(20,13)*2^13
    # bases are above the cap, with more joints than the support-query path
    # takes (12).
    dh = [[1, 0, 0, 0]] * 13
    A = np.random.default_rng(0).normal(size=(20, 13))
    with pytest.raises(tendon.TendonError, match="NLOPT_FORCED_STOP: the objective failed: "
                                                 "vertex enumeration") as info:
        tendon.best_configuration(("dh", dh), A, np.ones(20), -np.ones(13), np.ones(13))
    assert info.value.args[0].startswith("NLopt global search (GN_DIRECT_L)")
    assert info.value.code == -301 and info.value.status == "optimiser failure"
