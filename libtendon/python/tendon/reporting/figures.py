"""Figures for the reports (matplotlib).

Figures are embedded as inline SVG inside an HTML ``<figure>`` with its
caption, so the HTML stays self-contained, the PDF gets vector graphics, and
caption and figure never part across a page break. Colours are the Okabe-Ito
set (colour-blind safe) and every curve also differs by line style, so the
figures read in greyscale print too.
"""

from __future__ import annotations

import io
import itertools
from dataclasses import dataclass
from typing import Callable, Sequence

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from ..ellipsoid import Ellipsoid
from ..polytope import Polytope

COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
STYLES = ["-", "--", "-.", ":"]


def setup() -> None:
    """Matplotlib settings shared by every report figure."""
    plt.rcParams.update({
        "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
        "xtick.labelsize": 8, "ytick.labelsize": 8, "figure.dpi": 100,
        "svg.fonttype": "path", "axes.grid": True, "grid.alpha": 0.3,
        "axes.prop_cycle": matplotlib.cycler(color=COLORS),
    })


_figure_counter = itertools.count(1)


def show(fig: plt.Figure, caption: str, label: str | None = None) -> HTML:
    """The figure as inline SVG in a ``<figure>`` with its caption; closes it.
    ``label`` (e.g. "Figure R3") starts the caption in bold."""
    n = next(_figure_counter)
    with plt.rc_context({"svg.hashsalt": f"fig{n}"}):  # unique ids across inline SVGs
        buf = io.StringIO()
        fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    plt.close(fig)
    svg = buf.getvalue()
    svg = svg[svg.index("<svg"):]
    head = f"<b>{label}.</b> " if label else ""
    return HTML(f'<figure class="tendon-figure">{svg}<figcaption>{head}{caption}</figcaption></figure>')


def show_row(items: Sequence[tuple[plt.Figure, str, str | None]]) -> HTML:
    """Several (figure, caption, label) side by side, each with its caption
    (:func:`show`), kept together on one printed page: two small figures
    that would otherwise take a page each."""
    parts = [show(fig, caption, label).data for fig, caption, label in items]
    return HTML('<div class="figure-row">' + "".join(parts) + "</div>")


# ---------------------------------------------------------------- 2-D pieces

def label_velocity_plane(ax: plt.Axes, unit: str) -> None:
    """The axes of a planar plot of fingertip velocities: v_x and v_y [unit]."""
    ax.set_xlabel(f"fingertip velocity $v_x$ [{unit}]")
    ax.set_ylabel(f"fingertip velocity $v_y$ [{unit}]")


def ellipse_points(E: Ellipsoid, k: int = 361) -> np.ndarray:
    """Boundary of a 2-D ellipse, k x 2."""
    t = np.linspace(0, 2 * np.pi, k)
    return (E.axes @ np.diag(E.radii) @ np.vstack([np.cos(t), np.sin(t)])).T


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
    for i, (name, E) in enumerate(items):
        P = ellipse_points(E)
        ax.plot(P[:, 0], P[:, 1], color=COLORS[i], ls=STYLES[i % 4], lw=1.6,
                label=f"{name}: semi-axes {E.radii[0]:.3f}, {E.radii[-1]:.3f}")
        for r, a in zip(E.radii, E.axes.T) if E.condition > 1 + 1e-6 else ():
            ax.plot([-r * a[0], r * a[0]], [-r * a[1], r * a[1]], color=COLORS[i], lw=0.7,
                    ls=STYLES[i % 4], alpha=0.7)
    # Equal scales by widening the data limits, not by shrinking the axes: a
    # shrunk box would leave a gap between the ellipse and the legend.
    ax.set_aspect("equal", adjustable="datalim")
    label_velocity_plane(ax, unit)
    # Below the axes in figure space: a flat ellipse makes the axes short, and a legend
    # placed in axes fractions would then sit on the x label.
    fig.legend(loc="outside lower center", ncol=1, frameon=False)
    return fig


def facet_polygons(P: Polytope) -> list[np.ndarray]:
    """Each facet's vertices in cyclic order (3-D polytopes)."""
    polys = []
    for f, idx in enumerate(P.facet_vertices):
        pts = P.vertices[idx]
        c = pts.mean(axis=0)
        nrm = P.normals[f]
        u = pts[0] - c
        u = u - nrm * (nrm @ u)
        u /= np.linalg.norm(u)
        w = np.cross(nrm, u)
        ang = np.arctan2((pts - c) @ w, (pts - c) @ u)
        polys.append(pts[np.argsort(ang)])
    return polys


def facet_edges(polys: Sequence[np.ndarray]) -> list[np.ndarray]:
    """The edges (2 x 3 each) of facets given as cyclic vertex lists
    (:func:`facet_polygons`), each edge once per facet it bounds."""
    return [np.vstack([p[i], p[(i + 1) % len(p)]]) for p in polys for i in range(len(p))]


def facet_array(polys: Sequence[np.ndarray]) -> np.ndarray:
    """The facets as one masked (k, most vertices, 3) array for a
    Poly3DCollection, each facet padded by repeating its last vertex, the
    padding masked. Given the ragged list, matplotlib 3.11 pads it with
    np.empty and reads the padding when add_collection3d scales the axes
    (matplotlib issue 32272): the limits came out at random, at worst
    infinite, which fails the figure."""
    if not polys:
        return np.ma.masked_all((0, 0, 3))
    width = max(len(p) for p in polys)
    data = np.array([np.vstack([p, np.repeat(p[-1:], width - len(p), axis=0)]) for p in polys])
    padding = np.arange(width)[None, :] >= np.array([len(p) for p in polys])[:, None]
    return np.ma.MaskedArray(data, mask=np.repeat(padding[:, :, None], 3, axis=2))


def readable_labels(points: np.ndarray, min_gap: float, marks: np.ndarray | None = None,
                    order: Sequence[int] | None = None) -> list[int]:
    """Indices of the label positions ``points`` (k x 2, in one plane) that
    can be printed without overlapping: greedily, in ``order`` (default as
    given), a label is kept when it is at least ``min_gap`` from every label
    already kept and at least ``min_gap / 2`` from every mark (k x 2, e.g. the
    vertices' dots) but its own. Returned in increasing order. The tables
    list every vertex, so a crowded figure labels only some."""
    pts = np.asarray(points, dtype=float).reshape(len(points), -1)
    kept: list[int] = []
    for i in (range(len(pts)) if order is None else order):
        if any(np.linalg.norm(pts[i] - pts[k]) < min_gap for k in kept):
            continue
        if marks is not None and any(np.linalg.norm(pts[i] - m) < min_gap / 2
                                     for j, m in enumerate(marks) if j != i):
            continue
        kept.append(int(i))
    return sorted(kept)


def label_positions(V: np.ndarray, offset: float) -> tuple[np.ndarray, float]:
    """(where each vertex's label goes, the polytope's span): ``offset`` x the
    span (its largest extent) outward from the vertices' centroid, so the
    labels sit outside the polytope, clear of its edges."""
    span = np.ptp(V, axis=0).max() or 1.0
    d = V - V.mean(axis=0)
    d = d / np.maximum(np.linalg.norm(d, axis=1), 1e-300)[:, None]
    return V + offset * span * d, span


def polygon_2d(ax: plt.Axes, P: Polytope, color: str, label: str | None = None,
               vertex_labels: Sequence[str] | None = None, fill: bool = True,
               ls: str = "-") -> list[int]:
    """A 2-D polytope: polygon (filled unless ``fill`` is False), vertices
    marked and, where they stay readable, labelled. Returns the indices of
    the vertices labelled."""
    V = P.vertices
    c = V.mean(axis=0)
    order = np.argsort(np.arctan2(V[:, 1] - c[1], V[:, 0] - c[0]))
    ring = V[np.r_[order, order[0]]]
    if fill:
        ax.fill(ring[:, 0], ring[:, 1], color=color, alpha=0.18, label=label)
    ax.plot(ring[:, 0], ring[:, 1], color=color, lw=1.3, ls=ls, label=None if fill else label)
    ax.plot(V[:, 0], V[:, 1], "o", color=color, ms=4)
    kept: list[int] = []
    if vertex_labels:
        at, span = label_positions(V, 0.07)
        # 7 pt labels of 2-3 characters in a panel about 3 in wide: 8 % of the span apart.
        kept = readable_labels(at / span, 0.08)
        for i in kept:
            ax.annotate(vertex_labels[i], at[i], ha="center", va="center", fontsize=7)
    ax.margins(0.14)
    ax.set_aspect("equal")
    return kept


def circle_2d(ax: plt.Axes, r: float, label: str, color: str = "k", ls: str = "--") -> None:
    t = np.linspace(0, 2 * np.pi, 361)
    ax.plot(r * np.cos(t), r * np.sin(t), color=color, ls=ls, lw=1.0, label=label)


# ---------------------------------------------------------------- 3-D pieces

def axes3d(fig: plt.Figure, pos: int | tuple, labels: Sequence[str], title: str,
           view: tuple[float, float] = (22, -58)) -> plt.Axes:
    ax = fig.add_subplot(*pos, projection="3d") if isinstance(pos, tuple) else \
        fig.add_subplot(pos, projection="3d")
    ax.set_xlabel(labels[0], labelpad=2)
    ax.set_ylabel(labels[1], labelpad=2)
    ax.set_zlabel(labels[2], labelpad=2)
    ax.set_title(title, pad=0)
    ax.view_init(*view)
    ax.tick_params(pad=0)
    # The x axis ends where the y axis starts, at the front corner: the last x
    # and the first y tick label would print over each other.
    ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4, prune="upper"))
    ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4, prune="lower"))
    ax.zaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    return ax


def polytope_3d(ax: plt.Axes, P: Polytope, color: str, alpha: float = 0.22,
                vertex_labels: Sequence[str] | None = None, marker: str = "o") -> list[int]:
    """Facets shaded, edges drawn, vertices marked and, where they stay
    readable in this view, labelled. Returns the indices labelled."""
    polys = facet_polygons(P)
    ax.add_collection3d(Poly3DCollection(facet_array(polys), facecolor=color, alpha=alpha,
                                         edgecolor="none"))
    ax.add_collection3d(Line3DCollection(facet_edges(polys), colors=color, linewidths=0.9))
    V = P.vertices
    ax.scatter(V[:, 0], V[:, 1], V[:, 2], color="k", s=9, marker=marker, depthshade=False)
    # Room inside the axes box for the labels, which would otherwise sit on the tick labels.
    equal_3d(ax, V, pad=0.25 if vertex_labels else 0.08)
    kept: list[int] = []
    if vertex_labels:
        at, _ = label_positions(V, 0.09)
        seen, dots = projected(ax, at), projected(ax, V)
        # Only the silhouette's vertices: inside it labels land on edges and
        # other vertices. 7 pt labels of 2-3 characters need about 14 pt.
        kept = readable_labels(seen, 14.0, marks=dots, order=silhouette(dots))
        for i in kept:
            ax.text(*at[i], vertex_labels[i], fontsize=7, ha="center", va="center")
    return kept


def projected(ax: plt.Axes, pts: np.ndarray) -> np.ndarray:
    """Points of a 3-D axes where they print on the page, k x 2 [pt]."""
    from mpl_toolkits.mplot3d import proj3d

    ax.apply_aspect()
    x, y, _ = proj3d.proj_transform(pts[:, 0], pts[:, 1], pts[:, 2], ax.get_proj())
    return ax.transData.transform(np.column_stack([x, y])) * 72.0 / ax.get_figure().dpi


def silhouette(pts: np.ndarray) -> list[int]:
    """Indices of the corners of the convex hull of 2-D points (monotone chain)."""
    order = sorted(range(len(pts)), key=lambda i: (pts[i][0], pts[i][1]))

    def turn(o: int, a: int, b: int) -> float:
        (ax_, ay), (bx, by) = pts[a] - pts[o], pts[b] - pts[o]
        return float(ax_ * by - ay * bx)

    def half(idx: Sequence[int]) -> list[int]:
        out: list[int] = []
        for i in idx:
            while len(out) >= 2 and turn(out[-2], out[-1], i) <= 0:
                out.pop()
            out.append(i)
        return out[:-1]

    return half(order) + half(order[::-1])


def equal_3d(ax: plt.Axes, pts: np.ndarray, pad: float = 0.08) -> None:
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2 * (1 + pad)
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))


def sphere_3d(ax: plt.Axes, radius: float, color: str = "#D55E00", alpha: float = 0.35,
              shape: np.ndarray | None = None) -> None:
    """A ball of the given radius, or the ellipsoid x = shape @ unit sphere."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 37), np.linspace(0, np.pi, 19))
    X = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])
    M = radius * np.eye(3) if shape is None else shape
    X = np.einsum("ij,jkl->ikl", M, X)
    ax.plot_surface(X[0], X[1], X[2], color=color, alpha=alpha, linewidth=0, shade=True)
    ax.plot_wireframe(X[0], X[1], X[2], color=color, linewidth=0.25, alpha=0.6,
                      rstride=3, cstride=3)


# ---------------------------------------------------------------- v_a map

@dataclass
class VaMap:
    """v_a sampled over configuration grids. For 2 joints one full grid; for
    3+ joints one slice per adjacent joint pair through the working
    configuration (the other joints held there)."""

    pairs: list[tuple[int, int]]  #: joint indices (0-based) of each slice
    grids: list[tuple[np.ndarray, np.ndarray]]  #: joint values [rad] along each axis
    values: list[np.ndarray]  #: v_a, shape (len(g0), len(g1)) per slice
    q_work: np.ndarray
    best_q: np.ndarray  #: best sampled configuration [rad]
    best_va: float
    work_va: float
    ranges: tuple[np.ndarray, np.ndarray]  #: lower/upper joint value sampled [rad]
    from_limits: bool  #: ranges are the design's joint limits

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
    slices (default: the full grid for 2 joints, else each adjacent pair).
    """
    from ..maps import dexterity_map

    q0 = np.asarray(design.q, dtype=float)
    n = len(q0)
    lo, hi, from_limits = joint_ranges(design, span_deg)
    if pairs is None:
        pairs = [(0, 1)] if n == 2 else [(i, i + 1) for i in range(n - 1)]
    pairs = [tuple(p) for p in pairs]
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
        a, b = np.unravel_index(np.argmax(Z), Z.shape)  # first maximum, row-major
        if Z[a, b] > best_va:
            best_va, best_q = Z[a, b], Q[a, b].copy()
        grids.append((gi, gj))
        values.append(Z)
    work = (dexterity_map(design.kinematics, design.A, design.s_max, q0[None, :],
                          s_min=design.s_min, measures=("v_a",)).v_a[0]
            if evaluate is None else evaluate(q0))
    return VaMap(pairs, grids, values, q0, best_q, float(best_va), float(work),
                 (lo, hi), from_limits)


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
    """The best v_a on a full ``points``^n grid over [lo, hi] (one batch call)."""
    from ..maps import dexterity_map

    axes = [np.linspace(a, b, points) for a, b in zip(lo, hi)]
    Q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(lo))
    Z = dexterity_map(design.kinematics, design.A, design.s_max, Q, s_min=design.s_min,
                      measures=("v_a",)).v_a
    k = int(np.argmax(Z))
    return GridBest(Q[k].copy(), float(Z[k]), points, len(Q))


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
    im, projected = None, False
    for ax, (i, j), (gi, gj), Z in zip(axes[0], M.pairs, M.grids, M.values):
        # Rasterised: vector cells leave white seams between them in PDF viewers.
        im = ax.pcolormesh(np.degrees(gi), np.degrees(gj), Z.T, shading="nearest",
                           cmap="viridis", vmin=0, vmax=vmax, rasterized=True)
        ax.contour(np.degrees(gi), np.degrees(gj), Z.T, levels=6, colors="w", linewidths=0.4,
                   alpha=0.7)
        a, b = np.unravel_index(np.argmax(Z), Z.shape)
        ax.plot(np.degrees(gi[a]), np.degrees(gj[b]), "*", ms=11, mfc="#E69F00", mec="k",
                mew=0.8, zorder=7, clip_on=False, label="best in slice (value above the panel)")
        ax.plot(np.degrees(M.q_work[i]), np.degrees(M.q_work[j]), "o", ms=6, mfc="w", mec="k",
                label=f"{work_label}: {M.work_va:.3f}")
        if optimum is not None:
            held = [h for h in range(len(M.q_work)) if h not in (i, j)]
            projected |= not all(abs(optimum.q[h] - M.q_work[h]) < 1e-9 for h in held)
            ax.plot(np.degrees(optimum.q[i]), np.degrees(optimum.q[j]), "D", ms=11, mfc="#CC79A7",
                    mec="k", mew=0.8, clip_on=False, zorder=6)
        # The only per-panel value goes above the panel, the markers into one legend
        # line below the figure: three legend lines under each panel would make the
        # figure too tall to fit below its section's text.
        ax.set_title(f"best in slice: {Z[a, b]:.3f}", fontsize=8)
        ax.set_xlabel(f"joint angle $q_{i + 1}$ [deg]")
        ax.set_ylabel(f"joint angle $q_{j + 1}$ [deg]")
        ax.grid(False)
    handles, labels = axes[0][0].get_legend_handles_labels()
    if optimum is not None:
        from matplotlib.lines import Line2D
        handles.append(Line2D([], [], ls="", marker="D", ms=9, mfc="#CC79A7", mec="k", mew=0.8))
        name = optimum_label or ("optimum (projected)" if projected else "optimum")
        labels.append(f"{name}: {optimum.v_a:.3f}")
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), frameon=False,
               fontsize=8, handletextpad=0.3, columnspacing=1.2)
    cb = fig.colorbar(im, ax=axes[0].tolist(), shrink=0.9, pad=0.01)
    cb.set_label(f"${measure}$ [{unit}]")
    return fig


# ---------------------------------------------------------------- report figures

def velocity_labels(unit: str) -> list[str]:
    """Axis labels of fingertip velocity space."""
    return [f"$v_x$ [{unit}]", f"$v_y$ [{unit}]", f"$v_z$ [{unit}]"]


def ellipsoid_3d(ax: plt.Axes, E: Ellipsoid, alpha: float) -> None:
    """A 3-D velocity ellipsoid: the unit sphere mapped by its axes and radii."""
    sphere_3d(ax, 0, color=COLORS[0], alpha=alpha, shape=E.axes @ np.diag(E.radii))


def ellipsoid_figure_3d(E: Ellipsoid, unit: str) -> plt.Figure:
    """The velocity ellipsoid (eq. 8) alone, on equal axes."""
    # 2.1 in high and no title (the caption names it): it follows section 3's text,
    # and a taller one would go to the next page and leave a quarter of the page
    # before it empty.
    fig = plt.figure(figsize=(2.8, 2.1))
    ax = axes3d(fig, 111, velocity_labels(unit), "")
    ellipsoid_3d(ax, E, 0.5)
    r = E.radii.max()
    equal_3d(ax, np.vstack([-r * np.ones(3), r * np.ones(3)]))
    return fig


def ellipsoid_in_polytope_figure(E: Ellipsoid, Sv: Polytope, unit: str,
                                 vertex_labels: Sequence[str]) -> plt.Figure:
    """The velocity ellipsoid inside S_v, with S_v's inscribed ball."""
    fig = plt.figure(figsize=(5.6, 5.0))
    ax = axes3d(fig, 111, velocity_labels(unit), "velocity ellipsoid inside $S_v$")
    ellipsoid_3d(ax, E, 0.55)
    sphere_3d(ax, Sv.v_a, alpha=0.12)
    polytope_3d(ax, Sv, COLORS[2], alpha=0.08, vertex_labels=vertex_labels)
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
        polytope_3d(a1, Ss, COLORS[0], vertex_labels=ss_labels)
    a2 = axes3d(fig, 122 if Ss is not None else 111, velocity_labels(unit),
                f"fingertip velocities $S_v$, ball $v_a$ = {Sv.v_a:{va_format}}")
    sphere_3d(a2, Sv.v_a)
    polytope_3d(a2, Sv, COLORS[2], alpha=0.12, vertex_labels=sv_labels)
    if adjust:
        fig.subplots_adjust(**adjust)
    return fig


def velocity_polygons_figure(Ss: Polytope, Sv: Polytope, unit: str) -> plt.Figure:
    """A planar design's S_s (left, vertices t1..) and S_v (right, p1..) with
    the circle of radius v_a."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.2, 3.6))
    polygon_2d(a1, Ss, COLORS[0], vertex_labels=[f"t{i + 1}" for i in range(len(Ss.vertices))])
    a1.set_xlabel(f"tendon velocity $\\dot s_{Ss.independent[0] + 1}$ [{unit}]")
    a1.set_ylabel(f"tendon velocity $\\dot s_{Ss.independent[1] + 1}$ [{unit}]")
    a1.set_title("tendon velocities $S_s$")
    polygon_2d(a2, Sv, COLORS[2], vertex_labels=[f"p{i + 1}" for i in range(len(Sv.vertices))])
    circle_2d(a2, Sv.v_a, None, color=COLORS[1])
    label_velocity_plane(a2, unit)
    a2.set_title(f"fingertip velocities $S_v$, circle $v_a$ = {Sv.v_a:.4f}")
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
        polytope_3d(a1, Ss, COLORS[0], vertex_labels=ss_labels)
    a2 = fig.add_subplot(gs[1] if three else 111)
    polygon_2d(a2, Sv, COLORS[2], vertex_labels=sv_labels)
    circle_2d(a2, Sv.v_a, None, color=COLORS[1])
    label_velocity_plane(a2, unit)
    # v_a in the title, as in the 3-D figure: a legend below a flat polygon's short
    # axes would sit on the x label.
    a2.set_title(f"fingertip velocities $S_v$, circle $v_a$ = {Sv.v_a:.4g}")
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


__all__ = ["setup", "show", "show_row", "label_velocity_plane", "ellipse_points", "ellipse_figure",
           "facet_polygons", "facet_edges", "facet_array",
           "label_positions", "polygon_2d", "circle_2d", "axes3d", "polytope_3d", "equal_3d",
           "sphere_3d", "VaMap", "va_map", "va_map_figure", "joint_ranges", "GridBest", "grid_search",
           "velocity_labels", "ellipsoid_3d", "ellipsoid_figure_3d", "ellipsoid_in_polytope_figure",
           "velocity_polytopes_figure_3d", "velocity_polygons_figure",
           "velocity_polytopes_figure_planar", "readable_labels", "projected", "silhouette",
           "OptimumAgainstMap", "optimum_against_map", "COLORS", "STYLES"]
