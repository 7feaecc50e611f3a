"""Solve times of the design tools on the paper's examples (not a test).

    .venv/bin/python tests/bench/bench_design.py      (or: make bench-design)

Best of 3 wall-clock runs each; the machine's other load shows up here too.
"""

from __future__ import annotations

import time

import numpy as np

import tendon

S2, S3, S6 = np.sqrt(2), np.sqrt(3), np.sqrt(6)
L1, Q1 = [10, 10 / S2], np.radians([30, 135])
L2, Q2 = [10 / S2, 10, 10 / S2], np.radians([90, 45, 135])
A2 = np.array([[3 * S6 / 4, 0, 0], [-S6 / 4, S3, 0], [-S6 / 4, -S3 / 2, 1.5],
               [-S6 / 4, -S3 / 2, -1.5]])
P1 = [[1, 0], [-1, 1], [-1, -1]]
P2 = np.sign(A2).astype(int)
J1, J2 = tendon.planar_jacobian(L1, Q1), tendon.finger3_jacobian(L2, Q2)
LIM = (np.radians([45, 10, 30]), np.radians([135, 80, 150]))

CASES = [
    ("isotropic radii, Example 1 (5 radii, 8 starts)",
     lambda: tendon.isotropic_radii(J1, P1, 0.5, 5.0), lambda r: f"feasible, residual {r.residual:.1e}"),
    ("isotropic radii, Example 1, min-max objective",
     lambda: tendon.isotropic_radii(J1, P1, 0.5, 5.0, objective="min-max"),
     lambda r: f"feasible={r.feasible}, max radius {r.radii.max():.4f}"),
    ("isotropic radii, Example 1, one pulley per joint",
     lambda: tendon.isotropic_radii(J1, P1, 0.5, 5.0, share="joint"),
     lambda r: f"feasible={r.feasible}, radii {np.round(r.radii, 4)}"),
    ("isotropic radii, Example 1, free link lengths at (30,100) deg",
     lambda: tendon.isotropic_radii(None, P1, 0.5, 5.0, kinematics=("planar", L1),
                                    q=np.radians([30, 100]), length_min=5, length_max=15),
     lambda r: f"feasible={r.feasible}, lengths {np.round(r.lengths, 4)}"),
    ("isotropic radii, Example 1, radii in [1, 1.1] (infeasible)",
     lambda: tendon.isotropic_radii(J1, P1, 1.0, 1.1),
     lambda r: f"feasible={r.feasible}, smallest residual {r.residual:.3e}"),
    ("isotropic radii, Example 2 (9 radii, 8 starts)",
     lambda: tendon.isotropic_radii(J2, P2, 0.5, 5.0), lambda r: f"feasible, residual {r.residual:.1e}"),
    ("best configuration, Example 2, joint limits of the design",
     lambda: tendon.best_configuration(("finger3", L2), A2, [2, 2, 2, 4], *LIM),
     lambda r: f"v_a {r.v_a:.6f}, {r.evaluations} evaluations, {r.algorithm}"),
    ("best radii, Example 2, at its configuration",
     lambda: tendon.best_radii(("finger3", L2), P2, 0.5, 3.0, [2, 2, 2, 4], [Q2]),
     lambda r: f"v_a {r.v_a:.6f}, {r.evaluations} evaluations"),
    ("best radii, Example 2, isotropic at its configuration",
     lambda: tendon.best_radii(("finger3", L2), P2, 0.5, 3.0, [2, 2, 2, 4], [Q2], isotropic_at=0),
     lambda r: f"v_a {r.v_a:.6f}, residual {r.isotropy_residual:.1e}, {r.algorithm}"),
]


def main() -> None:
    print(f"{'case':62s} | {'seconds':>8s} | result")
    print("-" * 62 + "-+-" + "-" * 8 + "-+-" + "-" * 40)
    for name, run, describe in CASES:
        best, result = float("inf"), None
        for _ in range(3):
            t0 = time.perf_counter()
            result = run()
            best = min(best, time.perf_counter() - t0)
        print(f"{name:62s} | {best:8.3f} | {describe(result)}")


if __name__ == "__main__":
    main()
