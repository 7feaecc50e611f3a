#!/usr/bin/env python3
"""Writes the seed corpus (tests/fuzz/corpus/<target>/*) from the paper's
examples, encoded in the byte format the targets' `fuzz::Bytes` decoder reads
(see fuzz_common.hpp). Exact values travel as raw doubles (nasty tag 6).

    python3 tests/fuzz/gen_corpus.py      # rewrites the corpus in place
"""
import math
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent


class Enc:
    def __init__(self):
        self.b = bytearray()

    def byte(self, x):
        self.b.append(x & 0xFF)

    def range(self, lo, v):  # inverse of Bytes::range(lo, hi)
        self.byte(v - lo)

    def value(self, x):  # flag 1, nasty tag 6, raw double
        self.byte(1)
        self.byte(6)
        self.b += struct.pack("<d", float(x))

    def matrix(self, M):
        for i, row in enumerate(M):
            if i:
                self.byte(0)  # mode: plain values
                self.byte(0)
                self.byte(0)
            self.byte(128)  # factor byte (unused for mode 0)
            for x in row:
                self.value(x)


s2, s3, s6 = math.sqrt(2), math.sqrt(3), math.sqrt(6)
A_k1 = [[4 / s3, 0], [-2 / s3, 2], [-2 / s3, -2]]
A_k2 = [[2.4, 0], [-2.5, 2], [-1.5, -2.5]]
A_ex2 = [[3 * s6 / 4, 0, 0], [-s6 / 4, s3, 0], [-s6 / 4, -s3 / 2, 1.5], [-s6 / 4, -s3 / 2, -1.5]]


def planar_J(l, q):
    t1, t12 = q[0], q[0] + q[1]
    return [[-l[0] * math.sin(t1) - l[1] * math.sin(t12), -l[1] * math.sin(t12)],
            [l[0] * math.cos(t1) + l[1] * math.cos(t12), l[1] * math.cos(t12)]]


J_ex1 = planar_J([10, 10 / s2], [math.radians(30), math.radians(135)])
J_ex2 = [[-10 / s2 if i == j else 0.0 for j in range(3)] for i in range(3)]
J_flat = [[1.0, 2.0], [2.0, 4.0]]  # exactly singular
EXAMPLES = {  # name: (A, J, s_min or None, s_max)
    "ex1_k1": (A_k1, J_ex1, None, [1, 1, 1]),
    "ex1_k2": (A_k2, J_ex1, None, [1, 1, 1]),
    "ex2": (A_ex2, J_ex2, None, [2, 2, 2, 4]),
    "ex2_onesided": (A_ex2, J_ex2, [0, -2, -2, -4], [2, 2, 2, 4]),
    "ex1_flat": (A_k1, J_flat, None, [1, 1, 1]),
    "ex2_task2": (A_ex2, J_ex2[:2], None, [2, 2, 2, 4]),
}


def structure(A):
    e = Enc()
    e.byte(0)
    e.range(1, len(A))
    e.range(1, len(A[0]))
    e.matrix(A)
    e.byte(1)  # settings: defaults
    e.byte(1)  # tension wanted
    e.byte(1)  # explicit independent set 0..n-1
    for a in range(len(A[0])):
        e.range(-1, a)
    return e.b


def ellipsoid(A, J):
    e = Enc()
    n = len(A[0])
    e.range(1, n)
    e.range(1, len(A))
    e.range(1, len(J))
    e.byte(0)
    e.matrix(A)
    e.matrix(J)
    e.byte(1)
    for _ in range(4):
        e.byte(1)
    return e.b


def polytope(A, J, s_min, s_max):
    e = Enc()
    n, m = len(A[0]), len(A)
    e.range(1, n)
    e.range(1, m)
    e.range(1, len(J))
    e.matrix(A)
    e.matrix(J)
    e.range(0, 0 if s_min is None else 2)
    for i in range(m):
        e.byte(1)
        e.value(s_max[i])
        e.byte(1)
        e.value(-s_max[i] if s_min is None else s_min[i])
    e.byte(1)  # settings: defaults
    e.byte(0)  # best-conditioned independent set
    for a in range(n):
        e.range(-1, a)
    e.range(0, 4)  # first capacity: too small, exercises the two-call protocol
    return e.b


def kinematics(model, params, q, n):
    e = Enc()
    e.range(0, model)
    if model == 2:
        e.byte(1)
    else:
        e.range(-1, n)
    e.byte(0)
    flat = [x for row in params for x in row] if params and isinstance(params[0], list) else params
    flat = flat + [0.0] * (4 * n - len(flat))
    for x in flat:
        e.value(x)
    e.byte(0)
    for x in q:
        e.value(x)
    return e.b


def main():
    out = {"structure": {}, "ellipsoid": {}, "polytope": {}, "kinematics": {}}
    for name, (A, J, lo, hi) in EXAMPLES.items():
        out["structure"][name] = structure(A)
        out["ellipsoid"][name] = ellipsoid(A, J)
        out["polytope"][name] = polytope(A, J, lo, hi)
    d = math.radians
    out["kinematics"]["planar_ex1"] = kinematics(1, [10, 10 / s2], [d(30), d(135)], 2)
    out["kinematics"]["finger3_ex2"] = kinematics(2, [10 / s2, 10, 10 / s2], [d(90), d(45), d(135)], 3)
    out["kinematics"]["dh_finger4"] = kinematics(
        3, [[0, math.pi / 2, 0, 0], [5, 0, 0, 0], [4, 0, 0, 0], [3, 0, 0, 0]], [0.1, 0.5, 0.4, 0.3], 4)
    for target, files in out.items():
        folder = HERE / "corpus" / target
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (folder / name).write_bytes(bytes(data))


if __name__ == "__main__":
    main()
