"""How a report was made: the block at the end of every report.

The commit (and whether the checkout had uncommitted changes), the versions
of libtendon and of the Eigen / Ipopt / NLopt it was built with (from the C
library's ``tendon_build_info``), the Python packages that rendered it, every
parameter value, the SHA-256 of each input file and the one command that
regenerates it. Nothing here reads the clock: the only date is the commit's
(or ``SOURCE_DATE_EPOCH``'s), so two renders of one checkout are identical.
"""

from __future__ import annotations

import hashlib
import html
import os
import shlex
import subprocess
from dataclasses import dataclass, field
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable, Sequence

#: Python packages whose versions the block states.
PACKAGES = ("numpy", "matplotlib", "papermill", "nbconvert")
#: Parameters that are plumbing, not inputs (the temporary output folder).
HIDDEN = frozenset({"output_dir"})


def _git(root: Path, *args: str) -> str | None:
    try:
        proc = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True,
                              timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    return proc.stdout.strip() if proc.returncode == 0 else None


@dataclass(frozen=True)
class Commit:
    sha: str | None  #: full hex commit, None outside a git checkout
    dirty: bool  #: uncommitted changes to tracked files
    date: str | None  #: ISO date (UTC) of SOURCE_DATE_EPOCH, else of the commit

    @property
    def label(self) -> str:
        if self.sha is None:
            return "not a git checkout"
        return self.sha + (" (with uncommitted changes)" if self.dirty else "")


def commit(root: Path) -> Commit:
    """HEAD of the checkout at ``root``, its dirty flag and its date.
    Untracked files do not make it dirty (generated output is untracked)."""
    sha = _git(root, "rev-parse", "HEAD")
    status = _git(root, "status", "--porcelain", "--untracked-files=no")
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None and sha is not None:
        epoch = _git(root, "log", "-1", "--format=%ct", "HEAD")
    date = None
    if epoch and epoch.strip().lstrip("-").isdigit():
        date = datetime.fromtimestamp(int(epoch), tz=timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    return Commit(sha, bool(status), date)


def package_versions(names: Iterable[str] = PACKAGES) -> dict[str, str]:
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
    return h.hexdigest()


def _as_file(value: Any, root: Path) -> Path | None:
    """The input file a parameter value names: a path (relative to the
    repository root) or a shipped design's name; None for anything else."""
    from ..design_file import builtin_designs

    if not isinstance(value, str) or not value or "\n" in value:
        return None
    shipped = builtin_designs()
    if value in shipped:
        return Path(shipped[value])
    p = Path(value)
    p = p if p.is_absolute() else root / p
    return p if p.is_file() else None


def shown_path(path: Path, root: Path) -> str:
    """A path as the reader should see it: relative to the repository, or
    ``tendon/designs/NAME`` for a design shipped inside the package."""
    from ..design_file import builtin_designs

    path = Path(path).resolve()
    if path.is_relative_to(root.resolve()) and ".venv" not in path.relative_to(root.resolve()).parts:
        return str(path.relative_to(root.resolve()))
    for p in builtin_designs().values():
        if Path(p).resolve() == path:
            return f"tendon/designs/{path.name} (shipped)"
    return str(path)


def input_files(params: dict[str, Any], root: Path) -> dict[str, str]:
    """{shown path: SHA-256} of every file a parameter names (lists too)."""
    out: dict[str, str] = {}
    for key in sorted(params):
        if key in HIDDEN:
            continue
        values = params[key] if isinstance(params[key], (list, tuple)) else [params[key]]
        for v in values:
            p = _as_file(v, root)
            if p is not None:
                out[shown_path(p, root)] = sha256(p)
    return out


def regenerate_command(report: str, params: dict[str, Any], root: Path,
                       design: str | Sequence[str] | None = None,
                       overrides: Sequence[str] = ()) -> str:
    """``tendon report REPORT [DESIGN] [-p key=value ...]``, run from the
    repository root: the parameters that differ from the defaults the
    command would apply by itself are given as ``-p``."""
    words = ["tendon", "report", report]
    if design is not None:
        words += [_design_word(x, root) for x in ([design] if isinstance(design, str) else design)]
    for key in overrides:
        if key == "history" and report == "nightly" and params.get(key):
            words += ["--history", shown_path(Path(params[key]), root)]  # also appends the run
        elif key in params and key not in HIDDEN and key not in ("design", "designs"):
            words += ["-p", f"{key}={_yaml_word(params[key])}"]
    return " ".join(shlex.quote(w) for w in words)


def _design_word(design: str, root: Path) -> str:
    from ..design_file import builtin_designs

    p = Path(design)
    for name, path in builtin_designs().items():
        if p.exists() and Path(path).resolve() == p.resolve():
            return name
    return shown_path(p, root) if p.exists() else design


def _yaml_word(value: Any) -> str:
    import yaml

    return yaml.safe_dump(value, default_flow_style=True, width=10**6).strip().removesuffix("...").strip()


@dataclass
class Provenance:
    report: str
    commit: Commit
    build: dict[str, str]  #: tendon.build_info(): libtendon, eigen, ipopt, nlopt
    packages: dict[str, str]
    parameters: dict[str, Any]
    inputs: dict[str, str]  #: shown path -> SHA-256
    command: str
    extra: dict[str, str] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return {"report": self.report, "commit": self.commit.sha, "dirty": self.commit.dirty,
                "date": self.commit.date, "build": self.build, "packages": self.packages,
                "parameters": self.parameters, "inputs": self.inputs, "command": self.command}


def collect(report: str, params: dict[str, Any], root: Path | str, *,
            design: str | Sequence[str] | None = None,
            overrides: Sequence[str] = ()) -> Provenance:
    """Everything the block states, for a report run with ``params`` (every
    parameter's value, defaults included) from the checkout at ``root``."""
    import tendon

    root = Path(root)
    shown = {k: [_shown_value(x, root) for x in v] if isinstance(v, list) else _shown_value(v, root)
             for k, v in sorted(params.items()) if k not in HIDDEN}
    return Provenance(report, commit(root), tendon.build_info(), package_versions(), shown,
                      input_files(params, root), regenerate_command(report, params, root, design,
                                                                     overrides))


def _shown_value(value: Any, root: Path) -> Any:
    """An absolute path among the parameter values as ``shown_path`` gives it."""
    if isinstance(value, str) and Path(value).is_absolute() and Path(value).is_file():
        return shown_path(Path(value), root)
    return value


def _code(text: Any) -> str:
    return f"<code>{html.escape(str(text))}</code>"


def block_html(p: Provenance) -> str:
    """The "How this report was made" section as HTML (a definition table)."""
    b = p.build
    rows = [
        ("commit", _code(p.commit.label) + (f" of {p.commit.date}" if p.commit.date else "")),
        ("libtendon", f"{html.escape(b.get('libtendon', '?'))}, built with Eigen "
                      f"{html.escape(b.get('eigen', '?'))}, Ipopt {html.escape(b.get('ipopt', '?'))}, "
                      f"NLopt {html.escape(b.get('nlopt', '?'))}"),
        ("rendered by", ", ".join(f"{k} {html.escape(v)}" for k, v in p.packages.items())),
        ("parameters", "<br>".join(f"{_code(k)} = {_code(_yaml_word(v))}"
                                   for k, v in p.parameters.items()) or "none"),
        ("input files (SHA-256)", "<br>".join(f"{_code(k)}<br><code class='hash'>{v}</code>"
                                              for k, v in p.inputs.items()) or "none"),
        ("regenerate", _code(p.command) + " (from the repository root, at this commit; "
                       "<code>--out DIR</code> writes elsewhere than reports/out)"),
    ]
    body = "".join(f"<tr><th>{k}</th><td>{v}</td></tr>" for k, v in rows)
    return ("<section class='provenance'><h2 id='how-this-report-was-made'>How this report was "
            f"made</h2><table class='provenance'>{body}</table></section>")


__all__ = ["Commit", "commit", "package_versions", "sha256", "input_files", "shown_path",
           "regenerate_command", "Provenance", "collect", "block_html", "PACKAGES"]
