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


def force(A, J, t_min, t_max):
    e = Enc()
    n, m = len(A[0]), len(A)
    e.range(1, n)
    e.range(1, m)
    e.range(1, len(J))
    e.matrix(A)
    e.matrix(J)
    e.byte(1 if t_min is None else 0)  # t_min NULL
    for i in range(m):
        if t_min is not None:
            e.byte(1)
            e.value(t_min[i])
        e.byte(1)
        e.value(t_max[i] - (0 if t_min is None else t_min[i]))
    e.byte(1)  # settings: defaults
    e.range(0, 4)  # first capacity: too small, exercises the two-call protocol
    e.byte(0)  # ellipsoid weights: NULL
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


def finger(e, model, params, n=None):
    """fuzz_map / fuzz_design: shape byte (model), n unless finger3, parameters."""
    e.byte(model - 1)
    if model != 2 and n is not None:
        e.range(1, n)
    for x in params:
        e.value(x)


def sym_limits(e, s_max, mode_range=True):
    """Symmetric limits (s_min NULL), in the map's and design's decoders."""
    e.byte(0)
    for x in s_max:
        if mode_range:  # map: flag + raw value, twice
            e.byte(1)
            e.value(x)
            e.byte(1)
            e.value(-x)
        else:  # design: plain byte (not a nasty) + range(1, 8) / 2, twice
            e.byte(1)
            e.range(1, int(2 * x))
            e.byte(1)
            e.range(1, int(2 * x))


def dexterity_map(model, params, n, A, s_max, Q, outputs=15):
    e = Enc()
    finger(e, model, params, n)
    e.range(1, len(A))
    e.matrix(A)
    sym_limits(e, s_max)
    e.range(0, len(Q))
    for q in Q:
        e.byte(0)  # plain values
        for x in q:
            e.value(x)
    e.byte(0)  # Q given
    e.byte(1)  # settings: defaults
    e.byte(outputs)
    return e.b


def posture_map(stacks, s_max, t_max, outputs=31):
    """fuzz_posture_map: n, d, m, k, then per configuration A_i and J_i (fresh
    matrices), symmetric speed limits, tension limits [0, t_max], defaults."""
    A0, J0 = stacks[0]
    e = Enc()
    e.range(1, len(A0[0]))
    e.range(1, len(J0))
    e.range(1, len(A0))
    e.byte(0)  # m as decoded
    e.range(0, len(stacks))
    for c, (A, J) in enumerate(stacks):
        for M in (A, J):
            if c:
                e.byte(0)  # a fresh matrix, not a copy
            e.matrix(M)
    for hi, th in zip(s_max, t_max):
        e.byte(1)
        e.value(hi)
        e.byte(1)
        e.value(-hi)
        e.byte(1)
        e.value(0.0)
        e.byte(1)
        e.value(th)
    e.byte(0)  # s_min NULL, s_max, t_min NULL, t_max given
    e.byte(1)  # settings: defaults
    e.byte(outputs)
    return e.b


def routing(e, A):
    for row in A:
        for x in row:
            e.byte(0 if x < 0 else 2 if x > 0 else 1)
    e.byte(0)  # no share table
    e.byte(0)  # n_radii = number of non-zeros


def radius_bounds(e, count, lo, hi):
    for _ in range(count):
        e.byte(1)
        e.range(1, int(8 * lo))
        e.range(0, int(8 * (hi - lo)))


def optimize_options(e, global_evaluations=24, local_evaluations=16, local=0):
    e.byte(0)
    e.range(0, 0)  # DIRECT-L
    e.byte(0)
    e.range(0, local)
    e.byte(0)
    e.range(1, global_evaluations)
    e.byte(0)
    e.range(0, local_evaluations)
    e.byte(0)  # xtol_rel default
    e.byte(0)  # seed


def design_isotropic(A, J=None, kin=None, q=None, starts=1, max_iter=4):
    e = Enc()
    e.byte(0)  # tendon_isotropic_radii
    n = len(A[0])
    e.byte(1 if kin else 0)
    model, params = kin if kin else (1, [1.0, 1.0])
    finger(e, model, params, None)  # square: n follows from the model
    if not kin:
        e.range(2, n)
    e.range(n, len(A))
    routing(e, A)
    e.matrix(J if J else [[0.0] * n] * n)
    for x in q if q else [0.0] * n:
        e.value(x)
    if kin:
        e.byte(0)  # lengths fixed
    radius_bounds(e, max(len(params), 1), 1, 2)  # length bounds (unused)
    nnz = sum(x != 0 for row in A for x in row)
    radius_bounds(e, nnz, 0.5, 4.0)
    e.byte(0)  # r_nominal NULL
    for _ in range(nnz):
        e.byte(0)
    e.byte(0)
    e.range(0, 0)  # TENDON_ISO_NOMINAL
    e.byte(0)  # tension margin 0.05
    e.range(1, starts)
    e.byte(0)
    e.range(1, max_iter)
    e.byte(0)  # residual_tol 1e-8
    e.byte(0)  # seed
    return e.b


def design_best_configuration(model, params, n, A, s_max, q_box):
    e = Enc()
    e.byte(1)
    finger(e, model, params, n)
    e.range(1, len(A))
    e.matrix(A)
    sym_limits(e, s_max, mode_range=False)
    for lo, hi in q_box:
        e.byte(1)
        e.byte(int(round(lo * 16)) + 128)
        e.range(0, int(round((hi - lo) * 16)))
    optimize_options(e)
    return e.b


def design_best_radii(model, params, n, A, s_max, Q, isotropic_at=-1):
    e = Enc()
    e.byte(2)
    finger(e, model, params, n)
    e.range(1, len(A))
    routing(e, A)
    nnz = sum(x != 0 for row in A for x in row)
    radius_bounds(e, nnz, 0.5, 4.0)
    sym_limits(e, s_max, mode_range=False)
    e.range(1, len(Q))
    for q in Q:
        for x in q:
            e.value(x)
    e.byte(0)
    e.range(0, 0)  # worst case
    e.byte(0)  # tension margin 0.05
    e.range(-1, isotropic_at)
    optimize_options(e, global_evaluations=16, local_evaluations=8)
    return e.b


def main():
    out = {"structure": {}, "ellipsoid": {}, "polytope": {}, "force": {}, "kinematics": {}, "map": {},
           "design": {}, "posture_map": {}}
    for name, (A, J, lo, hi) in EXAMPLES.items():
        out["structure"][name] = structure(A)
        out["ellipsoid"][name] = ellipsoid(A, J)
        out["polytope"][name] = polytope(A, J, lo, hi)
    # Force polytopes: Example 2 with t in [1, 10] N (d = n, a rhombic
    # dodecahedron) and its d = 2 slice, a zero floor, an empty slice, a
    # singular J (unbounded), a tiny A and two parallel tendons.
    A_3 = [[1, 0], [0, 1], [-1, -1]]
    out["force"]["ex2"] = force(A_ex2, J_ex2, [1] * 4, [10] * 4)
    out["force"]["ex2_task2"] = force(A_ex2, J_ex2[:2], [1] * 4, [10] * 4)
    out["force"]["ex1_k1_zero_floor"] = force(A_k1, J_ex1, None, [5, 5, 5])
    out["force"]["empty_slice"] = force(A_3, [[1, 0]], [0, 2, 0], [1, 3, 1])
    out["force"]["singular_J"] = force(A_3, [[1, 0], [1, 0]], [0.5] * 3, [2] * 3)
    # Example 2 with A at 1e-170: every row norm squares to zero (regression).
    out["force"]["ex2_tiny_A"] = force([[a * 1e-170 for a in row] for row in A_ex2], J_ex2, [1] * 4,
                                       [10] * 4)
    # Forces of 1e-480 N, below the double range: refused (regression).
    out["force"]["force_underflow"] = force([[-16]], [[2.774480017616305e+180]], None, [1e-300])
    out["force"]["parallel"] = force([[1, 0], [2, 0], [0, 1], [-1, -1]], [[1, 0], [0, 1]], [0, 1, 0, 1],
                                     [2, 3, 1, 2])
    # d = 3 < n = 4 with 7 tendons whose columns sum to 0 (t = 1 is an internal
    # tension inside [0.5, 3]): 70 rows of Z, the slice taken as a polar hull.
    A_polar = [[3, 1, 0, 2], [-1, 2, 1, -1], [1, -2, 2, 1], [-2, 1, -3, 1], [2, -1, 1, -3],
               [-1, 0, 2, 2], [-2, -1, -3, -2]]
    out["force"]["polar_slice"] = force(A_polar, [[1, 0, 2, 1], [0, 1, -1, 2], [2, 1, 0, -1]],
                                        [0.5] * 7, [3] * 7)
    d = math.radians
    out["kinematics"]["planar_ex1"] = kinematics(1, [10, 10 / s2], [d(30), d(135)], 2)
    out["kinematics"]["finger3_ex2"] = kinematics(2, [10 / s2, 10, 10 / s2], [d(90), d(45), d(135)], 3)
    out["kinematics"]["dh_finger4"] = kinematics(
        3, [[0, math.pi / 2, 0, 0], [5, 0, 0, 0], [4, 0, 0, 0], [3, 0, 0, 0]], [0.1, 0.5, 0.4, 0.3], 4)
    # Maps: Example 1 (planar, both structure matrices) around its configuration
    # and through the singular stretched-out one; Example 2 (finger3); a
    # redundant planar chain (d < n: through the polytope); a 4-joint DH chain.
    l1 = [10, 10 / s2]
    Q1 = [[d(30), d(135)], [0.0, 0.0], [d(30), d(90)], [d(-45), d(60)]]
    out["map"]["ex1_k1"] = dexterity_map(1, l1, 2, A_k1, [1, 1, 1], Q1)
    out["map"]["ex1_k2"] = dexterity_map(1, l1, 2, A_k2, [1, 1, 1], Q1)
    l2 = [10 / s2, 10, 10 / s2]
    Q2 = [[d(90), d(45), d(135)], [0.0, 0.0, 0.0], [d(60), d(30), d(90)]]
    out["map"]["ex2"] = dexterity_map(2, l2, 3, A_ex2, [2, 2, 2, 4], Q2)
    out["map"]["planar3_redundant"] = dexterity_map(1, [5, 4, 3], 3, A_ex2, [2, 2, 2, 4], Q2, outputs=1)
    A_dh = [[1, 1, 1, 1], [-1, 1, 1, 1], [0, -1, 1, 1], [0, 0, -1, 1], [0, 0, 0, -1]]
    dh4 = [0, math.pi / 2, 0, 0, 5, 0, 0, 0, 4, 0, 0, 0, 3, 0, 0, 0]
    out["map"]["dh_finger4"] = dexterity_map(3, dh4, 4, A_dh, [1] * 5, [[0.1, 0.5, 0.4, 0.3], [0.0] * 4])
    # Regression: planar chain of one joint (d = 2 > n = 1) read past the
    # ellipsoid's singular values in the map (heap-buffer-overflow).
    out["map"]["regress_task_dim_above_n"] = dexterity_map(1, [1.0], 1, [[1.0], [-1.0]], [1, 1], [[0.5]])

    # Posture maps: Example 2 with the paper's A and twice it (d = n, and the
    # d = 2 slice), and a 7-tendon, 4-joint finger (d = 3 < n).
    A2x = [[2 * a for a in row] for row in A_ex2]
    out["posture_map"]["ex2"] = posture_map([(A_ex2, J_ex2), (A2x, J_ex2)], [2, 2, 2, 4], [10] * 4)
    out["posture_map"]["ex2_task2"] = posture_map([(A_ex2, J_ex2[:2]), (A2x, J_ex2[:2])], [2, 2, 2, 4],
                                                  [10] * 4)
    J_polar = [[1, 0, 2, 1], [0, 1, -1, 2], [2, 1, 0, -1]]
    out["posture_map"]["finger7x4"] = posture_map([(A_polar, J_polar)], [1] * 7, [3] * 7)

    # Design tools: the paper's routings with tiny iteration / evaluation caps.
    out["design"]["iso_ex1_fixed_J"] = design_isotropic(A_k1, J=J_ex1)
    out["design"]["iso_ex2_finger3"] = design_isotropic(A_ex2, kin=(2, l2), q=[d(90), d(45), d(135)])
    box1 = [(0.0, 1.5), (0.5, 2.5)]
    out["design"]["bestconf_ex1"] = design_best_configuration(1, l1, 2, A_k1, [1, 1, 1], box1)
    box2 = [(0.5, 2.0), (0.0, 1.5), (0.5, 2.5)]
    out["design"]["bestconf_ex2"] = design_best_configuration(2, l2, 3, A_ex2, [2, 2, 2, 4], box2)
    out["design"]["bestradii_ex1_isotropic"] = design_best_radii(1, l1, 2, A_k1, [1, 1, 1],
                                                                 [[d(30), d(135)], [d(30), d(90)]], 0)
    out["design"]["bestradii_ex2"] = design_best_radii(2, l2, 3, A_ex2, [2, 2, 2, 4],
                                                       [[d(90), d(45), d(135)]])
    for target, files in out.items():
        folder = HERE / "corpus" / target
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (folder / name).write_bytes(bytes(data))


if __name__ == "__main__":
    main()
