"""Rich display: each result's ``_repr_html_`` is valid markup holding the
quantities that matter (checked against values computed here, or printed in
the paper), its picture is well-formed SVG, strings are escaped, the text
repr stays one line, and a notebook executed by nbclient shows the tables."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

import numpy as np
import pytest

import tendon
from tendon.design_file import parse_design

SVG = "{http://www.w3.org/2000/svg}"
VOID = {"br", "hr", "img", "input", "meta", "link", "col", "area", "base", "wbr", "source"}


class _Checker(HTMLParser):
    """Tag balance, the table cells as (header, value) text pairs, and the SVGs."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.cells: dict[str, str] = {}
        self._th: str | None = None
        self._text: list[str] = []
        self._where: str | None = None

    def handle_starttag(self, tag, attrs):
        if tag not in VOID:
            self.stack.append(tag)
        if tag in ("th", "td"):
            self._where, self._text = tag, []

    def handle_startendtag(self, tag, attrs):
        pass

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.stack[-1:] or 'nothing'}")
            return
        self.stack.pop()
        if tag == "th":
            self._th = "".join(self._text).strip()
        elif tag == "td" and self._th is not None:
            self.cells[self._th] = "".join(self._text).strip()
        if tag in ("th", "td"):
            self._where = None

    def handle_data(self, data):
        if self._where:
            self._text.append(data)


def parse(html: str) -> tuple[dict[str, str], list[ET.Element]]:
    """(cells, svgs) of a display, failing on unbalanced markup."""
    p = _Checker()
    p.feed(html)
    p.close()
    assert p.errors == [] and p.stack == [], (p.errors, p.stack)
    svgs = [ET.fromstring(s) for s in re.findall(r"<svg\b.*?</svg>", html, flags=re.S)]
    return p.cells, svgs


def cell(cells: dict[str, str], start: str) -> str:
    keys = [k for k in cells if k.startswith(start)]
    assert len(keys) == 1, (start, list(cells))
    return cells[keys[0]]


@pytest.fixture(scope="module")
def ex2():
    d = tendon.load_design("paper_example2")
    return d, tendon.velocity_polytope(d.A, d.J, d.s_max, d.s_min)


def test_velocity_polytope_table_and_picture(ex2):
    d, Sv = ex2
    cells, svgs = parse(Sv._repr_html_())
    # The paper's exact values for Example 2: v_a = 40/(3 sqrt 3), v_max = sqrt(800/3).
    assert cell(cells, "v_a") == f"{40 / (3 * math.sqrt(3)):.6g}"
    assert cell(cells, "v_max") == f"{math.sqrt(800 / 3):.6g}"
    assert cell(cells, "vertices") == "12" and cell(cells, "facets") == "8"
    assert "units of the speed limits" in cell(cells, "unit")
    (svg,) = svgs
    dots = [c for c in svg.iter(SVG + "circle") if c.get("fill") == "#000000"]
    assert len(dots) == 12
    # Each vertex's tooltip holds its coordinates.
    tips = sorted(c.find(SVG + "title").text for c in dots)
    assert tips[0].startswith("p1 (") and len({t.split()[0] for t in tips}) == 12
    facets = [p for p in svg.iter(SVG + "polygon")]
    assert len(facets) == 8
    closest = [p for p in facets if p.get("fill") == "#D55E00"]
    assert len(closest) == 1 and "(closest)" in closest[0].find(SVG + "title").text


def test_a_2d_polygon_and_its_circle():
    d = tendon.load_design("paper_example1_k1")
    Sv = tendon.velocity_polytope(d.A, d.J, d.s_max, d.s_min)
    cells, (svg,) = parse(Sv._repr_html_())
    assert cell(cells, "v_a") == f"{Sv.v_a:.6g}"
    (poly,) = list(svg.iter(SVG + "polygon"))
    pts = np.array([[float(v) for v in p.split(",")] for p in poly.get("points").split()])
    assert len(pts) == len(Sv.vertices)
    ball = [c for c in svg.iter(SVG + "circle") if c.get("fill") == "none"]
    assert len(ball) == 1
    # The ring's width in pixels over the data's width is the circle's pixels per unit.
    scale = np.ptp(pts[:, 0]) / np.ptp(Sv.vertices[:, 0])
    assert float(ball[0].get("r")) == pytest.approx(Sv.v_a * scale, rel=1e-3)


def test_tendon_polytope_names_its_coordinates(ex2):
    d, _ = ex2
    Ss = tendon.tendon_polytope(d.A, d.s_max, d.s_min, d.independent)
    cells, _ = parse(Ss._repr_html_())
    assert cell(cells, "coordinates") == ", ".join(f"s{i + 1}" for i in Ss.independent)
    assert "tendon speeds" in cell(cells, "unit")


def test_force_polytope(ex2):
    d, _ = ex2
    F = tendon.force_polytope(d.A, d.J, [10.0] * 4, [1.0] * 4)
    cells, svgs = parse(F._repr_html_())
    # The rhombic dodecahedron of the paper report's section 6.4: f_a = 27 sqrt 2 / 20 N.
    assert cell(cells, "f_a") == f"{27 * math.sqrt(2) / 20:.6g}"
    assert cell(cells, "origin") == "interior"
    assert cell(cells, "vertices") == "14" and cell(cells, "facets") == "12"
    assert len(svgs) == 1


def test_ellipsoid_projection_of_a_sphere_is_a_circle(ex2):
    d, _ = ex2
    E = tendon.velocity_ellipsoid(d.A, d.J)  # Example 2 is isotropic: a sphere
    cells, (svg,) = parse(E._repr_html_())
    assert cell(cells, "semi-axes").startswith("(" + f"{E.radii[0]:.6g}")
    outline = next(svg.iter(SVG + "polygon"))
    pts = np.array([[float(v) for v in p.split(",")] for p in outline.get("points").split()])
    r = np.linalg.norm(pts - (pts.max(axis=0) + pts.min(axis=0)) / 2, axis=1)
    assert np.ptp(r) < 0.02 * r.mean()


def test_isotropy_and_structure_verdicts():
    d = tendon.load_design("paper_example1_k1")
    iso = tendon.isotropy(d.A, d.J)
    cells, svgs = parse(iso._repr_html_())
    assert cell(cells, "isotropic") == "yes" and svgs == []
    AtA, JtJ = d.A.T @ d.A, d.J.T @ d.J
    c = math.sqrt(np.sum(AtA * JtJ) / np.sum(AtA * AtA))  # eq. (10)'s least-squares c
    assert float(cell(cells, "c")) == pytest.approx(c, rel=1e-5)
    bad = tendon.structure_report([[1.0, 0.0], [0.0, 1.0]])
    cells, _ = parse(bad._repr_html_())
    assert cell(cells, "controllable") == "no"
    assert bad.reasons[0][:30] in cell(cells, "why not")


def test_design_table_escapes_and_draws_the_finger():
    base = tendon.load_design("paper_example2").raw
    d = parse_design(dict(base, name="<script>alert('x')</script> & co"), "evil.yaml")
    html = d._repr_html_()
    assert "<script" not in html and "&lt;script&gt;" in html
    cells, (svg,) = parse(html)
    assert cell(cells, "joints n, tendons m") == "3, 4"
    assert cell(cells, "configuration q") == "(90, 45, 135) deg"
    tip = [c for c in svg.iter(SVG + "circle") if c.get("fill") == "#D55E00"]
    p = tendon.tip_position(d.kinematics, d.q)
    assert tip[0].find(SVG + "title").text.startswith(f"tip at ({p[0]:.4g}")


def test_dexterity_map_and_optimiser_results():
    d = tendon.load_design("paper_example1_k1")
    g = np.radians(np.linspace(10, 170, 9))
    Q = np.stack(np.meshgrid(g, g, indexing="ij"), axis=-1)
    M = tendon.dexterity_map(d.kinematics, d.A, d.s_max, Q, s_min=d.s_min)
    cells, (svg,) = parse(M._repr_html_())
    best = max(tendon.dexterous_velocity(d.A, tendon.jacobian(d.kinematics, q), d.s_max)
               for q in Q.reshape(-1, 2))
    assert f".. {best:.6g}, largest" in cell(cells, "v_a")
    assert len(list(svg.iter(SVG + "rect"))) == 81
    best_q = tendon.best_configuration(d.kinematics, d.A, d.s_max, g[:2] * 0 + 0.2, g[:2] * 0 + 2.8)
    cells, _ = parse(best_q._repr_html_())
    assert cell(cells, "v_a") .startswith(f"{best_q.v_a:.6g}")
    assert "\n" not in repr(best_q)
    iso = tendon.isotropic_radii(d.J, np.sign(d.A), 0.5, 5.0)
    cells, _ = parse(iso._repr_html_())
    assert cell(cells, "feasible") == ("yes" if iso.feasible else "no")
    assert "\n" not in repr(iso)


def test_text_reprs_stay_one_line(ex2):
    d, Sv = ex2
    objs = [Sv, d, tendon.velocity_ellipsoid(d.A, d.J), tendon.isotropy(d.A, d.J),
            tendon.structure_report(d.A), tendon.force_polytope(d.A, d.J, [10.0] * 4)]
    assert all("\n" not in repr(o) for o in objs)


def test_a_notebook_shows_the_tables(tmp_path):
    nbformat = pytest.importorskip("nbformat", reason="the reports extra is not installed")
    nbclient = pytest.importorskip("nbclient", reason="the reports extra is not installed")
    code = [
        "import tendon\nd = tendon.load_design('paper_example2')\nd",
        "tendon.velocity_polytope(d.A, d.J, d.s_max)",
        "tendon.force_polytope(d.A, d.J, [10.0] * 4, [1.0] * 4)",
        "tendon.velocity_ellipsoid(d.A, d.J)",
        "tendon.isotropy(d.A, d.J)",
        "tendon.structure_report(d.A)",
    ]
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in code])
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    html = [o["data"]["text/html"] for c in nb.cells for o in c.outputs if "text/html" in o.get("data", {})]
    titles = [re.search(r"<caption[^>]*>(.*?)</caption>", h).group(1) for h in html]
    assert titles == ["Design Paper example 2, spatial 3-DOF finger",
                      "Polytope: velocity polytope S_v", "ForcePolytope F",
                      "Velocity ellipsoid (eq. 8), per unit tendon-speed norm", "Isotropy",
                      "StructureReport"]
    cells, svgs = parse(html[1])
    assert cell(cells, "v_a") == f"{40 / (3 * math.sqrt(3)):.6g}" and len(svgs) == 1
    # The text/plain beside it is still the one-line repr.
    plain = nb.cells[1].outputs[0]["data"]["text/plain"]
    assert plain.startswith("Polytope(dim 3: 12 vertices") and "\n" not in plain
