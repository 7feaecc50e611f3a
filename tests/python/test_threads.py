"""Concurrent calls from several Python threads give results identical (bit
for bit) to serial calls, for every public entry point of the C API.

ctypes releases the GIL for the duration of each C call, so these calls
really run in parallel inside libtendon; the library keeps no global mutable
state (tendon.h), which this test checks from the outside. Error paths run
concurrently too: each thread's message must be its own.
"""

from __future__ import annotations

import math
import pickle
import random
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import tendon
from tendon import _ffi

s2, s3, s6 = math.sqrt(2), math.sqrt(3), math.sqrt(6)
A1 = np.array([[4 / s3, 0], [-2 / s3, 2], [-2 / s3, -2]])
A2 = np.array([[3 * s6 / 4, 0, 0], [-s6 / 4, s3, 0], [-s6 / 4, -s3 / 2, 1.5], [-s6 / 4, -s3 / 2, -1.5]])
L1, Q1 = [10, 10 / s2], [math.radians(30), math.radians(135)]
L2, Q2 = [10 / s2, 10, 10 / s2], [math.radians(90), math.radians(45), math.radians(135)]
DH = [[0, math.pi / 2, 0, 0], [5, 0, 0, 0], [4, 0, 0, 0], [3, 0, 0, 0]]
A4 = np.array([[1, 0, 0, 0], [-1, 1, 0, 0], [-1, -1, 1, 0], [-1, -1, -1, 1], [1, 1, 1, -1.5]])
J1 = tendon.planar_jacobian(L1, Q1)
J2 = tendon.finger3_jacobian(L2, Q2)
J4 = tendon.dh_jacobian(DH, [0.1, 0.5, 0.4, 0.3])
SMAX2 = [2, 2, 2, 4]


def _error(fn, *args):
    try:
        fn(*args)
    except tendon.TendonError as exc:
        return ("error", str(exc))
    return ("no error",)


# name -> zero-argument callable; one per public entry point (and error paths).
CALLS = {
    "status_string": lambda: [_ffi.status_string(c) for c in range(-910, 1)],
    "version": lambda: tendon.__version__ + _ffi.lib.tendon_version().decode(),
    "build_info": lambda: tendon.build_info(),  # the first call builds the static string
    "structure_analyze": lambda: tendon.structure_report(A2),
    "structure_analyze_5x4": lambda: tendon.structure_report(A4),
    "coordination_best": lambda: tendon.coordination(A2),
    "coordination_given": lambda: tendon.coordination(A4, [0, 2, 3, 4]),
    "task_dim_jacobian_planar": lambda: tendon.planar_jacobian(L1, Q1),
    "jacobian_finger3": lambda: tendon.finger3_jacobian(L2, Q2),
    "jacobian_dh": lambda: tendon.dh_jacobian(DH, [0.1, 0.5, 0.4, 0.3]),
    "tip_position": lambda: [tendon.tip_position(("planar", L1), Q1),
                             tendon.tip_position(("finger3", L2), Q2),
                             tendon.tip_position(("dh", DH), [0.1, 0.5, 0.4, 0.3])],
    "joint_positions": lambda: [tendon.joint_positions(("planar", L1), Q1),
                                tendon.joint_positions(("finger3", L2), Q2),
                                tendon.joint_positions(("dh", DH), [0.1, 0.5, 0.4, 0.3]),
                                _error(tendon.joint_positions, ("dh", DH), [0.1, math.nan, 0, 0])],
    "velocity_ellipsoid": lambda: tendon.velocity_ellipsoid(A1, J1),
    "velocity_ellipsoid_redundant": lambda: tendon.velocity_ellipsoid(A4, J4),
    "isotropy": lambda: [tendon.isotropy(A1, J1), tendon.isotropy(A2, J2), tendon.isotropy(A4, J4)],
    "tendon_polytope": lambda: tendon.tendon_polytope(A2, SMAX2),
    "velocity_polytope": lambda: tendon.velocity_polytope(A2, J2, SMAX2),
    "velocity_polytope_projected": lambda: tendon.velocity_polytope(A4, J4, [1, 1, 1, 1, 1]),
    "velocity_polytope_flat": lambda: tendon.velocity_polytope(A1, [[1, 2], [2, 4]], [1, 1, 1]),
    "dexterous_velocity": lambda: [tendon.dexterous_velocity(A2, J2, SMAX2),
                                   tendon.dexterous_velocity(A4, J4, [1, 1, 1, 1, 1])],
    "force_polytope": lambda: [tendon.force_polytope(A2, J2, [10] * 4, [1] * 4),
                               tendon.force_polytope(A4, J4, [5] * 5, [1] * 5),
                               tendon.force_polytope(A1, [[1, 2], [2, 4]], [1, 1, 1])],
    "dexterous_force": lambda: [tendon.dexterous_force(A2, J2, [10] * 4, [1] * 4),
                                tendon.dexterous_force(A4, J4, [5] * 5, [1] * 5)],
    "force_ellipsoid": lambda: [tendon.force_ellipsoid(A2, J2, [1, 2, 3, 4]),
                                tendon.force_ellipsoid(A4, J4)],
    "error_tension": lambda: _error(tendon.force_polytope, A2, J2, [10] * 4, [-1, 0, 0, 0]),
    # Design tools: Ipopt and NLopt solves are serialised inside the
    # library; results must still be those of a serial call.
    "isotropic_radii": lambda: tendon.isotropic_radii(J1, np.sign(A1), 0.5, 5.0, n_starts=2),
    "best_configuration": lambda: tendon.best_configuration(
        ("finger3", L2), A2, SMAX2, np.radians([45, 10, 30]), np.radians([135, 80, 150])),
    "best_radii": lambda: tendon.best_radii(("finger3", L2), np.sign(A2), 0.5, 3.0, SMAX2, [Q2]),
    "dexterity_map": lambda: tendon.dexterity_map(
        ("finger3", L2), A2, SMAX2, np.radians([[90, 45, 135], [80, 40, 120], [100, 60, 100]]),
        threads=2),
    "force_map": lambda: tendon.dexterity_map(
        ("finger3", L2), A2, SMAX2, np.radians([[90, 45, 135], [80, 40, 120], [100, 60, 100]]),
        threads=2, measures=("f_a",), t_max=[10] * 4, t_min=[1] * 4),
    "posture_map": lambda: tendon.posture_map(
        np.stack([A2, 2 * A2, A2]), np.stack([tendon.jacobian(("finger3", L2), q) for q in
                                              np.radians([[90, 45, 135], [80, 40, 120], [100, 60, 100]])]),
        SMAX2, threads=2, t_max=[10] * 4, t_min=[1] * 4),
    "error_rank": lambda: _error(tendon.velocity_polytope, [[1, 0], [2, 0], [3, 0]], np.eye(2), [1, 1, 1]),
    "error_limits": lambda: _error(tendon.velocity_polytope, A1, J1, [1, -1, 1]),
    "error_nan": lambda: _error(tendon.isotropy, A1, [[1, float("nan")], [0, 1]]),
}


def _snapshot(name):
    return pickle.dumps(CALLS[name]())


@pytest.fixture(scope="module")
def serial():
    return {name: _snapshot(name) for name in CALLS}


@pytest.mark.parametrize("threads", [2, 8])
def test_concurrent_calls_equal_serial(serial, threads):
    jobs = [name for name in CALLS for _ in range(12)]
    random.Random(threads).shuffle(jobs)  # seeded: a different interleaving per thread count
    with ThreadPoolExecutor(max_workers=threads) as pool:
        results = list(pool.map(lambda n: (n, _snapshot(n)), jobs))
    assert len(results) == len(jobs)
    for name, got in results:
        assert got == serial[name], f"{name} differs when called from {threads} threads"


def test_every_public_function_is_exercised():
    """Guards the list above against new entry points: every C function in
    the ctypes signature table appears in some call."""
    exercised = {
        "tendon_status_string", "tendon_version", "tendon_build_info", "tendon_settings_default",
        "tendon_structure_analyze", "tendon_coordination", "tendon_task_dim", "tendon_jacobian",
        "tendon_tip_position", "tendon_joint_positions", "tendon_velocity_ellipsoid", "tendon_isotropy",
        "tendon_tendon_polytope", "tendon_velocity_polytope", "tendon_dexterous_velocity",
        "tendon_isotropic_problem_default", "tendon_isotropic_options_default",
        "tendon_isotropic_radii", "tendon_optimize_options_default", "tendon_best_configuration",
        "tendon_best_radii_problem_default", "tendon_best_radii",
        "tendon_dexterity_map", "tendon_force_map", "tendon_posture_map",
        "tendon_force_polytope", "tendon_dexterous_force", "tendon_force_ellipsoid",
    }
    missing = set(_ffi.SIGNATURES) - exercised
    assert not missing, f"add threaded calls for {sorted(missing)}"


def test_settings_default_concurrently():
    def fill(_):
        s = _ffi.Settings()
        _ffi.lib.tendon_settings_default(s)
        return (s.rank_tol, s.vertex_tol, s.isotropy_tol, s.max_combinations)

    with ThreadPoolExecutor(max_workers=8) as pool:
        assert len(set(pool.map(fill, range(200)))) == 1
