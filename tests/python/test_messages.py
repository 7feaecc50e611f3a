"""Messages that say what to fix: the exception type, its C status code and
its text, for each mistake a new user was seen to make."""

from __future__ import annotations

import numpy as np
import pytest

import tendon
from tendon import _ffi
from tendon.errors import STATUS_NAMES, Status

A2 = np.array([[1.8371173070873834, 0, 0], [-0.6123724356957945, 1.7320508075688772, 0],
               [-0.6123724356957945, -0.8660254037844386, 1.5],
               [-0.6123724356957945, -0.8660254037844386, -1.5]])
J2 = -7.0710678118654755 * np.eye(3)
J_PLANAR = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
A_PLANAR = np.array([[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]], dtype=float)


def test_python_status_mirror_matches_the_c_library():
    for code in range(-999, 1):
        name = _ffi.status_string(code)
        if name != "unknown status":
            assert code in STATUS_NAMES, f"C status {code} ({name}) missing from tendon.Status"
            assert STATUS_NAMES[code] == name
    assert set(STATUS_NAMES) == {int(s) for s in Status}


def raised(fn, *args, **kwargs) -> tendon.TendonError:
    with pytest.raises(tendon.TendonError) as info:
        fn(*args, **kwargs)
    return info.value


def test_errors_raised_in_python_carry_the_c_status_they_stand_for():
    e = raised(tendon.velocity_polytope, A2, J2, [2, 2, 2])  # s_max too short
    assert e.code == Status.DIMENSION and e.status == "dimension error"
    e = raised(tendon.velocity_polytope, A2, J2, ["x"] * 4)
    assert e.code == Status.INVALID_ARGUMENT and e.status == "invalid argument"
    assert e.code != Status.OK


@pytest.mark.parametrize("A, J", [(A2, J2), (A_PLANAR, J_PLANAR)], ids=["square", "planar3R"])
@pytest.mark.parametrize("call", [
    lambda A, J: tendon.velocity_polytope(A, J, np.full(A.shape[1], 2.0)),
    lambda A, J: tendon.dexterous_velocity(A, J, np.full(A.shape[1], 2.0)),
    lambda A, J: tendon.velocity_ellipsoid(A, J),
    lambda A, J: tendon.isotropy(A, J),
], ids=["velocity_polytope", "dexterous_velocity", "velocity_ellipsoid", "isotropy"])
def test_a_transposed_structure_matrix_is_named_as_such(A, J, call):
    e = raised(call, A.T, J)
    m, n = A.shape
    assert e.code == Status.DIMENSION
    assert f"A is {n}x{m} but J has {n} columns: A looks transposed" in str(e)
    assert f"pass the {m}x{n} structure matrix" in str(e)
    assert "J is" not in str(e)  # J is not blamed


def test_a_wrong_jacobian_is_still_blamed_on_j():
    e = raised(tendon.velocity_polytope, A2, np.eye(2), [2, 2, 2, 4])
    assert e.code == Status.DIMENSION and "J is 2x2 but must have 3 columns (one per joint)" in str(e)
    assert "transposed" not in str(e)
    e = raised(tendon.velocity_polytope, A2, np.eye(3, 2), [2, 2, 2, 4])
    assert "J is 3x2 but must have 3 columns (one per joint); it looks transposed" in str(e)


def test_a_transposed_matrix_against_the_joint_count_gets_the_hint():
    model = ("planar", [40, 30, 20])
    e = raised(tendon.dexterity_map, model, A_PLANAR.T, [2] * 4, np.zeros((1, 3)))
    assert e.code == Status.DIMENSION and "it looks transposed" in str(e)


def test_results_print_as_one_line_with_their_key_numbers():
    J = tendon.finger3_jacobian([7.0710678118654755, 10, 7.0710678118654755], np.radians([90, 45, 135]))
    P = tendon.velocity_polytope(A2, J, [2, 2, 2, 4])
    Q = np.radians([[90, 45, 135], [80, 40, 100]])
    shown = {
        "polytope": (repr(P), ["12 vertices", "8 facets", f"v_a={40 / (3 * np.sqrt(3)):.6g}"]),
        "planar": (repr(tendon.velocity_polytope(A_PLANAR, J_PLANAR, [2] * 4)), ["dim 2"]),
        "ellipsoid": (repr(tendon.velocity_ellipsoid(A2, J)), ["radii=[3.33333, 3.33333, 3.33333]"]),
        "isotropy": (repr(tendon.isotropy(A2, J)), ["isotropic", "c=3.33333"]),
        "structure": (repr(tendon.structure_report(A2)), ["controllable", "rank 3"]),
        "map": (repr(tendon.dexterity_map(("finger3", [7.07, 10, 7.07]), A2, [2, 2, 2, 4], Q)),
                ["2 configurations", "max v_a="]),
    }
    for name, (text, parts) in shown.items():
        assert "\n" not in text and len(text) < 200, name
        for part in parts:
            assert part in text, (name, text)
    flat = tendon.velocity_polytope(A2, tendon.finger3_jacobian([7.07, 10, 7.07], [np.pi / 2, 0, 0]),
                                    [2, 2, 2, 4])
    assert "flat, affine dim 2" in repr(flat) and "v_a=0" in repr(flat)
    bad = tendon.structure_report([[1, 0], [0, 1], [1, 1]])
    assert repr(bad).startswith("StructureReport(not controllable: no strictly positive tension")


def test_degrees_passed_as_radians_warn_at_the_callers_line():
    with pytest.warns(tendon.TendonWarning, match=r"q\[0\] = 90 rad is more than 2\*pi: the Python "
                      r"API takes radians \(np.radians") as record:
        tendon.finger3_jacobian([1, 2, 3], [90, 45, 135])
    assert record[0].filename == __file__


def test_non_positive_link_lengths_are_errors():
    e = raised(tendon.planar_jacobian, [1, -2], [0, 0])
    assert str(e).startswith("planar link length lengths[1] = -2 must be > 0: a real link has a "
                             "positive length")
    assert e.code == Status.INVALID_ARGUMENT
    assert "lengths[0] = 0 must be > 0" in str(raised(tendon.Model, ("finger3", [0, 1, 1])))
    assert "lengths[2] = -1 must be > 0" in str(raised(tendon.best_configuration, A=A_PLANAR,
                                                       kinematics=("planar", [40, 30, -1]),
                                                       s_max=[1] * 4, q_min=[0] * 3, q_max=[1] * 3))


def test_non_positive_link_length_in_a_design_file_names_the_key(tmp_path):
    text = EX2.replace("lengths: [10/sqrt(2), 10, 10/sqrt(2)]", "lengths: [10/sqrt(2), -10, 10]")
    e = raised(tendon.load_design, _design(tmp_path, text))
    assert "key 'kinematics.lengths[1]': -10 must be > 0: a real link has a positive length" in str(e)


def test_ordinary_input_does_not_warn():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tendon.finger3_jacobian([1, 2, 3], np.radians([90, 45, 135]))
        tendon.planar_jacobian([40, 30, 20], [-6.2, 0, 6.2])


def _design(tmp_path, text: str):
    path = tmp_path / "d.yaml"
    path.write_text(text)
    return path


EX2 = """kinematics: {model: finger3, lengths: [10/sqrt(2), 10, 10/sqrt(2)]}
configuration: {unit: deg, q: [90, 45, 135]}
structure_matrix:
  - [3*sqrt(6)/4, 0, 0]
  - [-sqrt(6)/4, sqrt(3), 0]
  - [-sqrt(6)/4, -sqrt(3)/2, 3/2]
  - [-sqrt(6)/4, -sqrt(3)/2, -3/2]
limits: {s_max: [2, 2, 2, 4]}
"""


@pytest.mark.parametrize("typo, key, meant", [
    ("structure_matrix:", "structure_matrx", "structure_matrix"),
    ("s_max:", "smax", "s_max"),
    ("configuration:", "configuraton", "configuration"),
])
def test_a_misspelt_key_is_named_with_a_suggestion(tmp_path, typo, key, meant):
    e = raised(tendon.load_design, _design(tmp_path, EX2.replace(typo, f"{key}:")))
    assert e.code == Status.INVALID_ARGUMENT
    assert f"'{key}" in str(e) or f".{key}'" in str(e)
    assert f"unknown key (did you mean '{meant}'?" in str(e)
    assert "is missing" not in str(e)


def test_a_link_count_that_disagrees_with_a_blames_the_kinematics(tmp_path):
    text = EX2.replace("model: finger3, lengths: [10/sqrt(2), 10, 10/sqrt(2)]",
                       "model: planar, lengths: [10, 10, 10, 10]")
    e = raised(tendon.load_design, _design(tmp_path, text))
    assert "key 'kinematics.lengths': 4 link lengths give 4 joints, but structure_matrix has 3 " \
           "columns (one per joint)" in str(e)
    assert "configuration" not in str(e)


def test_no_units_key_reads_as_length_units(tmp_path):
    d = tendon.load_design(_design(tmp_path, EX2))
    assert d.speed_unit == "length units/s"


def test_a_configuration_outside_the_joint_limits_warns_in_the_files_unit(tmp_path):
    text = EX2 + "joint_limits: {unit: deg, lower: [45, 50, 30], upper: [135, 80, 150]}\n"
    with pytest.warns(tendon.TendonWarning, match=r"configuration.q\[1\] = 45 deg is outside "
                      r"joint_limits \[50, 80\] deg"):
        tendon.load_design(_design(tmp_path, text))


SWEEP = {"name": "t", "base": "paper_example2", "grid": {"steps": 3},
         "parameters": [{"target": "s_max[0]", "values": [2, 3]}]}


def _sweep_error(tmp_path, **changes) -> tendon.TendonError:
    from tendon.sweeps import parse_sweep

    return raised(parse_sweep, {**SWEEP, **changes}, str(tmp_path / "s.yaml"))


def test_sweep_index_messages_read_as_sentences(tmp_path):
    e = _sweep_error(tmp_path, parameters=[{"target": "structure_matrix[0][5]", "values": [1]}])
    assert "structure_matrix[0][5]: index 5 is out of range (the structure matrix has 3 columns)" in str(e)
    e = _sweep_error(tmp_path, parameters=[{"target": "s_max[9]", "values": [1]}])
    assert "index 9 is out of range (the finger has 4 tendons)" in str(e)


def test_sweep_rank_of_the_wrong_type_is_a_tendon_error(tmp_path):
    e = _sweep_error(tmp_path, rank={"by": ["va_min"]})
    assert "key 'rank.by'" in str(e) and "is not a result column" in str(e)


def test_a_negative_s_max_without_s_min_blames_s_max():
    e = raised(tendon.velocity_polytope, A2, J2, [-1, 2, 2, 4])
    assert e.code == Status.LIMITS
    assert "s_max[0] = -1 must be > 0 (no s_min given: the limits are [-s_max, s_max])" in str(e)
    assert "s_min[0]" not in str(e)


def test_human_facing_output_uses_the_papers_1_based_labels(tmp_path):
    from tendon.analysis import format_text

    text = format_text(tendon.analyze(tendon.load_design("paper_example2")))
    assert "q = ( 90.0000,  45.0000,  135.0000) deg" in text  # the file's unit
    assert "independent tendons s1, s2, s3" in text
    assert "s4 = -1.0000*s1 -1.0000*s2 -1.0000*s3" in text
    assert "coordinates (s1, s2, s3)" in text and "\n  t1  (" in text and "\n  p12 (" in text
    assert "s0" not in text
    rep = tendon.structure_report([[1, 0, 1], [-1, 1, 1], [0, 0, 0], [-1, -1, -1]])
    assert any("tendon s1 (row A[0]) wraps joints 1..3 (columns 0..2) but skips 1" in r
               for r in rep.reasons), rep.reasons
    assert any("tendon s3 (row A[2]) wraps no joint" in r for r in rep.reasons), rep.reasons


def test_design_tools_refuse_an_uncontrollable_design_with_its_reasons(tmp_path):
    import contextlib
    import io

    from tendon.cli import main

    skipping = EX2.replace("- [-sqrt(6)/4, sqrt(3), 0]", "- [-sqrt(6)/4, 0, 1]")
    for argv, expect in (
        (["design", "best-config", "uncontrollable"], "no strictly positive tension vector"),
        (["design", "best-radii", str(_design(tmp_path, skipping))], "skips 1 of them"),
    ):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = main(argv)
        assert rc == 2, err.getvalue()
        assert "not controllable, so the design tools cannot run on it" in err.getvalue()
        assert expect in err.getvalue()


def test_isotropic_radii_refuses_a_jacobian_with_more_rows_than_joints():
    e = raised(tendon.isotropic_radii, np.vstack([J_PLANAR, J_PLANAR]), np.sign(A_PLANAR), 1, 8)
    assert e.code == Status.DIMENSION
    assert "J is 4x3: a Jacobian with more task rows than joints (d > n = 3) cannot be isotropic" in str(e)


def test_a_dh_table_of_the_wrong_width_names_its_columns():
    e = raised(tendon.dh_jacobian, [[1, 0, 0]], [0])
    assert "DH table is 1x3 but must have 4 columns (a, alpha, d, theta0 per joint)" in str(e)


@pytest.mark.parametrize("make, message", [
    (lambda a: a + np.where(np.arange(12).reshape(4, 3) == 5, 1j, 0),
     "A has complex entries: A[1][2] = 1j; pass the real part (np.real)"),
    (lambda a: a.astype(complex), "A has complex entries: A[0][0] = (6+0j)"),
    (lambda a: a > 0, "A has boolean entries: A[0][0] = True; pass a matrix of real numbers"),
    (lambda a: a.astype(str), "A has text entries: A[0][0] = '6.0'"),
    (lambda a: np.array([[6, 0, 0], [-5, "4", 0], [-5, -4, 3], [-5, -4, -3]], dtype=object),
     "A has entries that are not real numbers: A[1][1] = '4'"),
])
def test_arrays_of_anything_but_real_numbers_are_refused_not_cast(make, message):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy's ComplexWarning would be the only sign today
        e = raised(tendon.velocity_polytope, make(A_PLANAR.copy()), J_PLANAR, [1] * 4)
    assert str(e).startswith(message), str(e)
    assert e.code == Status.INVALID_ARGUMENT


def test_complex_jacobian_and_limits_are_refused_and_exact_objects_are_numbers():
    e = raised(tendon.velocity_polytope, A_PLANAR, J_PLANAR.astype(complex), [1] * 4)
    assert str(e).startswith("J has complex entries: J[0][0] = ")
    e = raised(tendon.velocity_polytope, A_PLANAR, J_PLANAR, [1, 1, 1 + 1e-3j, 1])
    assert str(e).startswith("s_max has complex entries: s_max[2] = (1+0.001j)")
    from fractions import Fraction

    exact = np.array([[Fraction(int(v)) for v in row] for row in A_PLANAR], dtype=object)
    assert tendon.velocity_polytope(exact, J_PLANAR, [1] * 4).v_a == \
        tendon.velocity_polytope(A_PLANAR, J_PLANAR, [1] * 4).v_a


FAST = dict(r_min=0.5, r_max=3, global_evaluations=20, local_evaluations=10)


def test_best_radii_configurations_in_degrees_warn_like_a_single_configuration():
    with pytest.warns(tendon.TendonWarning, match=r"Q\[1\]\[0\] = 90 rad is more than 2\*pi: the "
                      r"Python API takes radians") as record:
        tendon.best_radii("paper_example2", Q=[np.radians([90, 45, 135]), [90, 45, 135]], **FAST)
    assert record[0].filename == __file__


def test_radians_converted_twice_are_named_against_the_designs_joint_limits():
    q_rad = np.array([1.5707963, 0.7853982, 2.3561945])  # Example 2's q in radians
    with pytest.warns(tendon.TendonWarning, match=r"best_radii: design 'Paper example 2[^']*': Q\[0\]\[0\] = "
                      r"1.5708 deg is outside joint_limits \[45, 135\] deg \(Q is in radians: "
                      r"np.radians converts degrees\)"):
        tendon.best_radii("paper_example2", Q=np.radians(q_rad), **FAST)
    with pytest.warns(tendon.TendonWarning, match=r"isotropic_radii: design 'Paper example 2[^']*': q\[0\] "
                      r"= 1.5708 deg is outside joint_limits"):
        tendon.isotropic_radii("paper_example2", q=np.radians(q_rad), r_min=0.5, r_max=3, n_starts=1, max_iter=3)
    with pytest.warns(tendon.TendonWarning, match=r"^q\[0\] = 90 rad is more than 2\*pi"):
        tendon.isotropic_radii("paper_example2", q=[90, 45, 135], r_min=0.5, r_max=3, n_starts=1, max_iter=3)


def test_configurations_inside_the_joint_limits_in_radians_do_not_warn():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tendon.best_radii("paper_example2", Q=np.radians([[90, 45, 135], [60, 30, 90]]), **FAST)
        tendon.dexterity_map(("planar", [40, 30, 20]), A_PLANAR, [1] * 4, np.radians([[30, 45, 30]]))
    with pytest.warns(tendon.TendonWarning, match=r"Q\[0\]\[1\] = 45 rad is more than 2\*pi"):
        tendon.dexterity_map(("planar", [40, 30, 20]), A_PLANAR, [1] * 4, [[0.5, 45, 30]])


def test_link_lengths_in_metres_beside_radii_in_millimetres_warn(tmp_path):
    metres = EX2.replace("lengths: [10/sqrt(2), 10, 10/sqrt(2)]",
                         "lengths: [0.010/sqrt(2), 0.010, 0.010/sqrt(2)]")
    with pytest.warns(tendon.TendonWarning, match=r"d.yaml: pulley radius structure_matrix\[0\]\[0\] "
                      r"= 1.83712 \(tendon s1 at joint q1\) is larger than its link "
                      r"kinematics.lengths\[0\] = 0.00707107: are the link lengths in metres and "
                      r"the radii in millimetres\?") as record:
        tendon.load_design(_design(tmp_path, metres))
    assert len(record) == 1  # the first pulley out of scale, not all twelve


def test_radii_in_metres_beside_link_lengths_in_millimetres_warn(tmp_path):
    text = EX2.replace("lengths: [10/sqrt(2), 10, 10/sqrt(2)]", "lengths: [7071, 10000, 7071]")
    with pytest.warns(tendon.TendonWarning, match=r"structure_matrix\[0\]\[0\] = 1.83712 \(tendon s1 "
                      r"at joint q1\) is more than 1000x smaller than its link kinematics.lengths\[0\] "
                      r"= 7071: are the radii in metres and the link lengths in millimetres\?"):
        tendon.load_design(_design(tmp_path, text))


def test_the_pulley_rule_at_its_edges():
    from tendon.kinematics import pulley_scale_problem

    assert pulley_scale_problem(10, 10) is None and pulley_scale_problem(-0.01, 10) is None
    assert pulley_scale_problem(10.000001, 10).startswith("is larger than its link = 10")
    assert pulley_scale_problem(0.0099, 10).startswith("is more than 1000x smaller")
    assert pulley_scale_problem(0, 10) is None  # no pulley there


def _rank_over_the_rationals(A) -> int:
    """Gaussian elimination in exact fractions: every double is a rational."""
    from fractions import Fraction

    M = [[Fraction(float(v)) for v in row] for row in A]
    rank = 0
    for j in range(len(M[0])):
        pivot = next((i for i in range(rank, len(M)) if M[i][j] != 0), None)
        if pivot is None:
            continue
        M[rank], M[pivot] = M[pivot], M[rank]
        for i in range(rank + 1, len(M)):
            f = M[i][j] / M[rank][j]
            M[i] = [a - f * b for a, b in zip(M[i], M[rank])]
        rank += 1
    return rank


def test_a_structure_matrix_spanning_300_orders_has_its_true_rank():
    A = np.array([[1e308, -1, 0], [0, 1, -1], [-1e308, 0, 1], [1, 1, 1]])
    rep = tendon.structure_report(A)
    assert rep.rank == _rank_over_the_rationals(A) == 3
    assert not any("rank(A)" in reason for reason in rep.reasons)
    assert rep.tension_vector is None  # column 1: 1e308 (t1 - t3) + t4 = 0 forces t4 = 0
    B = A_PLANAR.copy()
    B[:, 0] *= 2.0 ** 1000  # one joint's radii 1e301 times the others'
    rep = tendon.structure_report(B)
    assert rep.rank == _rank_over_the_rationals(B) == 3 and rep.controllable
    t = tendon.structure_report(A_PLANAR).tension_vector
    np.testing.assert_allclose(rep.tension_vector, t, rtol=1e-12)  # columns scale, t does not
    e = raised(tendon.dexterous_velocity, A, J_PLANAR, [1] * 4)
    assert e.code == Status.RANK_DEFICIENT
    assert "has rank 3 only with its rows and columns rescaled: A[0][0] = 1e+308 and A[0][1] = -1 " \
           "are too far apart" in str(e)


def _many_tendon_design(tmp_path, m: int = 40, n: int = 8):
    """A planar 8-joint finger with 40 tendons and a known t0 > 0 in A's left null space."""
    rng = np.random.default_rng(7)
    t0 = rng.uniform(0.5, 2.0, m)
    A0 = rng.uniform(-1, 1, (m, n))
    A = A0 - np.outer(t0, t0 @ A0) / (t0 @ t0)
    lines = [f"kinematics: {{model: planar, lengths: [{', '.join(['10'] * n)}]}}",
             f"configuration: {{unit: deg, q: [{', '.join(['20'] * n)}]}}",
             "structure_matrix:"] + [f"  - [{', '.join(repr(float(v)) for v in row)}]" for row in A] + \
            [f"limits: {{s_max: [{', '.join(['1'] * m)}]}}"]
    path = tmp_path / "many.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path, A, t0


@pytest.mark.filterwarnings("ignore:.*pulley radius")  # random radii beside links of 10
def test_analyze_of_40_tendons_gives_its_verdict_and_skips_only_what_enumerates(tmp_path):
    path, A, t0 = _many_tendon_design(tmp_path)
    r = tendon.analyze(path)
    s = r["structure"]
    assert s["rank"] == 8 and s["controllable"]
    t = np.array(s["tension_vector"])
    assert np.abs(A.T @ t).max() <= 1e-12 * np.abs(A).max() * t.sum() and t.min() == pytest.approx(1)
    assert s["tension_margin"] >= t0.min() / t0.mean() - 1e-9  # the largest margin, >= t0's
    v = tendon.velocity_polytope(A, tendon.load_design(path).J, [1] * 40)
    assert r["velocity_polytope"]["v_a"] == pytest.approx(v.v_a, rel=1e-12)
    skipped = r["skipped_parts"]
    assert "coordination" in skipped and "C(40,8)" in skipped["coordination"]
    assert skipped["coordination"].startswith("skipped: ") and "max_combinations" in skipped["coordination"]
    from tendon.analysis import format_text

    text = format_text(r)
    assert "Coordination relation (eq. 5) skipped: " in text and "v_a (eq. 17)" in text
    assert "Tendon-velocity polytope S_s (figure 4) skipped: " in text


def test_max_combinations_is_settable_from_python_and_the_command_line(capsys):
    from tendon.cli import main

    with tendon.max_combinations(1):
        r = tendon.analyze("paper_example2")
        with pytest.raises(tendon.TendonError) as info:
            tendon.tendon_polytope(A2, [2, 2, 2, 4])
    assert info.value.code == Status.TOO_LARGE and "max_combinations = 1" in str(info.value)
    assert r["structure"]["controllable"]  # the verdict never needs the enumeration
    assert set(r["skipped_parts"]) == {"tendon_polytope", "force"}
    assert r["skipped_parts"]["tendon_polytope"] == ("skipped: vertex enumeration over C(4,3)*2^3 "
                                                     "bases exceeds settings.max_combinations = 1")
    full = tendon.analyze("paper_example2")  # the cap ends with the block
    assert "skipped_parts" not in full
    for key in ("v_a", "v_max"):  # S_v by support queries under the cap, by enumeration without
        assert r["velocity_polytope"][key] == pytest.approx(full["velocity_polytope"][key], rel=1e-12)
    assert main(["analyze", "paper_example2", "--json", "--max-combinations", "1"]) == 0
    import json

    assert set(json.loads(capsys.readouterr().out)["skipped_parts"]) == {"tendon_polytope", "force"}
    with pytest.raises(SystemExit):
        main(["analyze", "paper_example2", "--max-combinations", "0"])
    assert "--max-combinations: 0 must be a finite number > 0" in capsys.readouterr().err
    for bad in (0, -1, float("nan"), True, "2e7"):
        with pytest.raises(tendon.TendonError, match="must be a finite number > 0"):
            with tendon.max_combinations(bad):
                pass
