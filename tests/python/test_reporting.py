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


# ---------------------------------------------------------------- nightly verdict

def test_nightly_verdict_on_the_committed_golden_file_passes():
    res = G.nightly(GOLDEN, G.SUITE)
    assert res.passed and not res.failed
    assert len(res.checks) == len(res.design_checks) + len(res.tool_checks)
    assert res.tool_results == len(json.loads(GOLDEN.read_text())["design_tools"]) == 3
    s = res.summary()
    assert s == {"passed": True, "checked": len(res.checks), "failed": []}
    assert G.nightly(GOLDEN, ["finger4"], design_tools=False).tool_checks == []


def test_nightly_verdict_names_each_regression(tmp_path):
    gold = json.loads(GOLDEN.read_text())
    gold["designs"]["paper_example2"]["v_a"] += 1e-6  # beyond its tolerance 1e-9
    gold["designs"]["finger4"]["Sv_facets"] += 1
    gold["tolerances"]["v_max"] = 0.5
    gold["designs"]["paper_example2"]["v_max"] += 0.25  # within the loosened tolerance
    del gold["designs"]["paper_example1_k1"]
    f = tmp_path / "golden.json"
    f.write_text(json.dumps(gold))
    res = G.nightly(f, ["paper_example1_k1", "paper_example2", "finger4"], design_tools=False)
    assert not res.passed and res.tolerances["v_max"] == 0.5
    assert [(c.design, c.quantity) for c in res.failed] == [
        ("paper_example1_k1", "(golden values)"), ("paper_example2", "v_a"), ("finger4", "Sv_facets")]
    va = res.failed[1]
    assert va.difference == pytest.approx(1e-6 / max(1.0, gold["designs"]["paper_example2"]["v_a"]),
                                          rel=1e-6)
    s = json.loads(json.dumps(res.summary()))  # JSON-ready: the missing design's inf as 1e300
    assert s["passed"] is False and s["checked"] == len(res.checks)
    assert s["failed"][0]["difference"] == 1e300
    assert set(s["failed"][1]) == {"design", "quantity", "golden", "computed", "difference", "tol", "passed"}


def test_the_nightly_notebook_writes_no_verdict_file():
    """`tendon report nightly` decides its exit status from golden.nightly();
    the notebook only lays the comparison out."""
    from tendon.reporting.render import notebook_parameters

    src = ROOT / "notebooks" / "nightly.py"
    assert "output_dir" not in notebook_parameters(src)
    assert "write_text" not in src.read_text() and "G.nightly(" in src.read_text()
