"""tendon.from_mujoco on a musculoskeletal index finger of the project's own
(tests/python/models/index_finger.xml: 4 joints, 7 muscles on spatial tendons
through sites and wrapping a sphere and cylinders, a free body and a ball
joint ahead of the finger so qpos and dof addresses differ): A and J against
an independent dense extraction at several postures, and its velocity and
force polytopes against vertex enumeration and ConvexHull."""

from __future__ import annotations

import pickle
import warnings

import numpy as np
import pytest

from mujoco_helpers import (INDEX, INDEX_JOINTS, at_posture, central_difference, force_vertices,
                            hull_radius, mujoco, segment_dLdq, site_jacobian, velocity_vertices)

import tendon
from tendon.mujoco_model import MujocoFinger

POSTURES_DEG = [(0, 0, 0, 0), (30, 10, 45, 30), (-10, 20, 10, 5), (60, -15, 90, 60),
                (85, 0, 100, 75), (45, -20, 60, 40)]
MUSCLES = ["FDS", "FDP", "EDC", "EIP", "LU", "RI", "UI"]


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(INDEX))


@pytest.fixture(scope="module")
def finger(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return MujocoFinger(model, "fingertip", INDEX_JOINTS)


def relative(a, b) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


def test_the_model_exercises_the_index_mapping(model, finger):
    assert (model.nq, model.nv) == (15, 13)  # free body (7, 6) and ball wrist (4, 3) first
    assert finger.qpos_adr.tolist() == [11, 12, 13, 14]
    assert finger.dof_adr.tolist() == [9, 10, 11, 12]
    assert finger.tendons == tuple(f"{m}_tendon" for m in MUSCLES)  # every tendon, model order


@pytest.mark.parametrize("deg", POSTURES_DEG)
def test_A_and_J_match_an_independent_extraction(model, finger, deg):
    q = np.radians(deg)
    A, J = finger.evaluate(q)
    d = mujoco.MjData(model)
    at_posture(model, d, INDEX_JOINTS, q)
    dofs = [model.jnt_dofadr[model.joint(j).id] for j in INDEX_JOINTS]
    A_ind = -np.array([segment_dLdq(model, d, model.tendon(t).id) for t in finger.tendons])[:, dofs]
    J_ind = site_jacobian(model, d, "fingertip")[:, dofs]
    assert relative(A, A_ind) <= 1e-12
    assert relative(J, J_ind) <= 1e-12
    # Second check, by finite differences of MuJoCo's own lengths and site position.
    ids = [model.tendon(t).id for t in finger.tendons]
    A_fd = -central_difference(model, d, INDEX_JOINTS, q, lambda dd: dd.ten_length[ids])
    J_fd = central_difference(model, d, INDEX_JOINTS, q, lambda dd: dd.site("fingertip").xpos)
    assert relative(A, A_fd) <= 1e-6
    assert relative(J, J_fd) <= 1e-6


def test_the_postures_wrap_every_geom(model, finger):
    """The comparison above covers wrapped paths: each wrapping geom (the
    wrist cylinder excepted, the wrist stays at qpos0) carries a tangent point
    of some tendon at some of the postures."""
    d = mujoco.MjData(model)
    used = set()
    for deg in POSTURES_DEG:
        at_posture(model, d, INDEX_JOINTS, np.radians(deg))
        obj = np.asarray(d.wrap_obj).reshape(-1)
        for i in range(model.ntendon):
            start = d.ten_wrapadr[i]
            used |= {int(o) for o in obj[start:start + d.ten_wrapnum[i]] if o >= 0}
    names = {model.geom(g).name for g in used}
    assert {"mcp_sphere", "pip_wrap", "dip_wrap"} <= names


def test_evaluate_many_equals_evaluate(finger):
    Q = np.radians(np.array(POSTURES_DEG, float))
    A, J = finger.evaluate_many(Q)
    for k, q in enumerate(Q):
        a, j = finger.evaluate(q)
        assert np.array_equal(A[k], a) and np.array_equal(J[k], j)


def test_evaluate_fills_given_arrays(finger):
    A, J = np.empty((7, 4)), np.empty((3, 4))
    a, j = finger.evaluate(np.radians([30, 10, 45, 30]), A, J)
    assert a is A and j is J
    assert np.array_equal(A, finger.evaluate(np.radians([30, 10, 45, 30]))[0])
    with pytest.raises(tendon.TendonError, match="shape"):
        finger.evaluate(None, np.empty((4, 7)))


def test_a_pickled_or_copied_finger_evaluates_the_same(finger):
    q = np.radians([60, -15, 90, 60])
    for twin in (pickle.loads(pickle.dumps(finger)), finger.copy()):
        assert twin.data is not finger.data
        a, j = twin.evaluate(q)
        assert np.array_equal(a, finger.evaluate(q)[0]) and np.array_equal(j, finger.evaluate(q)[1])


def test_dict_posture_and_the_rest_of_the_model(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        by_name = MujocoFinger(model, "fingertip", INDEX_JOINTS,
                               qpos={"pip_flexion": 0.5, "mcp_flexion": 0.3})
    assert by_name.q.tolist() == [0.3, 0.0, 0.5, 0.0]
    assert np.array_equal(by_name.evaluate()[0], by_name.evaluate([0.3, 0, 0.5, 0])[0])
    assert np.array_equal(by_name.evaluate({"dip_flexion": 0.2})[1],
                          by_name.evaluate([0.3, 0, 0.5, 0.2])[1])


@pytest.fixture(scope="module")
def design(model):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(model, "fingertip", INDEX_JOINTS, qpos=np.radians([30, 10, 45, 30]))


def test_design_carries_A_J_names_and_limits(model, design):
    assert design.A.shape == (7, 4) and design.J.shape == (3, 4)
    assert design.tendons == tuple(f"{m}_tendon" for m in MUSCLES)
    assert design.kinematics[0] == "mujoco"
    assert np.array_equal(design.A, design.kinematics[1].evaluate(design.q)[0])
    assert design.s_max is not None and design.t_max is not None and design.q_min is not None
    assert design.missing == ()
    assert tendon.structure_report(design.A).controllable


def test_velocity_polytope_and_v_a_against_vertex_enumeration(design):
    r = tendon.analyze(design)
    V = velocity_vertices(design.A, design.J, design.s_max, -design.s_max)
    v_a, v_max, planes = hull_radius(V)
    assert r["velocity_polytope"]["v_a"] == pytest.approx(v_a, rel=1e-9)
    assert r["velocity_polytope"]["v_max"] == pytest.approx(v_max, rel=1e-9)
    for f in r["velocity_polytope"]["facets"]:  # each facet plane is one of the hull's
        gap = np.abs(planes[:, :3] @ f["normal"] - 1) + np.abs(-planes[:, 3] - f["offset"])
        assert gap.min() <= 1e-9 * v_max


def test_force_polytope_and_f_a_against_vertex_enumeration(design):
    F = tendon.force_polytope(design.A, design.J, design.t_max, design.t_min)
    assert F.bounded and F.origin == "interior"
    f_a, f_max, planes = hull_radius(force_vertices(design.A, design.J, design.t_min, design.t_max))
    assert F.f_a == pytest.approx(f_a, rel=1e-9)
    assert F.max_force == pytest.approx(f_max, rel=1e-9)
    for normal, offset in zip(F.normals, F.offsets):
        gap = np.abs(planes[:, :3] @ normal - 1) + np.abs(-planes[:, 3] - offset)
        assert gap.min() <= 1e-9 * f_max
    assert tendon.analyze(design)["force"]["f_a"] == pytest.approx(f_a, rel=1e-9)


SLIDER = """
<mujoco><compiler angle="radian"/>
  <worldbody>
    <site name="anchor" pos="-1 0 0.3"/><site name="anchor2" pos="-1 0 -0.3"/>
    <body name="carriage"><joint name="slide" type="slide" axis="1 0 0"/>
      <geom type="box" size=".2 .1 .1"/><site name="c1" pos="0.1 0 0.2"/>
      <body name="link" pos="0.3 0 0"><joint name="hinge" axis="0 1 0" range="-1 1"/>
        <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/>
        <geom name="pulley" type="cylinder" zaxis="0 1 0" size="0.15 0.05"/>
        <site name="side" pos="0 0 0.5"/><site name="l1" pos="0.6 0 0.1"/><site name="tip" pos="1 0 0"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="over"><site site="anchor"/><site site="c1"/><geom geom="pulley" sidesite="side"/>
      <site site="l1"/></spatial>
    <spatial name="under"><site site="anchor2"/><site site="l1"/></spatial>
    <fixed name="mixed"><joint joint="slide" coef="2"/><joint joint="hinge" coef="-0.5"/></fixed>
  </tendon>
</mujoco>"""


def test_a_slide_joint_and_unlimited_ranges():
    """A slide column of A is -dL/dx (dimensionless) and the grid spans an
    unlimited slide by the model's extent; checked by finite differences."""
    m = mujoco.MjModel.from_xml_string(SLIDER)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        d = tendon.from_mujoco(m, "tip", ["slide", "hinge"], qpos=[0.2, 0.4])
    assert d.tendons == ("over", "under", "mixed")
    assert d.A[2].tolist() == [-2.0, 0.5]
    data = mujoco.MjData(m)
    A_fd = -central_difference(m, data, ["slide", "hinge"], np.array([0.2, 0.4]),
                               lambda dd: dd.ten_length.copy())
    J_fd = central_difference(m, data, ["slide", "hinge"], np.array([0.2, 0.4]),
                              lambda dd: dd.site("tip").xpos.copy())
    assert relative(d.A, A_fd) <= 1e-6 and relative(d.J, J_fd) <= 1e-6
    assert d.J[:, 0].tolist() == [1.0, 0.0, 0.0]  # the slide moves the tip along its axis
    finger = d.kinematics[1]
    grid = tendon.mujoco_model.posture_grid(m, finger)
    assert grid[:, 0].min() == pytest.approx(0.2 - m.stat.extent) and grid[:, 1].max() == 1.0
    assert "q_min: joints 'slide' have no range" in "\n".join(d.missing)


def test_many_joints_use_a_seeded_random_grid():
    bodies = "".join(f'<body pos="1 0 0"><joint name="j{i}" axis="0 1 0" range="-1 1"/>'
                     f'<geom type="capsule" fromto="0 0 0 1 0 0" size=".1"/>' for i in range(8))
    xml = (f'<mujoco><compiler angle="radian"/><worldbody>{bodies}<site name="tip"/>'
           + "</body>" * 8 + '</worldbody><tendon><fixed name="last"><joint joint="j7" coef="1"/>'
           '</fixed></tendon></mujoco>')
    m = mujoco.MjModel.from_xml_string(xml)
    finger = MujocoFinger(m, "tip", [f"j{i}" for i in range(8)])
    grid = tendon.mujoco_model.posture_grid(m, finger)
    assert grid.shape == (1 + tendon.mujoco_model.MAX_GRID, 8)
    assert np.array_equal(grid, tendon.mujoco_model.posture_grid(m, finger))  # seeded
    assert (grid[1:] >= -1).all() and (grid[1:] <= 1).all()
    assert finger.tendons == ("last",) and finger.evaluate()[0].tolist() == [[0.0] * 7 + [-1.0]]
