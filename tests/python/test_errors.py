"""Every bad-input class of the core raises TendonError (a ValueError) whose
message names the problem and the offending value."""

from __future__ import annotations

import numpy as np
import pytest

import tendon
from tendon import TendonError

A2 = np.array([[3 * 6 ** .5 / 4, 0, 0], [-6 ** .5 / 4, 3 ** .5, 0],
               [-6 ** .5 / 4, -3 ** .5 / 2, 1.5], [-6 ** .5 / 4, -3 ** .5 / 2, -1.5]])
J2 = -(10 / 2 ** .5) * np.eye(3)
S2 = np.array([2.0, 2, 2, 4])


def raises(match, fn, *args, **kw):
    with pytest.raises(TendonError, match=match) as info:
        fn(*args, **kw)
    assert isinstance(info.value, ValueError)
    return info.value


def test_is_value_error_with_code():
    e = raises(r"s_min\[1\] = 3 must be < s_max\[1\] = 2", tendon.velocity_polytope, A2, J2, S2,
               [-1, 3, -1, -1])
    assert e.code == -104 and e.status == "invalid limits"


def test_tension_limit_errors_name_limits_not_speeds():
    e = raises(r"t_min\[0\] = 2 must be < t_max\[0\] = 1", tendon.force_polytope, A2, J2, [1] * 4, [2] * 4)
    assert e.code == -104 and e.status == "invalid limits"


@pytest.mark.parametrize("fn", [
    lambda A, J: tendon.velocity_polytope(A, J, S2),
    lambda A, J: tendon.velocity_ellipsoid(A, J),
    lambda A, J: tendon.isotropy(A, J),
    lambda A, J: tendon.dexterous_velocity(A, J, S2),
])
def test_shape_mismatch_J(fn):
    raises(r"J is 3x2 but must have 3 columns", fn, A2, J2[:, :2])


def test_shape_mismatches():
    raises(r"s_max has 3 entries but 4 are expected", tendon.velocity_polytope, A2, J2, S2[:3])
    raises(r"A must be a 2-D matrix, got an array of shape \(4,\)", tendon.structure_report, S2)
    raises(r"Jacobian has 4 rows but must have 1..n = 3 rows", tendon.velocity_polytope, A2,
           np.ones((4, 3)), S2)
    raises(r"q \(joint angles, rad\) has 2 entries but 3 are expected", tendon.finger3_jacobian,
           [1, 2, 3], [0, 0])
    raises(r"the 3-DOF finger model has 3 joints, got n_joints = 2", tendon.finger3_jacobian,
           [1, 2], [0, 0])
    raises(r"DH table is 2x3 but must have 4 columns", tendon.dh_jacobian, np.ones((2, 3)), [0, 0])


def test_empty():
    raises(r"A is empty \(shape \(0, 3\)\)", tendon.structure_report, np.zeros((0, 3)))
    raises(r"J is empty", tendon.velocity_ellipsoid, A2, np.zeros((0, 3)))
    raises(r"link lengths has 0 entries|number of joints|n_joints = 0", tendon.planar_jacobian, [], [])


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_not_finite(bad):
    A = A2.copy()
    A[2, 1] = bad
    raises(rf"A\[2\]\[1\] = {bad} is not finite".replace("inf", "-?inf").replace("nan", "-?nan"),
           tendon.velocity_polytope, A, J2, S2)
    J = J2.copy()
    J[0, 2] = bad
    raises(r"J\[0\]\[2\] = .* is not finite", tendon.velocity_ellipsoid, A2, J)
    s = S2.copy()
    s[3] = bad
    raises(r"s_max\[3\] = .* is not finite", tendon.velocity_polytope, A2, J2, s)
    raises(r"q\[1\] = .* is not finite", tendon.finger3_jacobian, [1, 2, 3], [0, bad, 0])


def test_limits():
    raises(r"s_min\[2\] = 2 must be < s_max\[2\] = 2", tendon.tendon_polytope, A2, S2,
           [-2, -2, 2, -4])  # zero-width interval
    raises(r"s_max\[0\] = 0 must be > 0 \(no s_min given", tendon.velocity_polytope, A2, J2,
           [0, 2, 2, 4])
    raises(r"tendon speed limits \[0.5, 2\] of tendon 1 must contain 0", tendon.velocity_polytope,
           A2, J2, S2, [-2, 0.5, -2, -4])
    raises(r"s_min\[3\] = 5 must be < s_max\[3\] = 4", tendon.velocity_polytope, A2, J2, S2,
           [-2, -2, -2, 5])


def test_rank_deficient():
    A = np.array([[1.0, 2, 0], [2, 4, 0], [-1, -2, 0], [3, 6, 0]])
    raises(r"structure matrix A \(4x3\) has rank 1 < n = 3", tendon.velocity_polytope, A, J2, S2)
    raises(r"rank 1 < n = 3", tendon.velocity_ellipsoid, A, J2)
    raises(r"rank 1 < n = 3", tendon.tendon_polytope, A, S2)
    rep = tendon.structure_report(A)  # analysis itself reports instead of raising
    assert not rep.controllable and any("rank(A) = 1 < n = 3" in r for r in rep.reasons)


def test_singular_independent_set():
    A = np.array([[1.0, 0], [2, 0], [-1, 1], [-1, -1]])
    raises(r"independent tendons \{0, 1\} give a singular 2x2 submatrix", tendon.coordination, A, [0, 1])
    raises(r"independent tendons \{0, 1\}", tendon.tendon_polytope, A, [1, 1, 1, 1], None, [0, 1])
    raises(r"independent\[1\] = 7 is not a tendon index in 0..3", tendon.coordination, A, [0, 7])
    raises(r"independent\[1\] = 0 repeats a tendon", tendon.coordination, A, [0, 0])
    raises(r"must be 2 integer tendon indices", tendon.coordination, A, [0.5, 1])


def test_non_numeric_inputs():
    raises(r"A has text entries: A\[0\]\[0\] = 'a'; pass a matrix of real numbers",
           tendon.structure_report, [["a", 1], [2, 3], [4, 5]])
    raises(r"s_max has text entries: s_max\[0\] = 'x'; pass a vector of real numbers",
           tendon.velocity_polytope, A2, J2, ["x"] * 4)
    raises(r"A must be a matrix of numbers", tendon.structure_report, [[1, 2], [3]])
    raises(r"kinematics model 'cartesian' is not one of", tendon.jacobian, ("cartesian", [1]), [0])
    raises(r"kinematics must be a \(model, parameters\) pair", tendon.jacobian, "planar", [0])
    raises(r"isotropy tolerance tol = -1", tendon.isotropy, A2, J2, tol=-1)


def test_lists_ints_and_transposes_are_accepted():
    """Convenient inputs never surface as a ctypes.ArgumentError."""
    P1 = tendon.velocity_polytope(A2.tolist(), J2.tolist(), [2, 2, 2, 4])
    P2 = tendon.velocity_polytope(np.asfortranarray(A2), J2.T.T, np.array([2, 2, 2, 4]))
    np.testing.assert_array_equal(P1.vertices, P2.vertices)
    # int matrix; rows 1, 2 are best conditioned: theta1 = -(s1 + s2)/2 = s0
    B = tendon.coordination(np.array([[1, 0], [-1, 1], [-1, -1]]))
    assert B.independent == (1, 2)
    np.testing.assert_allclose(B, [[-0.5, -0.5]])


def test_read_only_and_strided_inputs_are_passed_correctly():
    """Arrays reach the C API by address: writable ones through the buffer
    protocol, read-only ones (views of constants, memory maps) by their data
    pointer, strided ones after a contiguous copy. All give the same result."""
    s = np.array([2.0, 2, 2, 4])
    want = tendon.velocity_polytope(A2, J2, s)
    ro = [x.copy() for x in (A2, J2, s)]
    for x in ro:
        x.flags.writeable = False
    got = tendon.velocity_polytope(*ro)
    np.testing.assert_array_equal(got.vertices, want.vertices)
    wide = np.zeros((4, 6))
    wide[:, ::2] = A2  # a strided view of A2
    got = tendon.velocity_polytope(wide[:, ::2], J2, s[::1])
    np.testing.assert_array_equal(got.vertices, want.vertices)
    assert abs(tendon.dexterous_velocity(*ro) - want.inscribed_radius) <= 1e-12 * want.inscribed_radius
    assert [list(f) for f in got.facet_vertices] == [list(f) for f in want.facet_vertices]
