"""Drawings of a design from its file: the finger at its configuration (2-D
for a planar finger, 3-D for finger3 and DH kinematics) and the tendon
routing schematic read from the structure matrix A.

The finger's joints and tip are the library's own forward kinematics
(:func:`tendon.joint_positions`), so the drawn tip is ``tendon.tip_position``.
"""

from __future__ import annotations

from typing import Sequence

import matplotlib.pyplot as plt
import numpy as np

from ..design_file import as_design
from ..kinematics import joint_positions
from ..plotting import COLORS, joint_labels, plot_finger, plot_routing, routing_paths
from . import views


def finger_figure(design: object, q: Sequence[float] | None = None) -> plt.Figure:
    """The finger of ``design`` at ``q`` (default: its working configuration)
    in a figure of its own (:func:`tendon.plot_finger`)."""
    ax = plot_finger(design, q)
    if ax.name == "3d":
        d = as_design(design)
        pts = joint_positions(d.kinematics, d.q if q is None else q)
        views.attach(ax.get_figure(), views.View(f"the {d.kinematics[0]} finger", tuple(
            f"{c} [{d.length_unit}]" for c in "xyz"), (
            views.Part("finger", pts, "links, joints and tip", COLORS[0], unit=d.length_unit),)))
    return ax.get_figure()


def routing_figure(A: np.ndarray, names: Sequence[str] | None = None) -> plt.Figure:
    """The tendon routing schematic of A in a figure of its own
    (:func:`tendon.plot_routing`)."""
    return plot_routing(np.asarray(A, dtype=float), names=names).get_figure()


__all__ = ["joint_labels", "finger_figure", "routing_paths", "routing_figure"]
