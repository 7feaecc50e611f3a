"""HiGHS (through highspy) on the support-query sequences of bench_kernels'
lp section: the same designs and objectives, the model kept and only the
objective changed between queries (HiGHS then starts from the previous
basis), microseconds per query, best of 5 sequences.

    TENDON_LP_DUMP=DIR build/tests/bench/bench_kernels lp
    .venv/bin/python tests/bench/bench_lp_highs.py DIR     (make bench-kernels runs both)

The time per query includes the Python calls (changeColsCost, run,
getInfo): for a fair floor, the time of those calls on a model that is
already optimal is printed beside it."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import highspy
import numpy as np


def load(path: Path):
    lines = path.read_text().split("\n")
    m, n = map(int, lines[0].split())
    A = np.array([list(map(float, lines[1 + i].split())) for i in range(m)])
    lo = np.array(list(map(float, lines[1 + m].split())))
    hi = np.array(list(map(float, lines[2 + m].split())))
    C = np.array([list(map(float, l.split())) for l in lines[3 + m:] if l.strip()])
    return A, lo, hi, C


def model(A, lo, hi):
    m, n = A.shape
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, m
    lp.col_cost_ = np.zeros(n)
    lp.col_lower_, lp.col_upper_ = np.full(n, -highspy.kHighsInf), np.full(n, highspy.kHighsInf)
    lp.row_lower_, lp.row_upper_ = lo, hi
    lp.sense_ = highspy.ObjSense.kMaximize
    At = A.T.copy()  # column-wise storage
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = np.arange(0, m * n + 1, m, dtype=np.int32)
    lp.a_matrix_.index_ = np.tile(np.arange(m, dtype=np.int32), n)
    lp.a_matrix_.value_ = At.ravel()
    h.passModel(lp)
    return h


def run(A, lo, hi, C):
    h = model(A, lo, hi)
    idx = np.arange(A.shape[1], dtype=np.int32)
    out = []
    t0 = time.perf_counter()
    for c in C:
        h.changeColsCost(len(idx), idx, c)
        h.run()
        out.append(h.getInfo().objective_function_value)
    return time.perf_counter() - t0, np.array(out)


def floor(A, lo, hi, C):
    """The same calls with the objective unchanged (no pivots)."""
    h = model(A, lo, hi)
    idx = np.arange(A.shape[1], dtype=np.int32)
    h.changeColsCost(len(idx), idx, C[0])
    h.run()
    t0 = time.perf_counter()
    for _ in C:
        h.changeColsCost(len(idx), idx, C[0])
        h.run()
        h.getInfo().objective_function_value
    return time.perf_counter() - t0


def main() -> int:
    d = Path(sys.argv[1])
    print(f"lp (HiGHS {highspy.Highs().version()} through highspy): microseconds per query, best of 5")
    print(f"{'(m, n)':>10s} {'HiGHS':>10s} {'calls alone':>12s}")
    for path in sorted(d.glob("lp_*.txt"), key=lambda p: tuple(map(int, p.stem.split("_")[1:]))):
        A, lo, hi, C = load(path)
        t = min(run(A, lo, hi, C)[0] for _ in range(5))
        f = min(floor(A, lo, hi, C) for _ in range(5))
        m, n = A.shape
        print(f"({m:2d}, {n}) {t / len(C) * 1e6:10.2f} {f / len(C) * 1e6:12.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
