"""Design comparison (``tendon report compare D1 D2 ...``): the key numbers of
several designs side by side, from one :func:`tendon.analyze` call each."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..analysis import analyze
from .figures import COLORS, plt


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
                   len(sv["facets"]) if "facets" in sv else None)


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


def table_rows(summaries: Sequence[Summary], columns: Sequence[tuple[str, str]] = COLUMNS,
               ) -> list[list[str]]:
    """One row per design: its label, then ``columns``."""
    return [[s.name] + [_fmt(getattr(s, attr), attr) for _, attr in columns] for s in summaries]


def ranking(summaries: Sequence[Summary]) -> list[Summary]:
    """The designs by v_a, largest first; the uncontrollable ones last (in
    their given order), whatever their v_a."""
    ok = sorted((s for s in summaries if s.controllable and s.v_a is not None),
                key=lambda s: -s.v_a)
    return ok + [s for s in summaries if s not in ok]


def best(summaries: Sequence[Summary], attr: str = "v_a") -> Summary | None:
    """The controllable design with the largest ``attr`` (None if none has one)."""
    ok = [s for s in summaries if s.controllable and getattr(s, attr) is not None]
    return max(ok, key=lambda s: getattr(s, attr)) if ok else None


def speeds_figure(summaries: Sequence[Summary]) -> plt.Figure:
    """v_a and v_max of each design as bars (each in its design's speed unit);
    an uncontrollable design's bars are hatched."""
    k = len(summaries)
    fig, ax = plt.subplots(figsize=(min(7.5, 2.2 + 1.1 * k), 2.8))
    x = np.arange(k)
    for off, attr, color, label in ((-0.2, "v_a", COLORS[0], "v_a"),
                                    (0.2, "v_max", COLORS[1], "v_max")):
        vals = [getattr(s, attr) or 0.0 for s in summaries]
        bars = ax.bar(x + off, vals, 0.38, color=color, label=label)
        for b, s in zip(bars, summaries):
            if not s.controllable:
                b.set_hatch("//")
                b.set_alpha(0.5)
    ax.set_xticks(x, [f"{s.name}\n[{s.speed_unit}]" for s in summaries], fontsize=7,
                  rotation=20 if k > 3 else 0, ha="right" if k > 3 else "center")
    ax.set_yscale("log")
    ax.set_ylabel("speed (log scale)")
    ax.legend()
    return fig


__all__ = ["Summary", "summary", "COLUMNS", "STRUCTURE_COLUMNS", "VELOCITY_COLUMNS", "table_rows", "ranking", "best", "speeds_figure"]
