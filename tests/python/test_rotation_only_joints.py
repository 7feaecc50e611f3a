"""The first joint of every constant-A model turns the whole finger: v_a,
v_max and f_a are the same for every q1, so maps leave q1 out and the best
configuration is shown at the working q1; a MuJoCo finger has no such joint.

Checked independently: v_a from scipy's half-space intersection of
P = {q̇ : s_min <= A q̇ <= s_max}, mapped by J and hulled by qhull, over q1."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import tendon
from tendon.optimize import BestConfiguration, joints_at_limits, rotation_held
from tendon.reporting import design as load_design
from tendon.reporting import figures as F

from test_review_shapes import scipy_velocity_polytope

A_3R = np.array([[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]], float)
FINGER3 = ("finger3", [10 / 2**.5, 10, 10 / 2**.5])
DH4 = ("dh", [[0, np.pi / 2, 0, 0], [40, 0, 0, 0], [25, 0, 0, 0], [15, 0, 0, 0]])
A_4 = np.array([[5, 0, 0, 0], [-4, 4, 0, 0], [-4, -4, 3, 0], [-4, -4, -3, 2],
                [-4, -4, -3, -2]], float)


@pytest.mark.parametrize("kinematics, A", [(("planar", [40, 30, 20]), A_3R), (FINGER3, A_3R), (DH4, A_4)])
def test_v_a_is_the_same_for_every_q1(kinematics, A):
    assert tendon.rotation_only_joints(kinematics) == (0,)
    s_max = np.full(len(A), 40.0)
    q = np.radians([0.0, 40, 35, 20][:A.shape[1]])
    values = []
    for q1 in np.radians([-70, 0, 25, 110]):
        q[0] = q1
        J = tendon.jacobian(kinematics, q)
        _, v_a = scipy_velocity_polytope(A, J, s_max)
        values.append(v_a)
        assert tendon.dexterous_velocity(A, J, s_max) == pytest.approx(v_a, rel=1e-9)
    assert np.ptp(values) <= 1e-9 * max(values)
    # while q2 does change it (the test could fail)
    q[1] += 0.6
    assert scipy_velocity_polytope(A, tendon.jacobian(kinematics, q), s_max)[1] != pytest.approx(values[0])


def test_maps_leave_out_the_joint_that_only_turns_the_finger(tmp_path):
    spec = tmp_path / "p3r.yaml"
    spec.write_text("""name: 3R
kinematics: {model: planar, lengths: [40, 30, 20]}
configuration: {unit: deg, q: [30, 45, 30]}
structure_matrix: [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
limits: {s_max: [40, 40, 40, 40]}
joint_limits: {unit: deg, lower: [0, 0, 0], upper: [90, 100, 80]}
""")
    d = load_design(str(spec))
    M = F.va_map(d, points=7)
    assert M.pairs == [(1, 2)] and M.best_q[0] == d.q[0]
    assert F.default_pairs(4, (0,)) == [(1, 2), (2, 3)] and F.default_pairs(4, ()) == [(0, 1), (1, 2), (2, 3)]
    assert F.default_pairs(2, (0,)) == [(0, 1)]


def test_a_two_joint_map_puts_its_best_point_at_the_working_q1():
    d = load_design("paper_example1_k1")
    M = F.va_map(d, points=9)
    gi, gj = M.grids[0]
    Z = M.values[0]
    assert np.ptp(Z, axis=0).max() <= 1e-9 * Z.max()  # constant along q1
    assert M.best_q[0] == gi[np.argmin(np.abs(gi - d.q[0]))]
    assert M.best_va == pytest.approx(Z.max(), rel=1e-12)


def test_best_config_holds_q1_and_names_the_joints_at_their_limits():
    r = subprocess.run([sys.executable, "-m", "tendon.cli", "design", "best-config", "finger4", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    d = load_design("finger4")
    assert out["q_rad"][0] == pytest.approx(d.q[0], abs=0)
    J = tendon.jacobian(d.kinematics, out["q_rad"])
    assert tendon.dexterous_velocity(d.A, J, d.s_max, d.s_min) == pytest.approx(out["v_a"], rel=1e-9)
    assert "q1 turns the whole finger" in out["message"]
    expected = joints_at_limits(out["q_rad"], d.q_min, d.q_max)
    assert [s.split(" ")[0] for s in out["at_limits"]] == [f"q{j + 1}" for j, _ in expected]


def test_joints_at_limits_and_a_mujoco_finger_has_none_to_hold():
    assert joints_at_limits([0.0, 0.5, 0.9995], [0, 0, 0], [1, 1, 1]) == [(0, "lower"), (2, "upper")]
    best = BestConfiguration(np.array([0.1, 0.2]), 1.0, 1, 1, "x", 1, 1, 0, "m")
    assert rotation_held(best, ("mujoco", object()), [0.5, 0.5]) is best
    held = rotation_held(best, ("planar", [1, 1]), [0.5, 0.5])
    assert held.q.tolist() == [0.5, 0.2] and "q1 turns the whole finger" in held.message


def test_map_markers_at_a_panel_edge_are_whole_and_clear_of_the_title():
    """The optimum on the top edge of finger4's first slice (as best-config finds
    it): the star and the open diamond around it are drawn whole (not clipped
    by the panel) and below the panel's title, and the star shows inside the
    diamond (the diamond is not filled)."""
    d = load_design("finger4")
    M = F.va_map(d, points=9)
    i, j = M.pairs[0]
    (gi, gj), q = M.grids[0], np.array(M.q_work, float)
    q[i], q[j] = gi[4], gj[-1]  # on the top edge of the first panel
    opt = BestConfiguration(q, float(M.best_va), 1, 1, "x", 1, 1, 0, "m")
    fig = F.va_map_figure(M, "mm/s", optimum=opt)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    ax = fig.axes[0]
    marks = [ln for ln in ax.lines if ln.get_marker() in ("*", "D")]
    assert len(marks) == 2 and not any(ln.get_clip_on() for ln in marks)
    diamond = next(ln for ln in marks if ln.get_marker() == "D")
    assert diamond.get_markerfacecolor() == "none"
    title = ax.title.get_window_extent(r)
    for ln in marks:
        x, y = ax.transData.transform(ln.get_xydata()[0])
        half = ln.get_markersize() / 2 * fig.dpi / 72 + ln.get_markeredgewidth() * fig.dpi / 72
        assert y + half <= title.y0, "a marker on the top edge reaches into the title"
    F.plt.close(fig)
