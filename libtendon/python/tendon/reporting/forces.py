"""The force side of a design review (libtendon/docs/force.md): the force
polytope F beside the velocity polytope S_v, F's vertex (with tension vectors),
facet and summary tables, and the f_a map over the slices of the v_a map. The
review notebook only lays these out."""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML

from ..force import ForcePolytope, force_polytope
from ..kinematics import rotation_only_joints
from ..polytope import Polytope, velocity_polytope
from . import tables as T
from . import views
from .figures import (COLORS, VaMap, axes3d, best_cell, circle_2d, equal_3d, label_velocity_plane, polygon_2d,
                      polytope_3d, sphere_3d, velocity_labels)


@dataclass(frozen=True)
class ForceSide:
    """F and S_v of one design at its working configuration."""

    F: ForcePolytope
    Sv: Polytope
    unit: str  #: the tension (and force) unit, e.g. "N"
    speed_unit: str
    t_min: np.ndarray
    t_max: np.ndarray

    @property
    def drawable(self) -> bool:
        """F has vertices and facets to draw (bounded, non-empty, not flat)."""
        return self.F.bounded and not self.F.empty and not self.F.flat

    def __repr__(self) -> str:
        return (f"ForceSide({len(self.F.vertices)} vertices, {len(self.F.offsets)} facets, "
                f"f_a={self.F.f_a:.6g} {self.unit}, origin {self.F.origin})")


def force_side(design: object, t_max: np.ndarray | None = None, t_min: np.ndarray | None = None,
               unit: str | None = None) -> ForceSide:
    """F and S_v at the working configuration, with the design's tension
    limits or the ones given.

    Parameters
    ----------
    design : Design
        A design; with ``tension_limits`` unless ``t_max`` is given.
    t_max, t_min : array_like, optional
        Tension limits replacing the design's (``t_min`` default 0).
    unit : str, optional
        Their unit (default: the design's tension unit).

    Returns
    -------
    ForceSide
        ``.F`` (:func:`tendon.force_polytope`), ``.Sv``
        (:func:`tendon.velocity_polytope`), the units and the tension limits.
    """
    if t_max is None:
        t_max, t_min, unit = design.t_max, design.t_min, unit or design.tension_unit
    t_max = np.asarray(t_max, dtype=float)
    t_min = np.zeros_like(t_max) if t_min is None else np.asarray(t_min, dtype=float)
    J = design.J
    F = force_polytope(design.A, J, t_max, t_min)
    Sv = velocity_polytope(design.A, J, design.s_max, design.s_min)
    return ForceSide(F, Sv, unit or "N", design.speed_unit, t_min, t_max)


def tension_limits_text(side: ForceSide) -> str:
    """"lo ≤ t1 ≤ hi, ..." of each tendon (:func:`.tables.limits_text`), in
    the tension unit."""
    return T.limits_text(side.t_min, side.t_max, "t")


def force_names(dim: int) -> list[str]:
    return ["fx", "fy", "fz"][:dim]


def _force_labels(unit: str, dim: int) -> list[str]:
    return [f"tip force $f_{c}$ [{unit}]" for c in "xyz"[:dim]]


def force_figure(side: ForceSide) -> plt.Figure:
    """F with the circle (2-D) or ball (3-D) of radius f_a, beside S_v with
    that of radius v_a; axes labelled with their units. An F without facets
    (empty, flat or unbounded) leaves its panel with that word only.

    Parameters
    ----------
    side : ForceSide
        From :func:`force_side`.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: F (left), S_v (right).
    """
    F, Sv, dim = side.F, side.Sv, side.F.dim
    state = "empty" if F.empty else "unbounded" if not F.bounded else "flat"
    if dim == 2:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.2, 3.7))
        if side.drawable:
            polygon_2d(a1, F, COLORS[3], vertex_labels=[f"f{i + 1}" for i in range(len(F.vertices))])
            circle_2d(a1, F.f_a, f"$f_a$ = {F.f_a:.4g} {side.unit}", color=COLORS[1])
            a1.legend(loc="lower center", bbox_to_anchor=(0.5, -0.34), frameon=False)
        labels = _force_labels(side.unit, 2)
        a1.set_xlabel(labels[0])
        a1.set_ylabel(labels[1])
        a1.set_title("tip forces $F$" + ("" if side.drawable else f" ({state})"))
        polygon_2d(a2, Sv, COLORS[2])
        circle_2d(a2, Sv.v_a, f"$v_a$ = {Sv.v_a:.4g} {side.speed_unit}", color=COLORS[1])
        label_velocity_plane(a2, side.speed_unit)
        a2.set_title("fingertip velocities $S_v$")
        a2.legend(loc="lower center", bbox_to_anchor=(0.5, -0.34), frameon=False)
        fig.tight_layout()
        return fig
    # 3.2 in high: the 3-D panels are square, and a taller figure only added white
    # space and would not fit below the section's text.
    fig = plt.figure(figsize=(7.0, 3.2))
    a1 = axes3d(fig, 121, _force_labels(side.unit, 3),
                f"tip forces $F$, ball $f_a$ = {F.f_a:.4g} {side.unit}" if side.drawable
                else f"tip forces $F$ ({state})")
    if side.drawable:
        sphere_3d(a1, F.f_a)
        polytope_3d(a1, F, COLORS[3], alpha=0.12,
                    vertex_labels=[f"f{i + 1}" for i in range(len(F.vertices))])
        equal_3d(a1, F.vertices)
    a2 = axes3d(fig, 122, velocity_labels(side.speed_unit),
                f"fingertip velocities $S_v$, ball $v_a$ = {Sv.v_a:.4g} {side.speed_unit}")
    sphere_3d(a2, Sv.v_a)
    polytope_3d(a2, Sv, COLORS[2], alpha=0.12)
    if side.drawable:
        views.attach(fig, views.polytope_view(F, "tip forces F", views.force_axes(side.unit), "f",
                                              side.unit, COLORS[3], "f_a"))
    views.attach(fig, views.polytope_view(Sv, "fingertip velocities S_v",
                                          views.velocity_axes(side.speed_unit), "p",
                                          side.speed_unit, COLORS[2], "v_a"))
    return fig


def force_vertex_table(side: ForceSide, caption: str | None = None, prec: int = 4) -> HTML:
    """One row per vertex of F: label f1.., the force, its norm and the
    tensions t1..tm that produce it (``A.T @ t == J.T @ f``).

    Parameters
    ----------
    side : ForceSide
        From :func:`force_side`.
    caption : str, optional
        The table's caption.
    prec : int, default 4
        Significant digits.

    Returns
    -------
    IPython.display.HTML
        The table.
    """
    F = side.F
    m = F.tensions.shape[1] if F.tensions.ndim == 2 else len(side.t_max)
    rows = ([f"f{i + 1}"] + [T.num(x, prec) for x in v] + [T.num(np.linalg.norm(v), prec)]
            + [T.num(t, prec) for t in ten] for i, (v, ten) in enumerate(zip(F.vertices, F.tensions)))
    header = ["vertex"] + force_names(F.dim) + ["norm"] + [f"t{i + 1}" for i in range(m)]
    return T.table(header, rows, caption, css="vertices",
                   groups=[("", 1), (f"tip force [{side.unit}]", F.dim + 1),
                           (f"tensions [{side.unit}]", m)])


def force_facet_table(side: ForceSide, caption: str | None = None) -> HTML:
    """One row per facet of F: outward unit normal, signed distance from the
    origin, the vertices on it; the nearest (distance f_a) highlighted.

    Parameters
    ----------
    side : ForceSide
        From :func:`force_side`.
    caption : str, optional
        The table's caption.

    Returns
    -------
    IPython.display.HTML
        The table.
    """
    return T.facet_table(side.F, force_names(side.F.dim), caption,
                         labels=[f"f{i + 1}" for i in range(len(side.F.vertices))])


def force_summary_table(side: ForceSide, caption: str | None = None) -> HTML:
    """The tension limits and F's measures: f_a, f_max, the origin, the
    capacity margin and F's size.

    Parameters
    ----------
    side : ForceSide
        From :func:`force_side`.
    caption : str, optional
        The table's caption.

    Returns
    -------
    IPython.display.HTML
        The table.
    """
    F, u = side.F, side.unit
    shape = ("empty" if F.empty else "unbounded (singular configuration)" if not F.bounded
             else f"{len(F.vertices)} vertices, {len(F.offsets)} facets" + (", flat" if F.flat else ""))
    rows = [["tension limits", f"t_min = {T.vec(side.t_min, 3)}, t_max = {T.vec(side.t_max, 3)} {u}"],
            ["force polytope F", shape],
            ["origin of F", F.origin + ("" if F.origin == "interior" else
                                        " (the finger cannot hold zero force)"
                                        if F.origin == "exterior" else "")],
            [T.sub("f", "a"), f"{F.f_a:.6f} {u} (the force the tip exerts in every direction)"],
            [T.sub("f", "max"), f"{F.f_max:.6g} {u} (largest vertex norm)"],
            ["capacity margin", f"{F.capacity_margin:.6g} {u} (smallest signed distance from 0 to a facet)"]]
    return T.table(["quantity", "value"], rows, caption, css="wrap")


def fa_map(design: object, vmap: VaMap, threads: int = 1) -> VaMap:
    """f_a over the same slices (joint pairs, grids, held joints) as the v_a
    map ``vmap``, one :func:`tendon.dexterity_map` call per slice.

    Parameters
    ----------
    design : Design
        The design of ``vmap``, with tension limits.
    vmap : VaMap
        From :func:`tendon.reporting.figures.va_map`.
    threads : int, default 1
        Threads of the batch map.

    Returns
    -------
    VaMap
        Its ``values``, ``best_va`` and ``work_va`` hold f_a [tension unit].
    """
    from ..maps import dexterity_map

    n = len(vmap.q_work)
    still = rotation_only_joints(design.kinematics)
    values, best, best_q = [], -np.inf, vmap.q_work.copy()
    for (i, j), (gi, gj) in zip(vmap.pairs, vmap.grids):
        Q = np.broadcast_to(vmap.q_work, (len(gi), len(gj), n)).copy()
        Q[:, :, i] = gi[:, None]
        Q[:, :, j] = gj[None, :]
        Z = dexterity_map(design.kinematics, design.A, design.s_max, Q, threads=threads,
                          measures=("f_a",), t_max=design.t_max, t_min=design.t_min).f_a
        a, b = best_cell(Z, gi, gj, vmap.q_work[i], vmap.q_work[j], i in still, j in still)
        if Z[a, b] > best:
            best, best_q = float(Z[a, b]), Q[a, b].copy()
        values.append(Z)
    work = dexterity_map(design.kinematics, design.A, design.s_max, vmap.q_work[None, :],
                         measures=("f_a",), t_max=design.t_max, t_min=design.t_min).f_a[0]
    return VaMap(list(vmap.pairs), list(vmap.grids), values, vmap.q_work.copy(), best_q, best,
                 float(work), vmap.ranges, vmap.from_limits, still)


@dataclass(frozen=True)
class ClosedFormRow:
    """One quantity of F, computed against its closed form."""

    quantity: str
    computed: float
    closed_form: float
    expression: str  #: how the closed form is written, e.g. "27√2/20"
    tol: float

    @property
    def difference(self) -> float:
        return abs(self.computed - self.closed_form)

    @property
    def agrees(self) -> bool:
        return self.difference <= self.tol


def example2_closed_form(side: ForceSide) -> list[ClosedFormRow]:
    """The paper's Example 2 with t in [1, 10] N (docs/force.md): Z is a
    rhombic dodecahedron, F has 14 vertices (8 at 27√3/20 N, 6 at 2.7 N) and
    12 facets, all at distance f_a = 27√2/20 N.

    Parameters
    ----------
    side : ForceSide
        Example 2's F (:func:`force_side` with ``t_max = 10``, ``t_min = 1``).

    Returns
    -------
    list of ClosedFormRow
        Counts (exact), f_a, f_max, the shortest vertex and the capacity
        margin (to 1e-12 relative).
    """
    F = side.F
    norms = np.linalg.norm(F.vertices, axis=1) if len(F.vertices) else np.zeros(1)
    fa, short = 27 * np.sqrt(2) / 20, 27 * np.sqrt(3) / 20
    return [ClosedFormRow("vertices", len(F.vertices), 14, "8 + 6", 0),
            ClosedFormRow("facets", len(F.offsets), 12, "12 (rhombic dodecahedron)", 0),
            ClosedFormRow("f_a", F.f_a, fa, "27√2/20", 1e-12 * fa),
            ClosedFormRow("f_max", F.f_max, 2.7, "27/10", 1e-12 * 2.7),
            ClosedFormRow("shortest vertex", float(norms.min()), short, "27√3/20", 1e-12 * short),
            ClosedFormRow("capacity margin (every facet)", F.capacity_margin, fa, "27√2/20",
                          1e-12 * fa)]


def closed_form_table(rows: list[ClosedFormRow], unit: str, caption: str | None = None) -> HTML:
    """Computed against closed form, one row per quantity, with the
    difference and a verdict; disagreeing rows marked.

    Parameters
    ----------
    rows : list of ClosedFormRow
        E.g. from :func:`example2_closed_form`.
    unit : str
        The force unit, for the measures.
    caption : str, optional
        The table's caption.

    Returns
    -------
    IPython.display.HTML
        The table.
    """
    def show(r: ClosedFormRow, x: float) -> str:
        return f"{int(x)}" if r.tol == 0 else f"{x:.10f}"

    body = [[f"{r.quantity}: {r.expression}" + ("" if r.tol == 0 else f" {unit}"),
             show(r, r.computed), show(r, r.closed_form), f"{r.difference:.1e}",
             T.verdict_badge(r.agrees, "ok", "differs")] for r in rows]
    return T.table(["quantity: closed form", "computed", "closed form", "|difference|", "agrees"],
                   body, caption, css="wrap", row_classes=["" if r.agrees else "fail" for r in rows])


__all__ = ["ClosedFormRow", "example2_closed_form", "closed_form_table", "ForceSide", "force_side", "tension_limits_text", "force_names", "force_figure", "force_vertex_table",
           "force_facet_table", "force_summary_table", "fa_map"]
