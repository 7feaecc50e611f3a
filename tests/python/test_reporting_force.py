"""The review report's force section, without rendering: F beside S_v, the
tables and the f_a map, against Example 2's closed form (docs/force.md:
14 vertices, 12 facets, f_a = 27 sqrt(2)/20 N, f_max = 2.7 N), per-configuration
tendon.dexterous_force calls (not the batch map the figure uses), and the
tension vectors checked by their own definition A^T t = J^T f."""

from __future__ import annotations

import re
from math import sqrt

import matplotlib.pyplot as plt
import numpy as np
import pytest

import tendon
from tendon.reporting import design
from tendon.reporting import figures as F
from tendon.reporting import forces as FC


def cells(html: str) -> list[list[str]]:
    rows = re.findall(r"<tr[^>]*>(.*?)</tr>", html)
    return [re.findall(r"<td>(.*?)</td>", r) for r in rows if "<td>" in r]


def test_example2_force_side_is_the_closed_form():
    side = FC.force_side(design("paper_example2"))
    assert side.unit == "N" and side.drawable
    assert (len(side.F.vertices), len(side.F.offsets)) == (14, 12)
    assert side.F.f_a == pytest.approx(27 * sqrt(2) / 20, rel=1e-12)
    assert side.F.f_max == pytest.approx(2.7, rel=1e-12)
    assert FC.tension_limits_text(side).replace("\u00a0", " ").startswith("1 ≤ t1 ≤ 10, 1 ≤ t2 ≤ 10")
    summary = FC.force_summary_table(side).data
    assert "1.909188 N" in summary and "interior" in summary and "14 vertices, 12 facets" in summary


@pytest.mark.parametrize("name", ["paper_example2", "finger4"])
def test_vertex_table_tensions_balance_the_forces(name):
    d = design(name)
    side = FC.force_side(d)
    J = tendon.Model(d.kinematics).jacobian(d.q)
    rows = cells(FC.force_vertex_table(side).data)
    m, dim = d.A.shape[0], J.shape[0]
    assert len(rows) == len(side.F.vertices)
    for row in rows:
        f = np.array([float(x) for x in row[1:1 + dim]])
        t = np.array([float(x) for x in row[2 + dim:]])
        assert len(t) == m and np.all(t >= d.t_min - 1e-4) and np.all(t <= d.t_max + 1e-4)
        # The printed 4 decimals balance to their rounding.
        assert np.abs(d.A.T @ t - J.T @ f).max() <= 1e-3 * np.abs(d.A).sum()
    facets = cells(FC.force_facet_table(side).data)
    assert len(facets) == len(side.F.offsets)
    assert min(float(r[1 + dim]) for r in facets) == pytest.approx(side.F.f_a, abs=1e-4)


@pytest.mark.parametrize("name", ["paper_example2", "finger4"])
def test_fa_map_equals_dexterous_force_on_the_va_map_slices(name):
    d = design(name)
    vmap = F.va_map(d, points=5)
    fmap = FC.fa_map(d, vmap)
    model = tendon.Model(d.kinematics)
    assert fmap.pairs == vmap.pairs and len(fmap.values) == len(vmap.values)
    for (i, j), (gi, gj), Z in zip(fmap.pairs, fmap.grids, fmap.values):
        for a, b in [(0, 0), (2, 3), (4, 4)]:
            q = vmap.q_work.copy()
            q[i], q[j] = gi[a], gj[b]
            assert Z[a, b] == tendon.dexterous_force(d.A, model.jacobian(q), d.t_max, d.t_min)
    assert fmap.work_va == tendon.dexterous_force(d.A, model.jacobian(d.q), d.t_max, d.t_min)
    assert fmap.best_va == max(float(Z.max()) for Z in fmap.values)
    fig = F.va_map_figure(fmap, "N", measure="f_a")
    assert fig.axes[-1].get_ylabel() == "$f_a$ [N]"
    plt.close(fig)


@pytest.mark.parametrize("name, dim", [("paper_example2", 3), ("finger4", 3), ("planar", 2)])
def test_force_figure_axes_carry_units(name, dim, tmp_path):
    if name == "planar":
        d = tendon.load_design(write_planar(tmp_path))
    else:
        d = design(name)
    fig = FC.force_figure(FC.force_side(d))
    labels = [fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel()]
    assert all(lab.endswith("[N]") for lab in labels)
    assert "$f_a$" in fig.axes[0].get_title() + "".join(t.get_text() for t in fig.axes[0].texts) \
        or fig.axes[0].get_legend() is not None
    plt.close(fig)


def write_planar(tmp_path):
    p = tmp_path / "planar.yaml"
    p.write_text("""name: planar 3R
units: {length: mm, time: s}
kinematics: {model: planar, lengths: [40, 30, 20]}
configuration: {unit: deg, q: [30, 45, 30]}
structure_matrix: [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
limits: {s_max: [40, 40, 40, 40]}
tension_limits: {unit: N, t_min: 0.5, t_max: [12, 12, 10, 8]}
""")
    return p


def test_example2_closed_form_rows_agree_and_a_wrong_value_is_marked():
    side = FC.force_side(design("paper_example2"), t_max=[10.0] * 4, t_min=[1.0] * 4, unit="N")
    rows = FC.example2_closed_form(side)
    want = {"vertices": 14, "facets": 12, "f_a": 27 * sqrt(2) / 20, "f_max": 2.7,
            "shortest vertex": 27 * sqrt(3) / 20, "capacity margin (every facet)": 27 * sqrt(2) / 20}
    assert {r.quantity: r.closed_form for r in rows} == want
    assert all(r.agrees for r in rows)
    html = FC.closed_form_table(rows, "N").data.replace("<wbr>", "").replace("<wbr/>", "")  # break hints after underscores
    assert html.count('class="badge pass"') == 6 and "1.9091883092" in html and "f_a: 27√2/20 N" in html
    # The same rows for other limits (t in [0, 10]): F grows, the table says so.
    other = FC.example2_closed_form(FC.force_side(design("paper_example2"), t_max=[10.0] * 4))
    assert not next(r for r in other if r.quantity == "f_a").agrees
    assert 'class="fail"' in FC.closed_form_table(other, "N").data
