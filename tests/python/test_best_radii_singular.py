"""best_radii over configurations that include singular ones (rank J < d:
v_a = 0 for every radius set). They are found before the search, left out of
the aggregate and counted; the aggregate of the rest is checked against an
independent v_a (scipy: P's vertices by HalfspaceIntersection, ConvexHull of
J V, smallest facet offset; the closed form for a square J)."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import tendon
from test_redundant import _scipy_va

P3 = [[1, 0, 0], [-1, 1, 0], [-1, -1, 1], [-1, -1, -1]]
# Two tendons per joint, each wrapping one joint only (m = 2n).
P2N = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]


def scipy_va(A, J, lo, hi):
    """v_a by scipy (test_redundant's reference): P's vertices, hull of J V."""
    return _scipy_va(A, J, lo, hi)[0]


def check(r, model, Q, s_max, singular_rows):
    """The excluded count is numpy's rank verdict, and r.v_a is the worst case of
    scipy's v_a over the other configurations at the returned A."""
    s_max = np.asarray(s_max, float)
    Js = [model.jacobian(q) for q in Q]
    d = Js[0].shape[0]
    rank_deficient = [i for i, J in enumerate(Js) if np.linalg.matrix_rank(J, tol=1e-9 * np.abs(J).max()) < d]
    assert rank_deficient == singular_rows
    assert r.excluded_configurations == len(singular_rows)
    assert f"{len(singular_rows)} of {len(Q)} configurations excluded" in r.message
    assert r.failed_evaluations == 0
    ref = min(scipy_va(r.A, J, -s_max, s_max) for i, J in enumerate(Js) if i not in singular_rows)
    assert r.v_a > 0
    assert r.v_a == pytest.approx(ref, rel=1e-9)


def test_finger4_grid_with_the_straight_finger():
    """The straight finger (joints 2-4 at 0) is singular: once it pinned the
    worst case at 0 and the search returned every radius at r_min."""
    design = tendon.load_design("finger4")
    model = tendon.Model(design.kinematics)
    Q = np.array([design.q, [0.0, 0, 0, 0], [0.2, 0.5, 0.8, 0.6], [-0.3, 0, 0, 0]])
    pattern = np.sign(design.A).astype(int)
    r = tendon.best_radii(model, pattern, 2, 14, design.s_max, Q, global_evaluations=300,
                          local_evaluations=200)
    check(r, model, Q, design.s_max, [1, 3])
    assert r.feasible and not np.all(r.radii == 2)


def test_planar_3r_straight_configuration_is_excluded():
    model = tendon.Model(("planar", [40, 30, 20]))
    Q = np.radians([[0, 0, 0], [30, 45, 30], [10, 60, 20]])
    r = tendon.best_radii(model, P3, 2, 8, [40] * 4, Q, global_evaluations=400, local_evaluations=200)
    check(r, model, Q, [40] * 4, [0])


def test_a_2n_tendon_routing_with_a_singular_configuration():
    model = tendon.Model(("planar", [40, 30, 20]))
    Q = np.radians([[30, 45, 30], [20, 0, 0], [50, 30, 60]])
    r = tendon.best_radii(model, P2N, 2, 8, [40] * 6, Q, global_evaluations=300,
                          local_evaluations=200)
    check(r, model, Q, [40] * 6, [1])


def test_mean_aggregate_is_over_the_configurations_left():
    model = tendon.Model(("planar", [40, 30, 20]))
    Q = np.radians([[0, 0, 0], [30, 45, 30], [10, 60, 20]])
    r = tendon.best_radii(model, P3, 2, 8, [40] * 4, Q, aggregate="mean", global_evaluations=300,
                          local_evaluations=100)
    assert r.excluded_configurations == 1
    ref = np.mean([scipy_va(r.A, model.jacobian(q), -40 * np.ones(4), 40 * np.ones(4)) for q in Q[1:]])
    assert r.v_a == pytest.approx(ref, rel=1e-9)


def test_square_finger_singular_configuration_is_excluded():
    """d = n (finger3): the closed form's singularity test; v_a by the closed form
    min_i s_max_i / ||row_i(A J^-1)|| with numpy."""
    L = [10 / 2**.5, 10, 10 / 2**.5]
    model = tendon.Model(("finger3", L))
    Q = np.radians([[90, 45, 135], [90, 0, 0], [80, 60, 100]])
    s_max = np.array([2.0, 2, 2, 4])
    r = tendon.best_radii(model, P3, 0.5, 4, s_max, Q, global_evaluations=300, local_evaluations=200)
    Js = [model.jacobian(q) for q in Q]
    assert [np.linalg.matrix_rank(J) < 3 for J in Js] == [False, True, False]
    assert r.excluded_configurations == 1
    ref = min(np.min(s_max / np.linalg.norm(r.A @ np.linalg.inv(J), axis=1)) for J in (Js[0], Js[2]))
    assert r.v_a == pytest.approx(ref, rel=1e-9)


def test_every_configuration_singular_is_a_clear_error():
    model = tendon.Model(("planar", [40, 30, 20]))
    Q = np.radians([[0, 0, 0], [15, 0, 0]])
    with pytest.raises(tendon.TendonError) as e:
        tendon.best_radii(model, P3, 2, 8, [40] * 4, Q)
    assert "all 2 configurations are singular (rank J < d = 2" in str(e.value)
    assert "nothing to maximise" in str(e.value)


def test_progress_callback_sees_the_evaluations():
    model = tendon.Model(("planar", [40, 30, 20]))
    calls = []
    r = tendon.best_radii(model, P3, 2, 8, [40] * 4, np.radians([[30, 45, 30]]),
                          global_evaluations=300, local_evaluations=100,
                          progress=lambda done, budget: calls.append((done, budget)), progress_every=50)
    assert calls and all(b == 400 for _, b in calls)
    assert [c for c, _ in calls] == list(range(50, 50 * len(calls) + 1, 50))
    assert calls[-1][0] <= r.evaluations < calls[-1][0] + 50
    with pytest.raises(tendon.TendonError, match="progress_every = 0 must be >= 1"):
        tendon.best_radii(model, P3, 2, 8, [40] * 4, np.radians([[30, 45, 30]]),
                          progress=print, progress_every=0)


def test_cli_best_radii_reports_the_excluded_configurations():
    """finger4 --grid 2: the joint-limit corners with the last two joints at 0
    (a straight distal chain) are singular; numpy's rank counts them."""
    r = subprocess.run([sys.executable, "-m", "tendon.cli", "design", "best-radii", "finger4",
                        "--grid", "2", "--json"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    design = tendon.load_design("finger4")
    model = tendon.Model(design.kinematics)
    axes = [np.linspace(a, b, 2) for a, b in zip(design.q_min, design.q_max)]
    Q = np.vstack([design.q, np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4)])
    singular = sum(np.linalg.matrix_rank(model.jacobian(q), tol=1e-9 * 40) < 3 for q in Q)
    assert singular > 0
    assert out["configurations"] == len(Q) and out["excluded_configurations"] == singular
    assert out["v_a"] > 0 and out["feasible"]
    assert f"{singular} of {len(Q)} configurations left out of the min: J is singular there" in r.stderr
    # v_a at the returned A: the worst case of scipy's over the other configurations.
    A = np.array(out["A"])
    lo, hi = np.asarray(design.s_min, float), np.asarray(design.s_max, float)
    ref = min(scipy_va(A, model.jacobian(q), lo, hi) for q in Q
              if np.linalg.matrix_rank(model.jacobian(q), tol=1e-9 * 40) == 3)
    assert out["v_a"] == pytest.approx(ref, rel=1e-9)
