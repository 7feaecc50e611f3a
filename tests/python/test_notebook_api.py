"""The notebook API takes what a user has: tendon.analyze, the optimisers
and the plotting helpers accept a Design, a shipped design's name or a
design file's path, and give the same results as the explicit calls; a bad
name or path is a TendonError naming it and the shipped designs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import tendon

#: The shipped designs, read from the package's designs folder (not from the code under test).
SHIPPED = ", ".join(sorted(f.stem for f in (Path(tendon.__file__).parent / "designs").glob("*.yaml")))


def test_analyze_takes_a_name_a_path_or_a_design():
    d = tendon.load_design("paper_example2")
    path = tendon.builtin_designs()["paper_example2"]
    results = [tendon.analyze(x) for x in (d, "paper_example2", str(path), Path(path))]
    # Example 2's v_a is 40/(3 sqrt 3) (the paper's 7.698).
    assert all(r["velocity_polytope"]["v_a"] == pytest.approx(40 / (3 * math.sqrt(3)), rel=1e-12)
               for r in results)
    assert all(r["velocity_polytope"] == results[0]["velocity_polytope"] for r in results)


@pytest.mark.parametrize("bad", ["my.yaml", "no_such_design", Path("missing/finger.json")])
def test_a_bad_name_or_path_names_it_and_the_shipped_designs(bad):
    with pytest.raises(tendon.TendonError) as e:
        tendon.analyze(bad)
    assert str(bad) in str(e.value) and SHIPPED in str(e.value)
    assert "analyze" in str(e.value)


def test_something_else_says_what_is_accepted():
    with pytest.raises(tendon.TendonError, match="expected a Design, a shipped design's name or a "
                                                 "design file's path, got 3.*finger4"):
        tendon.analyze(3)


def test_best_configuration_of_a_design_is_the_explicit_call():
    d = tendon.load_design("paper_example2")
    explicit = tendon.best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max,
                                         s_min=d.s_min, seed=0, global_evaluations=300)
    for x in ("paper_example2", d):
        got = tendon.best_configuration(x, seed=0, global_evaluations=300)
        assert np.array_equal(got.q, explicit.q) and got.v_a == explicit.v_a
    # Another box than the design's joint limits, given explicitly, wins.
    lo, hi = np.radians([0, 40, 100]), np.radians([10, 50, 110])
    boxed = tendon.best_configuration(d, q_min=lo, q_max=hi, global_evaluations=200)
    assert np.all(boxed.q >= lo - 1e-12) and np.all(boxed.q <= hi + 1e-12)


def test_a_design_without_joint_limits_asks_for_them():
    from tendon.design_file import parse_design

    raw = tendon.load_design("paper_example1_k1").raw
    free = parse_design({k: v for k, v in raw.items() if k != "joint_limits"}, "free.yaml")
    with pytest.raises(tendon.TendonError, match="design .* has no q_min, q_max; pass q_min= and q_max="):
        tendon.best_configuration(free)
    with pytest.raises(tendon.TendonError, match="A, s_max, q_min, q_max not given"):
        tendon.best_configuration(("planar", [1.0, 1.0]))


def test_isotropic_radii_of_a_design():
    d = tendon.load_design("paper_example1_k2")
    got = tendon.isotropic_radii("paper_example1_k2", r_min=0.5, r_max=5.0)
    explicit = tendon.isotropic_radii(None, np.sign(d.A), 0.5, 5.0, kinematics=d.kinematics, q=d.q)
    assert np.array_equal(got.radii, explicit.radii) and got.feasible
    # Checked independently: c^2 A^T A = J^T J (eq. 10) with the returned A.
    c2AtA = got.c ** 2 * got.A.T @ got.A
    assert np.allclose(c2AtA, d.J.T @ d.J, atol=1e-6 * np.abs(d.J.T @ d.J).max())
    assert np.array_equal(np.sign(got.A), np.sign(d.A))
    with pytest.raises(tendon.TendonError, match="r_min and r_max not given|has no r_min, r_max"):
        tendon.isotropic_radii(d)


def test_best_radii_of_a_design():
    d = tendon.load_design("paper_example1_k1")
    kw = dict(global_evaluations=150, local_evaluations=100)
    got = tendon.best_radii(d, r_min=0.5, r_max=5.0, **kw)
    explicit = tendon.best_radii(d.kinematics, np.sign(d.A).astype(int), 0.5, 5.0, d.s_max,
                                 d.q[None, :], s_min=d.s_min, **kw)
    assert np.array_equal(got.radii, explicit.radii) and got.v_a == explicit.v_a
    # The v_a claimed is that of the returned A at the design's configuration.
    assert got.v_a == pytest.approx(tendon.dexterous_velocity(got.A, d.J, d.s_max), rel=1e-9)
