"""Evaluating a sweep: blocks of designs, each through the batch map.

A *block* is ``spec.block_size`` consecutive designs and is the unit of work
(one Dask task) and of storage (one part file). :func:`evaluate_block` is a
plain function of the spec and the block number, so it runs the same in this
process, on a local cluster or on a remote worker.

Per design it calls :func:`tendon.dexterity_map` over the configuration grid
(v_a, and f_a with the design's tension limits when the base design has them)
(in chunks of at most ``CHUNK`` configurations, so memory stays bounded), and
a few per-design calls at the working configuration. A design whose
evaluation raises gets a row with NaN values and the message in ``error``;
the rest of the block goes on.
"""

from __future__ import annotations

import math
import time
from typing import Any, Callable

import numpy as np

from ..ellipsoid import isotropy
from ..errors import TendonError
from ..force import dexterous_force
from ..kinematics import Model
from ..maps import dexterity_map
from ..optimize import best_configuration
from ..structure import structure_report
from .spec import SweepSpec, result_columns

CHUNK = 1 << 18  #: configurations per dexterity_map call (6 MB of Q for n = 3)

GRID_CACHE_BYTES = 128 << 20  #: grids up to this size are kept per worker process

_GRID_CACHE: dict[str, Any] = {"digest": None, "chunks": {}}


def _grid_chunk(spec: SweepSpec, start: int) -> np.ndarray:
    """Grid points start..start+CHUNK. Every design of a sweep shares the grid,
    so a worker keeps it (one sweep at a time) unless it is larger than
    GRID_CACHE_BYTES; then each chunk is rebuilt when needed."""
    Q = _GRID_CACHE["chunks"].get(start) if _GRID_CACHE["digest"] == spec.digest else None
    if Q is None:
        Q = spec.grid.points(start, min(start + CHUNK, spec.grid.size))
        if spec.grid.size * Q.shape[1] * 8 <= GRID_CACHE_BYTES:
            if _GRID_CACHE["digest"] != spec.digest:
                _GRID_CACHE["digest"], _GRID_CACHE["chunks"] = spec.digest, {}
            _GRID_CACHE["chunks"][start] = Q
    return Q


def _singular(model: Model, A: np.ndarray, s_max, s_min, Q: np.ndarray, va: np.ndarray) -> np.ndarray:
    """Which configurations of Q have a singular J: S_v is flat there and v_a
    is 0 whatever the design's radii. Only the rows with v_a = 0 can be, so
    only they are asked for the ellipsoid's condition number (inf when flat)."""
    singular = np.zeros(len(Q), dtype=bool)
    zero = np.flatnonzero(va == 0.0)
    if zero.size:
        cond = dexterity_map(model, A, s_max, Q[zero], s_min=s_min, threads=1,
                             measures=("condition",)).condition
        singular[zero] = ~np.isfinite(cond)
    return singular


def _grid_measures(spec: SweepSpec, model: Model, A: np.ndarray, limits: tuple,
                   row: dict[str, Any]) -> None:
    """The columns over the configuration grid: v_a's minimum and mean over
    the configurations where J is regular (a singular J gives v_a = 0 for
    every design, which would make every worst case 0), their number left out
    (``singular_configurations``), v_a's maximum (and where), the share of the
    whole grid above the threshold, and with tension limits f_a's minimum and
    mean over the same configurations. ``limits`` is (s_max, s_min, t_max,
    t_min) of the design."""
    k = spec.grid.size
    s_max, s_min, t_max, t_min = limits
    force = t_max is not None
    extra = {"measures": ("v_a", "f_a"), "t_max": t_max, "t_min": t_min} \
        if force else {"measures": ("v_a",)}
    va_min, va_max, total, above, arg, singular = math.inf, -math.inf, 0.0, 0, 0, 0
    fa_min, fa_total = math.inf, 0.0
    for start in range(0, k, CHUNK):
        Q = _grid_chunk(spec, start)
        M = dexterity_map(model, A, s_max, Q, s_min=s_min, threads=1, **extra)
        va = M.v_a
        i = int(np.argmax(va))
        if va[i] > va_max:
            va_max, arg = float(va[i]), start + i
        if spec.threshold is not None:
            above += int(np.count_nonzero(va > spec.threshold))
        regular = ~_singular(model, A, s_max, s_min, Q, va)
        singular += int(np.count_nonzero(~regular))
        if regular.any():
            va_min = min(va_min, float(va[regular].min()))
            total += float(va[regular].sum())
            if force:
                fa = M.f_a[regular]
                fa_min, fa_total = min(fa_min, float(fa.min())), fa_total + float(fa.sum())
    kept = k - singular
    row["va_min"], row["va_mean"], row["va_max"] = (va_min, total / kept, va_max) if kept else (0.0, 0.0, va_max)
    row["singular_configurations"] = singular
    q_arg = spec.grid.points(arg, arg + 1)[0]
    for j in range(model.n):
        row[f"q_va_max[{j}]"] = float(q_arg[j])
    if spec.threshold is not None:
        row["share_above"] = above / k
    if force:
        row["fa_min"], row["fa_mean"] = (fa_min, fa_total / kept) if kept else (0.0, 0.0)


def evaluate_design(spec: SweepSpec, design: int) -> dict[str, Any]:
    """All result columns of one design (raises TendonError on a bad design)."""
    kin, A, s_max, s_min = spec.design(design)
    t_max, t_min = spec.tensions(design)
    model = Model(kin)
    n = model.n
    row: dict[str, Any] = {}
    rep = structure_report(A)
    row["controllable"] = bool(rep.controllable)
    row["tension_margin"] = float(rep.tension_margin)

    _grid_measures(spec, model, A, (s_max, s_min, t_max, t_min), row)
    work = dexterity_map(model, A, s_max, spec.q_work.reshape(1, n), s_min=s_min, threads=1)
    row["va_work"] = float(work.v_a[0])
    row["condition_work"] = float(work.condition[0])
    if t_max is not None:
        row["fa_work"] = float(dexterous_force(A, model.jacobian(spec.q_work), t_max, t_min))
    iso = isotropy(A, model.jacobian(spec.q_work))
    row["isotropy_residual"] = float(iso.residual)
    row["c"] = float(iso.c)

    if spec.best_configuration:
        best = best_configuration(kin, A, s_max, spec.grid.lower, spec.grid.upper,
                                         s_min=s_min, seed=spec.seed)
        row["va_best"] = float(best.v_a)
        row["best_evaluations"] = int(best.evaluations)
        for j in range(n):
            row[f"q_best[{j}]"] = float(best.q[j])
    return row


def _empty(spec: SweepSpec) -> dict[str, Any]:
    n = spec.base.A.shape[1]
    cols = result_columns(spec.threshold, spec.best_configuration, n, spec.has_tension_limits)
    row: dict[str, Any] = {c: math.nan for c in cols}
    row["controllable"] = False
    if spec.best_configuration:
        row["best_evaluations"] = 0
    return row


def evaluate_block(spec: SweepSpec, block: int) -> dict[str, np.ndarray]:
    """Columns (one entry per design) of block number ``block``, plus the
    block's compute time in seconds under the key ``"_seconds"``."""
    t0 = time.perf_counter()
    lo, hi = spec.block_range(block)
    n = spec.base.A.shape[1]
    rows = []
    for i in range(lo, hi):
        try:
            row = evaluate_design(spec, i)
            row["error"] = ""
        except TendonError as exc:
            row = _empty(spec)
            row["error"] = f"{spec.describe(i)}: {exc}"
        except Exception as exc:  # a bug, not bad input: still keep the rest of the block
            row = _empty(spec)
            row["error"] = f"{spec.describe(i)}: {type(exc).__name__}: {exc}"
        row["design"], row["block"] = i, block
        row.update(spec.values(i))
        rows.append(row)
    names = ["design", "block", *spec.parameter_columns,
             *[c for c in result_columns(spec.threshold, spec.best_configuration, n,
                                         spec.has_tension_limits)
               if c not in ("design", "block")]]
    out: dict[str, np.ndarray] = {}
    for c in names:
        vals = [r[c] for r in rows]
        if c in ("design", "block", "best_evaluations"):
            out[c] = np.array(vals, dtype=np.int64)
        elif c == "controllable":
            out[c] = np.array(vals, dtype=bool)
        elif c == "error":
            out[c] = np.array(vals, dtype=object)
        else:
            out[c] = np.array(vals, dtype=np.float64)
    out["_seconds"] = np.array([time.perf_counter() - t0])
    return out


def run_serial(spec: SweepSpec, blocks: list[int], done: Callable[[int, dict], None],
               failed: Callable[[int, str], None]) -> None:
    """Evaluate the blocks in this process, one after the other."""
    for b in blocks:
        try:
            res = evaluate_block(spec, b)
        except Exception as exc:  # pragma: no cover - evaluate_block catches per design
            failed(b, f"{type(exc).__name__}: {exc}")
        else:
            done(b, res)


def run_dask(spec: SweepSpec, blocks: list[int], done: Callable[[int, dict], None],
             failed: Callable[[int, str], None], *, scheduler: Any = None, workers: int = 2,
             say: Callable[[str], None] = lambda s: None,
             started: Callable[[], None] = lambda: None) -> None:
    """Evaluate the blocks as Dask tasks: on the cluster at ``scheduler`` (an
    address or a ``distributed.Client``), else on a LocalCluster of ``workers``
    processes with one thread each. Results come back to this process, which
    alone writes files (workers need not share its filesystem)."""
    try:
        import logging

        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise TendonError("a parallel sweep needs Dask: pip install 'tendon[sweep]' "
                          "(or use workers=0 to run in this process)") from None

    cluster = None
    own_client = True
    if scheduler is None:
        say(f"starting a local Dask cluster: {workers} worker process(es), 1 thread each")
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    elif isinstance(scheduler, Client):
        client, own_client = scheduler, False
    else:
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise TendonError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
        nw = len(client.scheduler_info().get("workers", {}))
        say(f"connected to {scheduler} ({nw} worker(s))")
    try:
        spec_f = client.scatter(spec, broadcast=True, hash=False)
        started()
        futures = {client.submit(evaluate_block, spec_f, b, key=f"tendon-sweep-{spec.digest[:12]}-{b}",
                                 pure=False): b for b in blocks}
        for fut in as_completed(futures):
            b = futures[fut]
            try:
                res = fut.result()
            except Exception as exc:
                lo, hi = spec.block_range(b)
                failed(b, f"designs {lo}..{hi - 1}: {type(exc).__name__}: {exc}")
            else:
                done(b, res)
            fut.release()
    finally:
        if own_client:
            client.close()
        if cluster is not None:
            cluster.close()
