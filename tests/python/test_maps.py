"""tendon.dexterity_map: equal to the per-configuration functions exactly,
shaped like the grid, thread-safe, and strict about its inputs."""

from __future__ import annotations

import threading

import numpy as np
import pytest

import tendon

DH4 = [[0, np.pi / 2, 0, 0], [5, 0, 0, 0], [4, 0, 0, 0], [3, 0, 0, 0]]
A5 = [[1, 0, 0, 0], [-1, 1, 0, 0], [-1, -1, 1, 0], [-1, -1, -1, 1], [1, -1, -1, -1]]


def _cases(ex1, ex2):
    return [
        (("planar", ex1["lengths"]), ex1["A_k1"], [1.0, 1.5, 1.0]),
        (("finger3", ex2["lengths"]), ex2["A"], ex2["s_max"]),
        (("dh", DH4), A5, [1, 2, 1, 2, 1]),
        (("planar", [5.0, 4.0, 3.0]), [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]], [2, 2, 2, 4]),
    ]


def test_map_equals_per_configuration_calls_exactly(ex1, ex2):
    rng = np.random.default_rng(3)
    for kin, A, smax in _cases(ex1, ex2):
        model = tendon.Model(kin)
        Q = rng.uniform(-3, 3, size=(60, model.n))
        Q[0] = 0.0
        for threads in (1, 2):
            m = tendon.dexterity_map(kin, A, smax, Q, threads=threads)
            for i, q in enumerate(Q):
                J = model.jacobian(q)
                e = tendon.velocity_ellipsoid(A, J)
                assert m.v_a[i] == tendon.dexterous_velocity(A, J, smax)
                assert m.volume[i] == e.volume
                assert m.condition[i] == e.condition
                assert m.isotropy_residual[i] == tendon.isotropy(A, J).residual


def test_map_is_shaped_like_the_grid_and_finds_paper_value(ex2):
    t1, t2, t3 = np.meshgrid(np.linspace(0, np.pi, 5), np.linspace(0, 1.5, 4),
                             np.linspace(0.2, 2.5, 3), indexing="ij")
    Q = np.stack([t1, t2, t3], axis=-1)
    m = tendon.dexterity_map(("finger3", ex2["lengths"]), ex2["A"], ex2["s_max"], Q)
    for arr in (m.v_a, m.volume, m.condition, m.isotropy_residual):
        assert arr.shape == (5, 4, 3)
    one = tendon.dexterity_map(("finger3", ex2["lengths"]), ex2["A"], ex2["s_max"], [ex2["q"]])
    assert one.v_a[0] == pytest.approx(40 / (3 * np.sqrt(3)), rel=1e-9)
    assert one.condition[0] == pytest.approx(1.0, rel=1e-9)
    assert one.isotropy_residual[0] < 1e-12


def test_singular_configuration(ex1):
    m = tendon.dexterity_map(("planar", ex1["lengths"]), ex1["A_k1"], [1, 1, 1], [[0.4, 0.0]])
    assert m.v_a[0] == 0.0 and m.volume[0] == 0.0 and np.isinf(m.condition[0])


def test_selected_measures_leave_others_nan(ex2):
    m = tendon.dexterity_map(("finger3", ex2["lengths"]), ex2["A"], ex2["s_max"], [ex2["q"]],
                             measures=("v_a",))
    assert np.isfinite(m.v_a[0]) and np.isnan(m.volume[0]) and np.isnan(m.isotropy_residual[0])


def test_concurrent_python_threads_match_serial(ex2):
    rng = np.random.default_rng(11)
    Q = rng.uniform(-2, 2, size=(2000, 3))
    kin = ("finger3", ex2["lengths"])
    serial = tendon.dexterity_map(kin, ex2["A"], ex2["s_max"], Q)
    results = [None] * 6

    def work(i):
        results[i] = tendon.dexterity_map(kin, ex2["A"], ex2["s_max"], Q, threads=1 + i % 2)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r.v_a, serial.v_a)
        assert np.array_equal(r.condition, serial.condition)


@pytest.mark.parametrize("kwargs, message", [
    (dict(Q=[[0.1, 0.2]]), "last axis"),
    (dict(Q=[[0.1, np.nan, 0.3]]), "Q[0][1]"),
    (dict(s_max=[1, 2, 3]), "s_max"),
    (dict(threads=-1), "threads"),
    (dict(threads=1.5), "threads"),
    (dict(measures=("speed",)), "unknown measures"),
    (dict(A=[[1, 0], [0, 1], [1, 1], [1, 2]]), "columns"),
])
def test_bad_inputs_raise_tendon_error(ex2, kwargs, message):
    args = dict(kinematics=("finger3", ex2["lengths"]), A=ex2["A"], s_max=ex2["s_max"],
                Q=[ex2["q"]])
    args.update(kwargs)
    with pytest.raises(tendon.TendonError, match=message.replace("[", r"\[").replace("]", r"\]")):
        tendon.dexterity_map(**args)
