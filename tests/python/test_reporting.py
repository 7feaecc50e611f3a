"""The reporting layer's functions, without rendering a report: what the
notebooks lay out, checked against values independent of the code under test
(the paper's printed values, exact arithmetic, the committed golden file)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tendon.analysis import analyze
from tendon.reporting import design
from tendon.reporting import golden as G

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "reports" / "golden" / "nightly.json"


# ---------------------------------------------------------------- nightly quantities

def test_nightly_quantities_have_the_golden_files_keys():
    gold = json.loads(GOLDEN.read_text())["designs"]
    for name in G.SUITE:
        q = G.quantities(name)
        full = [k for k in G.DEFAULT_TOLERANCES]
        structure_only = ["controllable", "rank", "tension_vector"]
        assert list(q) == (full if len(q) > 3 else structure_only), name
        assert set(q) <= set(gold[name])


def test_nightly_quantities_of_example2_are_the_papers(ref):
    e = ref["example2"]
    q = G.quantities("paper_example2")
    assert q["controllable"] and q["rank"] == 3
    assert q["v_a"] == pytest.approx(40 / (3 * np.sqrt(3)), abs=1e-12)
    assert q["v_a"] == pytest.approx(e["exact_v_a"], abs=1e-12)
    assert q["v_max"] == pytest.approx(np.sqrt(800 / 3), abs=1e-12)
    assert len(q["Sv_vertices"]) == e["exact_vertex_count"] and q["Sv_facets"] == e["exact_facet_count"]
    np.testing.assert_allclose(q["coordination"], [e["coordination_s4_from_s1_s2_s3"]], atol=1e-12)
    t = np.asarray(q["tension_vector"])
    np.testing.assert_allclose(t / t[0], e["tension_vector"], atol=1e-12)
    assert q["isotropic"] and q["c"] ** 2 == pytest.approx(50 / 4.5, rel=1e-12)  # c^2 A^TA = J^TJ, 4.5 I and 50 I


def test_nightly_quantities_are_what_tendon_analyze_reports():
    """The nightly checks the numbers `tendon analyze` prints, not a second
    computation of them."""
    for name in ("finger4", "uncontrollable"):
        r = analyze(design(name))
        q = G.quantities(name)
        assert q["controllable"] == r["structure"]["controllable"]
        assert q["tension_vector"] == r["structure"]["tension_vector"]
        if "skipped" in r:
            assert "v_a" not in q
        else:
            assert q["v_a"] == r["velocity_polytope"]["v_a"]
            assert q["Sv_vertices"] == r["velocity_polytope"]["vertices"]
    assert "skipped" not in analyze(design("uncontrollable"))  # rank(A) = n: all quantities exist
    assert "v_a" in G.quantities("uncontrollable")


def test_nightly_quantities_of_a_rank_deficient_design_are_the_structure_only(tmp_path):
    f = tmp_path / "rank1.yaml"
    f.write_text("kinematics: {model: planar, lengths: [10, 7]}\n"
                 "configuration: {unit: deg, q: [30, 60]}\n"
                 "structure_matrix: [[1, 1], [-1, -1], [2, 2]]\n"
                 "limits: {s_max: [1, 1, 1]}\n")
    q = G.quantities_of(analyze(design(f)))
    assert list(q) == ["controllable", "rank", "tension_vector"]
    assert not q["controllable"] and q["rank"] == 1
    A = np.array([[1, 1], [-1, -1], [2, 2]])
    np.testing.assert_allclose(A.T @ q["tension_vector"], 0, atol=1e-12)  # A^T t = 0, t > 0
    assert min(q["tension_vector"]) > 0
