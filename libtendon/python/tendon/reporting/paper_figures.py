"""The paper report's own figures: figure 3 (tendon speeds round the unit
circle of fingertip velocities) and figure 4 (S_s inside the box of the
independent tendons' limits, cut by the dependent tendon's planes).

They draw the paper's examples (:mod:`.paper_examples`) with the general
pieces of :mod:`.figures`, which know nothing of any one report.
"""

from __future__ import annotations

import itertools
from typing import Sequence

import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from ..polytope import Polytope
from . import views
from .figures import COLORS, STYLES, axes3d, equal_3d, plt, polytope_3d
from .paper_examples import unit_circle_tendon_speeds


def tendon_speed_figure(cases: Sequence[tuple[str, np.ndarray, np.ndarray]], unit: str,
                        k: int = 721) -> plt.Figure:
    """Paper figure 3: tendon velocities s = A J^-1 v while the fingertip
    velocity v runs once round the unit circle, one panel per structure, the
    largest tendon speed marked."""
    fig, axes = plt.subplots(1, len(cases), figsize=(3.4 * len(cases), 3.0), sharey=True,
                             squeeze=False)
    speeds = [unit_circle_tendon_speeds(A, J, k) for _, A, J in cases]
    peak = max(np.abs(S).max() for _, S in speeds)
    for ax, (title, _, _), (phi, S) in zip(axes[0], cases, speeds):
        for i, s in enumerate(S):
            ax.plot(phi, s, color=COLORS[i], ls=STYLES[i % 4], lw=1.4, label=f"$\\dot s_{i + 1}$")
        smax = np.abs(S).max()
        i, j = np.unravel_index(np.argmax(np.abs(S)), S.shape)
        ax.axhline(smax, color="0.3", lw=0.8, ls=(0, (4, 2)))
        ax.axhline(-smax, color="0.3", lw=0.8, ls=(0, (4, 2)))
        ax.plot(phi[j], S[i, j], "o", color="k", ms=5, zorder=5)
        ax.annotate(f"max $|\\dot s|$ = {smax:.4f}", (phi[j], S[i, j]),
                    xytext=(0.5, 0.97), textcoords="axes fraction", ha="center", va="top",
                    fontsize=8, arrowprops=dict(arrowstyle="->", lw=0.6, color="0.2"))
        ax.set_title(title)
        ax.set_xlabel("direction of $v$, $\\varphi$ [deg]")
        ax.set_xticks(np.arange(0, 361, 90))
        ax.set_xlim(0, 360)
        ax.set_ylim(-1.3 * peak, 1.3 * peak)
    axes[0][0].set_ylabel(f"tendon velocity $\\dot s_i$ [{unit}]")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    handles, labs = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labs, loc="lower center", ncol=len(labs), frameon=False)
    return fig


def box_edges(lo: np.ndarray, hi: np.ndarray) -> list[np.ndarray]:
    corners = np.array(list(itertools.product(*zip(lo, hi))))
    out = []
    for a, b in itertools.combinations(range(8), 2):
        if np.count_nonzero(corners[a] != corners[b]) == 1:
            out.append(corners[[a, b]])
    return out


def plane_in_box(normal: np.ndarray, offset: float, lo: np.ndarray, hi: np.ndarray) -> np.ndarray | None:
    """The polygon where the plane normal . x = offset cuts the box [lo, hi]."""
    pts = []
    for e in box_edges(lo, hi):
        a, b = e
        fa, fb = normal @ a - offset, normal @ b - offset
        if fa * fb < 0 or (fa == 0):
            t = fa / (fa - fb) if fa != fb else 0.0
            pts.append(a + t * (b - a))
    if len(pts) < 3:
        return None
    P = np.unique(np.round(np.array(pts), 12), axis=0)
    c = P.mean(axis=0)
    u = P[0] - c
    u /= np.linalg.norm(u)
    w = np.cross(normal / np.linalg.norm(normal), u)
    return P[np.argsort(np.arctan2((P - c) @ w, (P - c) @ u))]


def box_and_planes_3d(ax: plt.Axes, lo: np.ndarray, hi: np.ndarray,
                      planes: Sequence[tuple[np.ndarray, float]], grow: float = 1.2) -> None:
    """Figure 4's construction: the speed-limit box (dashed) and the cutting
    planes of the coordination relation (translucent sheets, drawn ``grow``
    times beyond the box so they stand out from the facets they make)."""
    ax.add_collection3d(Line3DCollection(box_edges(lo, hi), colors="0.35", linewidths=0.8,
                                         linestyles="dashed"))
    c = (lo + hi) / 2
    big_lo, big_hi = c + grow * (lo - c), c + grow * (hi - c)
    for i, (nrm, off) in enumerate(planes):
        poly = plane_in_box(np.asarray(nrm, float), off, big_lo, big_hi)
        if poly is not None:
            ax.add_collection3d(Poly3DCollection([poly], facecolor=COLORS[4], alpha=0.25,
                                                 edgecolor=COLORS[1], linewidths=1.0))


def tendon_polytope_figure(Ss: Polytope, B: object, s_max: Sequence[float], unit: str,
                           vertex_labels: Sequence[str]) -> plt.Figure:
    """Paper figure 4: S_s in the coordinates of the independent tendons, the
    box of their speed limits and the two planes where the dependent
    tendon's relation (row 0 of the coordination matrix ``B``) meets its limit."""
    fig = plt.figure(figsize=(5.0, 4.5))
    ax = axes3d(fig, 111, [f"tendon velocity $\\dot s_{i + 1}$ [{unit}]" for i in Ss.independent],
                "$S_s$: box $|\\dot s_i| \\leq s_{i0}$ cut by $|\\dot s_4| \\leq s_{40}$", view=(16, -32))
    hi = np.asarray(s_max)[list(Ss.independent)]
    limit = s_max[B.dependent[0]]
    box_and_planes_3d(ax, -hi, hi, [(B[0], limit), (B[0], -limit)])
    polytope_3d(ax, Ss, COLORS[0], alpha=0.10, vertex_labels=vertex_labels)
    equal_3d(ax, 1.2 * np.vstack([-hi, hi]))
    views.attach(fig, views.polytope_view(Ss, "tendon velocities S_s (figure 4)",
                                          views.tendon_axes(Ss.independent, unit), "t", unit,
                                          COLORS[0], None, vertex_labels))
    return fig

__all__ = ["tendon_speed_figure", "tendon_polytope_figure", "box_edges", "plane_in_box",
           "box_and_planes_3d"]
