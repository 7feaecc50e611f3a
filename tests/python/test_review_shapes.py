"""Reports for every finger shape: the review of a planar 3R finger (d = 2 < n = 3)
and of the 4-joint DH finger (d = 3 < n = 4) draw S_v and word c for the
criterion that applies; the figure pieces behind them (readable vertex labels,
the planar S_v figure) checked on their own.

S_v is recomputed independently here: the vertices of P = {q̇ : s_min <= A q̇ <=
s_max} by scipy's half-space intersection, mapped by J, and their convex hull
(qhull) gives v_a as the smallest facet distance."""

from __future__ import annotations

import re
import warnings

import numpy as np
import pytest
from scipy.spatial import ConvexHull, HalfspaceIntersection

import tendon
from tendon.reporting import design as load_design
from tendon.reporting import figures as F
from tendon.reporting import tables as T

from test_reports import tendon_cli

PLANAR_3R = """name: "Planar 3R finger, 4 tendons"
units: {length: mm, time: s}
kinematics: {model: planar, lengths: [40, 30, 20]}
configuration: {unit: deg, q: [30, 45, 30]}
structure_matrix:
  - [6, 0, 0]
  - [-5, 4, 0]
  - [-5, -4, 3]
  - [-5, -4, -3]
limits: {s_max: [40, 40, 40, 40]}
joint_limits: {unit: deg, lower: [0, 0, 0], upper: [90, 100, 80]}
"""


def scipy_velocity_polytope(A, J, s_max, s_min=None):
    """(vertices of S_v, v_a) from scipy alone: P's vertices by half-space
    intersection (P contains the origin in its interior), S_v = hull of J P."""
    A = np.asarray(A, float)
    s_max = np.asarray(s_max, float)
    s_min = -s_max if s_min is None else np.asarray(s_min, float)
    halfspaces = np.vstack([np.hstack([A, -s_max[:, None]]), np.hstack([-A, s_min[:, None]])])
    P = HalfspaceIntersection(halfspaces, np.zeros(A.shape[1])).intersections
    hull = ConvexHull(P @ np.asarray(J, float).T)
    return hull.points[hull.vertices], float(np.min(-hull.equations[:, -1]))


def sphere_c(A, J):
    """c of the sphere criterion J(AᵀA)⁻¹Jᵀ = c²I, by numpy: c² = tr(S)/d."""
    A, J = np.asarray(A, float), np.asarray(J, float)
    S = J @ np.linalg.solve(A.T @ A, J.T)
    return float(np.sqrt(np.trace(S) / J.shape[0]))


@pytest.fixture(scope="module")
def planar_review(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("planar3r")
    f = tmp / "planar3r.yaml"
    f.write_text(PLANAR_3R)
    out = tmp / "out"
    tendon_cli("report", "review", str(f), "--out", str(out), "--no-pdf", "-p", "map_points=9")
    return load_design(f), (out / "review-planar3r.html").read_text()


def test_planar_3r_review_draws_S_v_with_the_v_a_circle(planar_review):
    d, html = planar_review
    J = tendon.jacobian(d.kinematics, d.q)
    V, va = scipy_velocity_polytope(d.A, J, d.s_max)
    caption = re.search(r"<b>Figure 4\.</b> (.*?)</figcaption>", html, re.S)
    assert caption, "the planar 3R review has no S_v figure"
    assert "fingertip velocity polygon S_v" in caption.group(1)
    assert "S_s (left" in caption.group(1)  # n = 3: S_s drawn in 3-D beside it
    assert f"circle of radius v_a = {va:.4g} mm/s" in caption.group(1)
    assert f"v<sub>a</sub> = {va:.6f} mm/s" in html
    assert len(re.findall(r"<tr><td>p\d+</td>", html)) == len(V)
    assert html.count('<figure class="tendon-figure">') == 5  # finger, routing, ellipse, S_s+S_v, map


def test_planar_3r_review_words_c_for_the_sphere_criterion(planar_review):
    d, html = planar_review
    J = tendon.jacobian(d.kinematics, d.q)
    flat = " ".join(html.split())
    assert "sphere criterion: d = 2 &lt; n = 3" in flat or "sphere criterion: d = 2 < n = 3" in flat
    assert "J(A^TA)^{-1}J^T = c^2 I" in flat
    assert "least-squares" not in flat
    assert re.search(r"c of the sphere criterion, .*? = " + f"{sphere_c(d.A, J):.6f}", flat)


def test_finger4_review_words_c_for_the_sphere_criterion(tmp_path):
    tendon_cli("report", "review", "finger4", "--out", str(tmp_path), "--no-pdf", "-p", "map_points=5")
    html = " ".join((tmp_path / "review-finger4.html").read_text().split())
    d = load_design("finger4")
    J = tendon.jacobian(d.kinematics, d.q)
    _, va = scipy_velocity_polytope(d.A, J, d.s_max, d.s_min)
    assert "d = 3 &lt; n = 4" in html or "d = 3 < n = 4" in html
    assert "least-squares" not in html
    assert f"c of the sphere criterion, " in html and f"= {sphere_c(d.A, J):.6f}" in html
    assert f"ball of radius v_a = {va:.4g} mm/s" in html
    assert "S_s is 4-dimensional and is given by its vertex table only" in html


def test_square_jacobian_c_is_the_least_squares_fit():
    """d = n: the wording names eq. 10's Frobenius fit, whose c the library
    reports (checked against numpy's <AᵀA, JᵀJ> / <AᵀA, AᵀA>)."""
    d = load_design("paper_example1_k2")
    J = tendon.jacobian(d.kinematics, d.q)
    W, G = d.A.T @ d.A, J.T @ J
    iso = tendon.isotropy(d.A, J)
    assert not iso.isotropic
    assert iso.c == pytest.approx(np.sqrt(np.sum(W * G) / np.sum(W * W)), rel=1e-12)
    assert T.isotropy_c_wording(False, 2, 2).startswith("least-squares c")
    assert T.isotropy_criterion(2, 2) == "c^2A^TA = J^TJ"
    assert T.isotropy_c_wording(True, 2, 2) == T.isotropy_c_wording(True, 2, 3) == "c"
    assert "sphere criterion" in T.isotropy_c_wording(False, 2, 3)


def test_readable_labels_keep_labels_apart_and_drop_only_crowded_ones():
    rng = np.random.default_rng(3)
    pts = rng.uniform(0, 1, (40, 2))
    kept = F.readable_labels(pts, 0.15)
    for a in kept:
        for b in kept:
            assert a == b or np.linalg.norm(pts[a] - pts[b]) >= 0.15
    for i in set(range(40)) - set(kept):  # each dropped label would touch a kept one
        assert min(np.linalg.norm(pts[i] - pts[k]) for k in kept) < 0.15
    grid = np.array([[i, j] for i in range(4) for j in range(4)], float)
    assert F.readable_labels(grid, 0.99) == list(range(16))


def test_planar_figure_labels_every_vertex_of_a_roomy_polygon():
    d = load_design("paper_example1_k2")  # planar 2R: a few well separated vertices
    J = tendon.jacobian(d.kinematics, d.q)
    Sv = tendon.velocity_polytope(d.A, J, d.s_max)
    fig, ax = F.plt.subplots()
    kept = F.polygon_2d(ax, Sv, F.COLORS[0], vertex_labels=[f"p{i + 1}" for i in range(len(Sv.vertices))])
    assert kept == list(range(len(Sv.vertices)))
    assert [t.get_text() for t in ax.texts] == [f"p{i + 1}" for i in kept]
    F.plt.close(fig)


def _overlapping_texts(fig):
    fig.canvas.draw()
    boxes = [t.get_window_extent() for ax in fig.axes for t in ax.texts]
    return [(a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:] if a.overlaps(b)]


@pytest.mark.parametrize("name", ["finger4", "paper_example2"])
def test_3d_vertex_labels_do_not_overlap_and_sit_on_the_outline(name):
    d = load_design(name)
    Sv = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    fig = F.plt.figure(figsize=(5.0, 4.6))
    ax = F.axes3d(fig, 111, F.velocity_labels("mm/s"), "S_v")
    kept = F.polytope_3d(ax, Sv, F.COLORS[2], vertex_labels=[f"p{i + 1}" for i in range(len(Sv.vertices))])
    assert kept and not _overlapping_texts(fig)
    # the outline as qhull sees the vertices' printed positions
    outline = set(ConvexHull(F.projected(ax, Sv.vertices)).vertices)
    assert set(kept) <= outline
    F.plt.close(fig)


class _UninitialisedNumpy:
    """numpy as mplot3d's art3d module sees it, except that np.empty fills
    its arrays with the largest double, as uninitialised memory may."""

    def __getattr__(self, name):
        return getattr(np, name)

    @staticmethod
    def empty(shape, *args, **kwargs):
        return np.full(shape, np.finfo(float).max)


def test_3d_polytope_does_not_read_uninitialised_padding(monkeypatch):
    """finger4's S_v has facets of 4 and 5 vertices. Given them as a ragged
    list, matplotlib pads them with np.empty and scales the axes with the
    padding too (matplotlib issue 32272): here that is the largest double, so
    the limits would overflow; polytope_3d passes them padded and masked."""
    from mpl_toolkits.mplot3d import art3d

    d = load_design("finger4")
    Sv = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    assert len({len(f) for f in Sv.facet_vertices}) > 1
    monkeypatch.setattr(art3d, "np", _UninitialisedNumpy())
    fig = F.plt.figure(figsize=(5.0, 4.6))
    ax = F.axes3d(fig, 111, F.velocity_labels("mm/s"), "S_v")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an overflow in the projection fails too
        F.polytope_3d(ax, Sv, F.COLORS[2])
        fig.canvas.draw()
    for k, (lo, hi) in enumerate((ax.get_xlim(), ax.get_ylim(), ax.get_zlim())):
        assert np.isfinite([lo, hi]).all()
        assert lo <= Sv.vertices[:, k].min() and Sv.vertices[:, k].max() <= hi
    F.plt.close(fig)


def test_facet_array_pads_each_facet_with_its_last_vertex():
    square, triangle = np.arange(12.0).reshape(4, 3), -np.arange(9.0).reshape(3, 3)
    a = F.facet_array([square, triangle])
    assert a.shape == (2, 4, 3) and np.isfinite(a.data).all()
    assert a.mask[:, :, 0].tolist() == [[False] * 4, [False, False, False, True]]
    np.testing.assert_array_equal(a.data[1, 3], triangle[-1])
    np.testing.assert_array_equal(a[0], square)
    np.testing.assert_array_equal(a[1, :3], triangle)


def test_planar_3r_figure_labels_do_not_overlap(planar_review):
    d, _ = planar_review
    J = tendon.jacobian(d.kinematics, d.q)
    Ss = tendon.tendon_polytope(d.A, d.s_max)
    Sv = tendon.velocity_polytope(d.A, J, d.s_max)
    fig = F.velocity_polytopes_figure_planar(Ss, Sv, "mm/s", [f"t{i + 1}" for i in range(len(Ss.vertices))],
                                             [f"p{i + 1}" for i in range(len(Sv.vertices))])
    assert not _overlapping_texts(fig)
    labels = {t.get_text() for ax in fig.axes for t in ax.texts}
    assert {f"p{i + 1}" for i in range(len(Sv.vertices))} <= labels  # a roomy polygon: every vertex
    F.plt.close(fig)


def test_planar_figure_without_S_s_when_it_has_more_than_three_dimensions(tmp_path):
    """A planar 4R finger (d = 2 < n = 4): S_s is 4-D, so the figure is S_v alone,
    its v_a (in the title) that of scipy's S_v."""
    f = tmp_path / "planar4r.yaml"
    f.write_text(PLANAR_3R.replace("lengths: [40, 30, 20]", "lengths: [40, 30, 20, 15]")
                 .replace("q: [30, 45, 30]", "q: [20, 30, 30, 20]")
                 .replace("""  - [6, 0, 0]
  - [-5, 4, 0]
  - [-5, -4, 3]
  - [-5, -4, -3]""", """  - [6, 0, 0, 0]
  - [-4, 7, 0, 0]
  - [-4, -5, 5, 0]
  - [-4, -5, -4, 4]
  - [-4, -5, -4, -4]""").replace("s_max: [40, 40, 40, 40]", "s_max: [40, 40, 40, 40, 40]")
                 .replace("lower: [0, 0, 0]", "lower: [0, 0, 0, 0]").replace("upper: [90, 100, 80]",
                                                                          "upper: [90, 90, 90, 80]"))
    d = load_design(f)
    J = tendon.jacobian(d.kinematics, d.q)
    assert J.shape == (2, 4)
    V, va = scipy_velocity_polytope(d.A, J, d.s_max)
    Sv = tendon.velocity_polytope(d.A, J, d.s_max)
    fig = F.velocity_polytopes_figure_planar(None, Sv, "mm/s", None, [f"p{i + 1}" for i in range(len(V))])
    assert len(fig.axes) == 1 and f"$v_a$ = {va:.4g}" in fig.axes[0].get_title()
    assert not _overlapping_texts(fig)
    F.plt.close(fig)


#: The cube S_s of an antagonistic 3R (2n = 6 tendons): its ticks run to both ends of each axis.
SIX_TENDONS_A = [[5, 0, 0], [-5, 0, 0], [4, 4, 0], [-4, -4, 0], [3, 3, 3], [-3, -3, -3]]


@pytest.mark.parametrize("name", ["cube", "finger4", "paper_example2"])
def test_3d_tick_labels_of_two_axes_never_meet_at_the_front_corner(name):
    """In axes3d's view the x axis ends where the y axis starts: no x tick in the
    last fifth of x and no y tick in the first fifth of y (mplot3d draws every
    tick of the locator, also those a little beyond the limits), and each axis
    keeps at least two ticks."""
    if name == "cube":
        P = tendon.tendon_polytope(SIX_TENDONS_A, [10] * 6)
    else:
        d = load_design(name)
        P = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    fig = F.plt.figure(figsize=(3.0, 3.0))
    ax = F.axes3d(fig, 111, ["x", "y", "z"], "P")
    F.polytope_3d(ax, P, F.COLORS[0])
    fig.canvas.draw()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    xt, yt = ax.xaxis.get_majorticklocs(), ax.yaxis.get_majorticklocs()
    assert len(xt) >= 2 and len(yt) >= 2
    assert max(xt) < x1 - 0.2 * (x1 - x0) and min(yt) > y0 + 0.2 * (y1 - y0)
    F.plt.close(fig)


def test_planar_S_v_title_gives_v_a_with_its_unit():
    Ss = tendon.tendon_polytope(SIX_TENDONS_A, [10] * 6)
    J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    Sv = tendon.velocity_polytope(SIX_TENDONS_A, J, [10] * 6)
    fig = F.velocity_polytopes_figure_planar(Ss, Sv, "mm/s", None, [f"p{i + 1}" for i in range(len(Sv.vertices))])
    assert fig.axes[1].get_title().endswith(f"$v_a$ = {Sv.v_a:.4g} mm/s")
    F.plt.close(fig)
