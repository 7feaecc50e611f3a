"""Design files whose finger is a MuJoCo model (kinematics.model: mujoco): the
shipped Example 2 designs against the paper and the finger3 design, the index
finger (d = 3 < n = 4) against vertex enumeration, the maps and the best
configuration through the posture map, and the file's errors named by key."""

from __future__ import annotations

import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from mujoco_helpers import INDEX, INDEX_JOINTS, hull_radius, mujoco, velocity_vertices  # noqa: F401

import tendon

EX2_RANGES = np.radians([[45, 135], [10, 80], [30, 150]])


def index_file(tmp_path: Path, **change) -> Path:
    """A design file for a copy of the index finger model in tmp_path/models
    (the file's path is relative to the design file), with sections or fields
    (``section__field``) changed."""
    (tmp_path / "models").mkdir(exist_ok=True)
    shutil.copy(INDEX, tmp_path / "models" / INDEX.name)
    doc = {"name": "index finger", "units": {"length": "m", "time": "s"},
           "kinematics": {"model": "mujoco", "file": f"models/{INDEX.name}",
                          "site": "fingertip", "joints": list(INDEX_JOINTS)},
           "structure_matrix": {"from": "mujoco"},
           "configuration": {"unit": "deg", "q": [30, 10, 45, 30]}}
    for key, value in change.items():
        section, _, field = key.partition("__")
        if field:
            doc[section][field] = value
        else:
            doc[section] = value
    path = tmp_path / "index.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.fixture
def index_design(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.load_design(index_file(tmp_path))


def test_shipped_spatial_design_is_example2(ex2):
    d = tendon.load_design("paper_example2_mujoco_spatial")
    assert d.kinematics[0] == "mujoco" and d.tendons == ("s1", "s2", "s3", "s4")
    assert np.abs(d.A - ex2["A"]).max() <= 1e-9 * np.abs(ex2["A"]).max()
    assert np.allclose([d.q_min, d.q_max], EX2_RANGES.T, rtol=0, atol=1e-12)
    assert d.t_max.tolist() == [10] * 4 and d.t_min.tolist() == [1] * 4 and d.tension_unit == "N"
    assert d.independent == (0, 1, 2) and d.missing == () and d.angle_unit == "deg"
    r = tendon.analyze(d)
    assert r["velocity_polytope"]["v_a"] == pytest.approx(40 / (3 * 3 ** 0.5), rel=1e-9)
    assert r["velocity_polytope"]["v_a"] == pytest.approx(ex2["printed_v_a"], rel=1e-3)


@pytest.mark.parametrize("name", ["paper_example2_mujoco_fixed", "paper_example2_mujoco_spatial"])
def test_maps_over_postures_equal_the_finger3_design(name):
    """MuJoCo's J(q) and A(q) against the paper's eq. (21) finger with constant A."""
    d, ref = tendon.load_design(name), tendon.load_design("paper_example2")
    g = [np.linspace(lo + 0.05, hi - 0.05, 5) for lo, hi in EX2_RANGES]
    Q = np.stack(np.meshgrid(*g, indexing="ij"), -1)
    M = tendon.dexterity_map(d.kinematics, d.A, d.s_max, Q, t_max=d.t_max, t_min=d.t_min)
    R = tendon.dexterity_map(ref.kinematics, ref.A, ref.s_max, Q, t_max=ref.t_max, t_min=ref.t_min)
    assert M.v_a.shape == (5, 5, 5) and np.array_equal(M.Q, Q)
    for measure in ("v_a", "volume", "f_a"):
        assert np.allclose(getattr(M, measure), getattr(R, measure), rtol=1e-9, atol=0), measure
    assert np.allclose(M.condition, R.condition, rtol=1e-8)


def test_best_configuration_of_a_mujoco_design(ex2):
    d = tendon.load_design("paper_example2_mujoco_spatial")
    best = tendon.best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, seed=1,
                                     global_evaluations=400, local_evaluations=300)
    assert np.all(best.q >= d.q_min) and np.all(best.q <= d.q_max)
    J = tendon.jacobian(("finger3", ex2["lengths"]), best.q)  # the paper's J, not MuJoCo's
    rows = ex2["A"] @ np.linalg.inv(J)
    assert best.v_a == pytest.approx(np.min(d.s_max / np.linalg.norm(rows, axis=1)), rel=1e-9)
    grid = tendon.dexterity_map(("finger3", ex2["lengths"]), ex2["A"], d.s_max,
                                np.stack(np.meshgrid(*[np.linspace(lo, hi, 15) for lo, hi in EX2_RANGES],
                                                     indexing="ij"), -1))
    assert best.v_a >= grid.v_a.max() * (1 - 1e-9)
    assert best.algorithm == "SAMPLE (posture map) + COMPASS" and best.evaluations <= 700


def test_index_finger_design_file_redundant(index_design):
    d = index_design
    assert d.A.shape == (7, 4) and d.J.shape == (3, 4) and d.source.endswith(".yaml")
    rng = np.random.default_rng(5)
    Q = d.q_min + (d.q_max - d.q_min) * rng.random((6, 4))
    M = tendon.dexterity_map(d.kinematics, None, d.s_max, Q, measures=("v_a",))
    finger = d.kinematics[1]
    for q, v in zip(Q, M.v_a):
        A, J = finger.evaluate(q)
        assert v == pytest.approx(hull_radius(velocity_vertices(A, J, d.s_max, -d.s_max))[0], rel=1e-9)
    best = tendon.best_configuration(d.kinematics, None, d.s_max, d.q_min, d.q_max,
                                     global_evaluations=200, local_evaluations=100)
    A, J = finger.evaluate(best.q)
    assert best.v_a == pytest.approx(hull_radius(velocity_vertices(A, J, d.s_max, -d.s_max))[0],
                                     rel=1e-9)
    sample = tendon.dexterity_map(d.kinematics, None, d.s_max, d.q_min + (d.q_max - d.q_min)
                                  * np.random.default_rng(0).random((199, 4)), measures=("v_a",))
    assert best.v_a >= 0.9 * sample.v_a.max()  # a search of 300 evaluations, near a sample's best


@pytest.mark.parametrize("change, match", [
    ({"kinematics__site": "fingertp"}, r"key 'kinematics.site': site 'fingertp' not found; sites in the model: fingertip, "),
    ({"kinematics__joints": ["mcp_flexion", "wrist", "pip_flexion", "dip_flexion"]}, r"key 'kinematics.joints': joint 'wrist' is a ball joint"),
    ({"kinematics__joints": ["mcp_flexion", "mcp_flexion", "pip_flexion", "dip_flexion"]}, r"key 'kinematics.joints\[1\]': joint 'mcp_flexion' is given twice"),
    ({"kinematics__file": "models/none.xml"}, r"key 'kinematics.file': 'models/none.xml': no such MJCF model file"),
    ({"kinematics__sight": "x"}, r"key 'kinematics.sight': unknown key \(did you mean 'site'\?"),
    ({"structure_matrix": {"from": "file"}}, r"key 'structure_matrix.from': must be 'mujoco', got 'file'"),
    ({"structure_matrix": {"from": "mujoco", "tendons": ["FDS_tendon", "thumb"]}},
     r"key 'structure_matrix.tendons': tendon 'thumb' not found"),
    ({"configuration": {"unit": "deg", "q": [1, 2, 3]}}, r"key 'configuration.q': expected 4 numbers, got 3"),
    ({"limits": {"s_max": [1, 2]}}, r"key 'limits.s_max': s_max must be a number or 7 numbers"),
    ({"tension_limits": {"unit": "N", "t_min": 5, "t_max": 2}}, r"key 'tension_limits.t_min': t_min\[0\], t_max\[0\]"),
    ({"joint_limits": {"unit": "deg", "lower": [0, 0, 0, 0], "upper": [0, 1, 1, 1]}},
     r"key 'joint_limits.lower': q_min\[0\] \(joint 'mcp_flexion'\) = 0 must be below"),
])
def test_errors_name_the_key(tmp_path, change, match):
    path = index_file(tmp_path, **change)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        with pytest.raises(tendon.TendonError, match=match) as exc:
            tendon.load_design(path)
    assert str(exc.value).startswith(str(path))


@pytest.mark.parametrize("deg", [(90, 45, 135), (60, 20, 100)])
def test_joint_positions_are_the_finger3_chains(deg):
    """MuJoCo's joint anchors and site against the library's finger3 chain (eq. 21's frames)."""
    d, ref = tendon.load_design("paper_example2_mujoco_spatial"), tendon.load_design("paper_example2")
    q = np.radians(deg)
    P = tendon.joint_positions(d.kinematics, q)
    assert P.shape == (4, 3)
    assert np.allclose(P, tendon.joint_positions(ref.kinematics, q), rtol=0, atol=1e-12)
    assert np.array_equal(P[-1], tendon.tip_position(d.kinematics, q))
