"""Figures for the reports (matplotlib).

The pieces they are drawn with (polytopes, balls, ellipsoids, map panels)
are :mod:`tendon.plotting`'s, the functions a notebook user calls too
(``P.plot()``, ``E.plot()``, ...); this module lays them out into the
reports' figures. Figures are embedded as inline SVG inside an HTML ``<figure>`` with its
caption, so the HTML stays self-contained, the PDF gets vector graphics, and
caption and figure never part across a page break. Colours are the Okabe-Ito
set (colour-blind safe) and every curve also differs by line style, so the
figures read in greyscale print too.
"""

from __future__ import annotations

import io
import itertools
import re
import textwrap
from dataclasses import dataclass
from typing import Callable, Sequence

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML

from ..ellipsoid import Ellipsoid
from ..kinematics import rotation_only_joints
from ..plotting import (COLORS, STYLES, axes3d, circle_2d, ellipse_points, ellipsoid_3d, equal_3d,
                        facet_array, facet_edges, facet_polygons, label_positions,
                        label_velocity_plane, map_panel, plot_ellipsoid, plot_polytope, polygon_2d,
                        polytope_3d, projected, readable_labels, silhouette, sphere_3d,
                        velocity_labels)
from ..polytope import Polytope
from . import views


def setup() -> None:
    """Matplotlib settings shared by every report figure."""
    plt.rcParams.update({
        "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
        "xtick.labelsize": 8, "ytick.labelsize": 8, "figure.dpi": 100,
        "svg.fonttype": "path", "axes.grid": True, "grid.alpha": 0.3,
        "axes.prop_cycle": matplotlib.cycler(color=COLORS),
    })


def balanced_wrap(text: str, width_in: float, pt: float = 8.0) -> str:
    """``text`` on as few lines as fit ``width_in`` inches at ``pt`` points,
    the lines of about equal length: matplotlib's own wrap fills each line to
    the edge and can leave one word alone on the last."""
    per_line = max(10, int(width_in * 72 / (0.6 * pt)))  # DejaVu Sans: about 0.6 em a character
    lines = 1
    while True:
        for width in range(-(-len(text) // lines), per_line + 1):
            wrapped = textwrap.wrap(text, width, break_long_words=False)
            if len(wrapped) <= lines:
                return "\n".join(wrapped)
        lines += 1


_figure_counter = itertools.count(1)


def _figure(fig: plt.Figure, caption: str, label: str | None) -> tuple[str, str]:
    """(the figure as inline SVG in a ``<figure>`` with its caption, the
    interactive views it carries (:mod:`.views`)); closes it. The views' ids
    come from the figure's number in the report and its label, so they are
    the same on every render."""
    n = next(_figure_counter)
    with plt.rc_context({"svg.hashsalt": f"fig{n}"}):  # unique ids across inline SVGs
        buf = io.StringIO()
        fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    slug = re.sub(r"[^a-z0-9]+", "-", (label or "").lower()).strip("-")
    interactive = views.render_attached(fig, f"tendon-3d-{n}" + (f"-{slug}" if slug else ""))
    plt.close(fig)
    svg = buf.getvalue()
    svg = svg[svg.index("<svg"):]
    head = f"<b>{label}.</b> " if label else ""
    return (f'<figure class="tendon-figure">{svg}<figcaption>{head}{caption}</figcaption></figure>',
            interactive)


def show(fig: plt.Figure, caption: str, label: str | None = None) -> HTML:
    """The figure as inline SVG in a ``<figure>`` with its caption; closes it.
    ``label`` (e.g. "Figure R3") starts the caption in bold. A 3-D figure's
    interactive views (when plotly is installed) follow it."""
    figure, interactive = _figure(fig, caption, label)
    return HTML(figure + interactive)


def show_row(items: Sequence[tuple[plt.Figure, str, str | None]]) -> HTML:
    """Several (figure, caption, label) side by side, each with its caption
    (:func:`show`), kept together on one printed page: two small figures
    that would otherwise take a page each."""
    parts = [_figure(fig, caption, label) for fig, caption, label in items]
    # The views go below the row: beside each other they would be too narrow to turn.
    return HTML('<div class="figure-row">' + "".join(f for f, _ in parts) + "</div>"
                + "".join(v for _, v in parts))


def ellipse_figure(items: Sequence[tuple[str, Ellipsoid]], unit: str) -> plt.Figure:
    """Velocity ellipses (eq. 8) of several structures on one set of axes."""
    # The height follows the ellipses' aspect: on equal axes a flat ellipse
    # would leave the rest of a square figure empty.
    pts = np.vstack([ellipse_points(E) for _, E in items])
    aspect = float(np.clip(np.ptp(pts[:, 1]) / max(np.ptp(pts[:, 0]), 1e-300), 0.3, 1.2))
    # At most 3.3 in high: a 4 in circle would not fit below a table and would leave
    # a third of the page empty.
    fig, ax = plt.subplots(figsize=(3.7, min(3.3, 0.7 + 2.2 * aspect + 0.2 * len(items))),
                           layout="constrained")
    # Equal scales by widening the data limits (plot_ellipsoid), not by shrinking
    # the axes: a shrunk box would leave a gap between the ellipse and the legend.
    for i, (name, E) in enumerate(items):
        plot_ellipsoid(E, ax, color=COLORS[i], ls=STYLES[i % 4], unit=unit,
                       label=f"{name}: semi-axes {E.radii[0]:.3f}, {E.radii[-1]:.3f}")
    # Below the axes in figure space: a flat ellipse makes the axes short, and a legend
    # placed in axes fractions would then sit on the x label.
    fig.legend(loc="outside lower center", ncol=1, frameon=False)
    return fig


# ---------------------------------------------------------------- v_a map

@dataclass
class VaMap:
    """v_a sampled over configuration grids. For 2 joints one full grid; for
    3+ joints one slice per adjacent pair of the joints v_a depends on,
    through the working configuration (the other joints held there)."""

    pairs: list[tuple[int, int]]  #: joint indices (0-based) of each slice
    grids: list[tuple[np.ndarray, np.ndarray]]  #: joint values [rad] along each axis
    values: list[np.ndarray]  #: v_a, shape (len(g0), len(g1)) per slice
    q_work: np.ndarray
    best_q: np.ndarray  #: best sampled configuration [rad]
    best_va: float
    work_va: float
    ranges: tuple[np.ndarray, np.ndarray]  #: lower/upper joint value sampled [rad]
    from_limits: bool  #: ranges are the design's joint limits
    still: tuple[int, ...] = ()  #: joints v_a does not depend on (:func:`tendon.rotation_only_joints`)

    @property
    def evaluations(self) -> int:
        """Configurations sampled, over all slices."""
        return sum(Z.size for Z in self.values)


def va_map(design: object, points: int = 41, span_deg: float = 60.0,
           evaluate: Callable[[np.ndarray], float] | None = None, threads: int = 1,
           pairs: Sequence[tuple[int, int]] | None = None) -> VaMap:
    """Sample v_a over the joint ranges of ``design`` (its joint limits, or
    the working configuration +- ``span_deg`` when it has none).

    Each grid (or slice) is one call of the batch API :func:`tendon.dexterity_map`
    (equal to per-configuration :func:`tendon.dexterous_velocity` calls);
    ``evaluate(q) -> v_a`` replaces it by a plain loop. ``pairs`` chooses the
    slices (default :func:`default_pairs`: the full grid for 2 joints, else
    each adjacent pair of the joints v_a depends on).
    """
    from ..maps import dexterity_map

    q0 = np.asarray(design.q, dtype=float)
    n = len(q0)
    lo, hi, from_limits = joint_ranges(design, span_deg)
    still = rotation_only_joints(design.kinematics)
    pairs = default_pairs(n, still) if pairs is None else [tuple(p) for p in pairs]
    grids, values = [], []
    best_va, best_q = -np.inf, q0.copy()
    for i, j in pairs:
        gi, gj = np.linspace(lo[i], hi[i], points), np.linspace(lo[j], hi[j], points)
        Q = np.broadcast_to(q0, (points, points, n)).copy()
        Q[:, :, i] = gi[:, None]
        Q[:, :, j] = gj[None, :]
        if evaluate is None:
            Z = dexterity_map(design.kinematics, design.A, design.s_max, Q, s_min=design.s_min,
                              threads=threads, measures=("v_a",)).v_a
        else:
            Z = np.array([[evaluate(q) for q in row] for row in Q])
        a, b = best_cell(Z, gi, gj, q0[i], q0[j], i in still, j in still)
        if Z[a, b] > best_va:
            best_va, best_q = Z[a, b], Q[a, b].copy()
        grids.append((gi, gj))
        values.append(Z)
    work = (dexterity_map(design.kinematics, design.A, design.s_max, q0[None, :],
                          s_min=design.s_min, measures=("v_a",)).v_a[0]
            if evaluate is None else evaluate(q0))
    return VaMap(pairs, grids, values, q0, best_q, float(best_va), float(work),
                 (lo, hi), from_limits, still)


def default_pairs(n: int, still: Sequence[int]) -> list[tuple[int, int]]:
    """The slices a map draws: each adjacent pair of the joints a measure
    depends on (``still``: :func:`tendon.rotation_only_joints`, held at the
    working configuration), or the full grid of a 2-joint finger."""
    moving = [j for j in range(n) if j not in still]
    if n == 2 or len(moving) < 2:
        return [(0, 1)]
    return [(moving[k], moving[k + 1]) for k in range(len(moving) - 1)]


def best_cell(Z: np.ndarray, gi: np.ndarray, gj: np.ndarray, qi: float, qj: float,
              i_still: bool, j_still: bool) -> tuple[int, int]:
    """The first maximum of Z (row-major); along an axis no measure depends
    on, the one at the working configuration's value, not an arbitrary one
    of the equal values rounding picks."""
    rows = [int(np.argmin(np.abs(gi - qi)))] if i_still else range(Z.shape[0])
    cols = [int(np.argmin(np.abs(gj - qj)))] if j_still else range(Z.shape[1])
    sub = Z[np.ix_(list(rows), list(cols))]
    a, b = np.unravel_index(np.argmax(sub), sub.shape)
    return list(rows)[a], list(cols)[b]


def joint_ranges(design: object, span_deg: float = 60.0) -> tuple[np.ndarray, np.ndarray, bool]:
    """(q_lo, q_hi, from_limits) [rad]: the design's joint limits, or the
    working configuration +- ``span_deg`` when it has none."""
    q0 = np.asarray(design.q, dtype=float)
    from_limits = design.q_min is not None
    lo = np.asarray(design.q_min, float) if from_limits else q0 - np.radians(span_deg)
    hi = np.asarray(design.q_max, float) if from_limits else q0 + np.radians(span_deg)
    return lo, hi, from_limits


@dataclass
class GridBest:
    """Best point of a full grid over all joints."""

    q: np.ndarray
    v_a: float
    points: int  #: per joint axis
    evaluations: int


def grid_search(design: object, lo: np.ndarray, hi: np.ndarray, points: int) -> GridBest:
    """The best v_a on a full grid over [lo, hi] (one batch call): ``points``
    per joint v_a depends on, the others (:func:`tendon.rotation_only_joints`)
    held at the working configuration."""
    from ..maps import dexterity_map

    still = rotation_only_joints(design.kinematics)
    axes = [np.array([design.q[j]], float) if j in still else np.linspace(a, b, points)
            for j, (a, b) in enumerate(zip(lo, hi))]
    Q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(lo))
    Z = dexterity_map(design.kinematics, design.A, design.s_max, Q, s_min=design.s_min,
                      measures=("v_a",)).v_a
    k = int(np.argmax(Z))
    return GridBest(Q[k].copy(), float(Z[k]), points, len(Q))


def optimum_projected(M: VaMap, optimum: object) -> bool:
    """Whether the optimum lies off some slice of M (a joint the slice holds at
    the working configuration has another value there): the map then shows
    its projection, which need not lie on a bright cell."""
    return any(abs(optimum.q[h] - M.q_work[h]) >= 1e-9 for i, j in M.pairs
               for h in range(len(M.q_work)) if h not in (i, j))


#: The optimiser's optimum on a map: an open diamond, drawn around the star
#: of the best sampled point when the two coincide.
OPTIMUM_MARKER = dict(marker="D", ms=13, mfc="none", mec="#CC79A7", mew=2.0)


def va_map_figure(M: VaMap, unit: str, optimum: object | None = None,
                  work_label: str = "working q", width: float = 3.3,
                  optimum_label: str | None = None, measure: str = "v_a") -> plt.Figure:
    """Heat map(s) of v_a with the best sampled point (star), the working
    configuration (circle) and, if given, the optimiser's optimum
    (:class:`tendon.BestConfiguration`, diamond; in a slice its projection
    when the held joints differ from the optimum's). ``measure`` names the
    mapped quantity on the colour bar (``"f_a"`` for :func:`.forces.fa_map`)."""
    k = len(M.pairs)
    # At most the printed page's width (7 in), so the 8 pt text is printed at 8 pt.
    # 2.45 in high at most: a taller map would not fit below the text of its section
    # and would leave a page half empty.
    fig, axes = plt.subplots(1, k, figsize=(min(width * k, 7.0), 2.45 if optimum is not None else 2.4),
                             squeeze=False, layout="constrained")
    vmax = max(float(np.max(Z)) for Z in M.values)
    if optimum is not None:
        vmax = max(vmax, float(optimum.v_a))
    im = None
    projected = optimum is not None and optimum_projected(M, optimum)
    for ax, (i, j), (gi, gj), Z in zip(axes[0], M.pairs, M.grids, M.values):
        im = map_panel(ax, gi, gj, Z, i, j, vmax)
        a, b = best_cell(Z, gi, gj, M.q_work[i], M.q_work[j], i in M.still, j in M.still)
        ax.plot(np.degrees(gi[a]), np.degrees(gj[b]), "*", ms=11, mfc="#E69F00", mec="k",
                mew=0.8, zorder=8, clip_on=False, label="best in slice (value above the panel)")
        ax.plot(np.degrees(M.q_work[i]), np.degrees(M.q_work[j]), "o", ms=6, mfc="w", mec="k",
                clip_on=False, zorder=6, label=f"{work_label}: {M.work_va:.3f}")
        if optimum is not None:
            # An open diamond around the star: the optimum often lies on the best
            # sampled cell, and a filled one would hide the star.
            ax.plot(np.degrees(optimum.q[i]), np.degrees(optimum.q[j]), **OPTIMUM_MARKER,
                    clip_on=False, zorder=7)
        # The only per-panel value goes above the panel, the markers into one legend
        # line below the figure: three legend lines under each panel would make the
        # figure too tall to fit below its section's text. The title clears a marker
        # on the top edge (ms 13: 6.5 pt).
        ax.set_title(f"best in slice: {Z[a, b]:.3f}", fontsize=8, pad=8)
    handles, labels = axes[0][0].get_legend_handles_labels()
    if optimum is not None:
        from matplotlib.lines import Line2D
        handles.append(Line2D([], [], ls="", **{**OPTIMUM_MARKER, "ms": 9}))
        name = optimum_label or ("optimum (projected)" if projected else "optimum")
        labels.append(f"{name}: {optimum.v_a:.3f}")
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), frameon=False,
               fontsize=8, handletextpad=0.3, columnspacing=1.2)
    cb = fig.colorbar(im, ax=axes[0].tolist(), shrink=0.9, pad=0.01)
    cb.set_label(f"${measure}$ [{unit}]")
    return fig


# ---------------------------------------------------------------- report figures

def ellipsoid_figure_3d(E: Ellipsoid, unit: str) -> plt.Figure:
    """The velocity ellipsoid (eq. 8) alone, on equal axes."""
    # 2.1 in high and no title (the caption names it): it follows section 3's text,
    # and a taller one would go to the next page and leave a quarter of the page
    # before it empty.
    fig = plt.figure(figsize=(2.8, 2.1))
    ax = axes3d(fig, 111, velocity_labels(unit), "")
    plot_ellipsoid(E, ax, alpha=0.5)
    r = E.radii.max()
    equal_3d(ax, np.vstack([-r * np.ones(3), r * np.ones(3)]))
    views.attach(fig, views.View("velocity ellipsoid (eq. 8)", views.velocity_axes(unit), (
        views.Part("ellipsoid", E, "velocity ellipsoid", COLORS[0], unit=unit),)))
    return fig


def ellipsoid_in_polytope_figure(E: Ellipsoid, Sv: Polytope, unit: str,
                                 vertex_labels: Sequence[str]) -> plt.Figure:
    """The velocity ellipsoid inside S_v, with S_v's inscribed ball."""
    fig = plt.figure(figsize=(5.6, 5.0))
    ax = axes3d(fig, 111, velocity_labels(unit), "velocity ellipsoid inside $S_v$")
    plot_ellipsoid(E, ax, alpha=0.55)
    sphere_3d(ax, Sv.v_a, alpha=0.12)
    polytope_3d(ax, Sv, COLORS[2], alpha=0.08, vertex_labels=vertex_labels)
    view = views.polytope_view(Sv, "velocity ellipsoid inside S_v", views.velocity_axes(unit), "p",
                               unit, COLORS[2], "v_a", vertex_labels)
    views.attach(fig, views.View(view.title, view.axes, (
        views.Part("ellipsoid", E, "velocity ellipsoid", COLORS[0], unit=unit), *view.parts)))
    return fig


def velocity_polytopes_figure_3d(Ss: Polytope | None, Sv: Polytope, unit: str,
                                 ss_labels: Sequence[str] | None, sv_labels: Sequence[str],
                                 figsize: tuple[float, float], va_format: str = ".4f",
                                 adjust: dict | None = None) -> plt.Figure:
    """S_s (left, when given: a 3-D S_s) and S_v (right) with S_v's inscribed
    ball of radius v_a. ``adjust``: keyword arguments of ``subplots_adjust``."""
    fig = plt.figure(figsize=figsize)
    if Ss is not None:
        a1 = axes3d(fig, 121, [f"$\\dot s_{i + 1}$ [{unit}]" for i in Ss.independent],
                    "tendon velocities $S_s$")
        plot_polytope(Ss, a1, vertex_labels=ss_labels, ball=False)
        views.attach(fig, _tendon_view(Ss, unit, ss_labels))
    a2 = axes3d(fig, 122 if Ss is not None else 111, velocity_labels(unit),
                f"fingertip velocities $S_v$\nball $v_a$ = {Sv.v_a:{va_format}} {unit}")
    plot_polytope(Sv, a2, vertex_labels=sv_labels)
    views.attach(fig, views.polytope_view(Sv, "fingertip velocities S_v", views.velocity_axes(unit),
                                          "p", unit, COLORS[2], "v_a", sv_labels))
    if adjust:
        fig.subplots_adjust(**adjust)
    return fig


def _tendon_view(Ss: Polytope, unit: str, labels: Sequence[str] | None) -> views.View:
    """The interactive view of a 3-D S_s: its vertices t1.. (or ``labels``)."""
    return views.polytope_view(Ss, "tendon velocities S_s", views.tendon_axes(Ss.independent, unit),
                               "t", unit, COLORS[0], None, labels)


def velocity_polygons_figure(Ss: Polytope, Sv: Polytope, unit: str) -> plt.Figure:
    """A planar design's S_s (left, vertices t1..) and S_v (right, p1..) with
    the circle of radius v_a."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.2, 3.6))
    plot_polytope(Ss, a1, ball=False)
    a1.set_xlabel(f"tendon velocity $\\dot s_{Ss.independent[0] + 1}$ [{unit}]")
    a1.set_ylabel(f"tendon velocity $\\dot s_{Ss.independent[1] + 1}$ [{unit}]")
    a1.set_title("tendon velocities $S_s$")
    plot_polytope(Sv, a2)
    label_velocity_plane(a2, unit)
    a2.set_title(f"fingertip velocities $S_v$\ncircle $v_a$ = {Sv.v_a:.4f} {unit}")
    fig.tight_layout()
    return fig


def velocity_polytopes_figure_planar(Ss: Polytope | None, Sv: Polytope, unit: str,
                                     ss_labels: Sequence[str] | None,
                                     sv_labels: Sequence[str]) -> plt.Figure:
    """A planar finger with n >= 3 joints: S_s in 3-D (left, when given: n = 3)
    and the polygon S_v (right) with the circle of radius v_a."""
    three = Ss is not None
    fig = plt.figure(figsize=(7.2, 3.9) if three else (4.8, 4.4))
    # S_v gets the wider cell: a planar S_v is usually long and flat, and on equal
    # axes in half the width it would be drawn much smaller than the 3-D S_s beside it.
    gs = fig.add_gridspec(1, 2, width_ratios=[1, 1.5], wspace=0.5) if three else None
    if three:
        a1 = axes3d(fig, (gs[0],), [f"$\\dot s_{i + 1}$ [{unit}]" for i in Ss.independent],
                    "tendon velocities $S_s$")
        plot_polytope(Ss, a1, vertex_labels=ss_labels, ball=False)
        views.attach(fig, _tendon_view(Ss, unit, ss_labels))
    a2 = fig.add_subplot(gs[1] if three else 111)
    plot_polytope(Sv, a2, vertex_labels=sv_labels)
    label_velocity_plane(a2, unit)
    # v_a in the title, as in the 3-D figure: a legend below a flat polygon's short
    # axes would sit on the x label.
    a2.set_title(f"fingertip velocities $S_v$\ncircle $v_a$ = {Sv.v_a:.4g} {unit}")
    fig.subplots_adjust(left=0.02 if three else 0.16, right=0.98, bottom=0.12, top=0.92)
    return fig


@dataclass(frozen=True)
class OptimumAgainstMap:
    """The optimiser's v_a against the best sampled point of a v_a map."""

    gain: float  #: optimum's v_a minus the map's best
    percent: float  #: gain in percent of the map's best
    verdict: str  #: "equal" (to 1e-9), "above" or "below"


def optimum_against_map(opt: object, M: VaMap) -> OptimumAgainstMap:
    gain = opt.v_a - M.best_va
    verdict = ("equal" if abs(gain) <= 1e-9 * max(1.0, abs(opt.v_a)) else
               "above" if gain > 0 else "below")
    return OptimumAgainstMap(gain, 100 * gain / M.best_va, verdict)


__all__ = ["setup", "balanced_wrap", "show", "show_row", "label_velocity_plane", "ellipse_points", "ellipse_figure",
           "facet_polygons", "facet_edges", "facet_array",
           "label_positions", "polygon_2d", "circle_2d", "axes3d", "polytope_3d", "equal_3d",
           "sphere_3d", "VaMap", "va_map", "va_map_figure", "optimum_projected", "default_pairs", "best_cell", "joint_ranges", "GridBest", "grid_search",
           "velocity_labels", "ellipsoid_3d", "ellipsoid_figure_3d", "ellipsoid_in_polytope_figure",
           "velocity_polytopes_figure_3d", "velocity_polygons_figure",
           "velocity_polytopes_figure_planar", "readable_labels", "projected", "silhouette",
           "OptimumAgainstMap", "optimum_against_map", "COLORS", "STYLES"]
