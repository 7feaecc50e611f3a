"""``tendon report``: render the paper, design-review and nightly reports.

    tendon report paper [--out DIR] [-p KEY=VALUE ...] [--params FILE] [--no-pdf]
    tendon report review DESIGN [--out DIR] [-p ...]
    tendon report nightly [--out DIR] [-p ...] [--update-golden] [--history FILE [--fail-slow]]
                          [--junit FILE]
    tendon report compare DESIGN DESIGN [...] [--out DIR] [-p ...]
    tendon report params {paper,review,nightly,compare}

Exit status: 0 done (nightly: no regression), 1 nightly regression, 2 error
(bad design file, failing notebook cell, missing tool), 143 terminated.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from ..design_file import load_design, resolve_design
from ..errors import TendonError

REPORTS = ("paper", "review", "nightly", "compare")


def _children() -> list[int]:
    """PIDs of this process's direct children (the Jupyter kernel, chromium)."""
    me, out = os.getpid(), []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                stat = Path(f"/proc/{d}/stat").read_text()
            except OSError:
                continue
            # The command name (field 2) may contain spaces; the parent PID is
            # the second field after its closing parenthesis.
            if int(stat[stat.rindex(")") + 2:].split()[1]) == me:
                out.append(int(d))
    return out


def _terminate_now(staging: dict[str, Any], out: Path) -> None:
    """SIGTERM: stop the kernel and chromium, remove the staging folder, exit
    143. Raising into papermill instead could hang for a minute in its kernel
    shutdown (nbclient waits for a kernel that was still starting), so nothing
    is unwound: the outputs are staged in a temporary folder and the move
    into place blocks SIGTERM, so there is nothing else to undo."""
    for pid in _children():
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    tmp = staging.get("tmp")
    if tmp is not None and not staging.get("committed"):
        shutil.rmtree(tmp, ignore_errors=True)
        _say(f"terminated; nothing in {out} was replaced")
    elif staging.get("committed"):
        _say(f"terminated after the report was written to {out}")
    else:
        _say(f"terminated before anything was written to {out}")
    os._exit(143)


def _say(text: str) -> None:
    print(f"tendon report: {text}", file=sys.stderr, flush=True)


def _size(p: Path) -> str:
    n = p.stat().st_size
    return f"{n / 1e6:.1f} MB" if n >= 1e6 else f"{n / 1e3:.0f} kB"


def _nightly_params(root: Path, params: dict[str, Any], param_file: str | Path | None,
                    update_golden: bool) -> dict[str, Any]:
    """The golden file, suite and design-tools switch the notebook will run
    with (notebook defaults < reports/params/nightly.yaml < --params FILE < -p),
    stated explicitly so that the notebook and the verdict compare the same
    things. With --update-golden the golden values are rewritten first."""
    from . import golden as G
    from .render import load_params

    merged = load_params(root / "reports" / "params" / "nightly.yaml")
    if param_file:
        merged.update(load_params(Path(param_file)))
    merged.update(params)
    gpath = Path(merged.get("golden", root / "reports" / "golden" / "nightly.json"))
    if not gpath.is_absolute():
        gpath = root / gpath
    suite = list(merged.get("suite") or G.SUITE)
    if update_golden:
        G.write_golden(gpath, suite)
        _say(f"golden values of {len(suite)} designs and the design tools rewritten in {gpath}; review them "
             "with git diff before committing")
    return {"golden": str(gpath), "suite": suite, "design_tools": bool(merged.get("design_tools", True))}


def _nightly_summary(params: dict[str, Any], out: Path) -> tuple[Any, Path]:
    """The nightly comparison itself (the one the notebook laid out), its
    summary written to OUT/nightly.json."""
    from . import golden as G

    result = G.nightly(params["golden"], params["suite"], params["design_tools"])
    path = out / "nightly.json"
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(result.summary(), indent=1))
    os.replace(tmp, path)
    return result, path


def _nightly_record(result: Any, seconds: dict[str, float], root: Path, history: str | None,
                    junit: str | None, fail_slow: bool) -> tuple[dict[str, Path], bool]:
    """JUnit file and history line of a nightly run; warns about slow stages.
    Returns the files written and whether a slow stage fails the run."""
    from . import history as H
    from .provenance import commit

    files: dict[str, Path] = {}
    if junit:
        files["junit"] = H.write_junit(junit, result.checks)
    slow: list[Any] = []
    if history:
        runs = H.read(history)
        slow = H.slow_stages(runs, seconds)
        H.append(history, H.record(result, seconds, commit(root).sha))
        files["history"] = Path(history)
        for s in slow:
            print(f"WARNING {s.message()}")
    return files, bool(slow) and fail_slow


def _nightly_exit(summary: dict[str, Any], slow_fails: bool = False) -> int:
    if not summary["passed"]:
        for r in summary["failed"]:
            print(f"REGRESSION {r['design']} {r['quantity']}: golden {r['golden']}, computed "
                  f"{r['computed']}, difference {r['difference']:.3g} > tol {r['tol']:g}")
        print(f"nightly: {len(summary['failed'])} of {summary['checked']} checks regressed")
        return 1
    print(f"nightly: all {summary['checked']} checks passed")
    if slow_fails:
        print("nightly: a render stage was slow and --fail-slow is set")
        return 1
    return 0


def _run(args: argparse.Namespace) -> int:
    return render_report(args.report, args.out,
                         design=getattr(args, "design", None) or getattr(args, "designs", None),
                         assignments=args.param or (), param_file=args.params,
                         pdf=not args.no_pdf, update_golden=args.update_golden,
                         history=getattr(args, "history", None), junit=getattr(args, "junit", None),
                         fail_slow=getattr(args, "fail_slow", False))


def render_report(report: str, out: str | Path | None = None, *,
                  design: str | Sequence[str] | None = None,
                  assignments: Sequence[str] = (), param_file: str | Path | None = None,
                  pdf: bool = True, update_golden: bool = False, history: str | None = None,
                  junit: str | None = None, fail_slow: bool = False) -> int:
    """Render one report (``report`` in REPORTS; ``design`` for the review,
    a list of designs for the comparison),
    print where its files went and return the exit status. This is all of
    ``tendon report REPORT``, callable by other commands (``tendon sweep
    --review-best``) without going through the argument parser."""
    from . import render as R

    root = R.find_repo_root()
    out = Path(out) if out else root / "reports" / "out"
    params = dict(R.parse_assignment(p) for p in assignments)
    overrides = set(params) | set(R.load_params(Path(param_file)) if param_file else ())
    output_name = report
    if report == "review":
        path = resolve_design(design).resolve()
        load_design(path)  # a broken design fails here, in one line, before any output
        params["design"] = str(path)
        output_name = f"review-{path.stem}"
    if report == "compare":
        paths = [resolve_design(x).resolve() for x in design or ()]
        if len(paths) < 2:
            raise TendonError("tendon report compare needs at least two designs")
        for p in paths:
            load_design(p)  # a broken design fails here, in one line, before any output
        params["designs"] = [str(p) for p in paths]
    if report == "nightly":
        params.update(_nightly_params(root, params, param_file, update_golden))
        if history:
            history = str(Path(history).resolve())
            params["history"] = history
            overrides.add("history")
    staging: dict[str, Any] = {}
    old = signal.signal(signal.SIGTERM, lambda signum, frame: _terminate_now(staging, out))
    try:
        t0 = time.perf_counter()
        res = R.render(report, out, params, param_file=Path(param_file) if param_file else None,
                       root=root, pdf=pdf, progress=_say,
                       output_name=output_name, progress_bar=sys.stderr.isatty(), staging=staging,
                       provenance={"design": design, "overrides": sorted(overrides)})
        wall = time.perf_counter() - t0
    finally:
        signal.signal(signal.SIGTERM, old)
    files, summary, slow_fails = dict(res.files), None, False
    if report == "nightly":
        result, files["nightly.json"] = _nightly_summary(params, out)
        summary = result.summary()
        more, slow_fails = _nightly_record(result, res.seconds, root, history, junit, fail_slow)
        files.update(more)
    for kind, p in files.items():
        print(f"{kind:12s} {p}  ({_size(p)})")
    steps = ", ".join(f"{k} {v:.1f} s" for k, v in res.seconds.items())
    print(f"render time {wall:.1f} s ({steps})")
    return 0 if summary is None else _nightly_exit(summary, slow_fails)


def _show_params(args: argparse.Namespace) -> int:
    from .render import find_repo_root, load_params, notebook_parameters

    root = find_repo_root()
    src = root / "notebooks" / f"{args.which}.py"
    yaml_params = load_params(root / "reports" / "params" / f"{args.which}.yaml")
    for key, decl in notebook_parameters(src).items():
        override = f"   [reports/params/{args.which}.yaml: {yaml_params[key]!r}]" if key in yaml_params else ""
        print(f"{key}: {decl}{override}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="render the paper / design-review / nightly report to HTML and PDF",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    rs = p.add_subparsers(dest="report", required=True)

    def common(q: argparse.ArgumentParser) -> None:
        q.add_argument("--out", metavar="DIR", help="output folder (default: REPO/reports/out)")
        q.add_argument("-p", "--param", action="append", metavar="KEY=VALUE",
                       help="set a notebook parameter (value read as YAML); repeatable")
        q.add_argument("--params", metavar="FILE",
                       help="YAML file of parameters (applied after reports/params/NAME.yaml)")
        q.add_argument("--no-pdf", action="store_true", help="HTML only")
        q.set_defaults(func=_run)

    common(rs.add_parser("paper", help="regenerate the paper's figures, tables and vertices"))
    q = rs.add_parser("review", help="design-review report of one design file")
    q.add_argument("design", help="design file (YAML/JSON) or shipped design name")
    common(q)
    q = rs.add_parser("nightly", help="regression suite against reports/golden/nightly.json")
    q.add_argument("--update-golden", action="store_true",
                   help="first rewrite the golden values from the current library (on purpose)")
    q.add_argument("--history", metavar="FILE",
                   help="append this run as one JSON line to FILE; the report draws the trends "
                        "and a stage slower than 1.5x the recent median is warned about")
    q.add_argument("--fail-slow", action="store_true",
                   help="with --history: a slow stage makes the run exit 1")
    q.add_argument("--junit", metavar="FILE",
                   help="write a JUnit XML file: one testcase per check (classname design, "
                        "name quantity)")
    common(q)
    q = rs.add_parser("compare", help="several designs side by side")
    q.add_argument("designs", nargs="+", metavar="DESIGN",
                   help="design files (YAML/JSON) or shipped design names, two or more")
    common(q)
    q = rs.add_parser("params", help="list a report's parameters and defaults")
    q.add_argument("which", choices=REPORTS)
    q.set_defaults(func=_show_params, report="params")
    p.set_defaults(update_golden=False)


__all__ = ["register", "render_report", "REPORTS", "TendonError"]
