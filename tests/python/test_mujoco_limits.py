"""Limits from a MuJoCo model: muscles give [0, F0] and vmax * L0 (F0 and L0
recomputed here from the model's fields and its mass matrix), motors and
servos on tendons give tension limits from forcerange or ctrlrange x gear
with tendons only pulling, joint ranges give q_min/q_max; what is missing is
listed and warned about, and every limit can be passed instead."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from mujoco_helpers import mujoco

import tendon

MUSCLE_JOINTS = ["mcp_abduction", "mcp_flexion", "pip"]
Q_MID = np.radians([0, 40, 50])


def quiet(*args, **kw) -> tendon.Design:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(*args, **kw)


@pytest.fixture(scope="module")
def muscle_model():
    return mujoco.MjModel.from_xml_path(str(tendon.mujoco_models()["muscle_finger"]))


def acc0(m, a) -> float:
    """||M^-1 moment|| at qpos0: the acceleration a unit actuator force gives,
    from the dense mass matrix and the actuator's tendon Jacobian times gear."""
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    ten_J = np.zeros((m.ntendon, m.nv))
    mujoco.mju_sparse2dense(ten_J, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
    moment = m.actuator_gear[a, 0] * ten_J[m.actuator_trnid[a, 0]]
    return float(np.linalg.norm(np.linalg.solve(M, moment)))


def test_muscle_peak_forces(muscle_model):
    m = muscle_model
    d = quiet(m, "fingertip", MUSCLE_JOINTS, qpos=Q_MID)
    assert d.tendons == ("flexor_profundus", "flexor_superficialis", "extensor",
                         "radial_interosseous", "ulnar_interosseous")
    # force="-1": F0 = scale / acc0, acc0 recomputed from M and the moment arm
    assert d.t_max[0] == pytest.approx(290000 / acc0(m, 0), rel=1e-9)
    assert d.t_max[2] == pytest.approx(155000 / acc0(m, 2), rel=1e-9)
    # force given in the file
    assert d.t_max[[1, 3, 4]].tolist() == [45.0, 20.0, 15.0]
    assert d.t_min.tolist() == [0.0] * 5 and d.tension_unit == "N"


def test_muscle_speed_limits_are_vmax_times_the_optimal_length(muscle_model):
    m = muscle_model
    d = quiet(m, "fingertip", MUSCLE_JOINTS, qpos=Q_MID)
    lr = m.actuator_lengthrange
    vmax = np.array([1.5, 1.5, 2.0, 1.5, 1.5])  # the file's vmax (EX) and MuJoCo's default
    width = np.array([0.3, 0.3, 0.3, 0.6, 0.3])  # the operating ranges 0.75..1.05, RI 0.6..1.2
    assert np.allclose(d.s_max, vmax * (lr[:, 1] - lr[:, 0]) / width, rtol=1e-12, atol=0)
    assert d.s_max[4] == pytest.approx(1.5 * (0.0467 - 0.0365) / 0.3, rel=1e-12)  # UI's own range
    # The moment arms are constant, so each tendon's length over the box of joint
    # ranges spans sum_j |A_ij| (q_max_j - q_min_j): MuJoCo's computed lengthrange
    # (by simulation) must agree with that, which checks the L0 the speeds use.
    span = np.abs(d.A) @ (d.q_max - d.q_min)
    assert np.allclose(lr[:4, 1] - lr[:4, 0], span[:4], rtol=2e-3, atol=0)


def test_joint_ranges_and_nothing_missing(muscle_model):
    # s_min is not a gap: without it the limits are the paper's |s| <= s_max.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        d = tendon.from_mujoco(muscle_model, "fingertip", MUSCLE_JOINTS, qpos=Q_MID)
    assert np.allclose(d.q_min, np.radians([-20, -10, 0])) and np.allclose(d.q_max, np.radians([20, 90, 100]))
    assert d.missing == () and d.s_min is None


ACTUATED = """
<mujoco model="actuated">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="b1"><joint name="a" axis="0 1 0" range="-1 1"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size=".1"/>
      <body name="b2" pos="1 0 0"><joint name="b" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 1 0 0" size=".1"/>
        <site name="tip" pos="1 0 0"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="t0"><joint joint="a" coef="1"/></fixed>
    <fixed name="t1"><joint joint="a" coef="-1"/><joint joint="b" coef="1"/></fixed>
    <fixed name="t2"><joint joint="b" coef="-1"/></fixed>
    <fixed name="t3"><joint joint="a" coef="0.5"/></fixed>
    <fixed name="t4"><joint joint="b" coef="0.5"/></fixed>
    <fixed name="t5"><joint joint="a" coef="-0.5"/></fixed>
    <fixed name="t6"><joint joint="b" coef="-0.5"/></fixed>
    <fixed name="t7"><joint joint="a" coef="0.2"/></fixed>
  </tendon>
  <actuator>
    <motor name="pull2" tendon="t0" gear="2" ctrlrange="-1 0"/>
    <motor name="both" tendon="t1" ctrlrange="-1 1"/>
    <motor name="capped" tendon="t2" ctrlrange="-10 10" forcerange="-5 0"/>
    <position name="servo" tendon="t3" kp="10"/>
    <position name="capped_servo" tendon="t4" kp="10" forcerange="-3 3"/>
    <motor name="pusher" tendon="t5" ctrlrange="0 1"/>
    <motor name="reversed" tendon="t6" gear="-1" ctrlrange="0 2"/>
  </actuator>
</mujoco>
"""


@pytest.fixture(scope="module")
def actuated():
    return mujoco.MjModel.from_xml_string(ACTUATED)


def test_motor_and_servo_tension_limits(actuated):
    d = quiet(actuated, "tip", ["a", "b"], qpos=[0.3, 0.4], t_max=[np.nan] * 3 + [7, np.nan, 8, np.nan, 9])
    # tension = -gear x force, cut at 0: tendons only pull
    assert d.t_max.tolist() == [2.0, 1.0, 5.0, 7.0, 3.0, 8.0, 2.0, 9.0]
    assert d.t_min.tolist() == [0.0] * 8
    assert d.missing[0].startswith("s_max: no speed limit for tendons 't0', 't1', 't2', 't3'")


def test_missing_tension_limits_name_the_tendons_and_why(actuated):
    with pytest.warns(tendon.TendonWarning, match="does not give s_max, t_max, q_min, q_max"):
        d = tendon.from_mujoco(actuated, "tip", ["a", "b"], qpos=[0.3, 0.4])
    line = next(m for m in d.missing if m.startswith("t_max"))
    assert "'t3', 't5', 't7'" in line  # the servo without forcerange, the pusher, no actuator
    assert d.t_max is None and d.tension_unit is None
    assert any(m.startswith("q_min: joints 'b'") for m in d.missing)
    assert d.q_min is None and d.q_max is None


def test_every_limit_can_be_passed(actuated):
    d = quiet(actuated, "tip", ["a", "b"], qpos=[0.3, 0.4], s_max=3, s_min=-1, t_max=20, t_min=1,
              q_min=[-1, -2], q_max=[1, 2], units={"length": "mm", "force": "kN"})
    assert d.s_max.tolist() == [3.0] * 8 and d.s_min.tolist() == [-1.0] * 8
    assert d.t_max.tolist() == [20.0] * 8 and d.t_min.tolist() == [1.0] * 8
    assert d.q_min.tolist() == [-1, -2] and d.q_max.tolist() == [1, 2]
    assert d.missing == () and (d.length_unit, d.tension_unit, d.speed_unit) == ("mm", "kN", "mm/s")


@pytest.mark.parametrize("kw,match", [
    ({"s_max": [1, 1, 1, 1, -1, 1, 1, 1]}, r"s_max\[4\] \(tendon 't4'\) = -1 must be > 0"),
    ({"s_max": 1, "s_min": 0.5}, r"tendon 't0'\) = \[0.5, 1\] must contain 0"),
    ({"t_max": 5, "t_min": 6}, r"t_min\[0\], t_max\[0\] \(tendon 't0'\) = \[6, 5\]"),
    ({"q_min": [0, 1], "q_max": [1, 1]}, r"q_min\[1\] \(joint 'b'\) = 1 must be below"),
    ({"s_max": [1, 2]}, r"s_max must be a number or 8 numbers"),
    ({"t_max": "lots"}, r"t_max must be a number or 8 numbers"),
    ({"t_max": np.inf}, r"t_max\[0\] \('t0'\) = inf is not finite"),
    ({"units": {"mass": "kg"}}, r"units must be a dict with keys among"),
])
def test_bad_limits_name_the_tendon_or_joint(actuated, kw, match):
    with pytest.raises(tendon.TendonError, match=match):
        quiet(actuated, "tip", ["a", "b"], qpos=[0.3, 0.4], **kw)


def test_muscle_force_range_caps_the_peak_force():
    xml = ACTUATED.replace('<motor name="pull2" tendon="t0" gear="2" ctrlrange="-1 0"/>',
                           '<muscle name="m" tendon="t0" force="40" forcerange="-25 0" '
                           'lengthrange="0.1 0.5"/>')
    d = quiet(mujoco.MjModel.from_xml_string(xml), "tip", ["a", "b"], qpos=[0.3, 0.4])
    assert "'t0'" not in next(m for m in d.missing if m.startswith("s_max"))
    found = tendon.mujoco_design.model_limits(mujoco, d.kinematics[1])
    assert found["t_max"][0] == 25.0 and found["s_max"][0] == pytest.approx(1.5 * 0.4 / 0.3)
