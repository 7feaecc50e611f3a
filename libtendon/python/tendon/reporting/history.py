"""The nightly run as a history, and as a JUnit file for CI.

``tendon report nightly --history FILE`` appends one JSON line per run (commit,
time, verdict, counts, every checked quantity, the render stages' and each
design's seconds, and v_a, v_max, c per design); the nightly report draws their trends once the file holds a
run, and a stage slower than 1.5 x the median of the recent runs is warned
about (``--fail-slow`` makes that exit 1). ``--junit FILE`` writes one
testcase per check (classname = design, name = quantity); a failure states
golden, computed, difference and tolerance.
"""

from __future__ import annotations

import fcntl
import json
import os
import statistics
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Sequence

#: A stage is slow when it takes more than SLOW_FACTOR x the median of the
#: last RECENT runs that timed it.
SLOW_FACTOR = 1.5
RECENT = 10
#: Quantities of each design kept in the history (scalars) for the trends.
TRACKED = ("v_a", "v_max", "c")


def read(path: str | Path) -> list[dict[str, Any]]:
    """The runs recorded in ``path`` (oldest first); no file is no runs, and a
    line that is not a JSON object (a torn write by another tool) is skipped."""
    p = Path(path)
    if not p.exists():
        return []
    runs = []
    for line in p.read_text(encoding="utf-8").splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(rec, dict):
            runs.append(rec)
    return runs


def append(path: str | Path, record: dict[str, Any]) -> None:
    """Add ``record`` as one line, atomically: the file is rewritten beside
    itself and renamed over, under an exclusive lock, so a reader sees the
    old or the new file and two runs never lose each other's line."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    line = json.dumps(record, sort_keys=True, separators=(",", ":")) + "\n"
    with open(p.with_name(f".{p.name}.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        old = p.read_bytes() if p.exists() else b""
        if old and not old.endswith(b"\n"):
            old += b"\n"
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", dir=p.parent)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(old + line.encode())
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, p)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise


def _tracked(result: Any) -> tuple[dict[str, dict[str, float]], dict[str, float]]:
    """(the :data:`TRACKED` scalars of each design of the suite, the seconds
    each design's analysis took)."""
    from .golden import quantities

    values, design_seconds = {}, {}
    for name in result.suite:
        t0 = time.perf_counter()
        q = quantities(name)
        design_seconds[name] = round(time.perf_counter() - t0, 4)
        values[name] = {k: q[k] for k in TRACKED if isinstance(q.get(k), (int, float))}
    return values, design_seconds


def current(result: Any) -> dict[str, Any]:
    """This run as the trend figure draws it before its history line exists:
    its failed checks and tracked values (the render stages' seconds are
    measured only once the report is written, so it has none)."""
    return {"failed": len(result.failed), "values": _tracked(result)[0]}


def record(result: Any, seconds: dict[str, float], commit: str | None,
           now: datetime | None = None) -> dict[str, Any]:
    """The history line of one nightly run: ``result`` is the
    :class:`~tendon.reporting.golden.Nightly` comparison, ``seconds`` the
    render stages' times. Each design is analysed once more here, timed:
    ``design_seconds`` holds those times, ``values`` the tracked scalars and
    ``checks`` every checked quantity with its computed value and difference."""
    values, design_seconds = _tracked(result)
    checks = {f"{c.design} {c.quantity}": {"computed": c.computed, "passed": c.passed,
                                           "difference": float(min(c.difference, 1e300))}
              for c in result.checks}
    when = (now or datetime.now(timezone.utc)).strftime("%Y-%m-%dT%H:%M:%SZ")
    return {"time": when, "commit": commit, "passed": result.passed,
            "checked": len(result.checks), "failed": len(result.failed),
            "failures": [f"{c.design} {c.quantity}" for c in result.failed],
            "seconds": {k: round(float(v), 3) for k, v in seconds.items()},
            "design_seconds": design_seconds, "values": values, "checks": checks}


@dataclass(frozen=True)
class Slow:
    stage: str
    seconds: float
    median: float
    runs: int  #: how many recent runs the median is of

    def message(self) -> str:
        return (f"slow stage {self.stage}: {self.seconds:.1f} s > {SLOW_FACTOR:g} x the median "
                f"{self.median:.1f} s of the last {self.runs} runs")


def slow_stages(runs: Sequence[dict[str, Any]], seconds: dict[str, float],
                factor: float = SLOW_FACTOR, recent: int = RECENT) -> list[Slow]:
    """The stages of this run slower than ``factor`` x the median of the last
    ``recent`` runs (``runs`` = the history before this run)."""
    out = []
    for stage, t in seconds.items():
        past = [r["seconds"][stage] for r in runs[-recent:]
                if isinstance(r.get("seconds", {}).get(stage), (int, float))]
        if past:
            med = statistics.median(past)
            if t > factor * med:
                out.append(Slow(stage, float(t), float(med), len(past)))
    return out


def junit_xml(checks: Sequence[Any], suite_name: str = "tendon nightly") -> str:
    """JUnit XML: one testcase per check (classname = design, name =
    quantity); a failed check's ``<failure>`` states golden, computed,
    difference and tolerance."""
    failed = [c for c in checks if not c.passed]
    root = ET.Element("testsuites", name=suite_name, tests=str(len(checks)),
                      failures=str(len(failed)))
    ts = ET.SubElement(root, "testsuite", name=suite_name, tests=str(len(checks)),
                       failures=str(len(failed)), errors="0", skipped="0")
    for c in checks:
        tc = ET.SubElement(ts, "testcase", classname=c.design, name=c.quantity)
        if not c.passed:
            text = (f"golden {c.golden}, computed {c.computed}, difference {c.difference:.3g}, "
                    f"tolerance {c.tol:g}")
            ET.SubElement(tc, "failure", message=f"{c.design} {c.quantity}: {text}",
                          type="regression").text = text
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_junit(path: str | Path, checks: Sequence[Any]) -> Path:
    """:func:`junit_xml` written atomically to ``path``."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(f".{p.name}.tmp")
    tmp.write_text(junit_xml(checks), encoding="utf-8")
    os.replace(tmp, p)
    return p


def trend_figure(runs: Sequence[dict[str, Any]]) -> Any:
    """Three panels over the runs (the last one may be :func:`current`):
    failed checks, the render stages' seconds, and v_a of each design
    relative to its first recorded value."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    from .figures import COLORS, STYLES

    x = list(range(1, len(runs) + 1))
    # The page's width (7 in), so the 8 pt legends print at 8 pt; the designs'
    # legend goes below the panels, where it has room for long names.
    fig, axes = plt.subplots(1, 3, figsize=(7.0, 3.1), layout="constrained")
    failed = [r.get("failed", 0) for r in runs]
    axes[0].plot(x, failed, "o-", color=COLORS[1], clip_on=False)  # points on 0 stay whole
    axes[0].set_ylim(0, max(1, max(failed)) * 1.1)
    axes[0].yaxis.set_major_locator(MaxNLocator(integer=True))  # a count: 0, 1, 2, ...
    axes[0].set(title="failed checks", xlabel="run", ylabel="checks")
    stages = sorted({s for r in runs for s in r.get("seconds", {})})
    for i, s in enumerate(stages):
        axes[1].plot(x, [r.get("seconds", {}).get(s, float("nan")) for r in runs], marker="o",
                     ls=STYLES[i % 4], color=COLORS[i % len(COLORS)], label=s)
    axes[1].set(title="render stages", xlabel="run", ylabel="seconds")
    if stages:
        top = max(t for r in runs for t in r.get("seconds", {}).values())
        axes[1].set_ylim(0, 1.5 * top)  # the top third holds the legend, above every point
        axes[1].legend(loc="upper center", ncol=len(stages), fontsize=7, handlelength=1.5,
                       columnspacing=0.8, borderaxespad=0.2, frameon=False)
    designs = sorted({d for r in runs for d in r.get("values", {})})
    for i, d in enumerate(designs):
        series = [r.get("values", {}).get(d, {}).get("v_a") for r in runs]
        first = next((v for v in series if v), None)
        rel = [(v / first - 1) if (v is not None and first) else float("nan") for v in series]
        axes[2].plot(x, rel, marker="o", ls=STYLES[i % 4], color=COLORS[i % len(COLORS)], label=d)
    axes[2].set(title="v_a / first run − 1", xlabel="run")
    if designs:
        fig.legend(*axes[2].get_legend_handles_labels(), loc="outside lower center",
                   ncol=min(3, len(designs)), fontsize=8, frameon=False)
    for ax in axes:
        ax.set_xticks(x if len(x) <= 12 else x[:: max(1, len(x) // 10)])
        ax.set_xlim(0.5, len(x) + 0.5)
    return fig


__all__ = ["SLOW_FACTOR", "RECENT", "read", "append", "record", "Slow", "slow_stages", "current",
           "junit_xml", "write_junit", "trend_figure"]
