"""Benchmark: Example 2's fingertip velocity polytope through the C API, the
Python package, and pycapacity (the closest peer library), in one run.

    make bench            # or: .venv/bin/python tests/bench/bench_polytope.py [BUILD_DIR]

Prints a table; the C numbers come from the bench_polytope executable.
"""

from __future__ import annotations

import subprocess
import sys
import timeit
from pathlib import Path

import numpy as np

import tendon

REPO = Path(__file__).resolve().parents[2]


def best_us(fn, number: int) -> float:
    return min(timeit.repeat(fn, number=number, repeat=5)) / number * 1e6


def main() -> int:
    build = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "build"
    exe = build / "tests" / "bench" / "bench_polytope"
    c = dict(line.split()[:2] for line in subprocess.run([str(exe)], check=True, capture_output=True,
                                                         text=True).stdout.splitlines())
    s2, s3, s6 = np.sqrt(2), np.sqrt(3), np.sqrt(6)
    A = np.array([[3 * s6 / 4, 0, 0], [-s6 / 4, s3, 0], [-s6 / 4, -s3 / 2, 1.5], [-s6 / 4, -s3 / 2, -1.5]])
    J = tendon.finger3_jacobian([10 / s2, 10, 10 / s2], np.radians([90, 45, 135]))
    s = np.array([2.0, 2, 2, 4])

    py = best_us(lambda: tendon.velocity_polytope(A, J, s), 2000)
    py_va = best_us(lambda: tendon.dexterous_velocity(A, J, s), 5000)
    P = tendon.velocity_polytope(A, J, s)

    import pycapacity.human as pch

    pc = best_us(lambda: pch.velocity_polytope(J, N=-A.T, dl_min=-s, dl_max=s), 20)
    Q = pch.velocity_polytope(J, N=-A.T, dl_min=-s, dl_max=s)
    qv = np.asarray(Q.vertices).T
    qv = np.unique(np.round(qv, 6), axis=0)
    dist = np.abs(qv[:, None, :] - P.vertices[None]).max(axis=2).min(axis=1)
    matched = dist < 1e-4 * P.v_max

    lo, hi = np.ones(4), np.full(4, 10.0)
    pyf = best_us(lambda: tendon.force_polytope(A, J, hi, lo), 2000)
    pyf_a = best_us(lambda: tendon.dexterous_force(A, J, hi, lo), 5000)
    F = tendon.force_polytope(A, J, hi, lo)
    pcf = best_us(lambda: pch.force_polytope(J, A.T, lo, hi, 1e-9), 5)
    R = np.asarray(pch.force_polytope(J, A.T, lo, hi, 1e-9).vertices).T
    support = max(abs(np.max(F.vertices @ u) - np.max(R @ u)) for u in F.normals)

    rows = [
        ("C API  tendon_velocity_polytope", float(c["velocity_polytope_ns"]) / 1e3, "target <= 5 us"),
        ("C API  tendon_dexterous_velocity (v_a only)", float(c["dexterous_velocity_ns"]) / 1e3, ""),
        ("Python tendon.velocity_polytope", py, ""),
        ("Python tendon.dexterous_velocity", py_va, ""),
        ("pycapacity.human.velocity_polytope 2.1.9", pc, ""),
    ]
    print(f"Example 2 velocity polytope (12 vertices, 8 facets, v_a = {P.v_a:.6f})")
    print(f"{'what':48s} {'time per call':>14s}")
    for name, us, note in rows:
        print(f"{name:48s} {us:11.2f} us  {note}")
    print(f"speed-up of tendon.velocity_polytope over pycapacity: {pc / py:.0f}x (target >= 100x)")
    print()
    print(f"Example 2 force polytope, t in [1, 10] N ({len(F.vertices)} vertices, "
          f"{len(F.offsets)} facets, f_a = {F.f_a:.6f} N)")
    frows = [
        ("C API  tendon_force_polytope", float(c["force_polytope_ns"]) / 1e3, "target <= 5 us"),
        ("C API  tendon_dexterous_force (f_a only)", float(c["dexterous_force_ns"]) / 1e3, ""),
        ("Python tendon.force_polytope", pyf, ""),
        ("Python tendon.dexterous_force", pyf_a, ""),
        ("pycapacity.human.force_polytope 2.1.9", pcf, ""),
    ]
    for name, us, note in frows:
        print(f"{name:48s} {us:11.2f} us  {note}")
    print(f"speed-up of tendon.force_polytope over pycapacity: {pcf / pyf:.0f}x (target >= 100x); "
          f"largest support-function difference at the facet normals {support:.1e} N")
    print(f"pycapacity returns {len(qv)} distinct points: {matched.sum()} are libtendon's vertices "
          f"(max difference {dist[matched].max():.1e}), {(~matched).sum()} are not extreme points")
    print()
    musculoskeletal(pch)
    return 0


def musculoskeletal(pch) -> None:
    """pycapacity's musculoskeletal sizes (seeded random A, J 3 x n, asymmetric
    two-way limits): libtendon's exact S_v from support queries against
    pycapacity's iterative convex hull (tolerance 1e-5, an approximation)."""
    print("Musculoskeletal sizes, S_v = J P exact (support queries; P's C(m, n) 2^n bases never enumerated)")
    print(f"{'(m, n, d)':11s} {'libtendon':>11s} {'pycapacity':>11s} {'ratio':>6s} {'v_a alone':>10s}  "
          "vertices (libtendon, pycapacity distinct, pycapacity's within 1e-4 v_max of libtendon's)")
    for m, n in [(20, 5), (35, 6), (50, 7)]:
        rng = np.random.default_rng(1000 * m + n)
        A = rng.uniform(-1, 1, size=(m, n))
        J = rng.uniform(-1, 1, size=(3, n))
        hi, lo = rng.uniform(0.5, 2.0, size=m), -rng.uniform(0.3, 2.5, size=m)
        lt = min(timeit.repeat(lambda: tendon.velocity_polytope(A, J, hi, lo), number=1, repeat=5))
        # v_a without S_v (closest facet refined only), as the maps take it for d < n
        va = min(timeit.repeat(lambda: tendon.dexterous_velocity(A, J, hi, lo), number=1, repeat=5))
        pc = min(timeit.repeat(lambda: pch.velocity_polytope(J, N=-A.T, dl_min=lo, dl_max=hi), number=1,
                               repeat=3))
        P = tendon.velocity_polytope(A, J, hi, lo)
        qv = np.unique(np.round(np.asarray(pch.velocity_polytope(J, N=-A.T, dl_min=lo, dl_max=hi).vertices).T,
                                9), axis=0)
        near = np.abs(qv[:, None, :] - P.vertices[None]).max(axis=2).min(axis=1) < 1e-4 * P.v_max
        print(f"({m}, {n}, 3){'':2s} {lt * 1e3:8.1f} ms {pc * 1e3:8.1f} ms {pc / lt:5.1f}x {va * 1e3:7.2f} ms  "
              f"{len(P.vertices)}, {len(qv)}, {near.sum()}")


if __name__ == "__main__":
    sys.exit(main())
