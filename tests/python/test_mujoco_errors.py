"""tendon.from_mujoco refuses what it cannot use with one TendonError naming
the element and what exists instead: unknown site, joint and tendon names, a
model that does not compile (MuJoCo's message included), a joint of the
wrong type, tendons that cross none of the joints, and bad arguments."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from mujoco_helpers import INDEX, INDEX_JOINTS, mujoco

import tendon


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(INDEX))


def fails(*args, **kw) -> str:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        with pytest.raises(tendon.TendonError) as info:
            tendon.from_mujoco(*args, **kw)
    return str(info.value)


def test_unknown_site_lists_the_sites_closest_first(model):
    msg = fails(model, "tip", INDEX_JOINTS)
    assert msg.startswith("site 'tip' not found; sites in the model: fingertip, ")
    assert "FDS_origin" in msg and "more)" in msg  # long lists are cut, with the count


def test_unknown_joint_lists_the_joints(model):
    msg = fails(model, "fingertip", ["mcp_flexion", "pip"])
    assert msg.startswith("joint 'pip' not found; joints in the model: pip_flexion, ")
    assert "mcp_abduction" in msg and "wrist" in msg


def test_unknown_tendon_lists_the_tendons(model):
    msg = fails(model, "fingertip", INDEX_JOINTS, tendons=["FDS_tendon", "FDX_tendon"])
    assert msg.startswith("tendon 'FDX_tendon' not found; tendons in the model: FDS_tendon, ")


@pytest.mark.parametrize("joint,kind", [("wrist", "ball"), ("object", "free")])
def test_a_joint_of_the_wrong_type(model, joint, kind):
    msg = fails(model, "fingertip", ["mcp_flexion", joint])
    assert msg.startswith(f"joint {joint!r} is a {kind} joint: a finger joint must be a hinge or a "
                          f"slide (one dof each); hinge and slide joints in the model: ")
    assert "pip_flexion" in msg and "wrist," not in msg


def test_a_tendon_that_crosses_none_of_the_joints(model):
    msg = fails(model, "fingertip", ["dip_flexion"], tendons=["FDP_tendon", "RI_tendon"])
    assert msg.startswith("tendon 'RI_tendon' crosses none of the joints dip_flexion")
    assert msg.endswith("tendons that cross them: FDP_tendon, EDC_tendon, LU_tendon")


def test_the_default_takes_only_the_tendons_that_cross(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        d = tendon.from_mujoco(model, "fingertip", ["dip_flexion"], qpos=[0.5])
    assert d.tendons == ("FDP_tendon", "EDC_tendon", "LU_tendon")


NO_CROSSING = """
<mujoco><compiler angle="radian"/>
  <worldbody><body><joint name="a" axis="0 1 0" range="-1 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".1"/><site name="s" pos="1 0 0"/>
    <body pos="1 0 0"><joint name="b" axis="0 1 0" range="-1 1"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size=".1"/><site name="tip" pos="1 0 0"/>
      <site name="s2" pos=".5 0 .1"/>
    </body></body></worldbody>
  <tendon><fixed name="on_a"><joint joint="a" coef="1"/></fixed>
    <spatial name="within_b"><site site="tip"/><site site="s2"/></spatial></tendon>
</mujoco>"""


def test_no_tendon_crosses_the_joints():
    m = mujoco.MjModel.from_xml_string(NO_CROSSING)
    msg = fails(m, "tip", ["b"])
    assert msg == "no tendon of the model crosses the joints b anywhere in their ranges; tendons in " \
                  "the model: on_a, within_b"


def test_a_model_without_tendons():
    m = mujoco.MjModel.from_xml_string(NO_CROSSING.replace(NO_CROSSING[NO_CROSSING.index("<tendon>"):
                                                                     NO_CROSSING.index("</mujoco>")], ""))
    assert fails(m, "tip", ["a", "b"]).startswith("the model has no tendons")


def test_a_model_that_does_not_compile_says_why(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body><joint type='hinge'/></body></worldbody></mujoco>")
    msg = fails(bad, "tip", ["a"])
    assert msg.startswith(f"{bad}: MuJoCo could not compile the model: ")
    assert "mass and inertia of moving bodies must be larger than mjMINVAL" in msg
    broken = tmp_path / "broken.xml"
    broken.write_text("<mujoco><worldbody><body>")
    assert "MuJoCo could not compile the model: " in fails(broken, "tip", ["a"])


def test_a_missing_file_and_a_wrong_model_type(tmp_path):
    assert fails(tmp_path / "none.xml", "tip", ["a"]) == f"{tmp_path / 'none.xml'}: no such MJCF model file"
    assert fails(42, "tip", ["a"]) == "model must be an MJCF file path or a mujoco.MjModel, got int"


@pytest.mark.parametrize("kw,match", [
    ({"joints": "mcp_flexion"}, r"joints must be a non-empty list of joint names"),
    ({"joints": []}, r"joints must be a non-empty list of joint names"),
    ({"joints": ["pip_flexion", "pip_flexion"]}, r"joint 'pip_flexion' is given twice"),
    ({"tendons": "FDS_tendon"}, r"tendons must be a non-empty list of tendon names"),
    ({"tendons": ["LU_tendon", "LU_tendon"]}, r"tendon 'LU_tendon' is given twice"),
    ({"qpos": [0, 0]}, r"q must be 4 joint values \(for mcp_flexion, mcp_abduction, pip_flexion, "
                       r"dip_flexion\), got \[0, 0\]"),
    ({"qpos": [0, 0, np.nan, 0]}, r"q\[2\] = nan \(joint 'pip_flexion'\) is not a finite number"),
    ({"qpos": {"pip": 0.1}}, r"joint 'pip' not found; joints in the model: pip_flexion"),
    ({"qpos": {"wrist": 0.1}}, r"joint 'wrist' is a ball joint"),
    ({"qpos": {"pip_flexion": "1"}}, r"qpos\['pip_flexion'\] must be a number, got '1'"),
    ({"site": 3}, r"site name must be non-empty text, got 3"),
])
def test_bad_arguments(model, kw, match):
    args = {"site": "fingertip", "joints": INDEX_JOINTS, **kw}
    with pytest.raises(tendon.TendonError, match=match):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", tendon.TendonWarning)
            tendon.from_mujoco(model, **args)


def test_warnings_for_degrees_and_postures_outside_the_ranges(model):
    for q, expected in (([0, 0, 45, 0], r"q[2] = 45 rad (joint 'pip_flexion') is more than 2*pi"),
                        ([0, 1.0, 0, 0], r"q[1] = 1 (joint 'mcp_abduction') is outside the joint's "
                                         r"range [-0.436332, 0.436332]")):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            tendon.from_mujoco(model, "fingertip", INDEX_JOINTS, qpos=q)
        said = [str(w.message) for w in caught if issubclass(w.category, tendon.TendonWarning)]
        assert any(m.startswith(expected) for m in said), said


def test_the_constant_A_calls_refuse_a_mujoco_design_clearly(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        d = tendon.from_mujoco(model, "fingertip", INDEX_JOINTS, qpos=np.radians([30, 10, 45, 30]))
    with pytest.raises(tendon.TendonError, match="a MuJoCo finger's A and J change with the posture"):
        tendon.best_radii(d.kinematics, np.sign(d.A), 0.001, 0.01, d.s_max, [d.q])
