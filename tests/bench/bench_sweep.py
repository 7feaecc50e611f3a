"""Sweep throughput: designs x configurations per second, in this process and
on a local Dask cluster of 1 and 2 workers (1 thread each).

    .venv/bin/python tests/bench/bench_sweep.py [--designs 256] [--steps 40] [--repeat 3]

The sweep varies two pulley radii and a speed limit of the paper's Example 2
finger (finger3, 4 tendons) over a steps^3 grid inside its joint limits. Each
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


def sweep_dict(designs: int, steps: int) -> dict:
    a = max(1, int(round(designs ** (1 / 3))))
    b = max(1, designs // (a * a))
    return {
        "name": "bench",
        "base": "paper_example2",
        "parameters": [
            {"target": "radius[0][0]", "range": {"from": 1.4, "to": 2.2, "num": a}},
            {"target": "radius[1][1]", "range": {"from": 1.4, "to": 2.2, "num": a}},
            {"target": "s_max[3]", "range": {"from": 2, "to": 5, "num": b}},
        ],
        "grid": {"steps": steps},
        "compute": {"threshold": 1.0},
    }


def best_of(repeat: int, fn) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--designs", type=int, default=256)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    spec = parse_sweep(sweep_dict(args.designs, args.steps), "bench")
    warm = parse_sweep(sweep_dict(8, 6), "warm-up")
    D, K = spec.n_designs, spec.grid.size
    print(f"sweep: {D} designs x {K} configurations ({D * K:.3g}), {spec.n_blocks} blocks of "
          f"{spec.block_size}; tendon {tendon.__version__}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    rows = []

    kin, A, s_max, s_min = spec.design(0)
    Q = spec.grid.points(0, K)
    model = tendon.Model(kin)
    t = best_of(args.repeat, lambda: tendon.dexterity_map(model, A, s_max, Q, measures=("v_a",)))
    rows.append(("batch map alone, 1 design", "-", K / t, t, None))

    def serial() -> None:
        tendon.sweep(spec, workers=0)

    t = best_of(args.repeat, serial)
    rows.append(("sweep in this process", "-", D * K / t, t, None))

    from distributed import Client, LocalCluster

    for n in (1, 2):
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
        start = time.perf_counter() - t0
        try:
            tendon.sweep(warm, scheduler=client)
            t = best_of(args.repeat, lambda: tendon.sweep(spec, scheduler=client))
        finally:
            client.close()
            cluster.close()
        rows.append((f"local cluster, {n} worker{'s' if n > 1 else ''}", n, D * K / t, t, start))

    base = rows[1][2]
    print(f"{'run':28s} {'workers':>7s} {'configs/s':>11s} {'wall s':>8s} {'vs serial':>9s} {'start-up s':>10s}")
    for name, n, rate, t, start in rows:
        print(f"{name:28s} {str(n):>7s} {rate:11.3g} {t:8.2f} {rate / base:9.2f} "
              f"{'' if start is None else f'{start:.1f}':>10s}")
    print(f"(designs x configurations per second; best of {args.repeat}; v_a grid statistics, "
          f"isotropy and controllability per design)")


if __name__ == "__main__":
    main()
