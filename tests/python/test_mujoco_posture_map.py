"""Posture maps of MuJoCo fingers: MujocoFinger.evaluate_many then
tendon.posture_map. The moment arms against central differences of MuJoCo's
tendon lengths, v_a and f_a against vertex enumeration and scipy's hull on
those A and J (d = 3 < n = 4, the index finger), and the spatial Example 2
(d = n) against the paper's v_a over its joint ranges."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from mujoco_helpers import (INDEX, INDEX_JOINTS, central_difference, force_vertices, hull_radius,
                            mujoco, velocity_vertices)

import tendon
from tendon.mujoco_model import MujocoFinger

POSTURES = np.radians([(0, 0, 0, 0), (30, 10, 45, 30), (60, -15, 90, 60), (45, -20, 60, 40),
                       (85, 0, 100, 75)])


@pytest.fixture(scope="module")
def index():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(INDEX, "fingertip", INDEX_JOINTS)


def test_index_finger_map_against_independent_computations(index):
    finger = index.kinematics[1]
    A, J = finger.evaluate_many(POSTURES)
    M = tendon.posture_map(A, J, index.s_max, t_max=index.t_max, t_min=index.t_min, Q=POSTURES)
    model = mujoco.MjModel.from_xml_path(str(INDEX))
    data = mujoco.MjData(model)
    for i, q in enumerate(POSTURES):
        lengths = central_difference(model, data, INDEX_JOINTS, q,
                                     lambda d: d.ten_length[finger.tendon_ids])
        assert np.abs(A[i] + lengths).max() <= 1e-6 * np.abs(A[i]).max()
        v_a, _, _ = hull_radius(velocity_vertices(A[i], J[i], index.s_max, -index.s_max))
        assert M.v_a[i] == pytest.approx(v_a, rel=1e-9)
        f_a, _, _ = hull_radius(force_vertices(A[i], J[i], index.t_min, index.t_max))
        assert M.f_a[i] == pytest.approx(max(f_a, 0.0), rel=1e-9, abs=1e-12)
    assert np.ptp(M.v_a) > 0.05 * M.v_a.max()  # the moment arms move: v_a changes with q


def test_index_finger_map_threads_and_single_calls(index):
    finger = index.kinematics[1]
    rng = np.random.default_rng(1)
    Q = index.q_min + (index.q_max - index.q_min) * rng.random((64, 4))
    A, J = finger.evaluate_many(Q)
    one = tendon.posture_map(A, J, index.s_max, t_max=index.t_max)
    two = tendon.posture_map(A, J, index.s_max, t_max=index.t_max, threads=2)
    assert one.v_a.tobytes() == two.v_a.tobytes() and one.f_a.tobytes() == two.f_a.tobytes()
    for i in (0, 17, 63):
        assert one.v_a[i] == tendon.dexterous_velocity(A[i], J[i], index.s_max)
        assert one.f_a[i] == tendon.dexterous_force(A[i], J[i], index.t_max, index.t_min)


def test_spatial_example2_map_is_the_papers_v_a(ex2):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        d = tendon.from_mujoco(tendon.mujoco_models()["paper_example2_spatial"], "tip",
                               ["j1", "j2", "j3"], qpos=ex2["q"], s_max=[2, 2, 2, 4])
    finger = d.kinematics[1]
    Q = np.radians([(90, 45, 135), (60, 30, 90), (120, 70, 40), (45, 10, 30)])
    A, J = finger.evaluate_many(Q)
    M = tendon.posture_map(A, J, d.s_max)
    for i in range(len(Q)):  # d = n: the closed form on the paper's A and MuJoCo's J
        rows = ex2["A"] @ np.linalg.inv(J[i])
        assert M.v_a[i] == pytest.approx(np.min(d.s_max / np.linalg.norm(rows, axis=1)), rel=1e-9)
    assert M.v_a[0] == pytest.approx(40 / (3 * 3 ** 0.5), rel=1e-9)
