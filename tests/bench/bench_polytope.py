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
    pycapacity_cases(pch)
    return 0


def best_s(fn, repeat: int) -> float:
    return min(timeit.repeat(fn, number=1, repeat=repeat))


def spread(xs) -> str:
    """median [min, max] of a list of numbers."""
    xs = np.asarray(xs, float)
    return f"{np.median(xs):7.2f} [{xs.min():.2f}, {xs.max():.2f}]"


SEEDS = range(5)


def human_case(m: int, n: int, seed: int, kind: str):
    """pycapacity's random human models: moment arms N (n x m) and J (3 x n)
    uniform in [-1, 1] (its benchmark script), J in [0, 1) (its tests)."""
    rng = np.random.default_rng(1000 * m + n + 100000 * seed)
    J = rng.uniform(-1, 1, size=(3, n)) if kind != "test" else rng.uniform(0, 1, size=(3, n))
    N = rng.uniform(-1, 1, size=(n, m))
    return J, N


def velocity_rows(pch):
    """(case, pycapacity call, libtendon call, vertices) per seed for the
    velocity polytope cases of pycapacity's benchmark script and tests.
    libtendon's A = -N^T (muscle velocity = -N^T q_dot, as pycapacity)."""
    cases = [("benchmark (50, 7, 3), dl in [-1, 1], tol 10", 50, 7, "bench", -1.0, 10.0),
             ("benchmark (50, 7, 3), converged (tol 1e-5)", 50, 7, "bench", -1.0, 1e-5),
             ("tests (20, 5, 3), dl in [0, 1], tol 1e-5", 20, 5, "test", 0.0, 1e-5),
             ("(35, 6, 3), dl in [-1, 1], tol 1e-5", 35, 6, "bench", -1.0, 1e-5)]
    for name, m, n, kind, low, tol in cases:
        ratios, va_ratios, nv, lt_ms, pc_ms = [], [], [], [], []
        for seed in SEEDS:
            J, N = human_case(m, n, seed, kind)
            A, hi, lo = -N.T, np.ones(m), np.full(m, low)
            lt = best_s(lambda: tendon.velocity_polytope(A, J, hi, lo), 3)
            va = best_s(lambda: tendon.dexterous_velocity(A, J, hi, lo), 3)
            # pycapacity's converged calls take seconds at these sizes: best of 1
            pc = best_s(lambda: pch.velocity_polytope(J, N=N, dl_min=lo, dl_max=hi, tol=tol),
                        3 if tol > 1 or m < 35 else 1)
            ratios.append(pc / lt)
            va_ratios.append(pc / va)
            lt_ms.append(lt * 1e3)
            pc_ms.append(pc * 1e3)
            nv.append(len(tendon.velocity_polytope(A, J, hi, lo).vertices))
        yield name, lt_ms, pc_ms, ratios, va_ratios, nv


def pycapacity_cases(pch) -> None:
    """Every case size of pycapacity's own benchmark scripts and tests that is
    a libtendon problem, side by side in this run, seeds 0-4: best of 3 calls
    each, the ratio pycapacity time / libtendon time per seed, then its median
    and range over the seeds. libtendon's S_v is exact; pycapacity's tol 10
    call returns a rough approximation."""
    import pycapacity.robot as pcr

    print("pycapacity's own cases (seeds 0-4; ratio = pycapacity / libtendon per seed: median [min, max])")
    print(f"{'case':46s} {'libtendon ms':>20s} {'pycapacity ms':>22s} {'ratio S_v':>20s} "
          f"{'ratio v_a alone':>22s}  vertices")
    for name, lt, pc, r, rv, nv in velocity_rows(pch):
        print(f"{name:46s} {spread(lt):>20s} {spread(pc):>22s} {spread(r):>20s} {spread(rv):>22s}  "
              f"{min(nv)}-{max(nv)}")
    rows = {"robot velocity, A = I (7, 7, 3), dq in [-1, 1]": [],
            "robot force, A = [I; -I] (14, 7, 3), t in [-1, 1]": [],
            "human force tests (20, 5, 3), F in [0, 1], tol 0.1": []}
    for seed in SEEDS:
        rng = np.random.default_rng(7000 + seed)
        J = rng.uniform(-1, 1, size=(3, 7))
        one, I = np.ones(7), np.eye(7)
        rows["robot velocity, A = I (7, 7, 3), dq in [-1, 1]"].append(
            (best_s(lambda: tendon.velocity_polytope(I, J, one, -one), 5),
             best_s(lambda: pcr.velocity_polytope(J, one, -one), 5)))
        A2 = np.vstack([I, -I])
        rows["robot force, A = [I; -I] (14, 7, 3), t in [-1, 1]"].append(
            (best_s(lambda: tendon.force_polytope(A2, J, np.ones(14), np.zeros(14)), 5),
             best_s(lambda: pcr.force_polytope(J, one, -one), 5)))
        Jh, N = human_case(20, 5, seed, "test")
        rows["human force tests (20, 5, 3), F in [0, 1], tol 0.1"].append(
            (best_s(lambda: tendon.force_polytope(N.T, Jh, np.ones(20), np.zeros(20)), 3),
             best_s(lambda: pch.force_polytope(Jh, N, np.zeros(20), np.ones(20), 0.1), 3)))
    for name, t in rows.items():
        lt, pc = np.array(t).T * 1e3
        print(f"{name:46s} {spread(lt):>20s} {spread(pc):>22s} {spread(pc / lt):>20s}")
    print("(pycapacity's human benchmark force case, 50 muscles with F in [-1, 1], is 100 one-way tendons "
          "for libtendon, past its 64)")
    print()
    va_versus_polytope()


def va_versus_polytope() -> None:
    """v_a alone against the whole S_v where the redundant kernel's candidate
    normals are many: (10, 7, 3) with pycapacity's random moment arms."""
    print("v_a alone vs the whole S_v, random moment arms, seeds 0-3 (best of 5)")
    for m, n in [(10, 7), (12, 6), (50, 7)]:
        r = []
        for seed in range(4):
            J, N = human_case(m, n, seed, "bench")
            A, hi, lo = -N.T, np.ones(m), -np.ones(m)
            sv = best_s(lambda: tendon.velocity_polytope(A, J, hi, lo), 5)
            va = best_s(lambda: tendon.dexterous_velocity(A, J, hi, lo), 5)
            r.append((sv * 1e3, va * 1e3))
        sv, va = np.array(r).T
        print(f"({m}, {n}, 3)  S_v {spread(sv)} ms  v_a {spread(va)} ms  v_a / S_v {spread(va / sv)}")


if __name__ == "__main__":
    sys.exit(main())
