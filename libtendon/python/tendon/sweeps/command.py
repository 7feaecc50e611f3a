"""``tendon sweep``: a design sweep on Dask.

    tendon sweep SWEEP_FILE --out DIR [--workers N | --scheduler ADDRESS] [--resume]
                 [--top K] [--review-best]

Without --scheduler a local cluster of N worker processes (1 thread each) is
started; --workers 0 evaluates in this process. With --scheduler the blocks go
to that running cluster (workers need this version of tendon installed; they
need not share the output folder: results come back to this process).

Exit status: 0 done, 1 done but some designs or blocks failed (listed; the
rest is written), 2 error (bad sweep file, unreachable scheduler, ...),
143 terminated (finished blocks are kept; rerun with --resume).
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

import yaml

from ..design_file import load_design
from ..errors import TendonError
from ..reporting.command import render_report


class Terminated(BaseException):
    """SIGTERM: unwind so the cluster is shut down; committed blocks stay."""


def _on_sigterm(signum: int, frame: object) -> None:
    raise Terminated()


def _say(text: str) -> None:
    print(f"tendon sweep: {text}", file=sys.stderr, flush=True)


def _review_best(spec, table, out: Path, rows: list[int], pdf: bool = True) -> int:
    if not rows:
        _say("no design to review: none is controllable and error-free")
        return 1
    i = rows[0]
    design = int(table["design"][i])
    path = out / "best.yaml"
    text = (f"# Best design of sweep {spec.name} by {spec.rank_by} ({spec.rank_order}); "
            f"written by tendon sweep --review-best\n"
            + yaml.safe_dump(spec.design_dict(design, name=f"{spec.name}-best"), sort_keys=False))
    path.write_text(text)
    load_design(path)  # what we wrote must be a valid design file
    print(f"best design: {path}")
    return render_report("review", out / "review", design=str(path), pdf=pdf)


def _run(args: argparse.Namespace) -> int:
    from .api import format_ranking, ranking, run
    from .spec import load_sweep

    spec = load_sweep(args.sweep_file)
    if args.top is not None and args.top < 1:
        raise TendonError(f"--top must be >= 1, got {args.top}")
    out = Path(args.out)
    where = (f"the Dask cluster at {args.scheduler}" if args.scheduler
             else "this process" if args.workers == 0 else f"{args.workers} local worker(s)")
    _say(f"{spec.name}: {spec.n_designs} designs x {spec.grid.size} configurations in "
         f"{spec.n_blocks} blocks of {spec.block_size}, on {where}")
    old = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        table, failed, store = run(spec, out, workers=args.workers, scheduler=args.scheduler,
                                   resume=args.resume, progress=True, say=_say)
    except Terminated:
        _say(f"terminated; finished blocks are kept in {out}: run again with --resume")
        return 143
    finally:
        signal.signal(signal.SIGTERM, old)

    status = 0
    errors = [str(e) for e in table.get("error", []) if e]
    for e in errors:
        print(f"FAILED {e}", file=sys.stderr)
    for b, msg in sorted(failed.items()):
        print(f"FAILED block {b}: {msg}", file=sys.stderr)
    if errors or failed:
        _say(f"{len(errors)} design(s) and {len(failed)} block(s) failed"
             + ("; rerun with --resume to retry the failed blocks" if failed else ""))
        status = 1
    if table:
        print(format_ranking(table, spec, args.top))
    if failed:
        return status
    if args.review_best:
        status = max(status, _review_best(spec, table, out, ranking(table, spec, 1),
                                                pdf=not args.no_pdf))
    return status


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sweep", help="evaluate many designs over a configuration grid on Dask",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sweep_file", metavar="SWEEP_FILE", help="sweep file (YAML or JSON)")
    p.add_argument("--out", metavar="DIR", required=True,
                   help="output folder: parts/, manifest.json, results.parquet")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786")
    p.add_argument("--workers", type=int, default=2, metavar="N",
                   help="local worker processes when no --scheduler (default 2; 0: this process)")
    p.add_argument("--resume", action="store_true",
                   help="finish the sweep in DIR, computing only blocks not yet committed")
    p.add_argument("--top", type=int, metavar="K", help="designs in the ranking (default: rank.top)")
    p.add_argument("--review-best", action="store_true",
                   help="write the winner to DIR/best.yaml and render its design-review report "
                        "(when 'tendon report review' exists)")
    p.add_argument("--no-pdf", action="store_true", help="with --review-best: HTML report only")
    p.set_defaults(func=_run)
