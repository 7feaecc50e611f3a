"""The paper's Example 2 finger in MJCF (tendon/designs/mujoco/): with fixed
tendons MuJoCo gives A = -coef exactly; with spatial tendons over pulleys of
the paper's radii, MuJoCo (an independent physics engine) reproduces the
paper's structure matrix, its Jacobian and its v_a."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from mujoco_helpers import mujoco

import tendon

JOINTS = ["j1", "j2", "j3"]


def example2(kind: str, q, **kw) -> tendon.Design:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.from_mujoco(tendon.mujoco_models()[f"paper_example2_{kind}"], "tip", JOINTS,
                                  qpos=q, **kw)


def closed_form_J(lengths, q) -> np.ndarray:
    """The paper's eq. (21), row 2 column 1 as corrected (l2 c2), 0-based angles."""
    l1, l2, l3 = lengths
    s1, c1 = np.sin(q[0]), np.cos(q[0])
    r = l1 + l2 * np.cos(q[1]) + l3 * np.cos(q[1] + q[2])
    h = l2 * np.sin(q[1]) + l3 * np.sin(q[1] + q[2])
    s23, c23 = np.sin(q[1] + q[2]), np.cos(q[1] + q[2])
    return np.array([[-r * s1, -h * c1, -l3 * s23 * c1],
                     [r * c1, -h * s1, -l3 * s1 * s23],
                     [0.0, l2 * np.cos(q[1]) + l3 * c23, l3 * c23]])


def test_fixed_tendons_give_minus_their_coefficients_exactly(ex2):
    d = example2("fixed", ex2["q"])
    m = d.kinematics[1].model
    coef = np.zeros((4, 3))
    for i in range(m.ntendon):
        for k in range(m.tendon_adr[i], m.tendon_adr[i] + m.tendon_num[i]):
            assert m.wrap_type[k] == mujoco.mjtWrap.mjWRAP_JOINT
            coef[i, m.wrap_objid[k]] = m.wrap_prm[k]
    assert np.array_equal(d.A, -coef)
    assert np.allclose(d.A, ex2["A"], rtol=0, atol=1e-15)
    assert d.tendons == ("s1", "s2", "s3", "s4")


@pytest.mark.parametrize("deg", [(90, 45, 135), (45, 10, 30), (135, 80, 150), (60, 20, 100),
                                 (120, 70, 40)])
def test_spatial_pulleys_reproduce_the_papers_A_in_the_whole_range(ex2, deg):
    d = example2("spatial", np.radians(deg))
    assert np.abs(d.A - ex2["A"]).max() <= 1e-9 * np.abs(ex2["A"]).max()


def test_spatial_jacobian_is_the_papers(ex2):
    d = example2("spatial", ex2["q"])
    assert np.abs(d.J - closed_form_J(ex2["lengths"], ex2["q"])).max() <= 1e-12 * 10
    assert np.allclose(d.J, -(10 / np.sqrt(2)) * np.eye(3), rtol=0, atol=1e-12)
    q = np.radians([60, 20, 100])
    assert np.abs(d.kinematics[1].jacobian(q) - closed_form_J(ex2["lengths"], q)).max() <= 1e-11


def test_spatial_example2_gives_the_papers_v_a(ex2):
    d = example2("spatial", ex2["q"], s_max=ex2["s_max"], units={"length": "mm"})
    r = tendon.analyze(d)
    v_a = r["velocity_polytope"]["v_a"]
    assert v_a == pytest.approx(40 / (3 * np.sqrt(3)), rel=1e-9)
    assert v_a == pytest.approx(ex2["printed_v_a"], rel=1e-3)
    assert r["velocity_polytope"]["v_max"] == pytest.approx(np.sqrt(800 / 3), rel=1e-9)
    assert len(r["velocity_polytope"]["vertices"]) == 12
    assert r["structure"]["controllable"] and r["structure"]["pseudo_triangular"]


def test_analyze_agrees_with_the_shipped_design_file(ex2):
    """The same finger through MuJoCo and through the finger3 design file."""
    a = tendon.analyze(example2("spatial", ex2["q"], s_max=ex2["s_max"], units={"length": "mm"}))
    b = tendon.analyze(tendon.load_design("paper_example2"))
    assert np.allclose(a["jacobian"], b["jacobian"], rtol=0, atol=1e-12)
    assert np.allclose(a["tip"], b["tip"], rtol=0, atol=1e-12)
    assert a["ellipsoid"]["volume"] == pytest.approx(b["ellipsoid"]["volume"], rel=1e-9)
    assert a["velocity_polytope"]["v_a"] == pytest.approx(b["velocity_polytope"]["v_a"], rel=1e-9)
    assert a["units"] == b["units"]


def test_the_shipped_models_are_listed_without_loading_mujoco():
    models = tendon.mujoco_models()
    assert set(models) == {"paper_example2_fixed", "paper_example2_spatial", "muscle_finger"}
    assert all(p.is_file() and p.suffix == ".xml" for p in models.values())


def test_the_mujoco_page_examples_run():
    """libtendon/docs/mujoco.md's >>> blocks, as doctests (the MyoHand block,
    plain code for readers with MyoSuite, is not run)."""
    import doctest
    import re

    from conftest import REPO

    page = (REPO / "libtendon" / "docs" / "mujoco.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", page, flags=re.S) if ">>>" in b]
    assert blocks
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        for i, block in enumerate(blocks):
            result = runner.run(parser.get_doctest(block, {}, f"mujoco.md block {i}", "mujoco.md", 0),
                                out=lambda s: pytest.fail(s))
            assert result.attempted > 0 and result.failed == 0
