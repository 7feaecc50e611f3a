"""Drawing of libtendon's results on matplotlib axes: polytopes (a 2-D
polygon, or 3-D facets with vertex labels), the inscribed ball of v_a or f_a,
ellipsoids, dexterity maps, the finger at a configuration and its tendon
routing. The reports draw with these same functions, and the results'
``.plot`` methods call them.

``import tendon`` does not load this module (nor matplotlib): the ``.plot``
methods and ``tendon.plot_finger``/``tendon.plot_routing`` import it on first
use. It never chooses matplotlib's backend, so a notebook's inline backend and
``plt.show()`` keep working. Colours are the Okabe-Ito set (colour-blind
safe) and curves also differ by line style, so the figures read in greyscale.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import matplotlib
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from .design_file import Design, as_design
from .ellipsoid import Ellipsoid
from .kinematics import joint_positions
from .polytope import Polytope

COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
STYLES = ["-", "--", "-.", ":"]

# ---------------------------------------------------------------- 2-D pieces

def label_velocity_plane(ax: plt.Axes, unit: str) -> None:
    """The axes of a planar plot of fingertip velocities: v_x and v_y [unit]."""
    ax.set_xlabel(f"fingertip velocity $v_x$ [{unit}]")
    ax.set_ylabel(f"fingertip velocity $v_y$ [{unit}]")


def ellipse_points(E: Ellipsoid, k: int = 361) -> np.ndarray:
    """Boundary of a 2-D ellipse, k x 2."""
    t = np.linspace(0, 2 * np.pi, k)
    return (E.axes @ np.diag(E.radii) @ np.vstack([np.cos(t), np.sin(t)])).T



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
    clear_front_corner(ax)


def clear_front_corner(ax: plt.Axes) -> None:
    """Ticks of the current limits, without the last x and the first y tick
    when they sit at the axes' ends: in :func:`axes3d`'s view the x axis ends
    where the y axis starts, and the two labels would print over each other
    (a locator's pruning acts on its ticks beyond the limits, not on these)."""
    for axis, lim, drop in ((ax.xaxis, ax.get_xlim(), -1), (ax.yaxis, ax.get_ylim(), 0)):
        ticks = [t for t in matplotlib.ticker.MaxNLocator(4).tick_values(*lim) if lim[0] <= t <= lim[1]]
        if len(ticks) > 2 and abs(ticks[drop] - lim[drop]) < 0.2 * (lim[1] - lim[0]):
            ticks.pop(drop)
        axis.set_ticks(ticks)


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


def velocity_labels(unit: str) -> list[str]:
    """Axis labels of fingertip velocity space."""
    return [f"$v_x$ [{unit}]", f"$v_y$ [{unit}]", f"$v_z$ [{unit}]"]


def ellipsoid_3d(ax: plt.Axes, E: Ellipsoid, alpha: float) -> None:
    """A 3-D velocity ellipsoid: the unit sphere mapped by its axes and radii."""
    sphere_3d(ax, 0, color=COLORS[0], alpha=alpha, shape=E.axes @ np.diag(E.radii))


# ---------------------------------------------------------------- the finger and its routing

def joint_labels(pts: np.ndarray, close: float = 0.05) -> list[tuple[np.ndarray, str]]:
    """Label positions of the joints (all rows of ``pts`` but the tip):
    joints closer than ``close`` x the finger's extent share one label
    ("q1, q2") placed at the last of them, so a short offset link does not
    print labels over each other nor its text over the next joint's circle."""
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    out: list[tuple[np.ndarray, list[str]]] = []
    for j, p in enumerate(pts[:-1]):
        if out and np.linalg.norm(p - out[-1][0]) <= close * span:
            out[-1] = (p, out[-1][1] + [f"q{j + 1}"])
        else:
            out.append((p, [f"q{j + 1}"]))
    return [(p, ", ".join(names)) for p, names in out]


def _finger_2d(ax: plt.Axes, pts: np.ndarray) -> None:
    ax.plot(pts[:, 0], pts[:, 1], "-", color=COLORS[0], lw=3, solid_capstyle="round", zorder=2)
    ax.plot(pts[:-1, 0], pts[:-1, 1], "o", ms=9, mfc="white", mec="k", zorder=3)
    ax.plot(pts[-1, 0], pts[-1, 1], "o", ms=6, color=COLORS[1], zorder=3)
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    for p, text in joint_labels(pts):
        ax.annotate(text, tuple(p), xytext=(6, -12), textcoords="offset points", fontsize=8)
    ax.annotate("tip", tuple(pts[-1]), xytext=(6, 4), textcoords="offset points", fontsize=8)
    ax.axhline(0, color="0.6", lw=0.8, ls=":")
    ax.plot([-0.08 * span, 0.08 * span], [0, 0], color="k", lw=4)  # the palm / ground
    ax.margins(0.15)  # room inside the frame for the labels offset from the tip and joints
    ax.set_aspect("equal", adjustable="datalim")


def _finger_3d(ax: plt.Axes, pts: np.ndarray) -> None:
    ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "-", color=COLORS[0], lw=3)
    ax.scatter(pts[:-1, 0], pts[:-1, 1], pts[:-1, 2], s=40, facecolors="white", edgecolors="k",
               depthshade=False)
    ax.scatter(*pts[-1], s=30, color=COLORS[1], depthshade=False)
    for p, text in joint_labels(pts):
        ax.text(*p, f"  {text}", fontsize=7)
    ax.text(*pts[-1], " tip", fontsize=7)
    equal_3d(ax, np.vstack([pts, np.zeros((1, 3))]), pad=0.15)


def routing_paths(A: np.ndarray) -> list[list[tuple[int, float]]]:
    """Per tendon, the joints it acts on in order and the signed pulley
    radius there (A's nonzero entries of its row): [(joint, a_ij), ...]."""
    A = np.asarray(A, dtype=float)
    tol = 1e-12 * max(1.0, float(np.abs(A).max()) if A.size else 1.0)
    return [[(j, float(a)) for j, a in enumerate(row) if abs(a) > tol] for row in A]


def _tendon_path(x0: float, lane: float, stops: list[tuple[int, float]], rmax: float,
                 k: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """The polyline of one tendon: straight along its lane, half a turn over
    (a > 0) or under (a < 0) the pulley at each joint it acts on."""
    xs, ys = [x0], [lane]
    for j, a in stops:
        r = 0.32 * abs(a) / rmax
        t = np.linspace(np.pi, 0.0, k)
        side = 1.0 if a > 0 else -1.0
        xs += list(j + 1 + r * np.cos(t))
        ys += list(lane + side * r * np.sin(t))
    return np.array(xs), np.array(ys)


def plot_finger(design: Design | str | Path, q: Sequence[float] | None = None,
                ax: plt.Axes | None = None) -> plt.Axes:
    """The finger at a configuration, as the reports draw it (figures R2, R3):
    links, joints q1.. (open circles) and the tip (orange); a planar finger in
    2-D, finger3 and DH fingers in 3-D. The joints are the library's own
    forward kinematics (:func:`tendon.joint_positions`).

    Parameters
    ----------
    design : Design, str or pathlib.Path
        A design, a shipped design's name (``"finger4"``) or a design file.
    q : sequence of float, optional
        Joint angles [rad]; default the design's working configuration.
    ax : matplotlib Axes, optional
        Where to draw (a 3-D axes for a spatial finger); default a new figure's.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on, labelled in the design's length unit.

    Raises
    ------
    TendonError
        Not a design, an unknown name or missing file (the message lists the
        shipped designs), or q of the wrong length.
    """
    d = as_design(design)
    kin, unit = d.kinematics, d.length_unit
    pts = joint_positions(kin, d.q if q is None else q)
    if pts.shape[1] == 2:
        if ax is None:
            _, ax = plt.subplots(figsize=(3.6, 2.8))
        _finger_2d(ax, pts)
        ax.set(xlabel=f"x [{unit}]", ylabel=f"y [{unit}]")
    else:
        if ax is None:
            ax = plt.figure(figsize=(4.0, 3.3)).add_subplot(projection="3d")
        _finger_3d(ax, pts)
        ax.set(xlabel=f"x [{unit}]", ylabel=f"y [{unit}]", zlabel=f"z [{unit}]")
        ax.view_init(elev=22, azim=-60)
        # Seven ticks on a foreshortened axis print over each other.
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax.set_title(f"{kin[0]} finger, {len(pts) - 1} joints", fontsize=9)
    return ax


def routing_size(A: np.ndarray) -> tuple[float, float]:
    """The figure size [in] of a routing schematic of A: 0.85 in per joint
    column and per tendon lane."""
    m, n = np.shape(A)
    return min(7.2, 0.85 * (n + 1.0) + 0.5), 0.85 * (m + 0.6)


def plot_routing(design: Design | str | Path | np.ndarray, ax: plt.Axes | None = None,
                 names: Sequence[str] | None = None) -> plt.Axes:
    """Tendon routing schematic read from the structure matrix A (figure R1):
    joint j is the column q_j, tendon s_i runs from its actuator (left) along
    its own lane and passes over (a_ij > 0) or under (a_ij < 0) a pulley of
    radius proportional to |a_ij| (printed, [L]) at each joint it acts on,
    anchored (square) after the last one.

    Parameters
    ----------
    design : Design, str, pathlib.Path or numpy.ndarray
        A design, a shipped design's name, a design file, or A itself (m x n).
    ax : matplotlib Axes, optional
        Where to draw; default a new figure's, sized to A.
    names : sequence of str, optional
        Tendon names; default the design's (MuJoCo) or s1..sm.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on (its frame turned off).

    Raises
    ------
    TendonError
        Not a design, an unknown name or missing file (the message lists the
        shipped designs).
    """
    if isinstance(design, np.ndarray):
        A = np.asarray(design, dtype=float)
    else:
        d = as_design(design)
        A, names = d.A, names or d.tendons
    m, n = A.shape
    names = list(names or [f"s{i + 1}" for i in range(m)])
    rmax = float(np.abs(A).max()) or 1.0
    if ax is None:
        _, ax = plt.subplots(figsize=routing_size(A))
    for j in range(n):
        ax.axvline(j + 1, color="0.8", lw=0.8, zorder=0)
        ax.text(j + 1, 0.55, f"q{j + 1}", ha="center", va="bottom", fontsize=9)
    for i, stops in enumerate(routing_paths(A)):
        lane, color = -float(i), COLORS[i % len(COLORS)]
        for j, a in stops:
            r = 0.32 * abs(a) / rmax
            ax.add_patch(plt.Circle((j + 1, lane), 0.82 * r, facecolor="0.9", edgecolor="0.55",
                                    lw=0.6, zorder=1))
            ax.text(j + 1 + r + 0.05, lane + 0.2 * np.sign(a), f"{a:+.3g}", fontsize=7,
                    color="0.2", va="center", ha="left")
        xs, ys = _tendon_path(0.25, lane, stops, rmax)
        ax.plot(xs, ys, color=color, ls=STYLES[i % len(STYLES)], lw=1.8, zorder=2)
        if stops:
            ax.plot(xs[-1], ys[-1], "s", color=color, ms=4.5, zorder=3)
        ax.text(0.18, lane, names[i], ha="right", va="center", fontsize=9, color=color)
    ax.set_xlim(-0.3, n + 0.7)
    ax.set_ylim(-m + 0.4, 1.0)
    ax.set_aspect("equal")
    ax.axis("off")
    return ax


# ---------------------------------------------------------------- results

def _vertex_prefix(P: Any) -> str:
    """t1.. for S_s, p1.. for S_v, f1.. for a force polytope (the reports' names)."""
    if hasattr(P, "tensions"):
        return "f"
    return "t" if getattr(P, "independent", ()) else "p"


def _space_labels(P: Any, unit: str | None) -> list[str]:
    u = f" [{unit}]" if unit else ""
    if hasattr(P, "tensions"):
        return [f"$f_{c}${u}" for c in "xyz"]
    if getattr(P, "independent", ()):
        return [f"$\\dot s_{i + 1}${u}" for i in P.independent]
    return [f"$v_{c}${u}" for c in "xyz"]


def plot_polytope(P: Any, ax: plt.Axes | None = None, *, color: str | None = None,
                  vertex_labels: bool | Sequence[str] = True, ball: bool = True,
                  unit: str | None = None, alpha: float | None = None,
                  ball_color: str = COLORS[1]) -> plt.Axes:
    """A velocity polytope (S_s or S_v) or force polytope: in 2-D the
    polygon with its vertices and the circle of its inscribed radius (v_a or
    f_a); in 3-D the shaded facets, edges, vertices and the inscribed ball.
    ``vertex_labels``: True (t1.. for S_s, p1.. for S_v, f1.. for F), False,
    or the names; a crowded view labels only the vertices that stay
    readable. ``unit`` goes into the axis labels. Returns the axes (a new 3-D
    one for a 3-D polytope when ``ax`` is None)."""
    V = np.asarray(P.vertices)
    if V.ndim != 2 or V.shape[1] not in (2, 3) or len(V) == 0:
        from .errors import TendonError

        raise TendonError(f"plot: a polytope of dimension {V.shape[-1] if V.ndim == 2 else '?'} "
                          f"with {len(V)} vertices cannot be drawn (2-D or 3-D, with vertices)")
    names = ([f"{_vertex_prefix(P)}{i + 1}" for i in range(len(V))] if vertex_labels is True
             else list(vertex_labels) if vertex_labels else None)
    color = color or (COLORS[0] if getattr(P, "independent", ()) or hasattr(P, "tensions")
                      else COLORS[2])
    labels = _space_labels(P, unit)
    r = float(P.inscribed_radius)
    if V.shape[1] == 2:
        if ax is None:
            _, ax = plt.subplots(figsize=(3.8, 3.6))
        polygon_2d(ax, P, color, vertex_labels=names)
        if ball and r > 0:
            circle_2d(ax, r, None, color=ball_color)
        ax.set_xlabel(labels[0])
        ax.set_ylabel(labels[1])
        return ax
    if ax is None:
        ax = axes3d(plt.figure(figsize=(4.6, 4.2)), 111, labels, "")
    if ball and r > 0:
        sphere_3d(ax, r, color=ball_color)
    polytope_3d(ax, P, color, alpha=(0.12 if ball else 0.22) if alpha is None else alpha,
                vertex_labels=names)
    return ax


def plot_ellipsoid(E: Ellipsoid, ax: plt.Axes | None = None, *, color: str = COLORS[0],
                   ls: str = "-", label: str | None = None, axes_lines: bool = True,
                   alpha: float = 0.5, unit: str | None = None) -> plt.Axes:
    """A velocity (or force) ellipsoid: in 2-D its ellipse and, unless it is a
    circle, its principal axes as thin lines; in 3-D the surface. Returns
    the axes."""
    if len(E.radii) == 2:
        if ax is None:
            _, ax = plt.subplots(figsize=(3.7, 3.3))
        pts = ellipse_points(E)
        ax.plot(pts[:, 0], pts[:, 1], color=color, ls=ls, lw=1.6, label=label)
        for r, a in zip(E.radii, E.axes.T) if axes_lines and E.condition > 1 + 1e-6 else ():
            ax.plot([-r * a[0], r * a[0]], [-r * a[1], r * a[1]], color=color, lw=0.7, ls=ls,
                    alpha=0.7)
        ax.set_aspect("equal", adjustable="datalim")
        if unit:
            label_velocity_plane(ax, unit)
        return ax
    if ax is None:
        ax = axes3d(plt.figure(figsize=(3.4, 3.0)), 111, velocity_labels(unit or "L/s"), "")
        rmax = float(np.max(E.radii))
        equal_3d(ax, np.vstack([-rmax * np.ones(3), rmax * np.ones(3)]))
    sphere_3d(ax, 0, color=color, alpha=alpha, shape=E.axes @ np.diag(E.radii))
    return ax


def map_panel(ax: plt.Axes, gi: np.ndarray, gj: np.ndarray, Z: np.ndarray, i: int, j: int,
              vmax: float, levels: int = 6) -> Any:
    """One heat map of a measure over two joint angles (gi, gj [rad], Z of
    shape (len(gi), len(gj))), white contour lines over it, axes in degrees;
    returns the mesh for a colour bar."""
    # Rasterised: vector cells leave white seams between them in PDF viewers.
    im = ax.pcolormesh(np.degrees(gi), np.degrees(gj), Z.T, shading="nearest",
                       cmap="viridis", vmin=0, vmax=vmax, rasterized=True)
    if np.ptp(Z) > 0:
        ax.contour(np.degrees(gi), np.degrees(gj), Z.T, levels=levels, colors="w",
                   linewidths=0.4, alpha=0.7)
    ax.set_xlabel(f"joint angle $q_{i + 1}$ [deg]")
    ax.set_ylabel(f"joint angle $q_{j + 1}$ [deg]")
    ax.grid(False)
    return im


def grid_joints(Q: np.ndarray) -> tuple[int, int]:
    """The joints that vary along the first two axes of a grid of
    configurations (k1, k2, n): the one changing most along each axis."""
    Q = np.asarray(Q, dtype=float)
    i = int(np.argmax(np.ptp(Q[:, 0, :], axis=0)))
    j = int(np.argmax(np.ptp(Q[0, :, :], axis=0)))
    return i, j


def plot_dexterity_map(M: Any, measure: str = "v_a", ax: plt.Axes | None = None,
                       unit: str | None = None, colorbar: bool = True) -> plt.Axes:
    """A measure of a :class:`tendon.DexterityMap` over its configurations:
    a heat map over the two joints a 2-D grid varies (star: its largest
    value), or the measure against the configuration's index for a 1-D
    list. Returns the axes."""
    from .errors import TendonError

    Z = getattr(M, measure, None) if measure in ("v_a", "f_a", "volume", "condition",
                                                 "isotropy_residual") else None
    if Z is None or Z.size == 0 or np.all(np.isnan(Z)):
        raise TendonError(f"plot: the map has no {measure!r} values (measures it computed: see "
                          "its repr; f_a needs t_max=)")
    if ax is None:
        _, ax = plt.subplots(figsize=(4.0, 3.2), layout="constrained")
    name = "$" + measure.replace("isotropy_residual", "isotropy\\ residual") + "$" + \
        (f" [{unit}]" if unit else "")
    if Z.ndim == 2 and min(Z.shape) > 1:
        i, j = grid_joints(M.Q)
        gi, gj = M.Q[:, 0, i], M.Q[0, :, j]
        finite = Z[np.isfinite(Z)]
        im = map_panel(ax, gi, gj, np.where(np.isfinite(Z), Z, np.nan), i, j,
                       float(finite.max()) if finite.size else 1.0)
        a, b = np.unravel_index(np.nanargmax(Z), Z.shape)
        ax.plot(np.degrees(gi[a]), np.degrees(gj[b]), "*", ms=11, mfc="#E69F00", mec="k", mew=0.8,
                zorder=7, clip_on=False)
        if colorbar:
            ax.get_figure().colorbar(im, ax=ax, shrink=0.9, pad=0.01).set_label(name)
        return ax
    ax.plot(np.arange(Z.size), Z.reshape(-1), "o-", color=COLORS[0], ms=3, lw=1.2)
    ax.set_xlabel("configuration (row of Q)")
    ax.set_ylabel(name)
    return ax


__all__ = ["COLORS", "STYLES", "plot_polytope", "plot_ellipsoid", "plot_dexterity_map",
           "plot_finger", "plot_routing", "routing_size", "map_panel", "grid_joints",
           "label_velocity_plane", "ellipse_points", "facet_polygons", "facet_edges",
           "facet_array", "readable_labels", "label_positions", "polygon_2d", "circle_2d",
           "axes3d", "polytope_3d", "projected", "silhouette", "equal_3d", "sphere_3d",
           "velocity_labels", "ellipsoid_3d", "joint_labels", "routing_paths"]
