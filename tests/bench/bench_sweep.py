"""Sweep throughput: designs x configurations per second, in this process and
on a local Dask cluster of 1 and 2 workers (1 thread each).

    .venv/bin/python tests/bench/bench_sweep.py [--designs 256] [--steps 40] [--steps4 12] [--repeat 3]

Two fingers, one table: the paper's Example 2 (finger3, 4 tendons, d = n = 3),
two pulley radii and a speed limit varied; and the shipped redundant finger4
(DH, 4 joints, 5 tendons, d = 3 < n = 4), two structure-matrix entries and a
speed limit varied. Each design's v_a statistics run over a grid inside the
joint limits: --steps^3 configurations for Example 2 (64 000), --steps4^4 for
finger4 (12^4 = 20 736: a redundant finger's v_a costs about 20x Example
2's per configuration, so the grid is smaller for similar wall times). Each
cluster is started before the clock starts (its start-up time is printed
separately) and warmed up with one small sweep; the best of --repeat runs is
kept. The first row is the batch map alone (one design, one call), the bound
the sweep machinery can approach.
"""

from __future__ import annotations

import argparse
import logging
import time


import tendon
from tendon.sweeps import parse_sweep


def sweep_dict(base: str, designs: int, steps: int, steps4: int) -> dict:
    a = max(1, int(round(designs ** (1 / 3))))
    b = max(1, designs // (a * a))
    if base == "paper_example2":
        varied = [("radius[0][0]", 1.4, 2.2), ("radius[1][1]", 1.4, 2.2), ("s_max[3]", 2, 5)]
        grid_steps = steps
    else:
        varied = [("structure_matrix[0][0]", 5, 7), ("structure_matrix[1][1]", 6, 8), ("s_max[4]", 40, 80)]
        grid_steps = steps4
    nums = (a, a, b)
    return {
        "name": "bench",
        "base": base,
        "parameters": [{"target": t, "range": {"from": lo, "to": hi, "num": k}}
                       for (t, lo, hi), k in zip(varied, nums)],
        "grid": {"steps": grid_steps},
        "compute": {"threshold": 1.0},
    }


def best_of(repeat: int, fn) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def finger_rows(base: str, args: argparse.Namespace, clients: dict) -> list[tuple]:
    spec = parse_sweep(sweep_dict(base, args.designs, args.steps, args.steps4), "bench")
    warm = parse_sweep(sweep_dict(base, 8, 6, 4), "warm-up")
    D, K = spec.n_designs, spec.grid.size
    print(f"{base}: {D} designs x {K} configurations ({D * K:.3g}), {spec.n_blocks} blocks of "
          f"{spec.block_size}", flush=True)
    kin, A, s_max, s_min = spec.design(0)
    Q = spec.grid.points(0, K)
    model = tendon.Model(kin)
    rows = []
    t = best_of(args.repeat, lambda: tendon.dexterity_map(model, A, s_max, Q, s_min=s_min,
                                                          measures=("v_a",)))
    rows.append((base, "batch map alone, 1 design", "-", K / t, t))
    t = best_of(args.repeat, lambda: tendon.sweep(spec, workers=0))
    rows.append((base, "sweep in this process", "-", D * K / t, t))
    for n, client in clients.items():
        tendon.sweep(warm, scheduler=client)
        t = best_of(args.repeat, lambda: tendon.sweep(spec, scheduler=client))
        rows.append((base, f"local cluster, {n} worker{'s' if n > 1 else ''}", n, D * K / t, t))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--designs", type=int, default=256)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--steps4", type=int, default=12)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    logging.getLogger("distributed").setLevel(logging.ERROR)
    print(f"tendon {tendon.__version__}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")

    from distributed import Client, LocalCluster

    clusters, clients, start = [], {}, {}
    for n in (1, 2):
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        clusters.append(cluster)
        clients[n] = Client(cluster)
        start[n] = time.perf_counter() - t0
    try:
        rows = [r for base in ("paper_example2", "finger4") for r in finger_rows(base, args, clients)]
    finally:
        for c in clients.values():
            c.close()
        for c in clusters:
            c.close()
    print(f"{'finger':15s} {'run':28s} {'workers':>7s} {'configs/s':>11s} {'wall s':>8s} "
          f"{'vs serial':>9s} {'start-up s':>10s}")
    serial = {r[0]: r[3] for r in rows if r[1] == "sweep in this process"}
    for base, name, n, rate, t in rows:
        up = f"{start[n]:.1f}" if n in start else ""
        print(f"{base:15s} {name:28s} {str(n):>7s} {rate:11.3g} {t:8.2f} {rate / serial[base]:9.2f} {up:>10s}")
    print(f"(designs x configurations per second; best of {args.repeat}; v_a and f_a grid "
          f"statistics (both bases have tension limits), isotropy and controllability per design)")


if __name__ == "__main__":
    main()
