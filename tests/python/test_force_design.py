"""The force side of design files, and `tendon analyze`, against independent
computations: the closed form of Example 2 (libtendon/docs/force.md) and scipy's
linprog on the definition of F (support values, feasibility of points on and
just beyond the inscribed ball)."""

from __future__ import annotations

import json
from math import sqrt

import numpy as np
import pytest
from scipy.optimize import linprog

import tendon
from tendon import TendonError
from tendon.errors import Status
from tendon.analysis import analyze, format_text
from tendon.design_file import parse_design

FORCE_KEYS = {"f_a", "f_max", "capacity_margin", "origin", "n_vertices", "n_facets", "bounded",
              "empty", "unit"}


def lp_support(A, J, lo, hi, u):
    """max u.f over F = {f : J^T f = A^T t, lo <= t <= hi}."""
    m, n = A.shape
    d = J.shape[0]
    r = linprog(np.concatenate([-np.asarray(u, float), np.zeros(m)]),
                A_eq=np.hstack([J.T, -A.T]), b_eq=np.zeros(n),
                bounds=[(None, None)] * d + list(zip(lo, hi)), method="highs")
    assert r.status == 0, r.message
    return -r.fun


def lp_contains(A, J, lo, hi, f):
    """Whether some tensions within the limits balance the tip force f."""
    r = linprog(np.zeros(len(lo)), A_eq=A.T, b_eq=J.T @ f, bounds=list(zip(lo, hi)),
                method="highs")
    return r.status == 0


def lp_dexterous_force(A, J, lo, hi, normals):
    """f_a as min over the candidate facet normals of the LP support value."""
    return min(lp_support(A, J, lo, hi, u) for u in normals)


def design_data(name):
    d = tendon.load_design(name)
    return d, tendon.Model(d.kinematics).jacobian(d.q)


# ---- design files ----------------------------------------------------------------

EX2 = {"kinematics": {"model": "finger3", "lengths": ["10/sqrt(2)", 10, "10/sqrt(2)"]},
       "configuration": {"unit": "deg", "q": [90, 45, 135]},
       "structure_matrix": [["3*sqrt(6)/4", 0, 0], ["-sqrt(6)/4", "sqrt(3)", 0],
                            ["-sqrt(6)/4", "-sqrt(3)/2", "3/2"], ["-sqrt(6)/4", "-sqrt(3)/2", "-3/2"]],
       "limits": {"s_max": [2, 2, 2, 4]}}


def with_tensions(section):
    return parse_design({**EX2, "tension_limits": section}, "d.yaml")


def test_tension_limits_lists_and_scalars():
    d = with_tensions({"unit": "N", "t_min": [1, 1, 1, "1/2"], "t_max": [10, 10, 10, "2*5"]})
    assert d.t_min.tolist() == [1, 1, 1, 0.5] and d.t_max.tolist() == [10] * 4
    assert d.tension_unit == "N" and d.has_tension_limits
    d = with_tensions({"unit": "N", "t_max": "20/2"})  # one number: every tendon
    assert d.t_max.tolist() == [10] * 4 and d.t_min is None
    assert not parse_design(EX2, "d.yaml").has_tension_limits


@pytest.mark.parametrize("section, message, code", [
    ({"unit": "N", "t_maxx": 10}, "key 'tension_limits.t_maxx': unknown key (did you mean 't_max'?",
     Status.INVALID_ARGUMENT),
    ({"unit": "N", "tmin": 1, "t_max": 10}, "key 'tension_limits.tmin': unknown key (did you mean "
     "'t_min'?", Status.INVALID_ARGUMENT),
    ({"t_max": 10}, "key 'tension_limits.unit': is missing", Status.INVALID_ARGUMENT),
    ({"unit": "N", "t_max": [10, 10, 10]}, "key 'tension_limits.t_max': expected 4 numbers, got 3",
     Status.INVALID_ARGUMENT),
    ({"unit": "N", "t_min": [1, 1, -1, 1], "t_max": 10},
     "key 'tension_limits.t_min[2]': -1 N must be >= 0 (tendons only pull)", Status.LIMITS),
    ({"unit": "N", "t_min": 1, "t_max": [10, 1, 10, 10]},
     "key 'tension_limits.t_max[1]': 1 N must be above tension_limits.t_min = 1", Status.LIMITS),
    ({"unit": "N", "t_max": [10, 10, 0, 10]},
     "key 'tension_limits.t_max[2]': 0 N must be above t_min (0 when not given)", Status.LIMITS),
    ({"unit": "N", "t_max": "ten"}, "key 'tension_limits.t_max': 'ten' uses something other than",
     Status.INVALID_ARGUMENT),
    ({"unit": "N", "t_max": {"all": 10}}, "key 'tension_limits.t_max': expected a number (for every "
     "tendon) or a list of 4 numbers, got {'all': 10}", Status.INVALID_ARGUMENT),
])
def test_tension_limit_errors_name_key_index_and_value(section, message, code):
    with pytest.raises(TendonError) as e:
        with_tensions(section)
    assert message in str(e.value) and str(e.value).startswith("d.yaml: ")
    assert e.value.code == code


def test_misspelt_section_is_suggested():
    with pytest.raises(TendonError, match="did you mean 'tension_limits'"):
        parse_design({**EX2, "tension_limit": {"unit": "N", "t_max": 10}}, "d.yaml")


# ---- analyze ------------------------------------------------------------------------

def test_analyze_example2_force_is_the_closed_form():
    r = analyze(tendon.load_design("paper_example2"))
    f = r["force"]
    assert FORCE_KEYS <= set(f)
    assert f["unit"] == "N" and f["origin"] == "interior" and f["bounded"] and not f["empty"]
    assert (f["n_vertices"], f["n_facets"]) == (14, 12)
    assert f["f_a"] == pytest.approx(27 * sqrt(2) / 20, rel=1e-12)
    assert f["f_max"] == pytest.approx(2.7, rel=1e-12)
    assert f["capacity_margin"] == pytest.approx(27 * sqrt(2) / 20, rel=1e-12)
    json.dumps(r, allow_nan=False)


@pytest.mark.parametrize("name", ["paper_example2", "finger4"])
def test_analyze_force_equals_the_polytope_and_linprog(name):
    d, J = design_data(name)
    f = analyze(d)["force"]
    F = tendon.force_polytope(d.A, J, d.t_max, d.t_min)
    assert f["f_a"] == F.f_a and f["f_max"] == F.f_max and f["capacity_margin"] == F.capacity_margin
    assert (f["n_vertices"], f["n_facets"], f["origin"]) == (len(F.vertices), len(F.offsets), F.origin)
    assert np.array_equal(f["vertices"], F.vertices) and np.array_equal(f["tensions"], F.tensions)
    lo = np.zeros(len(d.t_max)) if d.t_min is None else d.t_min
    # Facet planes support F (linprog), f_a is the nearest of them, and the ball
    # of radius f_a touches F's boundary there and nowhere closer.
    for u, b in zip(F.normals, F.offsets):
        assert lp_support(d.A, J, lo, d.t_max, u) == pytest.approx(b, rel=1e-7)
    k = int(np.argmin(F.offsets))
    assert lp_dexterous_force(d.A, J, lo, d.t_max, F.normals) == pytest.approx(f["f_a"], rel=1e-7)
    assert not lp_contains(d.A, J, lo, d.t_max, (1 + 1e-6) * f["f_a"] * F.normals[k])
    rng = np.random.default_rng(12)
    for u in rng.normal(size=(12, J.shape[0])):
        u /= np.linalg.norm(u)
        assert lp_contains(d.A, J, lo, d.t_max, (1 - 1e-6) * f["f_a"] * u)
        assert lp_support(d.A, J, lo, d.t_max, u) >= f["f_a"] * (1 - 1e-9)
    assert f["f_max"] == pytest.approx(max(np.linalg.norm(v) for v in F.vertices), rel=1e-12)


def test_no_force_entry_without_tension_limits():
    r = analyze(tendon.load_design("paper_example1_k1"))
    assert "force" not in r and "Force polytope" not in format_text(r)


def test_analyze_text_has_the_force_section():
    text = format_text(analyze(tendon.load_design("finger4")))
    assert "Force polytope F, tensions" in text and "Dexterous force f_a" in text
    assert "Origin of F: interior" in text and " N " in text
