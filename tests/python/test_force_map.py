"""The dexterous-force map (tendon.dexterity_map with tension limits): equal
bit for bit to tendon.dexterous_force at every configuration (the map's
contract), and to scipy's linprog on the definition of F at a few."""

from __future__ import annotations

import numpy as np
import pytest

import tendon
from tendon import TendonError
from tendon.errors import Status
from test_force_design import design_data, lp_dexterous_force

# ---- the f_a map ---------------------------------------------------------------------

PLANAR = (("planar", [40.0, 30.0, 20.0]),
          np.array([[6.0, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]),
          np.full(4, 40.0), np.full(4, 12.0), np.full(4, 0.5))


def map_cases():
    for name in ("paper_example2", "finger4"):
        d = tendon.load_design(name)
        lo = d.q_min if d.q_min is not None else d.q - 1
        hi = d.q_max if d.q_max is not None else d.q + 1
        yield name, d.kinematics, d.A, d.s_max, d.t_max, d.t_min, lo, hi
    kin, A, s_max, t_max, t_min = PLANAR
    yield "planar3r", kin, A, s_max, t_max, t_min, np.radians([-60, 0, 0]), np.radians([90, 120, 120])


@pytest.mark.parametrize("case", list(map_cases()), ids=lambda c: c[0])
def test_f_a_map_equals_dexterous_force_bit_for_bit(case):
    _, kin, A, s_max, t_max, t_min, lo, hi = case
    rng = np.random.default_rng(3)
    Q = lo + (hi - lo) * rng.random((60, len(lo)))
    Q[0] = 0.0  # stretched out: singular for the planar finger
    model = tendon.Model(kin)
    for threads in (1, 2):
        M = tendon.dexterity_map(kin, A, s_max, Q, threads=threads, t_max=t_max, t_min=t_min)
        each = [tendon.dexterous_force(A, model.jacobian(q), t_max, t_min) for q in Q]
        assert M.f_a.tobytes() == np.array(each).tobytes()
    assert np.all(M.f_a >= 0) and np.all(np.isfinite(M.f_a))


def test_f_a_map_against_linprog_at_a_few_configurations():
    d, _ = design_data("finger4")
    model = tendon.Model(d.kinematics)
    Q = np.radians([[5, 30, 40, 25], [-10, 60, 20, 70], [15, 10, 90, 5]])
    M = tendon.dexterity_map(d.kinematics, d.A, d.s_max, Q, measures=("f_a",), t_max=d.t_max,
                             t_min=d.t_min)
    assert np.all(np.isnan(M.v_a))
    for q, fa in zip(Q, M.f_a):
        J = model.jacobian(q)
        F = tendon.force_polytope(d.A, J, d.t_max, d.t_min)
        assert lp_dexterous_force(d.A, J, d.t_min, d.t_max, F.normals) == pytest.approx(fa, rel=1e-7)


def test_f_a_map_shape_and_errors():
    kin, A, s_max, t_max, _ = PLANAR
    Q = np.zeros((2, 3, 3))
    M = tendon.dexterity_map(kin, A, s_max, Q, t_max=t_max)
    assert M.f_a.shape == (2, 3) and "f_a" in repr(M)
    assert tendon.dexterity_map(kin, A, s_max, Q).f_a is None
    with pytest.raises(TendonError, match="measure f_a needs the tension limits: pass t_max"):
        tendon.dexterity_map(kin, A, s_max, Q, measures=("f_a",))
    with pytest.raises(TendonError, match=r"t_min\[1\] = 20 must be < t_max\[1\] = 12") as e:
        tendon.dexterity_map(kin, A, s_max, Q, t_max=t_max, t_min=[0, 20, 0, 0])
    assert e.value.code == Status.LIMITS
    assert tendon.dexterity_map(kin, A, s_max, np.zeros((0, 3)), t_max=t_max).f_a.shape == (0,)


# ---- DexterityMap.argmax ---------------------------------------------------------------


@pytest.mark.parametrize("case", list(map_cases()), ids=lambda c: c[0])
def test_argmax_of_each_measure_against_per_configuration_calls(case):
    _, kin, A, s_max, t_max, t_min, lo, hi = case
    rng = np.random.default_rng(5)
    Q = (lo + (hi - lo) * rng.random((4, 6, len(lo))))
    model = tendon.Model(kin)
    M = tendon.dexterity_map(kin, A, s_max, Q, t_max=t_max, t_min=t_min)
    rows = Q.reshape(-1, len(lo))
    direct = {
        "f_a": [tendon.dexterous_force(A, model.jacobian(q), t_max, t_min) for q in rows],
        "v_a": [tendon.dexterous_velocity(A, model.jacobian(q), s_max) for q in rows],
        "isotropy_residual": [tendon.isotropy(A, model.jacobian(q)).residual for q in rows],
    }
    for measure, values in direct.items():
        k = int(np.argmax(values))
        q, value = M.argmax(measure)
        assert q.tolist() == rows[k].tolist()
        assert value == pytest.approx(values[k], rel=1e-12)
    assert M.argmax()[1] == M.argmax("v_a")[1]


def test_argmax_refuses_a_measure_the_map_did_not_compute():
    kin, A, s_max, t_max, _ = PLANAR
    Q = np.radians([[10, 20, 30], [30, 40, 50]])
    no_force = tendon.dexterity_map(kin, A, s_max, Q)
    with pytest.raises(TendonError, match=r"did not compute f_a; pass t_max= \(and t_min=\)"):
        no_force.argmax("f_a")
    only_force = tendon.dexterity_map(kin, A, s_max, Q, measures=("f_a",), t_max=t_max)
    with pytest.raises(TendonError, match=r"did not compute v_a; include 'v_a' in measures="):
        only_force.argmax()
    assert only_force.argmax("f_a")[1] == only_force.f_a.max()
    with pytest.raises(TendonError, match=r"'speed' is not a measure of a dexterity map \(choose "
                                          r"from v_a, volume, condition, isotropy_residual, f_a\)"):
        no_force.argmax("speed")
    empty = tendon.dexterity_map(kin, A, s_max, np.zeros((0, 3)), t_max=t_max)
    with pytest.raises(TendonError, match="no configurations"):
        empty.argmax("f_a")
