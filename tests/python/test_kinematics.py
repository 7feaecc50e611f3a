"""tendon.joint_positions against a forward kinematics written here in numpy
(complex numbers for the planar chain, rotation matrices for finger3,
homogeneous transforms for DH), its last row against tendon.tip_position bit
for bit, and its errors against tip_position's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import tendon
from tendon.reporting import design


def planar_points(lengths: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Base, the end of each link: partial sums of l_k e^{i phi_k}."""
    ends = np.concatenate([[0], np.cumsum(lengths * np.exp(1j * np.cumsum(q)))])
    return np.column_stack([ends.real, ends.imag])


def _rz(t: float) -> np.ndarray:
    return np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]])


def _rx(t: float) -> np.ndarray:
    return np.array([[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]])


def finger3_points(lengths: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The flexion plane (x radial, z up) of a planar two-link chain behind
    link l1, turned about the base z axis by the abduction q[0]."""
    l1, l2, l3 = lengths
    flex = planar_points(np.array([l2, l3]), q[1:])  # (radial - l1, height)
    in_plane = [np.zeros(3)] + [np.array([l1 + x, 0.0, z]) for x, z in flex]
    return np.array([_rz(q[0]) @ p for p in in_plane])


def dh_points(table: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Frame origins o_0 .. o_n of T = prod Rz(q + theta0) Tz(d) Tx(a) Rx(alpha)."""
    T = np.eye(4)
    out = [T[:3, 3].copy()]
    for (a, alpha, d, theta0), qi in zip(table, q):
        Rz, Tz, Tx, Rx = np.eye(4), np.eye(4), np.eye(4), np.eye(4)
        Rz[:3, :3], Rx[:3, :3] = _rz(qi + theta0), _rx(alpha)
        Tz[2, 3], Tx[0, 3] = d, a
        T = T @ Rz @ Tz @ Tx @ Rx
        out.append(T[:3, 3].copy())
    return np.array(out)


REFERENCE = {"planar": planar_points, "finger3": finger3_points, "dh": dh_points}


def random_model(kind: str, rng: np.random.Generator) -> tuple:
    if kind == "planar":
        n = int(rng.integers(1, 9))
        return ("planar", rng.uniform(0.1, 5, n)), n
    if kind == "finger3":
        return ("finger3", rng.uniform(0.1, 5, 3)), 3
    n = int(rng.integers(1, 9))
    table = np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-3, 3, n),
                             rng.uniform(-3, 3, n)])
    return ("dh", table), n


@pytest.mark.parametrize("kind", ["planar", "finger3", "dh"])
def test_joint_positions_are_the_forward_kinematics(kind):
    rng = np.random.default_rng(20)
    for _ in range(200):
        spec, n = random_model(kind, rng)
        q = rng.uniform(-math.pi, math.pi, n)
        pts = tendon.joint_positions(spec, q)
        ref = REFERENCE[kind](np.asarray(spec[1]), q)
        assert pts.shape == (n + 1, 2 if kind == "planar" else 3)
        scale = float(np.abs(np.asarray(spec[1])).sum())
        np.testing.assert_allclose(pts, ref, rtol=0, atol=1e-13 * scale)
        assert np.array_equal(pts[-1], tendon.tip_position(spec, q))


@pytest.mark.parametrize("name", ["paper_example1_k1", "paper_example2", "finger4", "uncontrollable"])
def test_shipped_designs_start_at_the_base_and_end_at_the_tip(name):
    d = design(name)
    pts = tendon.joint_positions(d.kinematics, d.q)
    assert pts.shape == (d.A.shape[1] + 1, 2 if d.kinematics[0] == "planar" else 3)
    assert np.array_equal(pts[0], np.zeros(pts.shape[1]))
    assert np.array_equal(pts[-1], tendon.tip_position(d.kinematics, d.q))
    np.testing.assert_allclose(pts, REFERENCE[d.kinematics[0]](np.asarray(d.kinematics[1]), d.q),
                               rtol=0, atol=1e-12)


def test_finger3_joints_are_those_of_its_dh_table():
    """finger3 and the DH chain (l1, 90 deg), (l2, 0), (l3, 0) are the same
    finger; the library computes them by separate code."""
    lengths = [10 / math.sqrt(2), 10, 10 / math.sqrt(2)]
    table = [[lengths[0], math.pi / 2, 0, 0], [lengths[1], 0, 0, 0], [lengths[2], 0, 0, 0]]
    for q in np.random.default_rng(3).uniform(-3, 3, (20, 3)):
        np.testing.assert_allclose(tendon.joint_positions(("finger3", lengths), q),
                                   tendon.joint_positions(("dh", table), q), rtol=0, atol=1e-12)


@pytest.mark.parametrize("spec, q", [
    (("planar", [1, 1]), [0.1, math.nan]),
    (("planar", [1, 1]), [0.1]),
    (("finger3", [1, 1]), [0, 0]),
    (("dh", [[1, 0, 0]]), [0]),
    (("scara", [1, 1]), [0, 0]),
    (("planar", [1] * 65), [0] * 65),
])
def test_joint_positions_reject_what_tip_position_rejects(spec, q):
    with pytest.raises(tendon.TendonError) as tip:
        tendon.tip_position(spec, q)
    with pytest.raises(tendon.TendonError) as joints:
        tendon.joint_positions(spec, q)
    assert str(joints.value) == str(tip.value) and joints.value.code == tip.value.code
