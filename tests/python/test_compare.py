"""`tendon report compare D1 D2 ...`: the designs side by side."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
import sys

import numpy as np
import pytest
from matplotlib.collections import QuadMesh

import tendon
from tendon.reporting import compare as C
from tendon.reporting import figures as F
from tendon.reporting import design as load_design

from test_reports import ENV, ROOT, figures_wider_than_the_page, tendon_cli
from test_review_shapes import scipy_velocity_polytope

NAMES = ("paper_example2", "finger4", "uncontrollable")


def test_summary_and_ranking_put_the_uncontrollable_design_last():
    rows = [C.summary(load_design(n), n) for n in NAMES]
    assert [r.name for r in C.ranking(rows)] == ["finger4", "paper_example2", "uncontrollable"]
    bad = rows[2]
    assert not bad.controllable and bad.reasons and bad.tension_margin is None
    table = C.table_rows(rows, C.STRUCTURE_COLUMNS)
    assert table[2][-1] == "not controllable" and table[0][-1] == "controllable"
    assert C.best(rows).name == "finger4"


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    proc = tendon_cli("report", "compare", *NAMES, "--out", str(out), "--no-pdf")
    return out, proc


def test_compare_report_states_each_v_a_and_v_max_and_marks_the_uncontrollable(compared):
    out, _ = compared
    html = (out / "compare.html").read_text()
    for name in NAMES:  # S_v recomputed by scipy alone (half-spaces, then qhull)
        d = load_design(name)
        V, va = scipy_velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
        vmax = np.linalg.norm(V, axis=1).max()
        assert f"<td>{va:.4f}</td>" in html and f"<td>{vmax:.4f}</td>" in html, name
    assert "<b>uncontrollable: not controllable</b>, because:" in html
    assert html.count("not controllable</td>") == 2  # structure table and ranking
    assert html.count("Tendon routing read from A") == 0 and html.count("tendon routing read") == 3
    assert "tendon report compare paper_example2 finger4 uncontrollable" in html


def test_compare_with_a_bad_design_file_is_exit_2_and_no_report(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("kinematics: {model: planar, lengths: [1, 1]}\n")
    proc = tendon_cli("report", "compare", "finger4", str(bad), "--out", str(tmp_path / "o"),
                      check=False)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert not (tmp_path / "o" / "compare.html").exists()
    proc = tendon_cli("report", "compare", "finger4", "--out", str(tmp_path / "o"), check=False)
    assert proc.returncode == 2 and "at least two designs" in proc.stderr


def test_compare_report_lists_each_reason_and_draws_S_v_and_the_maps(compared):
    out, _ = compared
    html = (out / "compare.html").read_text()
    for reason in tendon.structure_report(load_design("uncontrollable").A).reasons:
        assert f"<li>{reason}</li>" in html
    captions = re.findall(r"<figcaption><b>(Figure \d+)\.</b> (.*?)</figcaption>", html, re.S)
    text = dict(captions)
    # finger3, dh and planar fingers: no common task space, and the figure says so
    assert "do not all share one" in text["Figure 2"]
    assert "one colour scale per task space" in text["Figure 3"]
    assert figures_wider_than_the_page(html) == []


def _linprog_f_a(design):
    """f_a from LPs and scipy's hull, independent of the library's zonotope
    facets: the maximisers of u.f over F = {f : J^T f = A^T t, t_min <= t <=
    t_max} along many directions u are F's vertices; f_a is the smallest
    distance from the origin to a facet of their hull."""
    from scipy.optimize import linprog
    from scipy.spatial import ConvexHull
    A, J = np.asarray(design.A, float), tendon.jacobian(design.kinematics, design.q)
    hi = design.t_max
    lo = np.zeros_like(hi) if design.t_min is None else design.t_min
    d, m = J.shape[0], A.shape[0]
    points = []
    for u in np.random.default_rng(7).normal(size=(1500, d)):
        # variables (f, t): maximise u.f subject to J^T f - A^T t = 0
        res = linprog(np.r_[-u, np.zeros(m)], A_eq=np.c_[J.T, -A.T], b_eq=np.zeros(A.shape[1]),
                      bounds=[(None, None)] * d + list(zip(lo, hi)), method="highs-ds")
        points.append(res.x[:d])
    return float(np.min(-ConvexHull(np.array(points)).equations[:, -1]))


def test_compare_report_shows_the_force_table_for_designs_with_tension_limits(compared):
    out, _ = compared
    html = (out / "compare.html").read_text()
    force = re.search(r"Table \d+\. Force capability.*?</table>", html, re.S).group(0)
    cells = [re.sub("<[^>]+>", "", c) for c in re.findall(r"<td>(.*?)</td>", force, re.S)]
    rows = [cells[i:i + 1 + len(C.FORCE_COLUMNS)] for i in range(0, len(cells), 1 + len(C.FORCE_COLUMNS))]
    by_name = {r[0]: r for r in rows}
    assert by_name["uncontrollable"][1:] == ["–"] * len(C.FORCE_COLUMNS)  # no tension limits
    for name in ("paper_example2", "finger4"):
        design = load_design(name)
        f_a = float(by_name[name][1].split()[0])
        assert f_a == pytest.approx(_linprog_f_a(design), abs=6e-5), name  # printed to 4 decimals
        assert by_name[name][1].endswith(" N")


def test_task_spaces_are_shared_by_same_model_and_dimension_only():
    k1, k2 = load_design("paper_example1_k1"), load_design("paper_example1_k2")
    ex2, f4 = load_design("paper_example2"), load_design("finger4")
    assert C.task_space(k1, "mm/s") == C.task_space(k2, "mm/s") == ("planar", 2, "mm/s")
    assert C.task_space(ex2, "mm/s") != C.task_space(f4, "mm/s")  # finger3 and dh, both 3-D
    rows = [C.summary(d) for d in (k1, k2)]
    fig, shared = C.sv_figure([k1, k2], rows)
    assert shared and len(fig.axes) == 1 and fig.get_suptitle() == ""
    C.plt.close(fig)
    rows = [C.summary(d) for d in (ex2, f4, k1)]
    fig, shared = C.sv_figure([ex2, f4, k1], rows)
    assert not shared and len([a for a in fig.axes if a.get_title()]) == 3  # one panel per task space
    assert "do not share one task space" in fig.get_suptitle()
    C.plt.close(fig)


def test_maps_share_one_colour_scale_and_bar_per_task_space():
    ds = [load_design(n) for n in ("paper_example2", "finger4", "paper_example1_k2")]
    rows = [C.summary(d) for d in ds]
    maps = [C.compare_map(d, points=7) for d in ds]
    for d, M in zip(ds, maps):
        assert len(M.pairs) == 1
        # the slice chosen is the one along which v_a varies most
        full = F.va_map(d, points=7)
        assert np.ptp(M.values[0]) == max(np.ptp(Z) for Z in full.values)
        # spot check against direct per-configuration calls
        (i, j), (gi, gj) = M.pairs[0], M.grids[0]
        q = np.array(M.q_work, float)
        q[i], q[j] = gi[3], gj[5]
        J = tendon.jacobian(d.kinematics, q)
        assert M.values[0][3, 5] == pytest.approx(tendon.dexterous_velocity(d.A, J, d.s_max, d.s_min),
                                                  rel=1e-9, abs=1e-12)
    fig = C.maps_figure(maps, rows)
    shown = [ax for ax in fig.axes if ax.get_visible()]
    panels = [ax for ax in shown if ax.get_label() != "<colorbar>"]
    mesh = {ax.get_title(): c for ax in panels for c in ax.collections if isinstance(c, QuadMesh)}
    assert len(mesh) == 3
    spatial = max(float(np.max(M.values[0])) for M in maps[:2])  # Example 2 and finger4: 3-D
    for r, M in zip(rows, maps):
        m = next(c for t, c in mesh.items() if t.replace("\n", " ") == r.name)
        assert m.norm.vmin == 0 and m.norm.vmax == (spatial if r.d == 3 else float(np.max(M.values[0])))
    bars = [ax for ax in shown if ax.get_label() == "<colorbar>"]
    assert sorted(b.get_ylabel().split(", ")[1] for b in bars) == ["tip in 2-D (planar)", "tip in 3-D (spatial)"]
    C.plt.close(fig)


FORCE = {"f_a": 1.90918831, "f_max": 2.7, "capacity_margin": 0.5, "origin": True, "n_vertices": 8,
         "n_facets": 6, "bounded": True, "empty": False, "unit": "N"}


def test_force_measures_join_the_table_when_a_design_has_tension_limits(monkeypatch):
    real = C.analyze

    def with_force(design):
        r = real(design)
        if design.name.startswith("4-joint"):
            r["force"] = dict(FORCE)
        return r

    names = ("paper_example1_k1", "finger4")  # Example 1 ships without tension limits
    assert C.force_rows([C.summary(load_design(n), n) for n in names[:1]]) is None
    monkeypatch.setattr(C, "analyze", with_force)
    rows = [C.summary(load_design(n), n) for n in names]
    assert rows[0].force is None and rows[1].force == FORCE
    table = C.force_rows(rows)
    assert table[0] == ["paper_example1_k1"] + ["–"] * len(C.FORCE_COLUMNS)
    assert table[1] == ["finger4", "1.9092 N", "2.7000 N", "0.5", "yes", "bounded", "8", "6"]
    assert len(table[1]) == 1 + len(C.FORCE_COLUMNS)
    unbounded = dataclasses.replace(rows[1], force=dict(FORCE, f_max="inf", bounded=False))
    assert C.force_rows([unbounded])[0][2:6] == ["inf N", "0.5", "yes", "unbounded"]


SITECUSTOMIZE = '''
import json, os
import tendon.analysis as _analysis

_real = _analysis.analyze
_forces = json.loads(os.environ["TENDON_TEST_FORCE"])


def analyze(design):
    r = _real(design)
    if design.name in _forces:
        r["force"] = _forces[design.name]
    return r


_analysis.analyze = analyze
'''


def test_compare_report_gains_the_force_table_when_analyze_gives_a_force_entry(tmp_path):
    """End to end: the report's kernel sees an analyze() whose "force" entry is
    hand-built (a sitecustomize on PYTHONPATH wraps it) for one design."""
    (tmp_path / "sitecustomize.py").write_text(SITECUSTOMIZE)
    env = dict(ENV, PYTHONPATH=str(tmp_path),
               TENDON_TEST_FORCE=json.dumps({load_design("finger4").name: FORCE}))
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "tendon.cli", "report", "compare", "paper_example1_k1",
                           "finger4", "--out", str(out), "--no-pdf"], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    html = (out / "compare.html").read_text()
    assert "Table 4. Force capability" in html and "Table 5. Ranking" in html
    force = re.search(r"Table 4\. Force capability.*?</table>", html, re.S).group(0)
    cells = [re.sub("<[^>]+>", "", c) for c in re.findall(r"<td>(.*?)</td>", force, re.S)]
    assert cells[:2] == ["paper_example1_k1", "–"]
    assert cells[len(C.FORCE_COLUMNS) + 1:] == ["finger4", "1.9092 N", "2.7000 N", "0.5", "yes", "bounded",
                                                "8", "6"]


def test_designs_are_named_by_their_file_stem_and_told_apart_when_stems_repeat():
    assert C.labels(["/a/b/finger.yaml", "/a/c/finger.yaml", "/x/planar3r_6t.yaml"]) == \
        ["b/finger", "c/finger", "planar3r_6t"]
    assert C.wrap_name("planar_3r_six_tendons_antagonistic", 14) == "planar_3r_six_\ntendons_\nantagonistic"
    assert C.wrap_name("finger4", 14) == "finger4"


def _planar_and_spatial_rows():
    names = ("paper_example1_k1", "finger4", "paper_example1_k2", "paper_example2")
    ds = [load_design(n) for n in names]
    return ds, [C.summary(d, n) for d, n in zip(ds, names)]


def test_planar_and_spatial_v_a_are_ranked_apart():
    ds, rows = _planar_and_spatial_rows()
    va = {r.name: scipy_velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max,
                                          d.s_min)[1] for d, r in zip(ds, rows)}
    table = C.ranking_rows(rows)
    for space, names in (("tip in 2-D (planar)", ("paper_example1_k1", "paper_example1_k2")),
                         ("tip in 3-D (spatial)", ("finger4", "paper_example2"))):
        ranked = [r for r in table if r[2] == space]
        assert [r[1] for r in ranked] == sorted(names, key=lambda n: -va[n])  # by scipy's v_a
        assert [r[0] for r in ranked] == [1, 2]
    tops = C.best_by_space(rows)
    assert [k for k, _ in tops] == ["tip in 2-D (planar)", "tip in 3-D (spatial)"]
    assert "not ranked against each other" in C.headline(tops)


def _overlap(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def test_speed_bars_are_linear_per_task_space_with_labels_apart_and_the_legend_clear():
    ds, rows = _planar_and_spatial_rows()
    rows[0] = dataclasses.replace(rows[0], name="planar_3r_six_tendons_antagonistic")
    fig = C.speeds_figure(rows)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    axes = fig.axes
    assert len(axes) == 2 and all(ax.get_yscale() == "linear" for ax in axes)
    for ax, group in zip(axes, (rows[0::2], rows[1::2])):
        heights = sorted(p.get_height() for p in ax.patches)
        assert heights == pytest.approx(sorted([s.v_a for s in group] + [s.v_max for s in group]))
        ticks = [t.get_window_extent(r) for t in ax.get_xticklabels()]
        assert not any(_overlap(a, b) for a, b in zip(ticks, ticks[1:]))
    legend = fig.legends[0].get_window_extent(r)
    bars = [p.get_window_extent(r) for ax in axes for p in ax.patches]
    assert not any(_overlap(legend, b) for b in bars)
    assert not any(_overlap(legend, ax.get_window_extent(r)) for ax in axes)
    C.plt.close(fig)


def test_a_wrapped_note_has_no_word_alone_on_a_line():
    note = ("The designs do not share one task space (kinematics family, d, unit): each panel "
            "overlays only the designs of its task space.")
    lines = F.balanced_wrap(note, 6.8).split("\n")
    assert " ".join(lines) == note and len(lines) == 2
    assert max(map(len, lines)) - min(map(len, lines)) <= 12  # about equal, not 110 + 1 word
    assert F.balanced_wrap("short", 6.8) == "short"
