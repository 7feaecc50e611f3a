"""Design.J, the Jacobian at the design's configuration, for every kinematics
model: the shipped design files (planar, finger3, dh, mujoco) against closed
forms and the paper's printed J; a design file names no tendons (a MuJoCo one
names the model's) and misses nothing."""

from __future__ import annotations

import numpy as np
import pytest

import tendon


def planar(lengths, q) -> np.ndarray:
    phi = np.cumsum(q)
    cols = [[-np.sum(lengths[j:] * np.sin(phi[j:])), np.sum(lengths[j:] * np.cos(phi[j:]))]
            for j in range(len(q))]
    return np.array(cols).T


@pytest.mark.parametrize("name", sorted(tendon.builtin_designs()))
def test_every_shipped_design_has_its_jacobian(name):
    if "mujoco" in name:
        pytest.importorskip("mujoco", reason="a MuJoCo design needs the optional mujoco package "
                                              "(pip install '.[mujoco]')")
    d = tendon.load_design(name)
    assert np.array_equal(d.J, tendon.jacobian(d.kinematics, d.q))
    assert d.J.shape == (2 if d.kinematics[0] == "planar" else 3, d.A.shape[1])
    assert (d.tendons is None) == (d.kinematics[0] != "mujoco") and d.missing == ()
    if d.kinematics[0] == "planar":
        assert np.allclose(d.J, planar(np.asarray(d.kinematics[1]), d.q), rtol=0, atol=1e-12)


def test_example2_J_is_the_papers(ex2):
    d = tendon.load_design("paper_example2")
    assert np.allclose(d.J, ex2["J"], rtol=0, atol=1e-11)
    assert np.allclose(d.J, -(10 / np.sqrt(2)) * np.eye(3), rtol=0, atol=1e-12)
