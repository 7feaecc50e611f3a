"""`tendon design ...` on the shipped designs: JSON agrees with the API's checks."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import tendon


def run(*args):
    return subprocess.run([sys.executable, "-m", "tendon.cli", "design", *args],
                          capture_output=True, text=True)


def test_isotropic_json_passes_check(ex1):
    r = run("isotropic", "paper_example1_k2", "--json")
    assert r.returncode == 0, r.stderr
    assert "Ipopt multi-start" in r.stderr  # progress on stderr, not stdout
    out = json.loads(r.stdout)
    assert out["feasible"] is True and out["seed"] == 0
    J = tendon.planar_jacobian(ex1["lengths"], ex1["q"])
    assert tendon.isotropy(np.array(out["A"]), J).residual <= 1e-8


def test_isotropic_infeasible_exit_status():
    r = run("isotropic", "paper_example1_k1", "--r-min", "1", "--r-max", "1.1", "--json")
    assert r.returncode == 1
    out = json.loads(r.stdout)
    assert out["feasible"] is False and "no isotropic radius set in these bounds" in out["message"]


def test_best_config_and_best_radii_json(ex2):
    r = run("best-config", "paper_example2", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["v_a"] >= 40 / (3 * np.sqrt(3)) - 1e-12
    assert out["algorithm"] == "GN_DIRECT_L + LN_SBPLX"
    r = run("best-radii", "paper_example2", "--isotropic", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["feasible"] and out["isotropy_residual"] <= 1e-8


def test_errors_are_one_line():
    r = run("best-config", "no_such_design")
    assert r.returncode == 2 and r.stderr.startswith("tendon: error:")
    r = run("isotropic", "finger4", "--starts", "0")
    assert r.returncode == 2 and "options.n_starts = 0 must be in 1..10000" in r.stderr


@pytest.mark.parametrize("grid, reason", [("-2", "-2 must be >= 0"), ("1", "1 point per joint is not a grid"),
                                          ("x", "'x' is not a whole number")])
def test_best_radii_grid_is_checked_before_work_starts(grid, reason):
    r = run("best-radii", "paper_example2", "--grid", grid)
    assert r.returncode == 2 and "argument --grid" in r.stderr and reason in r.stderr
    assert "NLopt" not in r.stderr  # refused before the optimiser ran


def test_negative_radius_bound_is_named_without_unit_advice():
    r = run("best-radii", "paper_example2", "--r-min", "-1")
    assert r.returncode == 2 and "r_min[0] = -1 must be positive: it bounds a pulley radius" in r.stderr
    assert "length unit" not in r.stderr


def _isotropic_by_numpy(A, J):
    """c²AᵀA = JᵀJ with c² the least-squares fit, relative Frobenius residual."""
    AtA, JtJ = A.T @ A, J.T @ J
    c2 = np.sum(AtA * JtJ) / np.sum(AtA * AtA)
    return np.linalg.norm(c2 * AtA - JtJ) / np.linalg.norm(JtJ)


def test_isotropic_write_gives_a_design_file_that_is_isotropic_as_read(tmp_path):
    out = tmp_path / "iso.yaml"
    r = run("isotropic", "paper_example1_k2", "--write", str(out), "--json")
    assert r.returncode == 0, r.stderr
    printed = json.loads(r.stdout)
    assert printed["written"] == str(out) and out.read_text().startswith("# isotropic radii: ")
    d = tendon.load_design(out)
    assert np.array_equal(d.A, np.array(printed["A"]))  # every digit, not 6 decimals
    assert _isotropic_by_numpy(d.A, d.J) <= 1e-12
    assert tendon.isotropy(d.A, d.J).isotropic
    # the 6-decimal copy a user would have pasted from the printed table is not
    six = np.round(d.A, 6)
    assert _isotropic_by_numpy(six, d.J) > 1e-9
    # the rest of the design is the shipped one's
    shipped = tendon.load_design("paper_example1_k2")
    assert d.kinematics[0] == shipped.kinematics[0] and np.array_equal(d.q, shipped.q)
    assert np.array_equal(d.s_max, shipped.s_max)


def test_write_refuses_an_existing_file_before_the_search_and_writes_nothing_without_answer(tmp_path):
    out = tmp_path / "kept.yaml"
    out.write_text("mine")
    r = run("best-config", "paper_example2", "--write", str(out))
    assert r.returncode == 2 and "exists; pass --force" in r.stderr and "NLopt" not in r.stderr
    assert out.read_text() == "mine"
    none = tmp_path / "none.yaml"
    r = run("isotropic", "paper_example1_k1", "--r-min", "1", "--r-max", "1.1", "--write", str(none))
    assert r.returncode == 1 and not none.exists() and "not written" in r.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["kept.yaml"]  # no temporary left behind


def test_best_config_write_and_best_radii_at_bounds(tmp_path):
    out = tmp_path / "best.yaml"
    r = run("best-config", "paper_example2", "--write", str(out), "--json")
    assert r.returncode == 0, r.stderr
    printed = json.loads(r.stdout)
    d = tendon.load_design(out)
    assert d.q.tolist() == printed["q_rad"]
    v_a = tendon.dexterous_velocity(d.A, d.J, d.s_max, d.s_min)
    assert v_a == pytest.approx(printed["v_a"], rel=1e-12)
    r = run("best-radii", "paper_example2", "--json")
    printed = json.loads(r.stdout)
    lo = 0.5 * np.abs(tendon.load_design("paper_example2").A[tendon.load_design("paper_example2").A != 0]).min()
    at_min = int(np.sum(np.array(printed["radii"]) <= lo * (1 + 1e-6)))
    assert at_min > 0 and printed["radii_at_bounds"][0].startswith(f"{at_min} of 9 radii at r_min")
