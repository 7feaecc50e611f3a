"""The plotting helpers (``P.plot()``, ``E.plot()``, ``M.plot()``,
``tendon.plot_finger``, ``tendon.plot_routing``): they draw on the caller's
axes, return matplotlib axes, and what they draw is the result's geometry
(checked against numpy); the reports draw with the same functions."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib", reason="matplotlib (the reports extra) is not installed")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402

import tendon  # noqa: E402

PACKAGE = Path(tendon.__file__).resolve().parent
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_a_2d_polytope_on_the_callers_axes():
    d = tendon.load_design("paper_example1_k1")
    Sv = tendon.velocity_polytope(d.A, d.J, d.s_max, d.s_min)
    fig, ax = plt.subplots()
    assert Sv.plot(ax, unit=d.speed_unit) is ax
    ring, circle = ax.lines[0].get_xydata(), ax.lines[-1].get_xydata()
    # The outline is the polytope's vertices, closed; the circle has radius v_a.
    assert sorted(map(tuple, ring[:-1].round(9))) == sorted(map(tuple, Sv.vertices.round(9)))
    assert np.allclose(np.linalg.norm(circle, axis=1), Sv.v_a)
    assert ax.get_xlabel() == f"$v_x$ [{d.speed_unit}]"
    texts = {t.get_text() for t in ax.texts}
    assert texts and texts <= {f"p{i + 1}" for i in range(len(Sv.vertices))}


def test_a_3d_polytope_draws_its_facets_vertices_and_ball():
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    d = tendon.load_design("paper_example2")
    Sv = tendon.velocity_polytope(d.A, d.J, d.s_max, d.s_min)
    ax = Sv.plot()
    assert isinstance(ax, Axes) and ax.name == "3d"
    ax.figure.canvas.draw()  # 3-D collections hold their faces once drawn
    ball, facets = [c._faces for c in ax.collections if isinstance(c, Poly3DCollection)]
    # Eight facets (the paper's S_v), each a polygon of S_v's vertices.
    assert len(facets) == 8
    corners = np.vstack([f[~np.ma.getmaskarray(f).any(axis=1)] for f in facets])
    assert all(np.min(np.linalg.norm(Sv.vertices - c, axis=1)) < 1e-9 for c in corners)
    # The ball: points at distance v_a from the origin.
    assert np.allclose(np.linalg.norm(np.asarray(ball).reshape(-1, 3), axis=1), Sv.v_a)
    assert {t.get_text() for t in ax.texts} <= {f"p{i + 1}" for i in range(12)}


def test_force_polytope_plot_names_vertices_f():
    d = tendon.load_design("paper_example2")
    F = tendon.force_polytope(d.A, d.J, [10.0] * 4, [1.0] * 4)
    ax = F.plot(unit="N")
    labels = {t.get_text() for t in ax.texts}
    assert labels and all(x.startswith("f") for x in labels)
    assert ax.get_xlabel() == "$f_x$ [N]"


def test_an_ellipse_satisfies_eq_8():
    d = tendon.load_design("paper_example1_k2")
    E = tendon.velocity_ellipsoid(d.A, d.J)
    ax = E.plot(unit=d.speed_unit)
    pts = ax.lines[0].get_xydata()
    S = d.J @ np.linalg.inv(d.A.T @ d.A) @ d.J.T  # eq. (8): v^T S^-1 v = 1
    assert np.allclose(np.einsum("ki,ij,kj->k", pts, np.linalg.inv(S), pts), 1.0)
    assert len(ax.lines) == 3  # not a circle: its two principal axes too


def test_dexterity_map_heat_map_is_the_map():
    d = tendon.load_design("paper_example1_k1")
    g1, g2 = np.radians(np.linspace(10, 80, 8)), np.radians(np.linspace(100, 170, 6))
    Q = np.stack(np.meshgrid(g1, g2, indexing="ij"), axis=-1)
    M = tendon.dexterity_map(d.kinematics, d.A, d.s_max, Q, s_min=d.s_min)
    ax = M.plot(unit=d.speed_unit)
    mesh = ax.collections[0]
    assert np.allclose(np.asarray(mesh.get_array()).reshape(6, 8), M.v_a.T)
    star = ax.lines[-1].get_xydata()[0]
    a, b = np.unravel_index(np.argmax(M.v_a), M.v_a.shape)
    assert np.allclose(star, np.degrees([g1[a], g2[b]]))
    assert ax.get_xlabel() == "joint angle $q_1$ [deg]"
    with pytest.raises(tendon.TendonError, match="f_a"):
        M.plot("f_a")


def test_plot_finger_takes_a_name_a_path_or_a_design():
    d = tendon.load_design("paper_example2")
    path = tendon.builtin_designs()["paper_example2"]
    for what in ("paper_example2", path, str(path), d):
        ax = tendon.plot_finger(what)
        x, y, z = ax.lines[0].get_data_3d()
        assert np.allclose(np.column_stack([x, y, z]), tendon.joint_positions(d.kinematics, d.q))
    q = np.radians([0.0, 30.0, 60.0])
    x, y, z = tendon.plot_finger(d, q).lines[0].get_data_3d()
    assert np.allclose([x[-1], y[-1], z[-1]], tendon.tip_position(d.kinematics, q))
    with pytest.raises(tendon.TendonError, match="no_such_finger.*finger4"):
        tendon.plot_finger("no_such_finger")


def test_plot_routing_draws_one_path_per_tendon():
    d = tendon.load_design("finger4")
    fig, ax = plt.subplots()
    assert tendon.plot_routing(d, ax) is ax
    m = d.A.shape[0]
    names = [t.get_text() for t in ax.texts if t.get_text().startswith("s")]
    assert names == [f"s{i + 1}" for i in range(m)]
    printed = sorted(t.get_text() for t in ax.texts if t.get_text()[:1] in "+-")
    assert printed == sorted(f"{a:+.3g}" for a in d.A.ravel() if abs(a) > 1e-12)


def test_plotting_loads_on_first_use_only():
    code = ("import sys, tendon\n"
            "assert 'tendon.plotting' not in sys.modules and 'matplotlib' not in sys.modules\n"
            "f = tendon.plot_finger\n"
            "import tendon.plotting\n"
            "assert f is tendon.plotting.plot_finger\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def _functions(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}


def test_one_drawing_code_path():
    """The reports' figure modules define none of the drawing functions of
    tendon.plotting again (they import them), the plotting module imports
    nothing of the reports, and the notebooks draw nothing themselves."""
    plotting = _functions(PACKAGE / "plotting.py")
    for module in ("figures.py", "drawing.py", "forces.py", "compare.py", "paper_figures.py"):
        again = plotting & _functions(PACKAGE / "reporting" / module)
        assert again == set(), f"reporting/{module} defines {sorted(again)} again"
    from tendon.reporting import drawing, figures

    assert figures.polytope_3d is tendon.plotting.polytope_3d
    assert drawing.routing_paths is tendon.plotting.routing_paths
    text = (PACKAGE / "plotting.py").read_text(encoding="utf-8")
    assert "reporting" not in "".join(l for l in text.splitlines() if l.startswith(("import", "from")))
    for nb in sorted((REPO / "notebooks").glob("*.py")):
        src = nb.read_text(encoding="utf-8")
        assert "matplotlib" not in src and ".plot(" not in src.replace("P.plot(", ""), nb.name
