"""The reporting layer's functions, without rendering a report: what the
notebooks lay out, checked against values independent of the code under test
(the paper's printed values, exact arithmetic, the committed golden file)."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import tendon
from tendon.analysis import analyze
from tendon.reporting import design
from tendon.reporting import figures as F
from tendon.reporting import golden as G
from tendon.reporting import paper_examples as PE
from tendon.reporting import paper_results as PR
from tendon.reporting import tables as T

from test_review_shapes import PLANAR_3R

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "reports" / "golden" / "nightly.json"


# ---------------------------------------------------------------- nightly quantities

def test_nightly_quantities_have_the_golden_files_keys():
    gold = json.loads(GOLDEN.read_text())["designs"]
    per_posture = ["postures", "moment_arms", "posture_v_a", "posture_f_a"]
    for name in G.SUITE:
        q = G.quantities(name)
        full = [k for k in G.DEFAULT_TOLERANCES if k not in per_posture]
        if design(name).kinematics[0] == "mujoco":
            full += per_posture
        structure_only = ["controllable", "rank", "tension_vector"]
        assert list(q) == (full if len(q) > 3 else structure_only), name
        assert set(q) <= set(gold[name])


def test_nightly_values_per_posture_of_the_mujoco_example2_are_the_papers(ref):
    """The MuJoCo Example 2 holds A(q), v_a and f_a at 3^3 postures over its
    joint ranges: A(q) is the paper's printed A at each (its pulleys are coaxial
    with the joints), and v_a, f_a are those of the constant-A design (the C
    finger3 kinematics, no MuJoCo) at the same postures."""
    q = G.quantities("paper_example2_mujoco_spatial")
    Q, A = np.array(q["postures"]), np.array(q["moment_arms"])
    const = design("paper_example2")
    assert Q.shape == (27, 3) and A.shape == (27, 4, 3)
    np.testing.assert_allclose(np.degrees(Q.min(axis=0)), [45, 10, 30], atol=1e-9)
    np.testing.assert_allclose(np.degrees(Q.max(axis=0)), [135, 80, 150], atol=1e-9)
    np.testing.assert_allclose(A, np.broadcast_to(const.A, A.shape), rtol=1e-9, atol=1e-9 * np.abs(const.A).max())
    for k, qk in enumerate(Q):
        J = tendon.kinematics.jacobian(const.kinematics, qk)
        v_a = tendon.velocity_polytope(const.A, J, const.s_max).v_a
        f_a = tendon.force_polytope(const.A, J, t_max=const.t_max, t_min=const.t_min).f_a
        assert q["posture_v_a"][k] == pytest.approx(v_a, rel=1e-9, abs=1e-12)
        assert q["posture_f_a"][k] == pytest.approx(f_a, rel=1e-9, abs=1e-12)


def test_nightly_fails_when_a_moment_arm_moves_at_one_posture():
    gold = json.loads(GOLDEN.read_text())
    name = "paper_example2_mujoco_spatial"
    gold["designs"][name]["moment_arms"][26][3][2] += 1e-6  # one entry, at the last posture
    failed = [c for c in G.compare(gold, [name]) if not c.passed]
    assert [(c.design, c.quantity) for c in failed] == [(name, "moment_arms")]
    assert failed[0].golden == "27 x 4 x 3 values" and failed[0].difference > 1e-9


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


# ---------------------------------------------------------------- design tools on the paper's examples

def test_best_configuration_result_arithmetic():
    r = PR.BestConfigurationResult(
        design="x", q=np.array([0.3, 0.1, 2.0]), v_a=5.0, q_paper=np.array([0.5, 0.5, 1.5]),
        v_a_at_paper_configuration=4.0, q_min=np.array([0.0, 0.1, 0.0]), q_max=np.array([1.0, 1.0, 2.0]),
        evaluations=10, algorithm="a", seed=0, message="")
    assert r.gain == 1.0 and r.gain_percent == 25.0
    np.testing.assert_allclose(r.q_change, [-0.2, -0.4, 0.5], atol=1e-15)
    assert r.joints_at_limit() == [(1, "lower"), (2, "upper")]  # joint 0 (abduction) is never reported


def test_example2_best_configuration(ref):
    d = design("paper_example2")
    best = PR.example2_best_configuration(0, design=d)
    assert isinstance(best, PR.BestConfigurationResult) and best.seed == 0
    assert best.v_a_at_paper_configuration == pytest.approx(ref["example2"]["exact_v_a"], abs=1e-12)
    np.testing.assert_allclose(np.degrees(best.q_paper), ref["example2"]["configuration_deg"], atol=1e-12)
    assert best.gain > 0 and best.v_a <= G.quantities("paper_example2")["v_max"]
    assert np.all(best.q >= d.q_min - 1e-12) and np.all(best.q <= d.q_max + 1e-12)
    # The abduction turns S_v rigidly: v_a does not change along it.
    assert PR.abduction_spread(d, best.q) < 1e-9


def test_independent_isotropy_check_on_example1(ref, ex1):
    e = ref["example1"]
    J = np.linalg.cholesky(ex1["JtJ"]).T  # any J with J^T J = 50 I will do
    ok = PR.independent_isotropy_check(ex1["A_k1"], e["A_k1"]["c"], np.array(e["A_k1"]["tension_vector"]), J)
    assert ok.passes and ok.residual < 1e-15 and ok.At_t < 1e-15
    np.testing.assert_allclose(ok.lhs, ex1["JtJ"], atol=1e-12)
    np.testing.assert_allclose(ok.JtJ, ex1["JtJ"], atol=1e-12)
    bad = PR.independent_isotropy_check(ex1["A_k2"], e["A_k1"]["c"], np.array(e["A_k2"]["tension_vector"]), J)
    assert not bad.passes and bad.residual > 0.1
    negative = PR.independent_isotropy_check(ex1["A_k1"], e["A_k1"]["c"], -np.ones(3), J)
    assert not negative.passes and negative.residual < 1e-15


def test_pulleys_name_tendon_and_joint(ex1):
    assert PR.pulleys(ex1["A_k1"]) == [("s1, joint 1", 0), ("s2, joint 1", 2), ("s2, joint 2", 3),
                                      ("s3, joint 1", 4), ("s3, joint 2", 5)]
    assert PR.pulleys(np.array([[0, 1, 0], [2, 0, -1]])) == [("s1, joint 2", 1), ("s2, joint 1", 3),
                                                          ("s2, joint 3", 5)]


def test_example1_isotropic_radii_and_tight_bounds(ex1):
    res = PR.example1_isotropic_radii(0)
    assert res.feasible and res.check.passes and res.tension_positive
    assert np.array_equal(np.sign(res.A), np.sign(ex1["A_k1"]))  # the routing is kept
    assert np.all((res.radii >= 0.5 - 1e-12) & (res.radii <= 5.0 + 1e-12))
    assert res.A_k2_residual > 0.1 and res.check_residual <= PR.CHECK_TOL
    tight = PR.example1_tight_bounds(0)
    assert not tight.feasible and tight.max_ratio == pytest.approx(1.2)
    assert tight.grid_points == 9 and tight.grid_smallest_residual >= tight.residual - 1e-9


def test_golden_entries_are_the_golden_files_design_tools_section():
    computed = json.loads(json.dumps(PR.golden_entries()))  # JSON-ready
    gold = json.loads(GOLDEN.read_text())["design_tools"]
    assert list(computed) == list(gold)
    for name, entry in computed.items():
        assert list(entry["values"]) == list(gold[name]["values"]) == list(entry["tolerances"])
    checks = G.compare_design_tools({"design_tools": gold})
    assert checks and all(c.passed for c in checks)


# ---------------------------------------------------------------- the paper's examples

def _planar_jacobian(lengths, q):
    """The 2R Jacobian written out, independent of the library's kinematics."""
    (l1, l2), (q1, q2) = lengths, q
    return np.array([[-l1 * np.sin(q1) - l2 * np.sin(q1 + q2), -l2 * np.sin(q1 + q2)],
                     [l1 * np.cos(q1) + l2 * np.cos(q1 + q2), l2 * np.cos(q1 + q2)]])


def test_tendon_speeds_round_the_unit_circle(ex1):
    J = _planar_jacobian(ex1["lengths"], ex1["q"])
    phi, S = PE.unit_circle_tendon_speeds(ex1["A_k1"], J, 721)
    assert phi[0] == 0 and phi[-1] == 360 and S.shape == (3, 721)
    # A_k1 is isotropic: three sinusoids of amplitude (4/sqrt 3)/sqrt 50 (paper, figure 3).
    np.testing.assert_allclose(np.abs(S).max(axis=1), 4 / np.sqrt(3) / np.sqrt(50), rtol=1e-4)
    assert PE.EXACT_K1_AMPLITUDE == pytest.approx(4 / np.sqrt(150), rel=1e-15)
    v = np.array([np.cos(np.radians(phi[100])), np.sin(np.radians(phi[100]))])
    np.testing.assert_allclose(S[:, 100], ex1["A_k1"] @ np.linalg.solve(J, v), atol=1e-12)


def test_example1_at_its_configuration(ref, ex1):
    e = ref["example1"]
    k1, k2 = PE.at_configuration(design("paper_example1_k1")), PE.at_configuration(design("paper_example1_k2"))
    np.testing.assert_allclose(k1.JtJ, e["JtJ"], atol=1e-12)
    np.testing.assert_allclose(k1.AtA, e["A_k1"]["AtA"], atol=1e-12)
    np.testing.assert_allclose(k2.AtA, e["A_k2"]["AtA"], atol=1e-12)
    np.testing.assert_allclose(k1.J, _planar_jacobian(ex1["lengths"], ex1["q"]), atol=1e-12)
    assert k1.isotropy.isotropic and k1.isotropy.c == pytest.approx(e["A_k1"]["c"], abs=1e-12)
    assert not k2.isotropy.isotropic
    np.testing.assert_allclose(k1.amplitudes(721), PE.EXACT_K1_AMPLITUDE, rtol=1e-4)
    np.testing.assert_allclose(k1.ellipsoid.radii, e["A_k1"]["c"], atol=1e-12)  # a circle of radius c


def test_match_to_printed_pairs_one_to_one():
    printed = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    computed = printed[[2, 0, 1]] + 1e-4
    idx, dist = PE.match_to_printed(computed, printed)
    assert idx.tolist() == [1, 2, 0]
    np.testing.assert_allclose(dist, np.sqrt(2) * 1e-4, rtol=1e-9)
    idx, dist = PE.match_to_printed(computed[:2], printed)  # one printed vertex left over
    assert sorted(idx.tolist()) == [-1, 0, 1] and np.isnan(dist[idx == -1]).all()


def test_example2_vertices_against_the_printed_ones(ref):
    e = ref["example2"]
    d = design("paper_example2")
    J = np.array(e["jacobian_at_configuration"])
    Ss = tendon.tendon_polytope(d.A, d.s_max, d.s_min, d.independent)
    Sv = tendon.velocity_polytope(d.A, J, d.s_max, d.s_min)
    V = PE.label_vertices(d.A, J, Ss, Sv, e["printed_vertices_p1_to_p12"])
    printed = np.array(e["printed_vertices_p1_to_p12"])
    assert V.labels == [f"p{k}" for k in range(1, 13)] and sorted(V.match.tolist()) == list(range(12))
    assert V.within(1e-3) and not V.within(1e-6)  # the printed values are rounded to 4 digits
    assert V.max_coordinate_difference <= 1e-3 and V.max_distance <= 1e-3 * np.sqrt(3)
    np.testing.assert_allclose(V.in_paper_order, printed, atol=1e-3)
    for k, label in enumerate(V.sv_labels):
        np.testing.assert_allclose(Sv.vertices[k], printed[V.labels.index(label)], atol=1e-3)
    # S_s's vertex carries the label of its image J A_I^-1 s (eq. 15).
    M = J @ np.linalg.inv(d.A[list(Ss.independent)])
    for s, label in zip(Ss.vertices, V.ss_labels):
        np.testing.assert_allclose(M @ s, printed[V.labels.index(label)], atol=1e-3)
    assert [V.ss_labels[i] for i in V.ss_order] == V.labels


def test_example2_speeds_against_the_printed_ones(ref):
    e = ref["example2"]
    d = design("paper_example2")
    Sv = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    va, vm = PE.speeds_against_printed(Sv, e)
    assert (va.printed, vm.printed) == (e["printed_v_a"], e["printed_v_max"])
    assert va.computed == pytest.approx(PE.EXACT_V_A, abs=1e-12) == pytest.approx(e["exact_v_a"])
    assert vm.computed == pytest.approx(PE.EXACT_V_MAX, abs=1e-12) == pytest.approx(e["exact_v_max"])
    assert va.difference == va.computed - e["printed_v_a"] and va.within(1e-3) and not va.within(1e-6)
    assert PE.PrintedValue(2.0, 1.5).difference == 0.5 and not PE.PrintedValue(2.0, 1.5).within(0.4)


def test_example2_facet_distances(ref):
    e = ref["example2"]
    A, J, s_max = np.array(e["A_k"]["value"]), np.array(e["jacobian_at_configuration"]), e["tendon_speed_limits"]
    h = PE.facet_pair_distances(A, J, s_max)
    exact = 40 / (3 * np.sqrt(3))
    np.testing.assert_allclose(h, [exact, exact, exact, 2 * exact], rtol=1e-9)  # tendons 1-3 set v_a
    assert PE.limit_keeping_va(h, s_max, 3) == pytest.approx(2.0, rel=1e-9)  # s_40 = 4 halved
    assert PE.limit_keeping_va(np.array([1.0, 2.0, 4.0]), [3.0, 3.0, 3.0], 0) == 6.0


# ---------------------------------------------------------------- tables and maps

def test_speed_limits_text():
    nb, minus = "\u00a0", "\u2212"
    text = T.speed_limits(None, [2, 4.5])
    assert text.replace(nb, " ").replace(minus, "-") == "-2 ≤ ṡ1 ≤ 2, -4.5 ≤ ṡ2 ≤ 4.5"
    assert T.speed_limits([-1, 0], [2, 3]).replace(nb, " ").replace(minus, "-") == "-1 ≤ ṡ1 ≤ 2, 0 ≤ ṡ2 ≤ 3"
    # a line can end only between two inequalities: the one breakable space follows each comma
    assert [part.count(" ") for part in text.split(", ")] == [0, 0] and text.count(" ") == 1


def test_check_table_marks_the_failed_rows():
    checks = [G.Check("d", "v_a", "1", "1", 0.0, 1e-9, True), G.Check("d", "Sv", "2", "-", np.inf, 0, False)]
    html = T.check_table(checks, "design", caption="c").data
    assert html.count('<tr class="fail">') == 1 and ">inf<" in html and ">0.00e+00<" in html


def test_optimum_against_map_and_map_evaluations():
    d = design("paper_example2")
    M = F.va_map(d, points=5)
    assert M.evaluations == 25  # one slice of 5 x 5: (q2, q3), q1 only turns the finger
    for v_a, verdict in ((M.best_va, "equal"), (M.best_va + 0.5, "above"), (M.best_va - 0.5, "below")):
        r = F.optimum_against_map(SimpleNamespace(v_a=v_a), M)
        assert r.verdict == verdict and r.gain == pytest.approx(v_a - M.best_va, abs=1e-15)
    assert F.optimum_against_map(SimpleNamespace(v_a=2 * M.best_va), M).percent == pytest.approx(100)


# ------------------------------------------------------- drawings of a design

def test_joint_labels_merge_coincident_joints():
    from tendon.reporting import drawing

    pts = np.array([[0, 0, 0], [0.5, 0, 0], [40, 0, 0], [60, 0, 0.0]])
    labels = drawing.joint_labels(pts)
    assert [t for _, t in labels] == ["q1, q2", "q3"]
    assert labels[0][0].tolist() == [0.5, 0, 0]  # at q2, so its text starts past both circles


def test_planar_finger_labels_stay_inside_the_frame(tmp_path):
    import matplotlib.pyplot as plt

    from tendon.plotting import plot_finger

    f = tmp_path / "planar3r.yaml"
    f.write_text(PLANAR_3R)
    ax = plot_finger(design(f))
    ax.figure.canvas.draw()
    r = ax.figure.canvas.get_renderer()
    frame = ax.get_window_extent(r)
    texts = [t for t in ax.texts if t.get_text()]
    assert [t.get_text() for t in texts][-1] == "tip"
    for t in texts:
        box = t.get_window_extent(r)
        assert frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1, \
            t.get_text()
    plt.close(ax.figure)


def test_routing_paths_follow_the_rows_of_A():
    from tendon.reporting import design, drawing

    A = design("finger4").A
    paths = drawing.routing_paths(A)
    assert len(paths) == A.shape[0]
    assert paths[0] == [(0, 6.0)] and [j for j, _ in paths[4]] == [0, 1, 2, 3]
    assert all(np.sign(a) == np.sign(A[i, j]) for i, p in enumerate(paths) for j, a in p)


def test_finger_and_routing_figures_draw_every_design():
    import matplotlib.pyplot as plt

    from tendon.reporting import design, drawing

    for name in ("paper_example1_k1", "paper_example2", "finger4"):
        d = design(name)
        fig = drawing.finger_figure(d)
        assert (fig.axes[0].name == "3d") == (d.kinematics[0] != "planar")
        plt.close(fig)
        fig = drawing.routing_figure(d.A)
        assert len(fig.axes[0].patches) == int(np.count_nonzero(d.A))
        plt.close(fig)
