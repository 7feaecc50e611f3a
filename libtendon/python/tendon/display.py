r"""Rich display in notebooks: the HTML behind each result's ``_repr_html_``.

A result shows as a compact table of the quantities that matter (with their
units and the paper's equation numbers) and, when it has a picture, a small
inline SVG beside it: a 2-D polygon or ellipse as it is, a 3-D polytope,
ellipsoid or finger projected orthographically from the reports' default
view. Only the standard library and numpy are used, so this stays in the core
(no matplotlib); every string that reaches the markup is escaped, and the SVG
is well-formed XML.
"""

from __future__ import annotations

import html
import math
from typing import Any, Iterable, Sequence

import numpy as np

#: Fill and line colours (Okabe-Ito, as the report figures).
BLUE, ORANGE, GREEN, GREY = "#0072B2", "#D55E00", "#009E73", "#555555"
#: The reports' 3-D view: elevation and azimuth [deg] (matplotlib's convention).
VIEW = (22.0, -58.0)
#: Side of the inline pictures [px].
SIZE = 180
_STYLE = ("display:flex;gap:1.2em;align-items:flex-start;flex-wrap:wrap;"
          "font-family:sans-serif;font-size:0.85em")


def esc(x: Any) -> str:
    """Any value as text safe inside HTML and XML."""
    return html.escape(str(x), quote=True)


def num(x: float, digits: int = 6) -> str:
    """A number to ``digits`` significant digits; inf and nan as words."""
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.{digits}g}"


def vec(v: Iterable[float], digits: int = 4) -> str:
    return "(" + ", ".join(num(x, digits) for x in v) + ")"


def labels(prefix: str, indices: Iterable[int]) -> str:
    """0-based indices as the paper's 1-based names: [0, 2] -> 's1, s3'."""
    return ", ".join(f"{prefix}{i + 1}" for i in indices)


def verdict(ok: bool, yes: str = "yes", no: str = "no") -> str:
    """A yes/no cell, coloured; the word carries the meaning in greyscale."""
    color = GREEN if ok else ORANGE
    return f'<b style="color:{color}">{esc(yes if ok else no)}</b>'


Row = tuple[str, str]


def row(name: str, value: Any, unit: str | None = None) -> Row:
    """A table row of escaped text: (quantity, value [unit])."""
    text = esc(value) + (f" {esc(unit)}" if unit else "")
    return esc(name), text


def table(title: str, rows: Sequence[Row], svg: str = "") -> str:
    """The display of one result: a titled two-column table of
    (quantity, value) rows, already escaped (see :func:`row`), and the
    picture beside it."""
    body = "".join(f'<tr><th style="text-align:left">{k}</th><td style="text-align:left">{v}</td></tr>'
                   for k, v in rows)
    tab = (f'<table class="tendon-table"><caption style="text-align:left;font-weight:bold">'
           f"{esc(title)}</caption><tbody>{body}</tbody></table>")
    return f'<div class="tendon-repr" style="{_STYLE}">{tab}{svg}</div>'


# ---------------------------------------------------------------- projections

def screen_axes(view: tuple[float, float] = VIEW) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, up, towards the viewer): the unit vectors of an orthographic
    camera at elevation and azimuth ``view`` [deg], as matplotlib's 3-D axes
    place it."""
    el, az = np.radians(view)
    right = np.array([-np.sin(az), np.cos(az), 0.0])
    up = np.array([-np.cos(az) * np.sin(el), -np.sin(az) * np.sin(el), np.cos(el)])
    toward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    return right, up, toward


def project(points: np.ndarray, view: tuple[float, float] = VIEW) -> np.ndarray:
    """k x 3 points as k x 2 screen coordinates (2-D points unchanged)."""
    P = np.asarray(points, dtype=float).reshape(len(points), -1)
    if P.shape[1] == 2:
        return P
    right, up, _ = screen_axes(view)
    return np.column_stack([P @ right, P @ up])


class Canvas:
    """An SVG picture of a region of the plane: data coordinates (y up) are
    mapped onto a square of :data:`SIZE` px with a margin, one scale for
    both axes so shapes keep their proportions."""

    def __init__(self, points: np.ndarray, title: str, size: int = SIZE) -> None:
        P = np.asarray(points, dtype=float).reshape(-1, 2)
        P = P[np.all(np.isfinite(P), axis=1)] if P.size else np.zeros((1, 2))
        lo, hi = (P.min(axis=0), P.max(axis=0)) if len(P) else (np.zeros(2), np.ones(2))
        span = float(max(hi - lo)) or 1.0
        self.size, self.pad = size, 0.08 * size
        self.scale = (size - 2 * self.pad) / span
        self.mid = (lo + hi) / 2
        self.parts: list[str] = [f"<title>{esc(title)}</title>"]

    def xy(self, p: Sequence[float]) -> str:
        x = self.size / 2 + (p[0] - self.mid[0]) * self.scale
        y = self.size / 2 - (p[1] - self.mid[1]) * self.scale
        return f"{x:.2f},{y:.2f}"

    def polygon(self, pts: np.ndarray, fill: str, stroke: str, opacity: float = 0.2,
                tip: str | None = None, width: float = 1.0, closed: bool = True) -> None:
        kind = "polygon" if closed else "polyline"
        inner = f"<title>{esc(tip)}</title>" if tip else ""
        self.parts.append(f'<{kind} points="{" ".join(self.xy(p) for p in pts)}" fill="{fill}" '
                          f'fill-opacity="{opacity:g}" stroke="{stroke}" stroke-width="{width:g}" '
                          f'stroke-linejoin="round">{inner}</{kind}>')

    def dot(self, p: Sequence[float], color: str, r: float = 2.0, tip: str | None = None,
            stroke: str = "none") -> None:
        x, y = self.xy(p).split(",")
        inner = f"<title>{esc(tip)}</title>" if tip else ""
        self.parts.append(f'<circle cx="{x}" cy="{y}" r="{r:g}" fill="{color}" stroke="{stroke}">'
                          f"{inner}</circle>")

    def circle(self, centre: Sequence[float], radius: float, color: str, tip: str) -> None:
        x, y = self.xy(centre).split(",")
        self.parts.append(f'<circle cx="{x}" cy="{y}" r="{radius * self.scale:.2f}" fill="none" '
                          f'stroke="{color}" stroke-dasharray="4 2" stroke-width="1.2">'
                          f"<title>{esc(tip)}</title></circle>")

    def svg(self) -> str:
        s = self.size
        return (f'<svg xmlns="http://www.w3.org/2000/svg" class="tendon-svg" width="{s}" '
                f'height="{s}" viewBox="0 0 {s} {s}" role="img">{"".join(self.parts)}</svg>')


def ring(points: np.ndarray) -> np.ndarray:
    """2-D points in counter-clockwise order about their centroid."""
    c = points.mean(axis=0)
    return points[np.argsort(np.arctan2(points[:, 1] - c[1], points[:, 0] - c[0]))]


def facet_rings(vertices: np.ndarray, normals: np.ndarray,
                facet_vertices: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Each facet of a 3-D polytope as its vertices in cyclic order."""
    out = []
    for f, idx in enumerate(facet_vertices):
        pts = vertices[np.asarray(idx, dtype=np.intp)]
        c, nrm = pts.mean(axis=0), normals[f]
        u = pts[0] - c - nrm * (nrm @ (pts[0] - c))
        u /= np.linalg.norm(u) or 1.0
        w = np.cross(nrm, u)
        out.append(pts[np.argsort(np.arctan2((pts - c) @ w, (pts - c) @ u))])
    return out


def polytope_svg(P: Any, prefix: str, ball: float, ball_name: str, color: str = GREEN) -> str:
    """A 2-D polytope as its polygon, a 3-D one projected (facets back to
    front, the closest facet to the origin in orange), vertices marked and
    named in their tooltips, and the inscribed ball's outline (its
    projection is a circle of the same radius)."""
    V = np.asarray(P.vertices, dtype=float)
    if len(V) == 0 or V.shape[1] not in (2, 3) or not np.all(np.isfinite(V)):
        return ""
    S = project(V)
    cv = Canvas(np.vstack([S, [[ball, ball], [-ball, -ball]]]) if ball > 0 else S,
                f"{len(V)} vertices, seen from the reports' view")
    if V.shape[1] == 2 or P.flat or len(P.offsets) == 0:
        cv.polygon(ring(S) if len(S) > 2 else S, color, color, tip="the polytope")
    else:
        closest = int(np.argmin(P.offsets))
        _, _, toward = screen_axes()
        rings = facet_rings(V, np.asarray(P.normals), P.facet_vertices)
        order = np.argsort([r.mean(axis=0) @ toward for r in rings])
        for f in order:
            near = f == closest
            cv.polygon(project(rings[f]), ORANGE if near else color, ORANGE if near else color,
                       opacity=0.35 if near else 0.12, width=1.4 if near else 0.8,
                       tip=f"facet {f + 1}: distance {num(P.offsets[f])}"
                           + (" (closest)" if near else ""))
    if ball > 0:
        cv.circle((0.0, 0.0), ball, ORANGE, f"{ball_name} = {num(ball)}")
    for i, (p, v) in enumerate(zip(S, V)):
        cv.dot(p, "#000000", tip=f"{prefix}{i + 1} {vec(v)}")
    return cv.svg()


def ellipse_outline(shape: np.ndarray, k: int = 97) -> np.ndarray:
    """The outline of x = shape @ (unit sphere or circle) on the screen: for
    3-D the projection of an ellipsoid, the ellipse of M M^T seen through
    the camera's two screen axes."""
    M = np.asarray(shape, dtype=float)
    if M.shape[0] == 3:
        right, up, _ = screen_axes()
        M = np.vstack([right, up]) @ M
    C = M @ M.T
    w, U = np.linalg.eigh(C)
    t = np.linspace(0, 2 * np.pi, k)
    return (U @ np.diag(np.sqrt(np.maximum(w, 0))) @ np.vstack([np.cos(t), np.sin(t)])).T


def ellipsoid_svg(E: Any) -> str:
    """An ellipse (2-D), or the outline of a projected ellipsoid (3-D), with
    its principal axes."""
    radii = np.asarray(E.radii, dtype=float)
    if len(radii) not in (2, 3) or not np.all(np.isfinite(radii)):
        return ""
    shape = np.asarray(E.axes) @ np.diag(radii)
    out = ellipse_outline(shape)
    cv = Canvas(np.vstack([out, -out]), "the ellipsoid, from the reports' view")
    cv.polygon(out, BLUE, BLUE, opacity=0.18, width=1.2, tip="semi-axes " + vec(radii))
    for k in range(len(radii)):
        a = project(np.vstack([-shape[:, k], shape[:, k]]))
        cv.polygon(a, "none", GREY, width=0.7, closed=False, tip=f"semi-axis {k + 1}: {num(radii[k])}")
    return cv.svg()


def finger_svg(points: np.ndarray, unit: str) -> str:
    """The finger's links and joints (joint_positions' rows), projected
    when spatial; the tip in orange."""
    S = project(points)
    cv = Canvas(np.vstack([S, [[0.0, 0.0]]]), "the finger at its configuration")
    cv.polygon(S, "none", BLUE, width=3.0, closed=False, tip="links")
    for j, (p, v) in enumerate(zip(S[:-1], points[:-1])):
        cv.dot(p, "#ffffff", r=3.5, tip=f"q{j + 1} at {vec(v)} {unit}", stroke="#000000")
    cv.dot(S[-1], ORANGE, r=3.0, tip=f"tip at {vec(points[-1])} {unit}")
    return cv.svg()


#: Viridis at five stops, interpolated linearly (the reports' map colours).
_VIRIDIS = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]])


def _colour(t: float) -> str:
    if not math.isfinite(t):
        return "#ffffff"
    x = min(max(t, 0.0), 1.0) * (len(_VIRIDIS) - 1)
    i = min(int(x), len(_VIRIDIS) - 2)
    c = _VIRIDIS[i] + (x - i) * (_VIRIDIS[i + 1] - _VIRIDIS[i])
    return "#" + "".join(f"{int(round(v)):02x}" for v in c)


def heatmap_svg(Z: np.ndarray, name: str, most: int = 48) -> str:
    """A 2-D grid of values as coloured cells (row i of Z at the bottom),
    at most ``most`` cells a side (sampled evenly); 0 to the largest value."""
    Z = np.asarray(Z, dtype=float)
    if Z.ndim != 2 or Z.size < 2:
        return ""
    rows = np.unique(np.linspace(0, Z.shape[0] - 1, min(most, Z.shape[0])).round().astype(int))
    cols = np.unique(np.linspace(0, Z.shape[1] - 1, min(most, Z.shape[1])).round().astype(int))
    sub = Z[np.ix_(rows, cols)]
    top = float(np.nanmax(sub)) if np.any(np.isfinite(sub)) else 0.0
    cw, ch = SIZE / len(cols), SIZE / len(rows)
    cells = [f"<title>{esc(name)} over the first two grid axes, 0 (dark) to {num(top)} "
             "(light)</title>"]
    for a in range(len(rows)):
        for b in range(len(cols)):
            v = sub[a, b]
            cells.append(f'<rect x="{b * cw:.2f}" y="{SIZE - (a + 1) * ch:.2f}" width="{cw + 0.05:.2f}" '
                         f'height="{ch + 0.05:.2f}" fill="{_colour(v / top if top > 0 else 0.0)}">'
                         f"<title>{esc(name)}[{rows[a]}, {cols[b]}] = {num(v)}</title></rect>")
    return (f'<svg xmlns="http://www.w3.org/2000/svg" class="tendon-svg" width="{SIZE}" '
            f'height="{SIZE}" viewBox="0 0 {SIZE} {SIZE}" role="img">{"".join(cells)}</svg>')


# ---------------------------------------------------------------- one per result type

#: What the polytopes' numbers are in: they carry no unit of their own.
SPEED_UNIT = "units of the speed limits"
FORCE_UNIT = "units of the tension limits"


def polytope_html(P: Any) -> str:
    """A velocity polytope: S_s (it knows its independent tendons) or S_v."""
    tendon_space = bool(P.independent)
    name = "tendon-velocity polytope S_s" if tendon_space else "velocity polytope S_v"
    shape = (f"flat (affine dimension {P.affine_dim}): a singular configuration" if P.flat
             else f"{len(P.offsets)}")
    rows = [row("dimension", P.dim), row("vertices", len(P.vertices)), row("facets", shape)]
    if tendon_space:
        rows.append(row("coordinates (independent tendons)", labels("s", P.independent)))
    rows += [row("v_a, inscribed ball radius (eq. 17)", num(P.v_a)),
             row("v_max, largest vertex norm", num(P.v_max))]
    if len(P.offsets):
        rows.append(row("closest facet", f"facet {int(np.argmin(P.offsets)) + 1}, "
                                         f"distance {num(float(np.min(P.offsets)))}"))
    rows.append(row("unit", SPEED_UNIT + (" (tendon speeds)" if tendon_space else
                                          " mapped by J (fingertip velocities)")))
    prefix = "t" if tendon_space else "p"
    return table(f"Polytope: {name}", rows, polytope_svg(P, prefix, P.v_a, "v_a"))


def force_polytope_html(F: Any) -> str:
    shape = ("empty" if F.empty else "unbounded (singular configuration)" if not F.bounded
             else f"flat (affine dimension {F.affine_dim})" if F.flat else f"{len(F.offsets)}")
    rows = [row("dimension", F.dim), row("vertices", len(F.vertices)), row("facets", shape),
            row("origin", F.origin),
            row("f_a, inscribed ball radius", num(F.f_a)),
            row("f_max, largest vertex norm", num(F.f_max)),
            row("capacity margin", num(F.capacity_margin)),
            row("unit", FORCE_UNIT + " (tip forces)")]
    picture = polytope_svg(F, "f", F.f_a, "f_a", BLUE) if F.bounded and not F.empty else ""
    return table("ForcePolytope F", rows, picture)


def ellipsoid_html(E: Any, title: str, unit: str) -> str:
    rows = [row("dimension d", len(E.radii)), row("rank", E.rank),
            row("semi-axes", vec(E.radii, 6), unit), row("volume", num(E.volume)),
            row("condition (largest / smallest semi-axis)", num(E.condition))]
    return table(title, rows, ellipsoid_svg(E))


def isotropy_html(I: Any) -> str:
    rows = [(esc("isotropic (eq. 10)"), verdict(I.isotropic)), row("c", num(I.c)),
            row("relative residual", num(I.residual, 3)), row("tolerance", num(I.tol, 3)),
            row("unit of c", "fingertip speed per unit tendon-speed norm")]
    return table("Isotropy", rows)


def structure_html(R: Any) -> str:
    t = "none" if R.tension_vector is None else vec(R.tension_vector, 4)
    rows = [(esc("controllable (section 2)"), verdict(R.controllable)), row("rank A", R.rank),
            row("positive tension t, Aᵀt = 0", t),
            row("tension margin min t / mean t", num(R.tension_margin, 4)),
            (esc("routing over consecutive joints"), verdict(R.contiguous)),
            (esc("pseudo-triangular (eq. 3)"), verdict(R.pseudo_triangular, no="no (not required)"))]
    if R.reasons:
        items = "".join(f"<li>{esc(r)}</li>" for r in R.reasons)
        rows.append((esc("why not"), f'<ul style="margin:0;padding-left:1.2em">{items}</ul>'))
    return table("StructureReport", rows)


def matrix_text(A: np.ndarray, digits: int = 4) -> str:
    return "[" + "; ".join(", ".join(num(x, digits) for x in r) for r in np.asarray(A)) + "]"


def design_html(d: Any, points: np.ndarray | None) -> str:
    """A design; ``points`` are its joint positions at q (None: no picture)."""
    m, n = d.A.shape
    scale = 180 / np.pi if d.angle_unit == "deg" else 1.0
    rows = [row("name", d.name), row("source", d.source), row("kinematics", d.kinematics[0]),
            row("joints n, tendons m", f"{n}, {m}"),
            row("configuration q", vec(np.asarray(d.q) * scale), d.angle_unit),
            row("structure matrix A", matrix_text(d.A) if m * n <= 64 else f"{m} x {n}", d.length_unit)]
    if d.s_max is not None:
        rows.append(row("speed limits s_max", vec(d.s_max), d.speed_unit))
    if d.s_min is not None:
        rows.append(row("speed limits s_min", vec(d.s_min), d.speed_unit))
    if d.t_max is not None:
        lo = "0" if d.t_min is None else vec(d.t_min)
        rows.append(row("tension limits", f"{lo} .. {vec(d.t_max)}", d.tension_unit))
    if d.q_min is not None:
        rows.append(row("joint limits", f"{vec(np.asarray(d.q_min) * scale)} .. "
                                        f"{vec(np.asarray(d.q_max) * scale)}", d.angle_unit))
    rows += [row("units", f"length {d.length_unit}, time {d.time_unit}")]
    rows += [row("missing", line) for line in getattr(d, "missing", ())]
    picture = "" if points is None else finger_svg(points, d.length_unit)
    return table(f"Design {d.name}", rows, picture)


def map_html(M: Any, measures: Sequence[str]) -> str:
    """A dexterity map: per computed measure its range and where it peaks."""
    rows = [row("configurations", f"{M.v_a.size}, grid shape {tuple(M.v_a.shape)}")]
    for name in measures:
        values = getattr(M, name)
        if values is None or values.size == 0 or np.all(np.isnan(values)):
            continue
        flat = values.reshape(-1)
        k = int(np.nanargmax(flat))
        q = M.Q.reshape(-1, M.Q.shape[-1])[k]
        rows.append(row(name, f"{num(np.nanmin(flat))} .. {num(flat[k])}, largest at q = "
                              f"{vec(np.degrees(q), 4)} deg"))
    rows.append(row("units", "v_a: of the speed limits; f_a: of the tension limits; "
                             "volume: (v_a's unit)^d"))
    picture = heatmap_svg(M.v_a, "v_a") if not np.all(np.isnan(M.v_a)) else ""
    return table("DexterityMap", rows, picture)


def result_html(title: str, fields: Sequence[tuple[str, Any, str | None]],
                feasible: bool | None = None) -> str:
    """An optimiser's result: its verdict (when it has one), then
    (name, value, unit) rows; arrays are written as vectors."""
    rows: list[Row] = []
    if feasible is not None:
        rows.append((esc("feasible"), verdict(feasible)))
    for name, value, unit in fields:
        if value is None:
            continue
        text = (vec(value, 6) if isinstance(value, np.ndarray) and value.ndim == 1
                else matrix_text(value) if isinstance(value, np.ndarray)
                else num(value) if isinstance(value, float) else value)
        rows.append(row(name, text, unit))
    return table(title, rows)


__all__ = ["esc", "num", "vec", "labels", "verdict", "row", "table", "screen_axes", "project",
           "Canvas", "ring", "facet_rings", "polytope_svg", "ellipse_outline", "ellipsoid_svg",
           "finger_svg", "heatmap_svg", "polytope_html", "force_polytope_html",
           "ellipsoid_html", "isotropy_html", "structure_html", "design_html", "map_html",
           "result_html", "VIEW", "SIZE"]
