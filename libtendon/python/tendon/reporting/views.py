"""Interactive 3-D views in the HTML reports (plotly, the ``views`` extra).

Each 3-D report figure also gets a view the reader can turn, zoom and hover:
a polytope's facets (hover: the facet's distance h from the origin, the
closest one in orange since its distance is v_a or f_a), its edges and
labelled vertices (hover: label and coordinates), the inscribed ball, an
ellipsoid, a finger. The figure functions describe their views as data
(:func:`attach`), and :func:`tendon.reporting.figures.show` renders them
below the static figure, each in an element of class ``tendon-3d`` with a
fixed id, so two renders are byte-identical. The report's HTML then gets
plotly's offline bundle once (:func:`inline_bundle`): nothing is loaded from
the network. The print stylesheet hides the views; the PDF keeps the static
matplotlib figures.

Without plotly installed :func:`available` is False and the reports carry
the static figures only. The core never imports this module.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from ..display import esc, facet_rings, screen_axes

#: Colours as the static figures' (Okabe-Ito).
ORANGE, CLOSEST = "#D55E00", "#E69F00"
#: Where the camera starts: the static figures' view (elevation, azimuth [deg]).
START_VIEW = (22.0, -58.0)
NOTE = "Interactive view: drag to turn, scroll to zoom, hover a vertex or a facet."
#: Comments around each view and the bundle's script tag, so that the page the
#: PDF is printed from can leave them out (:func:`without_views`).
START, END = "<!--tendon-3d-->", "<!--/tendon-3d-->"
BUNDLE_TAG = '<script type="text/javascript" id="tendon-plotly">'


def available() -> bool:
    """Whether plotly (the ``views`` extra) can be imported."""
    try:
        import plotly  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class Part:
    """One thing a view shows: ``kind`` is "polytope" (a Polytope or
    ForcePolytope: facets, edges, vertices), "ball" (radius ``obj``),
    "ellipsoid" (an Ellipsoid) or "finger" (joint positions, n+1 x 3)."""

    kind: str
    obj: Any
    name: str
    color: str = "#009E73"
    labels: Sequence[str] | None = None
    unit: str = ""
    #: a polytope's closest facets in orange (where their distance is v_a or f_a)
    highlight: bool = True


@dataclass(frozen=True)
class View:
    title: str
    axes: tuple[str, str, str]  #: axis titles with their units
    parts: tuple[Part, ...] = field(default_factory=tuple)


def attach(fig: Any, *views: View) -> None:
    """Let a matplotlib figure carry the views of what it draws, rendered
    by :func:`tendon.reporting.figures.show` beside it."""
    fig.tendon_views = [*getattr(fig, "tendon_views", []), *views]


def polytope_view(P: Any, title: str, axes: Sequence[str], prefix: str, unit: str,
                  color: str, ball_name: str | None, labels: Sequence[str] | None = None) -> View:
    """A view of a 3-D polytope with its inscribed ball (when ``ball_name``
    and a positive radius) and vertices named ``prefix``1.. (or ``labels``)."""
    names = list(labels) if labels is not None else [f"{prefix}{i + 1}" for i in range(len(P.vertices))]
    parts = [Part("polytope", P, title, color, names, unit, highlight=bool(ball_name))]
    r = float(P.inscribed_radius)
    if ball_name and r > 0:
        parts.append(Part("ball", r, f"ball {ball_name} = {r:.4g} {unit}", ORANGE, unit=unit))
    return View(title, tuple(axes), tuple(parts))


def velocity_axes(unit: str) -> tuple[str, str, str]:
    return tuple(f"v{c} [{unit}]" for c in "xyz")


def tendon_axes(independent: Sequence[int], unit: str) -> tuple[str, ...]:
    """ṡ_i [unit] of the independent tendons, 1-based as the paper."""
    return tuple(f"\u1e61{i + 1} [{unit}]" for i in independent)


def force_axes(unit: str) -> tuple[str, str, str]:
    return tuple(f"f{c} [{unit}]" for c in "xyz")


def _num(x: float) -> float:
    """Six significant digits: the views' data stay small and print the same."""
    return float(f"{float(x):.6g}")


def _nums(a: np.ndarray) -> list[float]:
    return [_num(x) for x in np.asarray(a, dtype=float).ravel()]


def _coords(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.4g}" for x in v) + ")"


def _polytope_traces(part: Part) -> list[dict]:
    """Facets (one mesh, each facet with its own vertex copies so that
    hovering shows its distance), the closest facets, edges and vertices."""
    P, unit = part.obj, part.unit
    V = np.asarray(P.vertices, dtype=float)
    rings = facet_rings(V, np.asarray(P.normals), P.facet_vertices)
    h = np.asarray(P.offsets, dtype=float)
    closest = (set(np.flatnonzero(h <= h.min() + 1e-9 * max(1.0, abs(h.min()))).tolist())
               if len(h) and part.highlight else set())
    traces = []
    for near in (False, True):
        xyz, tri, tips = [], [], []
        for f, ring in enumerate(rings):
            if (f in closest) != near:
                continue
            base = len(xyz)
            xyz += ring.tolist()
            tri += [(base, base + j, base + j + 1) for j in range(1, len(ring) - 1)]
            tip = f"facet {f + 1}: distance h = {h[f]:.4g} {unit}" + (" (closest)" if near else "")
            tips += [tip] * len(ring)
        if not tri:
            continue
        X, T = np.array(xyz), np.array(tri)
        traces.append(dict(type="mesh3d", x=_nums(X[:, 0]), y=_nums(X[:, 1]), z=_nums(X[:, 2]),
                           i=T[:, 0].tolist(), j=T[:, 1].tolist(), k=T[:, 2].tolist(),
                           color=CLOSEST if near else part.color, opacity=0.4 if near else 0.18,
                           flatshading=True, hovertext=tips, hoverinfo="text", showlegend=True,
                           name=(f"closest facet{'s' if len(closest) > 1 else ''} ({len(closest)}, "
                                 f"h = {h.min():.4g})") if near else f"{part.name}: facets"))
    ex, ey, ez = [], [], []
    for ring in rings:
        loop = np.vstack([ring, ring[:1]])
        ex += _nums(loop[:, 0]) + [None]
        ey += _nums(loop[:, 1]) + [None]
        ez += _nums(loop[:, 2]) + [None]
    traces.append(dict(type="scatter3d", mode="lines", x=ex, y=ey, z=ez, hoverinfo="skip",
                       line=dict(color=part.color, width=3), showlegend=False, name="edges"))
    labels = list(part.labels or [])
    traces.append(dict(type="scatter3d", mode="markers+text", x=_nums(V[:, 0]), y=_nums(V[:, 1]),
                       z=_nums(V[:, 2]), text=labels, textposition="top center",
                       hovertext=[f"{lab} {_coords(v)} {unit}" for lab, v in zip(labels, V)],
                       hoverinfo="text", marker=dict(size=3, color="#000000"),
                       textfont=dict(size=10), name=f"{part.name}: vertices"))
    return traces


def _surface(shape: np.ndarray, part: Part, tip: str) -> dict:
    """The surface x = shape @ (unit sphere) as a mesh."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25)[:-1], np.linspace(0, np.pi, 13))
    S = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)]).reshape(3, -1)
    X = (shape @ S).T
    rows, cols = u.shape
    tri = []
    for a in range(rows - 1):
        for b in range(cols):
            p, q = a * cols + b, a * cols + (b + 1) % cols
            tri += [(p, q, p + cols), (q, q + cols, p + cols)]
    T = np.array(tri)
    return dict(type="mesh3d", x=_nums(X[:, 0]), y=_nums(X[:, 1]), z=_nums(X[:, 2]),
                i=T[:, 0].tolist(), j=T[:, 1].tolist(), k=T[:, 2].tolist(), color=part.color,
                opacity=0.3, hovertext=tip, hoverinfo="text", name=part.name, showlegend=True)


def _finger_traces(part: Part) -> list[dict]:
    pts = np.asarray(part.obj, dtype=float)
    names = [f"q{j + 1}" for j in range(len(pts) - 1)] + ["tip"]
    return [dict(type="scatter3d", mode="lines+markers+text", x=_nums(pts[:, 0]), y=_nums(pts[:, 1]),
                 z=_nums(pts[:, 2]), text=names, textposition="top center",
                 hovertext=[f"{n} {_coords(p)} {part.unit}" for n, p in zip(names, pts)],
                 hoverinfo="text", line=dict(color=part.color, width=8),
                 marker=dict(size=5, color=["#ffffff"] * (len(pts) - 1) + [ORANGE],
                             line=dict(color="#000000", width=1)), name=part.name)]


def traces(view: View) -> list[dict]:
    """The plotly traces of a view, as plain dicts."""
    out: list[dict] = []
    for part in view.parts:
        if part.kind == "polytope":
            out += _polytope_traces(part)
        elif part.kind == "ball":
            r = float(part.obj)
            out.append(_surface(r * np.eye(3), part, part.name))
        elif part.kind == "ellipsoid":
            E = part.obj
            semi = ", ".join(f"{x:.4g}" for x in E.radii)
            out.append(_surface(np.asarray(E.axes) @ np.diag(E.radii), part,
                                f"{part.name}: semi-axes {semi} {part.unit}"))
        elif part.kind == "finger":
            out += _finger_traces(part)
        else:
            raise ValueError(f"unknown view part {part.kind!r}")
    return out


def _layout(view: View) -> dict:
    _, _, toward = screen_axes(START_VIEW)
    # 2.4 scene units away: nearer, a long polytope's ends leave the frame.
    eye = dict(zip("xyz", (2.4 * toward).round(4).tolist()))
    axis = [dict(title=dict(text=t), showspikes=False) for t in view.axes]
    return dict(title=dict(text=view.title, font=dict(size=13)), height=460,
                margin=dict(l=0, r=0, t=36, b=0), paper_bgcolor="#ffffff",
                legend=dict(orientation="h", y=-0.02, font=dict(size=10)),
                scene=dict(xaxis=axis[0], yaxis=axis[1], zaxis=axis[2], aspectmode="data",
                           camera=dict(eye=eye)))


def render(view: View, div_id: str) -> str:
    """A view as HTML: an element of class ``tendon-3d`` holding the plotly
    div ``div_id`` and the call that draws it (the bundle is not included)."""
    import plotly.graph_objects as go
    import plotly.io as pio

    fig = go.Figure(data=traces(view), layout=_layout(view))
    body = pio.to_html(fig, include_plotlyjs=False, full_html=False, div_id=div_id,
                       config={"displaylogo": False, "responsive": True}, validate=True)
    return (f'{START}<div class="tendon-3d" id="{esc(div_id)}-view" data-title="{esc(view.title)}">'
            f'<p class="tendon-3d-note">{esc(NOTE)}</p>{body}</div>{END}')


def render_attached(fig: Any, base_id: str) -> str:
    """The views a figure carries (:func:`attach`), with ids ``base_id-1``,
    ``base_id-2``, ...; empty without plotly or views."""
    views = getattr(fig, "tendon_views", [])
    if not views or not available():
        return ""
    return "".join(render(v, f"{base_id}-{k + 1}") for k, v in enumerate(views))


def inline_bundle(html: str) -> str:
    """The report's HTML with plotly's offline bundle in its head, once,
    when it holds views (else unchanged)."""
    if 'class="tendon-3d"' not in html or not available():
        return html
    from plotly.offline import get_plotlyjs

    script = f"{BUNDLE_TAG}{get_plotlyjs()}</script>"
    at = html.index("</head>")
    return html[:at] + script + html[at:]


def without_views(html: str) -> str:
    """The report's HTML without its views and plotly's bundle: the page the
    PDF is printed from, which shows the static figures only (the print
    stylesheet would hide the views, but Chromium would still run plotly's
    WebGL for each one, which made printing the paper report 3.5 times slower)."""
    html = re.sub(f"{re.escape(START)}.*?{re.escape(END)}", "", html, flags=re.S)
    at = html.find(BUNDLE_TAG)
    if at < 0:
        return html
    end = html.index("</script>", at) + len("</script>")
    return html[:at] + html[end:]


__all__ = ["available", "Part", "View", "attach", "polytope_view", "velocity_axes", "tendon_axes",
           "force_axes", "traces", "render",
           "render_attached", "inline_bundle", "without_views", "NOTE"]
