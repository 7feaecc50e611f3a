"""Design comparison (``tendon report compare D1 D2 ...``): the key numbers of
several designs side by side, from one :func:`tendon.analyze` call each."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..analysis import analyze
from ..kinematics import jacobian
from ..polytope import Polytope, velocity_polytope
from . import views
from .figures import (COLORS, STYLES, VaMap, balanced_wrap, best_cell, circle_2d, polygon_2d, plt,
                      va_map)


@dataclass(frozen=True)
class Summary:
    """The compared quantities of one design (None where the analysis stops,
    e.g. no polytope for rank A < n)."""

    name: str
    file: str
    model: str
    n: int
    m: int
    d: int
    speed_unit: str
    rank: int
    controllable: bool
    reasons: tuple[str, ...]  #: why the structure cannot control the finger (empty if it can)
    tension_margin: float | None
    v_a: float | None
    v_max: float | None
    condition: float | None
    volume: float | None
    isotropic: bool | None
    c: float | None
    sv_vertices: int | None
    sv_facets: int | None
    #: ``analyze(design)["force"]`` (f_a, f_max, capacity_margin, ..., unit)
    #: when the design has tension limits, else None
    force: dict | None = None


def summary(design: Any, label: str | None = None) -> Summary:
    """One design's :class:`Summary` (``label`` names it in the tables)."""
    r = analyze(design)
    s, e, iso, sv = (r.get(k) or {} for k in ("structure", "ellipsoid", "isotropy",
                                              "velocity_polytope"))
    unit = f"{r['units']['length']}/{r['units']['time']}"
    return Summary(label or r["name"], str(r.get("source", "")), design.kinematics[0], r["n"], r["m"],
                   len(r["tip"]), unit, s["rank"], s["controllable"], tuple(s.get("reasons") or ()),
                   s.get("tension_margin") if s.get("tension_vector") is not None else None,
                   sv.get("v_a"), sv.get("v_max"),
                   e.get("condition"), e.get("volume"), iso.get("isotropic"), iso.get("c"),
                   len(sv["vertices"]) if "vertices" in sv else None,
                   len(sv["facets"]) if "facets" in sv else None, r.get("force"))


def _fmt(x: Any, attr: str = "") -> str:
    """A table cell: speeds with 4 decimals, other reals to 4 significant digits."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return ("controllable" if x else "not controllable") if attr == "controllable" else \
            ("yes" if x else "no")
    if isinstance(x, float):
        return f"{x:.4f}" if attr in ("v_a", "v_max") else f"{x:.4g}"
    return str(x)


#: (column header, Summary attribute) of the two comparison tables: the
#: structure, then the velocities (one table of all would not fit an A4 page).
STRUCTURE_COLUMNS = (("model", "model"), ("n joints", "n"), ("m tendons", "m"),
                     ("task dim d", "d"), ("rank A", "rank"), ("tension margin", "tension_margin"),
                     ("verdict", "controllable"))
VELOCITY_COLUMNS = (("v_a", "v_a"), ("v_max", "v_max"), ("ellipsoid condition", "condition"),
                    ("isotropic", "isotropic"), ("c", "c"), ("S_v vertices", "sv_vertices"),
                    ("S_v facets", "sv_facets"))
COLUMNS = STRUCTURE_COLUMNS + VELOCITY_COLUMNS


#: Column headers of the force table, shown when any compared design has
#: tension limits (what :func:`force_rows` puts in each row after the name).
FORCE_COLUMNS = ("f_a", "f_max", "capacity margin", "origin inside F", "F", "F vertices", "F facets")


def _force_cells(f: dict) -> list[str]:
    """One design's ``analyze(design)["force"]`` as the cells of :data:`FORCE_COLUMNS`;
    forces with their unit (designs may differ), "inf" for an unbounded f_max."""
    unit = f.get("unit", "")

    def force(x: Any) -> str:
        return "–" if x is None else (f"{x:.4f} {unit}" if isinstance(x, float) else f"{x} {unit}")

    state = "empty" if f.get("empty") else ("bounded" if f.get("bounded") else "unbounded")
    return [force(f.get("f_a")), force(f.get("f_max")), _fmt(f.get("capacity_margin")),
            _fmt(f.get("origin")), state, _fmt(f.get("n_vertices")), _fmt(f.get("n_facets"))]


def force_rows(summaries: Sequence[Summary]) -> list[list[str]] | None:
    """One row per design of its force measures (:data:`FORCE_COLUMNS`); a
    design without tension limits has dashes. None when no design has them."""
    if not any(s.force for s in summaries):
        return None
    return [[s.name] + (_force_cells(s.force) if s.force else ["–"] * len(FORCE_COLUMNS))
            for s in summaries]


def table_rows(summaries: Sequence[Summary], columns: Sequence[tuple[str, str]] = COLUMNS,
               ) -> list[list[str]]:
    """One row per design: its label, then ``columns``."""
    return [[s.name] + [_fmt(getattr(s, attr), attr) for _, attr in columns] for s in summaries]


def labels(sources: Sequence[str]) -> list[str]:
    """Each design's short name in the tables and figures: its file's stem (a
    shipped design's name), with the parent folder in front where two files
    share a stem. Not the free-text ``name:`` of the file (Table 1 lists it),
    which may be a sentence long and would not fit a map title or a bar."""
    stems = [Path(x).stem for x in sources]
    return [f"{Path(x).parent.name}/{t}" if stems.count(t) > 1 else t for x, t in zip(sources, stems)]


def wrap_name(name: str, width: int) -> str:
    """``name`` on lines of at most ``width`` characters where it can break:
    after a space, an underscore, a slash or a hyphen (a file stem has no
    spaces); a longer piece keeps its own line."""
    lines = [""]
    for piece in re.split(r"(?<=[ _/-])", name):
        if lines[-1] and len(lines[-1]) + len(piece) > width:
            lines.append("")
        lines[-1] += piece
    return "\n".join(x.strip() for x in lines)


def space(s: Summary) -> tuple[int, str]:
    """What two designs' v_a must share to be ranked together: the task
    dimension d (a speed in the plane is no measure of one in space) and the
    speed unit."""
    return s.d, s.speed_unit


def space_label(key: tuple[int, str]) -> str:
    """"tip in 2-D (planar)" or "tip in 3-D (spatial)" of a :func:`space`."""
    return f"tip in {key[0]}-D ({'planar' if key[0] == 2 else 'spatial'})"


def _spaces(summaries: Sequence[Summary]) -> list[tuple[int, str]]:
    """The :func:`space` of the designs in order of first appearance."""
    return list(dict.fromkeys(space(s) for s in summaries))


def ranking(summaries: Sequence[Summary]) -> list[Summary]:
    """The designs by v_a, largest first, within each task space (:func:`space`,
    in order of first appearance); the uncontrollable ones last (in their given
    order), whatever their v_a."""
    order = _spaces(summaries)
    ok = sorted((s for s in summaries if s.controllable and s.v_a is not None),
                key=lambda s: (order.index(space(s)), -s.v_a))
    return ok + [s for s in summaries if s not in ok]


def ranking_rows(summaries: Sequence[Summary]) -> list[list[Any]]:
    """The ranking table: rank within the design's task space (a dash when not
    controllable), name, task space, v_a, unit, verdict."""
    rows, seen = [], {}
    for s in ranking(summaries):
        ok = s.controllable and s.v_a is not None
        seen[space(s)] = seen.get(space(s), 0) + ok
        rows.append([seen[space(s)] if ok else "–", s.name, space_label(space(s)),
                     "–" if s.v_a is None else f"{s.v_a:.4f}", s.speed_unit,
                     "controllable" if s.controllable else "not controllable"])
    return rows


def best(summaries: Sequence[Summary], attr: str = "v_a") -> Summary | None:
    """The controllable design with the largest ``attr`` (None if none has one)."""
    ok = [s for s in summaries if s.controllable and getattr(s, attr) is not None]
    return max(ok, key=lambda s: getattr(s, attr)) if ok else None


def best_by_space(summaries: Sequence[Summary]) -> list[tuple[str, Summary]]:
    """(task space label, the controllable design of largest v_a in it) for
    each task space that has one."""
    found = [(space_label(k), best([s for s in summaries if space(s) == k])) for k in _spaces(summaries)]
    return [(k, b) for k, b in found if b is not None]


def headline(tops: Sequence[tuple[str, Summary]]) -> str:
    """The report's first verdict from :func:`best_by_space`: the design of
    largest v_a, per task space when the designs move their tips in several."""
    def one(s: Summary) -> str:
        return f"{s.name} (v_a = {s.v_a:.4g} {s.speed_unit})"

    if len(tops) == 1:
        return "Largest v_a among the controllable designs: " + one(tops[0][1])
    return ("Largest v_a among the controllable designs, per task space (not ranked against each "
            "other): " + "; ".join(f"{k}: {one(s)}" for k, s in tops))


def _speed_bars(ax: plt.Axes, summaries: Sequence[Summary]) -> None:
    """v_a and v_max bars of designs of one task space on a linear scale, each
    bar labelled with its value (so a short bar still reads); an
    uncontrollable design's bars are hatched."""
    x = np.arange(len(summaries))
    for off, attr, color in ((-0.2, "v_a", COLORS[0]), (0.2, "v_max", COLORS[1])):
        vals = [getattr(s, attr) for s in summaries]
        bars = ax.bar(x + off, [v or 0.0 for v in vals], 0.38, color=color, label=attr)
        for b, s in zip(bars, summaries):
            if not s.controllable:
                b.set_hatch("//")
                b.set_alpha(0.5)
        ax.bar_label(bars, ["–" if v is None else f"{v:.4g}" for v in vals], fontsize=6.5, padding=1)
    ax.set_xticks(x, [wrap_name(s.name, 14) for s in summaries], fontsize=7)
    ax.set_xlim(-0.6, len(summaries) - 0.4)
    ax.margins(y=0.12)  # room for the value labels above the tallest bar
    ax.grid(axis="x", visible=False)


def speeds_figure(summaries: Sequence[Summary]) -> plt.Figure:
    """v_a and v_max of each design as bars on a linear scale, one panel per
    task space (:func:`space`: planar and spatial speeds, or speeds in other
    units, share no axis); one legend above the panels, clear of the bars."""
    groups = [[s for s in summaries if space(s) == k] for k in _spaces(summaries)]
    k = len(summaries)
    fig, axes = plt.subplots(1, len(groups), figsize=(min(7.2, 1.6 + 1.15 * k + 0.6 * len(groups)), 2.9),
                             squeeze=False, layout="constrained",
                             gridspec_kw={"width_ratios": [len(g) for g in groups]})
    for ax, g in zip(axes[0], groups):
        _speed_bars(ax, g)
        ax.set_title(space_label(space(g[0])), fontsize=8)
        ax.set_ylabel(f"speed [{g[0].speed_unit}]")
    fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside upper center", ncol=2,
               frameon=False)
    return fig


def task_space(design: Any, speed_unit: str) -> tuple[str, int, str]:
    """What two designs' S_v must share to be drawn on one set of axes: the
    kinematics family, the task dimension d and the speed unit."""
    J = jacobian(design.kinematics, design.q)
    return design.kinematics[0], int(J.shape[0]), speed_unit


def velocity_polytopes(designs: Sequence[Any], summaries: Sequence[Summary]) -> list[Polytope | None]:
    """S_v of each design at its working configuration (None for rank A < n,
    where it does not exist); kinematic only for an uncontrollable design."""
    return [velocity_polytope(d.A, jacobian(d.kinematics, d.q), d.s_max, d.s_min)
            if s.rank == s.n else None for d, s in zip(designs, summaries)]


def _sv_panel(ax: plt.Axes, items: Sequence[tuple[int, Summary, Polytope]], dim: int) -> list:
    """The S_v of several designs on one axes, each in its colour and line
    style; returns their legend handles."""
    from matplotlib.lines import Line2D
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    from .figures import equal_3d, facet_edges, facet_polygons

    handles = []
    for k, s, P in items:
        color, ls = COLORS[k % len(COLORS)], STYLES[k % len(STYLES)]
        if dim == 2:
            polygon_2d(ax, P, color, fill=False, ls=ls)
            circle_2d(ax, P.v_a, None, color=color, ls=":")
        elif P.flat:
            ax.scatter(*P.vertices.T, color=color, s=9)
        else:
            ax.add_collection3d(Line3DCollection(facet_edges(facet_polygons(P)), colors=color,
                                                 linewidths=1.0, linestyles=ls))
        handles.append(Line2D([], [], color=color, ls=ls,
                              label=f"{s.name}: $v_a$ = {s.v_a:.4g} {s.speed_unit}"))
    if dim == 3:
        equal_3d(ax, np.vstack([P.vertices for _, _, P in items]))
    return handles


def _sv_view(title: str, unit: str, items: Sequence[tuple[int, Summary, Polytope]]) -> views.View:
    """The interactive view of a 3-D panel of :func:`sv_figure`: each
    design's S_v (facets, vertices) in its colour, the closest facets in
    orange when the panel has one design (several designs' would be one
    orange); flat ones are left out."""
    parts = [views.Part("polytope", P, f"{s.name} S_v (v_a = {s.v_a:.4g})", COLORS[k % len(COLORS)],
                        [f"p{i + 1}" for i in range(len(P.vertices))], unit,
                        highlight=len(items) == 1)
             for k, s, P in items if not P.flat]
    return views.View(f"S_v: {title}", views.velocity_axes(unit), tuple(parts))


def _sv_notes(groups: dict, summaries: Sequence[Summary], polys: Sequence[Polytope | None]) -> str:
    """What the S_v figure must say: task spaces that differ, designs without S_v."""
    notes = []
    if len(groups) > 1:
        notes.append("The designs do not share one task space (kinematics family, d, unit): "
                     "each panel overlays only the designs of its task space.")
    missing = [s.name for s, P in zip(summaries, polys) if P is None]
    if missing:
        notes.append("No S_v (rank A < n): " + ", ".join(missing) + ".")
    return "\n".join(notes)


#: An S_v whose largest vertex norm is below this fraction of the largest in its
#: panel is hard to see in the overlay: the caption says so.
SMALL_SV = 0.2


def sv_scale_notes(designs: Sequence[Any], summaries: Sequence[Summary],
                   polytopes: Sequence[Polytope | None] | None = None) -> str:
    """A sentence for each S_v overlaid (same task space) with one at least
    1/:data:`SMALL_SV` times larger, which it then looks like a dot beside;
    "" when every overlaid S_v is drawn at a readable size.

    Parameters
    ----------
    designs : sequence of Design
        The designs of :func:`sv_figure`.
    summaries : sequence of Summary
        Their :func:`summary`.
    polytopes : sequence of Polytope or None, optional
        Their S_v (default: :func:`velocity_polytopes`).

    Returns
    -------
    str
        E.g. "In the finger3 panel, S_v of A (v_max 0.5 mm/s) is 30x smaller
        than that of B (v_max 15 mm/s): read its size from Table 3."
    """
    polys = velocity_polytopes(designs, summaries) if polytopes is None else polytopes
    groups: dict[tuple, list] = {}
    for d, s, P in zip(designs, summaries, polys):
        if P is not None and len(P.vertices):
            groups.setdefault(task_space(d, s.speed_unit), []).append((s, P.v_max))
    notes = []
    for (model, _dim, unit), items in groups.items():
        big, top = max(items, key=lambda it: it[1])
        for s, size in items:
            if size < SMALL_SV * top:
                ratio = top / size if size > 0 else float("inf")
                notes.append(f"In the {model} panel, S_v of {s.name} (v_max {size:.4g} {unit}) is "
                             f"{ratio:.0f}x smaller than that of {big.name} (v_max {top:.4g} {unit}) "
                             "and nearly a dot on their common scale: read its size from Table 3.")
    return " ".join(notes)


def sv_figure(designs: Sequence[Any], summaries: Sequence[Summary],
              polytopes: Sequence[Polytope | None] | None = None) -> tuple[plt.Figure, bool]:
    """S_v of the designs overlaid, one panel per task space (:func:`task_space`,
    two panels a row), one legend below; the figure says when the task spaces
    differ. Returns (figure, whether they all share one task space). Designs
    without S_v (rank A < n) are named in it."""
    from .figures import axes3d, label_velocity_plane, velocity_labels

    polys = velocity_polytopes(designs, summaries) if polytopes is None else polytopes
    groups: dict[tuple, list] = {}
    for k, (d, s, P) in enumerate(zip(designs, summaries, polys)):
        if P is not None:
            groups.setdefault(task_space(d, s.speed_unit), []).append((k, s, P))
    shared = len(groups) == 1 and all(P is not None for P in polys)
    cols = min(2, max(len(groups), 1))
    rows = -(-max(len(groups), 1) // cols)
    spare = rows * cols > len(groups)
    fig = plt.figure(figsize=(3.4 * cols if cols > 1 else 4.4,
                              3.5 * rows + (0.4 if spare else 0.25 * len(designs) + 0.4)),
                     layout="constrained")
    handles = []
    for g, ((model, dim, unit), items) in enumerate(groups.items()):
        title = f"{model} fingers, tip in {dim}-D"
        if dim == 3:
            ax = axes3d(fig, (rows, cols, g + 1), velocity_labels(unit), title)
        else:
            ax = fig.add_subplot(rows, cols, g + 1)
            ax.set_title(title)
            label_velocity_plane(ax, unit)
        handles += _sv_panel(ax, items, dim)
        if dim == 3:
            views.attach(fig, _sv_view(title, unit, items))
    handles.sort(key=lambda h: [s.name for s in summaries].index(h.get_label().split(": $v_a$")[0]))
    if spare:  # an empty cell of the grid holds the legend
        ax = fig.add_subplot(rows, cols, rows * cols)
        ax.axis("off")
        ax.legend(handles=handles, loc="center", frameon=False, fontsize=8)
    else:
        fig.legend(handles=handles, loc="outside lower center", ncol=1, frameon=False, fontsize=8)
    notes = _sv_notes(groups, summaries, polys)
    if notes:
        fig.suptitle(balanced_wrap(notes, fig.get_figwidth()), fontsize=8)
    return fig, shared


def compare_map(design: Any, points: int = 21, span_deg: float = 60.0) -> VaMap:
    """The v_a map of one design for the comparison: its full grid for 2
    joints, else the slice of :func:`.figures.va_map` (an adjacent pair of
    the joints v_a depends on, through the working configuration) over which
    v_a varies most."""
    M = va_map(design, points=points, span_deg=span_deg)
    k = int(np.argmax([np.ptp(Z) for Z in M.values]))
    Z, (gi, gj), (i, j) = M.values[k], M.grids[k], M.pairs[k]
    a, b = best_cell(Z, gi, gj, M.q_work[i], M.q_work[j], i in M.still, j in M.still)
    best_q = np.array(M.q_work, dtype=float)
    best_q[i], best_q[j] = gi[a], gj[b]
    return VaMap([(i, j)], [(gi, gj)], [Z], M.q_work, best_q, float(Z[a, b]), M.work_va,
                 M.ranges, M.from_limits, M.still)


def maps_figure(maps: Sequence[VaMap | None], summaries: Sequence[Summary]) -> plt.Figure:
    """The designs' v_a maps, three a row, one block of rows per task space
    (:func:`space`: a planar and a spatial v_a are not the same measure), each
    block on its own colour scale (0 to its largest v_a) with its colour bar;
    star: best point, circle: working configuration."""
    items = [(M, s) for M, s in zip(maps, summaries) if M is not None]
    groups = [[(M, s) for M, s in items if space(s) == key] for key in _spaces([s for _, s in items])]
    cols = min(3, max(len(g) for g in groups))
    blocks = [-(-len(g) // cols) for g in groups]
    fig, axes = plt.subplots(sum(blocks), cols, figsize=(2.1 * cols + 0.9, 2.5 * sum(blocks) + 0.2),
                             squeeze=False, layout="constrained")
    row = 0
    for group, nrows in zip(groups, blocks):
        block = axes[row:row + nrows].ravel()
        row += nrows
        _maps_block(fig, block, group)
    return fig


def _maps_block(fig: plt.Figure, block: np.ndarray, group: Sequence[tuple[VaMap, Summary]]) -> None:
    """The maps of one task space on its axes ``block``, one colour scale and bar."""
    vmax = max(float(np.max(M.values[0])) for M, _ in group) or 1.0
    im = None
    for ax, (M, s) in zip(block, group):
        (i, j), (gi, gj), Z = M.pairs[0], M.grids[0], M.values[0]
        im = ax.pcolormesh(np.degrees(gi), np.degrees(gj), Z.T, shading="nearest", cmap="viridis",
                           vmin=0, vmax=vmax, rasterized=True)
        ax.plot(*np.degrees([M.best_q[i], M.best_q[j]]), "*", ms=11, mfc="#E69F00", mec="k",
                mew=0.8, clip_on=False, zorder=7)
        ax.plot(*np.degrees([M.q_work[i], M.q_work[j]]), "o", ms=6, mfc="w", mec="k", clip_on=False,
                zorder=6)
        ax.set_title(wrap_name(s.name, 24), fontsize=8)
        ax.set_xlabel(f"$q_{i + 1}$ [deg]")
        ax.set_ylabel(f"$q_{j + 1}$ [deg]")
        ax.grid(False)
    for ax in block[len(group):]:
        ax.set_visible(False)
    key = space(group[0][1])
    cb = fig.colorbar(im, ax=list(block), shrink=0.9, pad=0.02)
    cb.set_label(f"$v_a$ [{key[1]}], {space_label(key)}", fontsize=8)


__all__ = ["Summary", "summary", "COLUMNS", "FORCE_COLUMNS", "force_rows", "STRUCTURE_COLUMNS", "VELOCITY_COLUMNS", "table_rows", "labels", "wrap_name", "space", "space_label", "ranking",
           "ranking_rows", "best", "best_by_space", "headline", "speeds_figure",
           "task_space", "velocity_polytopes", "sv_figure", "sv_scale_notes", "SMALL_SV", "compare_map", "maps_figure"]
