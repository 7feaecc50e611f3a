"""``tendon.sweep``: run a design sweep and return one row per design."""

from __future__ import annotations

import math
import os
import sys
import time
from typing import Any, Callable

import numpy as np

from ..errors import TendonError
from . import engine
from .spec import SweepSpec, load_sweep, parse_sweep
from .store import Store, concat


class Progress:
    """Progress on stderr: one line per update, at most every ``every`` seconds
    (rewritten in place on a terminal)."""

    def __init__(self, spec: SweepSpec, todo: int, already: int, stream: Any = None,
                 every: float = 0.5) -> None:
        self.spec, self.todo, self.already = spec, todo, already
        self.stream = stream if stream is not None else sys.stderr
        self.every = every
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.t0 = time.perf_counter()
        self.last = -math.inf
        self.blocks = self.designs = self.failed_designs = self.failed_blocks = 0

    def restart(self) -> None:
        """Start the clock now (after the cluster came up)."""
        self.t0 = time.perf_counter()

    def update(self, designs: int, failed_designs: int = 0, failed_block: bool = False) -> None:
        self.blocks += 1
        self.designs += designs
        self.failed_designs += failed_designs
        self.failed_blocks += int(failed_block)
        now = time.perf_counter()
        if now - self.last < self.every and self.blocks < self.todo:
            return
        self.last = now
        wall = now - self.t0
        rate = self.designs * self.spec.grid.size / wall if wall > 0 else 0.0
        left = (self.todo - self.blocks) * wall / self.blocks if self.blocks else math.nan
        fails = ""
        if self.failed_designs or self.failed_blocks:
            fails = f", failed: {self.failed_designs} design(s), {self.failed_blocks} block(s)"
        line = (f"sweep: {self.already + self.blocks}/{self.already + self.todo} blocks, "
                f"{self.designs} designs this run{fails}, {rate:.3g} configurations/s, "
                f"about {left:.0f} s left")
        end = "" if self.tty and self.blocks < self.todo else "\n"
        print(("\r" if self.tty else "") + line, end=end, file=self.stream, flush=True)


def _as_spec(sweep: Any) -> SweepSpec:
    if isinstance(sweep, SweepSpec):
        return sweep
    if isinstance(sweep, dict):
        return parse_sweep(sweep, "<sweep>")
    if isinstance(sweep, (str, os.PathLike)):
        return load_sweep(sweep)
    raise TendonError(f"sweep must be a sweep file path, a dict or a SweepSpec, got {type(sweep).__name__}")


def to_frame(table: dict[str, np.ndarray]) -> Any:
    """A pandas DataFrame when pandas is installed, else the dict itself."""
    try:
        import pandas as pd
    except ImportError:
        return table
    return pd.DataFrame(table)


def run(spec: SweepSpec, out: str | os.PathLike | None = None, *, workers: int = 2,
        scheduler: Any = None, resume: bool = False, progress: bool | Any = False,
        say: Callable[[str], None] = lambda s: None) -> tuple[dict[str, np.ndarray], dict[int, str], Store | None]:
    """Run the sweep; returns (table sorted by design, failed blocks, store)."""
    if not isinstance(workers, int) or isinstance(workers, bool) or workers < 0:
        raise TendonError(f"workers must be a non-negative integer, got {workers!r}")
    store = Store(out, spec, resume) if out is not None else None
    done_before = store.done_blocks() if store is not None else set()
    todo = [b for b in range(spec.n_blocks) if b not in done_before]
    if store is not None and done_before:
        say(f"resuming {store.dir}: {len(done_before)} of {spec.n_blocks} blocks already done, "
            f"computing {len(todo)}")
    results: dict[int, dict[str, np.ndarray]] = {}
    failed: dict[int, str] = {}
    prog = None
    if progress:
        prog = Progress(spec, len(todo), len(done_before),
                        stream=None if progress is True else progress)

    def on_done(b: int, cols: dict[str, np.ndarray]) -> None:
        seconds = float(cols.pop("_seconds")[0])
        if store is not None:
            store.commit(b, cols, seconds)
        else:
            results[b] = cols
        if prog:
            prog.update(len(cols["design"]), int(np.count_nonzero(cols["error"] != "")))

    def on_failed(b: int, message: str) -> None:
        failed[b] = message
        if prog:
            prog.update(0, failed_block=True)

    if todo:
        if workers == 0 and scheduler is None:
            engine.run_serial(spec, todo, on_done, on_failed)
        else:
            engine.run_dask(spec, todo, on_done, on_failed, scheduler=scheduler,
                            workers=max(workers, 1), say=say, started=prog.restart if prog else lambda: None)
    if store is not None:
        parts = [store.read_block(b) for b in sorted(store.done_blocks())]
    else:
        parts = [results[b] for b in sorted(results)]
    table = concat(parts)
    if store is not None and not failed and len(store.done_blocks()) == spec.n_blocks:
        path = store.finish(table)
        say(f"results: {path} ({spec.n_designs} designs)")
    return table, failed, store


def sweep(sweep: str | os.PathLike | dict[str, Any] | SweepSpec,
          out: str | os.PathLike | None = None, *, workers: int = 2,
          scheduler: Any = None, resume: bool = False, progress: bool = False) -> Any:
    r"""A design sweep: for every candidate design :math:`D` (the Cartesian
    product, or zip, of the sweep's parameters) the dexterity over the grid
    :math:`G` of configurations, e.g. :math:`\min_{q \in G} v_a(q; D)`, one row
    per design, evaluated in blocks of designs on Dask.

    Each block goes through :func:`tendon.dexterity_map` (no per-configuration
    Python); the file format is in ``libtendon/docs/sweeps.md``.

    Parameters
    ----------
    sweep : str, os.PathLike, dict or SweepSpec
        A sweep file (YAML/JSON path), its content as a dict, or a parsed
        :class:`~tendon.sweeps.SweepSpec`.
    out : str or os.PathLike, optional
        Output folder (part files, manifest, ``results.parquet``); None keeps
        the results in memory only.
    workers : int, default 2
        Local Dask worker processes (1 thread each) when no ``scheduler`` is
        given; 0 evaluates in this process without Dask.
    scheduler : str or distributed.Client, optional
        Address of a running Dask scheduler (``tcp://host:8786``) or a client.
    resume : bool, default False
        Continue the sweep already in ``out``, computing only the blocks its
        manifest does not list.
    progress : bool, default False
        Print progress lines on stderr.

    Returns
    -------
    pandas.DataFrame or dict of str to ndarray
        One row per design, sorted by design number (a dict of columns when
        pandas is missing). Columns: ``design``, ``block``, the varied
        parameters (named by target), ``error`` (empty, or the failed design
        and why), ``controllable``, ``tension_margin``,
        ``va_min``/``va_mean`` over the grid's configurations where J is
        regular, ``singular_configurations`` (those left out), ``va_max``
        over the whole grid, ``q_va_max[j]`` [rad],
        ``share_above`` (with a threshold), ``va_work``, ``condition_work``,
        ``isotropy_residual``, ``c`` (at the working configuration) and, with
        ``best_configuration``, ``va_best``, ``best_evaluations``, ``q_best[j]``.

    Raises
    ------
    TendonError
        A bad sweep file (naming the key), a ``sweep`` of another type,
        ``workers`` not a non-negative integer, or, after the run, whole blocks
        that failed (the others are committed; ``resume=True`` retries the
        rest). A single failed design is a row with ``error`` set, not an error.
    """
    spec = _as_spec(sweep)
    table, failed, _ = run(spec, out, workers=workers, scheduler=scheduler, resume=resume,
                           progress=progress)
    if failed:
        first = next(iter(sorted(failed.items())))
        raise TendonError(f"{len(failed)} block(s) of sweep {spec.name} failed (block {first[0]}: "
                          f"{first[1]})")
    return to_frame(table)


def ranking(table: dict[str, np.ndarray], spec: SweepSpec, top: int | None = None) -> list[int]:
    """Row indices of the best designs: controllable, without error, finite
    ``rank.by``; ordered by it (ties: lower design number first)."""
    key = np.asarray(table[spec.rank_by], dtype=float)
    ok = (np.asarray(table["error"]) == "") & np.asarray(table["controllable"], dtype=bool) & np.isfinite(key)
    idx = np.nonzero(ok)[0]
    sign = -1.0 if spec.rank_order == "descending" else 1.0
    order = np.lexsort((np.asarray(table["design"])[idx], sign * key[idx]))
    return [int(i) for i in idx[order][: top or spec.top]]


def format_ranking(table: dict[str, np.ndarray], spec: SweepSpec, top: int | None = None) -> str:
    rows = ranking(table, spec, top)
    cols = ["design", *spec.parameter_columns]
    for c in (spec.rank_by, "va_min", "va_mean", "share_above", "va_best", "fa_min",
              "isotropy_residual", "c"):
        if c in table and c not in cols:
            cols.append(c)
    n_ok = int(np.count_nonzero(np.asarray(table["error"]) == ""))
    n_ctrl = int(np.count_nonzero((np.asarray(table["error"]) == "") & np.asarray(table["controllable"])))
    head = (f"best {len(rows)} of {len(table['design'])} designs by {spec.rank_by} ({spec.rank_order}); "
            f"{n_ok - n_ctrl} uncontrollable and {len(table['design']) - n_ok} failed designs not ranked")
    if not rows:
        return head
    width = {c: max(len(c), 10) for c in cols}
    lines = [head, "rank  " + "  ".join(c.rjust(width[c]) for c in cols)]
    for r, i in enumerate(rows, 1):
        cells = []
        for c in cols:
            v = table[c][i]
            cells.append((str(int(v)) if c == "design" else f"{float(v):.6g}").rjust(width[c]))
        lines.append(f"{r:4d}  " + "  ".join(cells))
    return "\n".join(lines)


__all__ = ["sweep", "run", "ranking", "format_ranking", "to_frame"]
