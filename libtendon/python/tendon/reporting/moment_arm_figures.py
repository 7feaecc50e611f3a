"""Figures and the table of the review report's moment-arm section (a MuJoCo
design, A changing with the posture): each moment arm A_ij against each joint
angle, and v_a and f_a over two joints through the posture map."""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np

from ..design_file import Design
from ..maps import dexterity_map
from ..moment_arms import moment_arm_sweeps, posture_grid


def moment_arm_figure(design: Design, tendons: list[str], joints: list[str]) -> plt.Figure:
    """One panel per joint j: A_ij of every tendon i as joint j sweeps its
    range, the other joints at the working configuration (dashed line)."""
    angles, arms = moment_arm_sweeps(design)
    n = len(joints)
    fig, axes = plt.subplots(1, n, figsize=(2.6 * n, 2.8), sharey=True, squeeze=False)
    for j, ax in enumerate(axes[0]):
        for i, name in enumerate(tendons):
            ax.plot(np.degrees(angles[j]), arms[j, :, i], label=name)
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.axvline(np.degrees(design.q[j]), color="0.5", ls="--", lw=0.8)
        ax.set_xlabel(f"{joints[j]} angle [deg]")
        ax.set_title(f"joint {joints[j]}")
    axes[0][0].set_ylabel(f"moment arm $A_{{ij}}$ [{design.length_unit}]")
    axes[0][-1].legend(loc="center left", bbox_to_anchor=(1.02, 0.5), frameon=False)
    fig.tight_layout()
    return fig


def map_joints(design: Design) -> tuple[int, int]:
    """The two joints of widest range: the axes of the posture maps."""
    Q, _ = posture_grid(design)
    span = Q.max(axis=0) - Q.min(axis=0)
    a, b = sorted(np.argsort(-span)[:2])
    return int(a), int(b)


def posture_maps_figure(design: Design, joints: list[str], points: int = 41) -> tuple[plt.Figure, tuple[int, int]]:
    """v_a and (with tension limits) f_a over the two joints of widest range,
    the others at the working configuration: A(q), J(q) at every grid point."""
    a, b = map_joints(design)
    Q, _ = posture_grid(design)
    ga = np.linspace(Q[:, a].min(), Q[:, a].max(), points)
    gb = np.linspace(Q[:, b].min(), Q[:, b].max(), points)
    grid = np.tile(design.q, (points, points, 1))
    grid[:, :, a], grid[:, :, b] = np.meshgrid(ga, gb, indexing="ij")
    extra: dict[str, Any] = {}
    if design.t_max is not None:
        extra = {"t_max": design.t_max, "t_min": design.t_min}
    M = dexterity_map(design.kinematics, None, design.s_max, grid, s_min=design.s_min,
                      measures=("v_a",) + (("f_a",) if extra else ()), **extra)
    panels = [("v_a", M.v_a, f"$v_a$ [{design.speed_unit}]")]
    if M.f_a is not None:
        panels.append(("f_a", M.f_a, f"$f_a$ [{design.tension_unit}]"))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.0), squeeze=False)
    for ax, (name, values, label) in zip(axes[0], panels):
        # rasterized: one image, without the hairline seams of 41 x 41 vector cells in the PDF
        im = ax.pcolormesh(np.degrees(gb), np.degrees(ga), values, shading="auto", cmap="viridis",
                           rasterized=True)
        ax.plot(np.degrees(design.q[b]), np.degrees(design.q[a]), "w+", ms=9)
        ax.grid(False)
        ax.set_xlabel(f"{joints[b]} angle [deg]")
        ax.set_ylabel(f"{joints[a]} angle [deg]")
        fig.colorbar(im, ax=ax, label=label)
    fig.tight_layout()
    return fig, (a, b)


def checks_rows(c: dict[str, Any], length_unit: str) -> list[list[str]]:
    """Rows (check, result) of the moment-arm table."""
    g = c["grid"]
    how = f"{g['per_joint']} per joint" if g["per_joint"] else "seeded random"
    rows = [["postures (grid within the joint ranges)", f"{g['postures']} ({how})"],
            ["rank A(q) = n and a positive tension vector (section 2)", f"{c['valid']} of {g['postures']}"],
            ["rank A(q) < n", str(c["rank_deficient"])],
            ["no strictly positive tension vector", str(c["no_positive_tension"])]]
    rows += [[f"fails at q = ({', '.join(f'{x:.1f}' for x in f['q_deg'])})°", f["reason"]]
             for f in c["failing"][:5]]
    rows += [[f"sign change: {s['tendon']} at {s['joint']}",
              f"A from {s['min']:.4g} to {s['max']:.4g} {length_unit}: the path crosses the axis"]
             for s in c["sign_changes"]]
    rows += [[f"slack: {s['tendon']}", f"crosses no joint at {s['postures']} postures"] for s in c["slack"]]
    if c["no_joint"]:
        rows.append(["crosses no joint anywhere", ", ".join(c["no_joint"])])
    if not (c["sign_changes"] or c["slack"] or c["no_joint"]):
        rows.append(["sign changes, slack tendons", "none"])
    return rows
