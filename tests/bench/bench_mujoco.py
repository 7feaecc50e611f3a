"""Benchmark: a posture map of a MuJoCo finger against the constant-A map.

    make bench-mujoco      # or: .venv/bin/python tests/bench/bench_mujoco.py [K] [ROUNDS]

The finger is tests/python/models/index_finger.xml (7 muscles on spatial
tendons, 4 joints, d = 3 < n), K postures (default 10^4) uniform in its joint
ranges, seeded. In one run, best of ROUNDS (default 5) each:

(a) MuJoCo alone: per posture the qpos write and MuJoCo's mj_kinematics,
    mj_comPos, mj_tendon and mj_jacSite, nothing read back;
(b) the whole posture map: MujocoFinger.evaluate_many (the same calls plus
    the gathers of A and J) and tendon.posture_map;
(c) the same map with a constant A (the design's A at its posture) through
    the existing entry point, tendon.dexterity_map on a 4-joint DH chain (J
    computed inside the C call).

Each for the v_a map, then for v_a and f_a together; then the same for the
spatial Example 2 (d = n = 3, the closed form; (c) on the paper's finger3
kinematics). The target is (b) - (a) <= 2 (c): the time outside MuJoCo at
most twice the constant-A map's.
"""

from __future__ import annotations

import os
import sys
import time
import warnings
from pathlib import Path

import numpy as np

import tendon

REPO = Path(__file__).resolve().parents[2]
MODEL = REPO / "tests" / "python" / "models" / "index_finger.xml"
JOINTS = ["mcp_flexion", "mcp_abduction", "pip_flexion", "dip_flexion"]
#: A 4-joint DH chain of an index finger's proportions (abduction, then three
#: flexions; metres), the constant-A map's kinematics: its cost per
#: configuration does not depend on the link values.
DH = [[0.0, np.pi / 2, 0.0, 0.0], [0.045, 0.0, 0.0, 0.0], [0.025, 0.0, 0.0, 0.0],
      [0.021, 0.0, 0.0, 0.0]]


def best(fn, rounds: int) -> float:
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def mujoco_alone(finger, Q: np.ndarray) -> None:
    """MuJoCo's own evaluation per posture, as evaluate_many calls it."""
    model, data, adr, site = finger.model, finger.data, finger.qpos_adr, finger.site_id
    kinematics, com, tendon_step = finger._steps
    jac_site, jacp = finger._jac_site, finger._jacp
    qpos = data.qpos
    qpos[:] = finger.qpos_rest
    for q in Q:
        qpos[adr] = q
        kinematics(model, data)
        com(model, data)
        tendon_step(model, data)
        jac_site(model, data, jacp, None, site)


def bench_finger(label: str, design, constant_kinematics, k: int, rounds: int) -> None:
    """The three timings of one finger, for v_a and for v_a with f_a."""
    finger = design.kinematics[1]
    Q = design.q_min + (design.q_max - design.q_min) * np.random.default_rng(0).random((k, finger.n))
    print(f"\n{label}: m = {finger.m} tendons, n = {finger.n} joints, d = 3; k = {k} postures "
          f"in the joint ranges; best of {rounds}")
    a = best(lambda: mujoco_alone(finger, Q), rounds)
    ev = best(lambda: finger.evaluate_many(Q), rounds)
    A, J = finger.evaluate_many(Q)
    print(f"(a) MuJoCo alone {a * 1e3:.1f} ms; evaluate_many (MuJoCo and the gathers of A, J) "
          f"{ev * 1e3:.1f} ms")
    print("measures | (b) whole  | (b)-(a)    | posture_map | (c) constant A | ((b)-(a))/(c) | <= 2?")
    for measures, extra in ((("v_a",), {}), (("v_a", "f_a"), {"t_max": design.t_max,
                                                               "t_min": design.t_min})):
        def whole():
            A_, J_ = finger.evaluate_many(Q)
            tendon.posture_map(A_, J_, design.s_max, measures=measures, **extra)
        b = best(whole, rounds)
        pm = best(lambda: tendon.posture_map(A, J, design.s_max, measures=measures, **extra), rounds)
        c = best(lambda: tendon.dexterity_map(constant_kinematics, design.A, design.s_max, Q,
                                              measures=measures, **extra), rounds)
        print(f"{'+'.join(measures):8s} | {b * 1e3:7.1f} ms | {(b - a) * 1e3:7.1f} ms | "
              f"{pm * 1e3:8.1f} ms | {c * 1e3:11.1f} ms | {(b - a) / c:13.2f} | "
              f"{'met' if b - a <= 2 * c else 'missed'}")


def main() -> int:
    k = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    print(time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "load", os.getloadavg()[0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        index = tendon.from_mujoco(MODEL, "fingertip", JOINTS)
        ex2 = tendon.from_mujoco(tendon.mujoco_models()["paper_example2_spatial"], "tip",
                                 ["j1", "j2", "j3"], qpos=np.radians([90, 45, 135]),
                                 s_max=[2, 2, 2, 4], t_max=10, t_min=1)
    bench_finger("index_finger.xml (d < n)", index, ("dh", DH), k, rounds)
    bench_finger("paper_example2_spatial.xml (d = n)", ex2,
                 ("finger3", [10 / 2 ** 0.5, 10, 10 / 2 ** 0.5]), k, rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
