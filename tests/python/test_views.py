"""Interactive 3-D views (tendon/reporting/views.py, the ``views`` extra):
what a view shows is the polytope's geometry (vertices with their labels and
coordinates, the closest facets, the ball of radius v_a), two renders are the
same bytes, the bundle is inlined once and loads nothing from the network; a
report renders without plotly (static figures only); and headless Chromium
draws every view of a rendered report without a console error."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tendon

ROOT = Path(__file__).resolve().parents[2]
pytest.importorskip("matplotlib", reason="the reports extra is not installed")
from tendon.reporting import figures as F  # noqa: E402
from tendon.reporting import views  # noqa: E402

needs_plotly = pytest.mark.skipif(not views.available(), reason="plotly (the views extra) is not installed")


def _example2():
    d = tendon.load_design("paper_example2")
    return d, tendon.velocity_polytope(d.A, d.J, d.s_max, d.s_min)


def _plot_data(html: str) -> list[dict]:
    """The traces a view hands to Plotly.newPlot."""
    m = re.search(r'Plotly\.newPlot\(\s*"[^"]+",\s*(\[.*?\]),\s*\{', html, re.S)
    assert m, html[:300]
    return json.loads(m.group(1))


@needs_plotly
def test_a_view_shows_the_polytope_its_closest_facets_and_ball():
    d, Sv = _example2()
    labels = [f"p{i + 1}" for i in range(len(Sv.vertices))]
    view = views.polytope_view(Sv, "S_v", views.velocity_axes("mm/s"), "p", "mm/s", "#009E73", "v_a")
    html = views.render(view, "view-test")
    assert html.startswith('<!--tendon-3d--><div class="tendon-3d" id="view-test-view"')
    data = _plot_data(html)
    points = next(t for t in data if t["name"].endswith("vertices"))
    assert points["text"] == labels
    V = np.column_stack([points["x"], points["y"], points["z"]])
    assert np.allclose(V, Sv.vertices, rtol=1e-5)
    assert points["hovertext"][0].startswith("p1 (") and points["hovertext"][0].endswith("mm/s")
    # Example 2: h_i = s_i0 / |(A J^-1)_i| (the paper's section 4); the closest facets lie at the
    # smallest, v_a, and every corner of the highlighted mesh is on such a plane.
    rows = d.A @ np.linalg.inv(d.J)
    h = d.s_max / np.linalg.norm(rows, axis=1)
    closest = next(t for t in data if t["name"].startswith("closest facet"))
    X = np.column_stack([closest["x"], closest["y"], closest["z"]])
    near = np.abs(Sv.normals @ X.T - h.min()).min(axis=0)
    assert np.all(near < 1e-4)
    n_closest = int(np.sum(np.isclose(Sv.offsets, h.min())))
    assert len(set(closest["hovertext"])) == n_closest
    ball = next(t for t in data if t["name"].startswith("ball v_a"))
    B = np.column_stack([ball["x"], ball["y"], ball["z"]])
    assert np.allclose(np.linalg.norm(B, axis=1), 40 / (3 * np.sqrt(3)), rtol=1e-5)
    assert views.render(view, "view-test") == html


@needs_plotly
def test_a_figure_carries_its_views_into_the_report_html():
    d, Sv = _example2()
    Ss = tendon.tendon_polytope(d.A, d.s_max, d.s_min, d.independent)
    fig = F.velocity_polytopes_figure_3d(Ss, Sv, "mm/s", None, None, figsize=(6, 3))
    html = F.show(fig, "caption", "Figure R7").data
    assert html.startswith('<figure class="tendon-figure"><svg')
    ids = re.findall(r'<div class="tendon-3d" id="([^"]+)"', html)
    assert len(ids) == 2 and all(re.fullmatch(r"tendon-3d-\d+-figure-r7-[12]-view", i) for i in ids)
    titles = re.findall(r'data-title="([^"]+)"', html)
    assert titles == ["tendon velocities S_s", "fingertip velocities S_v"]
    # S_v's closest facets (at v_a) are highlighted; S_s has no ball, so none of its are.
    ss, sv = (_plot_data(part) for part in html.split('<div class="tendon-3d"')[1:])
    assert not any(t["name"].startswith("closest") for t in ss)
    assert [t["name"] for t in sv if t["name"].startswith("closest")] == ["closest facets (6, h = 7.698)"]


@needs_plotly
def test_the_bundle_is_inlined_once_and_only_with_views():
    page = "<html><head><title>t</title></head><body>{}</body></html>"
    plain = page.format("<p>no views</p>")
    assert views.inline_bundle(plain) == plain
    _, Sv = _example2()
    v = views.polytope_view(Sv, "S_v", views.velocity_axes("mm/s"), "p", "mm/s", "#009E73", "v_a")
    html = views.inline_bundle(page.format(views.render(v, "a") + views.render(v, "b")))
    assert html.count('<script type="text/javascript" id="tendon-plotly">') == 1
    assert html.index("tendon-plotly") < html.index("</head>")
    assert not re.search(r"""<(script|link)[^>]+(src|href)=["']https?:""", html)
    # The page the PDF is printed from: no views, no bundle, the rest as it was.
    assert views.without_views(html) == page.format("")


def test_without_plotly_a_figure_has_no_views(monkeypatch):
    monkeypatch.setattr(views, "available", lambda: False)
    _, Sv = _example2()
    fig = F.velocity_polytopes_figure_3d(None, Sv, "mm/s", None, None, figsize=(4, 3))
    html = F.show(fig, "caption").data
    assert "tendon-3d" not in html and html.count("<svg") >= 1
    page = "<html><head></head><body>" + html + "</body></html>"
    assert views.inline_bundle(page) == page


def _hide_plotly(tmp_path: Path) -> dict:
    """An environment in which ``import plotly`` fails, as when it is not
    installed: a package of that name first on the path that raises."""
    shadow = tmp_path / "shadow" / "plotly"
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text("raise ImportError(\"No module named 'plotly'\")\n")
    path = os.pathsep.join(p for p in (str(shadow.parent), os.environ.get("PYTHONPATH")) if p)
    return dict(os.environ, TENDON_REPO=str(ROOT), PYTHONPATH=path)


def _review(out: Path, env: dict) -> str:
    subprocess.run([sys.executable, "-m", "tendon.cli", "report", "review", "finger4", "--out",
                    str(out), "--no-pdf", "-p", "map_points=5"], cwd=ROOT, env=env, check=True,
                   capture_output=True, text=True, timeout=300)
    return (out / "review-finger4.html").read_text()


def test_a_report_renders_without_plotly(tmp_path):
    env = _hide_plotly(tmp_path)
    probe = subprocess.run([sys.executable, "-c", "from tendon.reporting import views; "
                            "print(views.available())"], env=env, capture_output=True, text=True)
    assert probe.stdout.strip() == "False", probe.stderr
    html = _review(tmp_path / "out", env)
    assert "tendon-3d\"" not in html and "tendon-plotly" not in html
    assert html.count('<figure class="tendon-figure"><svg') >= 6  # the static figures


def _chromium() -> str | None:
    return next((shutil.which(n) for n in ("chromium", "chromium-browser") if shutil.which(n)), None)


#: Put first in the page's head: records uncaught errors and console.error
#: calls, and writes them into the DOM once the page has settled.
PROBE = """<script>window.__errs=[];
window.addEventListener('error',function(e){window.__errs.push('error: '+e.message)});
(function(){var o=console.error;console.error=function(){
  window.__errs.push('console.error: '+Array.prototype.join.call(arguments,' '));o.apply(console,arguments)};})();
window.addEventListener('load',function(){setTimeout(function(){
  document.documentElement.setAttribute('data-errors',JSON.stringify(window.__errs));},4000)});
</script>"""


def rendered_views(html_path: Path, tmp_path: Path) -> tuple[list[str], list[str]]:
    """(for each tendon-3d element of the page as headless Chromium renders
    it, what plotly drew into it: 'svg+gl' when both its SVG layer and its
    WebGL canvas exist; the errors the page logged)."""
    page = html_path.read_text()
    at = page.index("<head>") + len("<head>")
    probe = tmp_path / "probe.html"
    probe.write_text(page[:at] + PROBE + page[at:])
    cmd = [_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
           "--enable-unsafe-swiftshader", "--disable-background-networking", "--no-first-run",
           f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=30000",
           "--window-size=1200,900", "--dump-dom", probe.as_uri()]
    dom = subprocess.run(cmd, capture_output=True, text=True, timeout=240).stdout
    errors = json.loads(re.search(r'data-errors="([^"]*)"', dom).group(1).replace("&quot;", '"'))
    parts = dom.split('<div class="tendon-3d"')[1:]
    drawn = ["svg+gl" if 'class="main-svg"' in p.split('<div class="tendon-3d"')[0] and "<canvas" in p
             else "not drawn" for p in parts]
    return drawn, errors


@needs_plotly
@pytest.mark.skipif(_chromium() is None, reason="chromium is not installed")
def test_chromium_draws_every_view_without_errors(tmp_path):
    env = dict(os.environ, TENDON_REPO=str(ROOT))
    html = _review(tmp_path / "out", env)
    n = html.count('<div class="tendon-3d"')
    assert n == 5  # Figures 1 (the finger), 3 (ellipsoid), 4 (S_v) and 6 (F and S_v: two)
    # nbconvert keeps the markers the PDF's page is cut along.
    printed = views.without_views(html)
    assert html.count(views.START) == n and "tendon-3d\"" not in printed and "tendon-plotly" not in printed
    assert printed.count('<figure class="tendon-figure"><svg') == html.count('<figure class="tendon-figure"><svg')
    drawn, errors = rendered_views(tmp_path / "out" / "review-finger4.html", tmp_path)
    assert drawn == ["svg+gl"] * n
    assert errors == []


@needs_plotly
def test_compare_has_a_view_per_3d_panel_and_finger(tmp_path):
    out = tmp_path / "out"
    subprocess.run([sys.executable, "-m", "tendon.cli", "report", "compare", "paper_example2",
                    "finger4", "--out", str(out), "--no-pdf", "-p", "map_points=5"], cwd=ROOT,
                   env=dict(os.environ, TENDON_REPO=str(ROOT)), check=True, capture_output=True,
                   timeout=300)
    html = (out / "compare.html").read_text()
    titles = re.findall(r'<div class="tendon-3d" data-title="([^"]+)"', html)
    # Figure 2's two 3-D task spaces (finger3, dh) and each design's spatial finger.
    assert titles == ["S_v: finger3 fingers, tip in 3-D", "S_v: dh fingers, tip in 3-D",
                      "the finger3 finger", "the dh finger"]
    assert html.count('id="tendon-plotly"') == 1
