"""Moment-arm checks of MuJoCo designs (tendon.analyze's ``moment_arms``): the
validity conditions over the posture grid against numpy's rank and a scipy LP
for a strictly positive tension vector, the sign changes and slack tendons
against central differences of MuJoCo's tendon lengths, on the index finger
(d = 3 < n = 4) and on a 3-joint finger (d = n) whose fifth tendon passes
through joint 3's axis at q3 = 0."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.optimize import linprog

from mujoco_helpers import INDEX, INDEX_JOINTS, central_difference, mujoco

import tendon
from tendon.moment_arms import moment_arm_checks, moment_arm_sweeps, posture_grid

CROSSING = """
<mujoco model="crossing">
  <compiler angle="degree" autolimits="true"/>
  <worldbody>
    <body name="l1">
      <joint name="j1" axis="0 0 1" range="-30 30"/><geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
      <body name="l2" pos="1 0 0">
        <joint name="j2" axis="0 -1 0" range="10 60"/><geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
        <site name="before" pos="0.2 0 0"/>
        <body name="l3" pos="1 0 0">
          <joint name="j3" axis="0 -1 0" range="-30 30"/><geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
          <site name="after" pos="0.5 0 0"/>
          <site name="tip" pos="1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="f1"><joint joint="j1" coef="-1"/><joint joint="j2" coef="-1"/><joint joint="j3" coef="-1"/></fixed>
    <fixed name="f2"><joint joint="j1" coef="1"/><joint joint="j2" coef="-1"/><joint joint="j3" coef="-1"/></fixed>
    <fixed name="f3"><joint joint="j2" coef="1"/><joint joint="j3" coef="-1"/></fixed>
    <fixed name="f4"><joint joint="j2" coef="1"/><joint joint="j3" coef="2"/></fixed>
    <spatial name="through"><site site="before"/><site site="after"/></spatial>
  </tendon>
</mujoco>
"""


def positive_tension(A: np.ndarray) -> bool:
    """max s subject to A^T t = 0, sum t = 1, t >= s (scipy's HiGHS): s > 0."""
    m, n = A.shape
    c = np.zeros(m + 1)
    c[-1] = -1.0
    A_eq = np.vstack([np.hstack([A.T, np.zeros((n, 1))]), np.append(np.ones(m), 0.0)])
    A_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    r = linprog(c, A_ub=A_ub, b_ub=np.zeros(m), A_eq=A_eq, b_eq=np.append(np.zeros(n), 1.0),
                bounds=[(0, None)] * m + [(None, None)], method="highs")
    return r.status == 0 and -r.fun > 1e-9


def independent_moment_arms(path, joints, Q, tendon_names) -> np.ndarray:
    """-dL/dq by central differences of MuJoCo's tendon lengths (k x m x n)."""
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    ids = [model.tendon(t).id for t in tendon_names]
    return np.stack([-central_difference(model, data, joints, q, lambda d: d.ten_length[ids]) for q in Q])


@pytest.fixture(scope="module")
def index():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(INDEX, "fingertip", INDEX_JOINTS)


@pytest.fixture(scope="module")
def crossing(tmp_path_factory):
    path = tmp_path_factory.mktemp("crossing") / "crossing.xml"
    path.write_text(CROSSING)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(path, "tip", ["j1", "j2", "j3"], s_max=1.0, t_max=10.0), path


def test_index_finger_checks_against_an_lp_and_finite_differences(index):
    c = moment_arm_checks(index)
    Q, per = posture_grid(index)
    assert per == 5 and c["grid"]["postures"] == len(Q) == 625
    A = independent_moment_arms(INDEX, INDEX_JOINTS, Q, index.tendons)
    rank_ok = np.array([np.linalg.matrix_rank(a) == 4 for a in A])
    tension_ok = np.array([positive_tension(a) for a in A])
    assert c["rank_deficient"] == int((~rank_ok).sum())
    assert abs(c["no_positive_tension"] - int((~tension_ok).sum())) <= 2  # LP tolerance at the border
    assert c["valid"] == len(Q) - c["no_positive_tension"] - c["rank_deficient"] + int(
        (~rank_ok & ~tension_ok).sum())
    tol = 1e-6 * np.abs(A).max()
    both = (A > tol).any(axis=0) & (A < -tol).any(axis=0)
    expected = {(index.tendons[i], INDEX_JOINTS[j]) for i, j in zip(*np.nonzero(both))}
    assert {(s["tendon"], s["joint"]) for s in c["sign_changes"]} == expected
    assert len(expected) >= 3 and c["slack"] == [] and c["no_joint"] == []
    assert c["v_a"]["min"] > 0 and c["f_a"]["max"] >= c["f_a"]["mean"] >= c["f_a"]["min"]


def test_a_tendon_through_an_axis_changes_sign_and_goes_slack(crossing):
    d, path = crossing
    c = moment_arm_checks(d)
    assert c["grid"]["postures"] == 125 and c["rank_deficient"] == 0
    Q, _ = posture_grid(d)
    A = independent_moment_arms(path, ["j1", "j2", "j3"], Q, d.tendons)
    through = A[:, 4, 2]  # the fifth tendon at joint 3: 0 where q3 = 0 (site, axis, site in line)
    assert through.min() < -1e-3 and through.max() > 1e-3
    assert [(s["tendon"], s["joint"]) for s in c["sign_changes"]] == [("through", "j3")]
    zero = np.abs(Q[:, 2]) < 1e-12
    assert c["slack"] == [{"tendon": "through", "postures": int(zero.sum())}] and zero.sum() == 25
    text = tendon.analysis.format_text(tendon.analyze(d))
    assert "sign change: tendon through at joint j3" in text and "slack: tendon through" in text


def test_sweeps_against_finite_differences(crossing):
    d, path = crossing
    angles, arms = moment_arm_sweeps(d, points=7)
    assert angles.shape == (3, 7) and arms.shape == (3, 7, 5)
    for j in range(3):
        Q = np.tile(d.q, (7, 1))
        Q[:, j] = angles[j]
        A = independent_moment_arms(path, ["j1", "j2", "j3"], Q, d.tendons)
        assert np.allclose(arms[j], A[:, :, j], rtol=0, atol=1e-6)


def test_review_figures_are_labelled_with_units(crossing):
    import matplotlib

    matplotlib.use("Agg")
    from tendon.reporting import moment_arm_figures as MA

    d, _ = crossing
    fig = MA.moment_arm_figure(d, list(d.tendons), ["j1", "j2", "j3"])
    labels = [ax.get_xlabel() for ax in fig.axes]
    assert labels == ["j1 angle [deg]", "j2 angle [deg]", "j3 angle [deg]"]
    assert fig.axes[0].get_ylabel() == f"moment arm $A_{{ij}}$ [{d.length_unit}]"
    assert len(fig.axes[0].lines) == 5 + 2  # one per tendon, the zero line, the working q
    fig, (a, b) = MA.posture_maps_figure(d, ["j1", "j2", "j3"], points=9)
    assert (a, b) == (1, 2) or (a, b) == (0, 2)
    cbar = [ax.get_ylabel() for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert cbar == [f"$v_a$ [{d.speed_unit}]", f"$f_a$ [{d.tension_unit}]"]
    rows = MA.checks_rows(moment_arm_checks(d), d.length_unit)
    assert ["slack: through", "crosses no joint at 25 postures"] in rows


def test_analyze_json_of_the_shipped_spatial_design(capsys):
    import json

    from tendon.cli import main

    assert main(["analyze", "paper_example2_mujoco_spatial", "--json"]) == 0
    c = json.loads(capsys.readouterr().out)["moment_arms"]
    # Constant A = the paper's over the ranges: valid everywhere, no sign change;
    # v_a at the grid's postures by the closed form on the paper's finger3 J.
    assert c["valid"] == c["grid"]["postures"] == 125 and c["sign_changes"] == [] == c["slack"]
    d, ref = tendon.load_design("paper_example2_mujoco_spatial"), tendon.load_design("paper_example2")
    Q, _ = posture_grid(d)
    v = [np.min(d.s_max / np.linalg.norm(ref.A @ np.linalg.inv(tendon.jacobian(ref.kinematics, q)), axis=1))
         for q in Q]
    assert c["v_a"]["min"] == pytest.approx(min(v), rel=1e-9)
    assert c["v_a"]["max"] == pytest.approx(max(v), rel=1e-9)
