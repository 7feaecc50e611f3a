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
