"""Drawings of a design from its file: the finger at its configuration (2-D
for a planar finger, 3-D for finger3 and DH kinematics) and the tendon
routing schematic read from the structure matrix A.

The finger's joints and tip are the library's own forward kinematics
(:func:`tendon.joint_positions`), so the drawn tip is ``tendon.tip_position``.
"""

from __future__ import annotations

from typing import Sequence

import matplotlib.ticker
import numpy as np

from ..kinematics import joint_positions
from .figures import COLORS, STYLES, equal_3d, plt


def joint_labels(pts: np.ndarray, close: float = 0.05) -> list[tuple[np.ndarray, str]]:
    """Label positions of the joints (all rows of ``pts`` but the tip):
    joints closer than ``close`` x the finger's extent share one label
    ("q1, q2"), so a short offset link does not print labels over each other."""
    span = float(np.ptp(pts, axis=0).max()) or 1.0
    out: list[tuple[np.ndarray, list[str]]] = []
    for j, p in enumerate(pts[:-1]):
        if out and np.linalg.norm(p - out[-1][0]) <= close * span:
            out[-1][1].append(f"q{j + 1}")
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


def finger_figure(design: object, q: Sequence[float] | None = None) -> plt.Figure:
    """The finger of ``design`` at ``q`` (default: its working configuration):
    links, joints q1.., tip; planar in 2-D, finger3 and DH in 3-D."""
    kin = design.kinematics
    unit = design.length_unit
    pts = joint_positions(kin, design.q if q is None else q)
    if pts.shape[1] == 2:
        fig, ax = plt.subplots(figsize=(3.6, 2.8))
        _finger_2d(ax, pts)
        ax.set(xlabel=f"x [{unit}]", ylabel=f"y [{unit}]")
    else:
        fig = plt.figure(figsize=(4.0, 3.3))
        ax = fig.add_subplot(projection="3d")
        _finger_3d(ax, pts)
        ax.set(xlabel=f"x [{unit}]", ylabel=f"y [{unit}]", zlabel=f"z [{unit}]")
        ax.view_init(elev=22, azim=-60)
        # Seven ticks on a foreshortened axis print over each other.
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax.set_title(f"{kin[0]} finger, {len(pts) - 2 + 1} joints", fontsize=9)
    return fig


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


def routing_figure(A: np.ndarray, names: Sequence[str] | None = None) -> plt.Figure:
    """Tendon routing schematic: joint j is the column q_j, tendon s_i runs
    from its actuator (left) along its own lane and passes over (a_ij > 0) or
    under (a_ij < 0) a pulley of radius proportional to |a_ij| at each joint
    it acts on, ending (anchored) at the last one."""
    A = np.asarray(A, dtype=float)
    m, n = A.shape
    names = list(names or [f"s{i + 1}" for i in range(m)])
    rmax = float(np.abs(A).max()) or 1.0
    fig, ax = plt.subplots(figsize=(min(7.2, 0.85 * (n + 1.0) + 0.5), 0.85 * (m + 0.6)))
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
    return fig


__all__ = ["joint_labels", "finger_figure", "routing_paths", "routing_figure"]
