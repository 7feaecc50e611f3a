"""What a reader sees on the printed page: figures that fit below their
section's text instead of leaving the page before them half empty, panels
whose labels stay apart, and a compare overlay that says when one S_v is too
small to read beside another.

Page checks read the PDF (pdftotext, one page per form feed); the size of S_v
is recomputed with scipy alone (test_review_shapes.scipy_velocity_polytope)."""

from __future__ import annotations

import dataclasses
import re
import subprocess

import numpy as np
import pytest

import tendon
from tendon.reporting import compare as C
from tendon.reporting import design as load_design
from tendon.reporting import figures as F

from test_reports import tendon_cli
from test_review_shapes import PLANAR_3R, scipy_velocity_polytope


def pdf_pages(pdf) -> list[str]:
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    return text.split("\f")


def page_of(pages: list[str], pattern: str) -> int:
    hits = [i for i, p in enumerate(pages) if re.search(pattern, p)]
    assert hits, f"{pattern!r} is on no page"
    return hits[0]


@pytest.fixture(scope="module")
def printed_reviews(tmp_path_factory):
    out = tmp_path_factory.mktemp("printed")
    for name in ("finger4", "paper_example2"):
        tendon_cli("report", "review", name, "--out", str(out))
    return {name: pdf_pages(out / f"review-{name}.pdf") for name in ("finger4", "paper_example2")}


def test_finger4_ellipsoid_stays_on_the_page_of_section_3(printed_reviews):
    pages = printed_reviews["finger4"]
    assert page_of(pages, r"Figure 3\.") == page_of(pages, r"3\. Velocity ellipsoid and isotropy")


def test_finger4_force_vertex_table_follows_the_force_summary(printed_reviews):
    pages = printed_reviews["finger4"]
    assert page_of(pages, r"Table 8\. Vertices") == page_of(pages, r"Table 7\. Force capability")


def test_example2_force_figure_stays_on_the_page_of_section_6(printed_reviews):
    pages = printed_reviews["paper_example2"]
    assert page_of(pages, r"Figure 6\. Force polytope") == page_of(pages, r"6\. Force capability")


def _extents(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def test_planar_S_v_panel_is_wider_than_the_3d_S_s_and_their_labels_stay_apart(tmp_path):
    f = tmp_path / "planar3r.yaml"
    f.write_text(PLANAR_3R)
    d = load_design(f)
    J = tendon.planar_jacobian(d.kinematics[1], d.q)
    Ss = tendon.tendon_polytope(d.A, d.s_max, d.s_min, d.independent)
    Sv = tendon.velocity_polytope(d.A, J, d.s_max, d.s_min)
    fig = F.velocity_polytopes_figure_planar(Ss, Sv, "mm/s", None, [f"p{i + 1}" for i in range(len(Sv.vertices))])
    r = _extents(fig)
    a1, a2 = fig.axes
    assert a2.get_position().width > 1.3 * a1.get_position().width
    # S_s's z label and S_v's y label: side by side, never over each other
    assert a1.get_tightbbox(r).x1 <= a2.get_tightbbox(r).x0
    F.plt.close(fig)


def test_va_map_has_one_legend_line_below_the_x_labels():
    d = load_design("finger4")
    M = F.va_map(d, points=7)
    fig = F.va_map_figure(M, "mm/s")
    r = _extents(fig)
    assert len(fig.legends) == 1 and not any(ax.get_legend() for ax in fig.axes)
    legend = fig.legends[0]
    assert legend._ncols == len(legend.get_texts())  # one line
    top = legend.get_window_extent(r).y1
    panels = [ax for ax in fig.axes if ax.get_xlabel().startswith("joint angle")]
    assert len(panels) == len(M.pairs)
    for ax, Z in zip(panels, M.values):
        assert top <= ax.xaxis.label.get_window_extent(r).y0
        # the panel's best value is in its title
        assert ax.get_title().startswith(f"best in slice: {np.max(Z):.3f}")
    assert fig.get_size_inches()[1] <= 2.45
    F.plt.close(fig)


def test_compare_caption_says_when_an_S_v_is_too_small_to_read():
    k1 = load_design("paper_example1_k1")
    slow = dataclasses.replace(k1, s_max=k1.s_max / 10, s_min=None if k1.s_min is None else k1.s_min / 10)
    big, _ = scipy_velocity_polytope(k1.A, tendon.planar_jacobian(k1.kinematics[1], k1.q), k1.s_max, k1.s_min)
    small, _ = scipy_velocity_polytope(k1.A, tendon.planar_jacobian(k1.kinematics[1], k1.q),
                                       slow.s_max, slow.s_min)
    ratio = np.linalg.norm(big, axis=1).max() / np.linalg.norm(small, axis=1).max()
    assert ratio == pytest.approx(10)
    rows = [C.summary(k1, "fast"), C.summary(slow, "slow")]
    note = C.sv_scale_notes([k1, slow], rows)
    assert "S_v of slow" in note and f"{ratio:.0f}x smaller than that of fast" in note
    # of similar size (k1 and k2, scipy: within the factor SMALL_SV), no note
    k2 = load_design("paper_example1_k2")
    v2, _ = scipy_velocity_polytope(k2.A, tendon.planar_jacobian(k2.kinematics[1], k2.q), k2.s_max, k2.s_min)
    assert np.linalg.norm(v2, axis=1).max() > C.SMALL_SV * np.linalg.norm(big, axis=1).max()
    assert C.sv_scale_notes([k1, k2], [C.summary(k1), C.summary(k2)]) == ""
