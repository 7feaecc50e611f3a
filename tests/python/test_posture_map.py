"""tendon.posture_map: one (A_i, J_i) per configuration. Each value equals the
per-configuration functions exactly (the C promise), d = n against the closed
form computed here with numpy and f_a against scipy's hull of the force
zonotope; bad input names its configuration."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import tendon

A_EX2 = np.array([[3 * 6 ** 0.5 / 4, 0, 0], [-(6 ** 0.5) / 4, 3 ** 0.5, 0],
                  [-(6 ** 0.5) / 4, -(3 ** 0.5) / 2, 1.5], [-(6 ** 0.5) / 4, -(3 ** 0.5) / 2, -1.5]])
S_MAX = np.array([2.0, 2, 2, 4])
T_MAX = np.array([10.0, 12, 14, 16])


def stacks(k: int, d: int, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """k structure matrices of Example 2's routing with moment arms scaled by
    0.5..1.5 per entry, and k Jacobians uniform in [-10, 10] (d x 3)."""
    rng = np.random.default_rng(seed)
    A = A_EX2 * rng.uniform(0.5, 1.5, (k, 4, 3))
    J = rng.uniform(-10, 10, (k, d, 3))
    return A, J


@pytest.mark.parametrize("d", [3, 2])
def test_equals_per_configuration_calls_exactly(d):
    A, J = stacks(40, d)
    M = tendon.posture_map(A, J, S_MAX, t_max=T_MAX)
    for i in range(len(A)):
        e = tendon.velocity_ellipsoid(A[i], J[i])
        exact = [tendon.dexterous_velocity(A[i], J[i], S_MAX), e.volume, e.condition,
                 tendon.isotropy(A[i], J[i]).residual, tendon.dexterous_force(A[i], J[i], T_MAX)]
        got = [M.v_a[i], M.volume[i], M.condition[i], M.isotropy_residual[i], M.f_a[i]]
        assert np.array(got).tobytes() == np.array(exact, dtype=float).tobytes(), i


def test_square_v_a_is_the_closed_form():
    """d = n: v_a = min_i s_max_i / |row_i(A J^-1)| (section 4), in numpy."""
    A, J = stacks(30, 3, seed=8)
    M = tendon.posture_map(A, J, S_MAX, measures=("v_a",))
    for i in range(len(A)):
        rows = A[i] @ np.linalg.inv(J[i])
        expected = np.min(S_MAX / np.linalg.norm(rows, axis=1))
        assert M.v_a[i] == pytest.approx(expected, rel=1e-10)
    assert np.isnan(M.volume).all() and M.f_a is None


def test_square_f_a_is_the_zonotope_inradius():
    """d = n: F = J^-T A^T [0, t_max], a zonotope; its inscribed radius about 0
    from scipy's hull of the 2^m images of the box corners."""
    A, J = stacks(12, 3, seed=9)
    M = tendon.posture_map(A, J, t_max=T_MAX, measures=("f_a",))
    corners = np.array(list(itertools.product((0, 1), repeat=4))) * T_MAX
    for i in range(len(A)):
        points = corners @ A[i] @ np.linalg.inv(J[i])  # rows: (J^-T A^T t)^T
        hull = ConvexHull(points)
        assert M.f_a[i] == pytest.approx(max(0.0, float(np.min(-hull.equations[:, 3]))), rel=1e-9)


def test_threads_agree_and_grid_shape():
    A, J = stacks(2 * 3 * 5, 2, seed=4)
    A, J = A.reshape(2, 15, 4, 3), J.reshape(2, 15, 2, 3)
    Q = np.zeros((2, 15, 3))
    one = tendon.posture_map(A, J, S_MAX, t_max=T_MAX, Q=Q)
    two = tendon.posture_map(A, J, S_MAX, t_max=T_MAX, Q=Q, threads=2)
    assert one.v_a.shape == (2, 15) and one.Q.shape == (2, 15, 3)
    for name in ("v_a", "volume", "condition", "isotropy_residual", "f_a"):
        assert getattr(one, name).tobytes() == getattr(two, name).tobytes(), name


def test_constant_stack_is_the_constant_map():
    q = np.radians(np.stack([np.linspace(30, 120, 9), np.linspace(10, 80, 9), np.linspace(20, 150, 9)], 1))
    kin = ("finger3", [10 / 2 ** 0.5, 10, 10 / 2 ** 0.5])
    J = np.stack([tendon.jacobian(kin, qi) for qi in q])
    A = np.broadcast_to(A_EX2, (9, 4, 3))
    posture = tendon.posture_map(A, J, S_MAX, t_max=T_MAX, Q=q)
    constant = tendon.dexterity_map(kin, A_EX2, S_MAX, q, t_max=T_MAX)
    for name in ("v_a", "volume", "condition", "isotropy_residual", "f_a"):
        assert getattr(posture, name).tobytes() == getattr(constant, name).tobytes(), name
    assert posture.argmax()[0].tolist() == constant.argmax()[0].tolist()


@pytest.mark.parametrize("threads", [1, 2])
def test_bad_configuration_is_named(threads):
    A, J = stacks(10, 3)
    A[6, 1, 1] = np.nan
    with pytest.raises(tendon.TendonError, match=r"configuration 6: A\[1\]\[1\] = nan") as exc:
        tendon.posture_map(A, J, S_MAX, threads=threads)
    assert exc.value.code == tendon.errors.Status.NOT_FINITE
    A, J = stacks(10, 3)
    A[4, :, 2] = 0.0  # no tendon acts on joint 3 there: rank 2
    A[8, :, 2] = 0.0
    with pytest.raises(tendon.TendonError, match=r"^configuration 4: ") as exc:
        tendon.posture_map(A, J, S_MAX, threads=threads)
    assert exc.value.code == tendon.errors.Status.RANK_DEFICIENT


@pytest.mark.parametrize("A, J, kwargs, match", [
    (np.ones((4, 3)), np.ones((3, 3)), {}, "stack of m x n structure"),
    (np.ones((2, 4, 3)), np.ones((3, 3, 3)), {}, "configurations of shape"),
    (np.ones((2, 4, 3)), np.ones((2, 3, 2)), {}, "one column per joint"),
    (np.ones((2, 4, 3)), np.ones((2, 4, 3)), {"s_max": S_MAX}, "must have 1..n = 3 rows"),
    (np.ones((2, 4, 3)), np.ones((2, 3, 3)), {}, "measure v_a needs the tendon speed limits"),
    (np.ones((2, 4, 3)), np.ones((2, 3, 3)), {"s_max": S_MAX, "measures": ("f_a",)}, "t_max"),
    (np.ones((2, 4, 3)), np.ones((2, 3, 3)), {"s_max": S_MAX, "threads": 1.5}, "threads"),
    (np.ones((2, 4, 3)), np.ones((2, 3, 3)), {"s_max": S_MAX, "Q": np.ones((3, 3))}, "Q has shape"),
])
def test_bad_shapes(A, J, kwargs, match):
    with pytest.raises(tendon.TendonError, match=match):
        tendon.posture_map(A, J, **kwargs)
