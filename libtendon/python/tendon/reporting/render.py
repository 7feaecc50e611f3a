"""Render a report notebook to HTML and PDF, atomically.

Pipeline: ``notebooks/NAME.py`` (jupytext percent format) -> papermill executes
it with parameters (notebook defaults < ``reports/params/NAME.yaml`` <
``--params FILE`` < ``-p key=value``) -> nbconvert HTML without code (template
``reports/templates/tendon.html.j2``, maths by the local Debian MathJax; plotly's
offline bundle once when the report holds interactive 3-D views) -> headless
chromium prints the HTML to PDF (the print stylesheet hides the views).

Everything is written into a temporary folder inside the output folder and
moved into place only when every step succeeded, so a failed or killed run
never replaces a good report. A failed run keeps its executed notebook in
``OUT/failed/NAME.ipynb`` and the error names the failing cell.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

import yaml

from ..errors import TendonError

#: Environment variable naming the repository root (the folder holding
#: notebooks/ and reports/); otherwise it is searched upward from the cwd,
#: then from this package's location (editable installs).
ROOT_ENV = "TENDON_REPO"
MATHJAX = Path("/usr/share/javascript/mathjax/MathJax.js")
MATHJAX_URL = f"file://{MATHJAX}?config=TeX-AMS_CHTML-full,Safe"
CHROMIUM_CANDIDATES = ("chromium", "chromium-browser", "google-chrome")


class ReportError(TendonError):
    """A report could not be rendered; the message says which step failed."""


def _is_root(p: Path) -> bool:
    return (p / "notebooks").is_dir() and (p / "reports" / "params").is_dir()


def find_repo_root(start: Path | None = None) -> Path:
    """The repository root: $TENDON_REPO, else the first folder upward of
    ``start`` (default: cwd) or of this file holding notebooks/ and
    reports/params/."""
    env = os.environ.get(ROOT_ENV)
    if env:
        p = Path(env).expanduser().resolve()
        if not _is_root(p):
            raise ReportError(f"{ROOT_ENV}={env}: no notebooks/ and reports/params/ there")
        return p
    for base in (Path(start or Path.cwd()).resolve(), Path(__file__).resolve()):
        for p in (base, *base.parents):
            if _is_root(p):
                return p
    raise ReportError("cannot find the libtendon repository (a folder with notebooks/ and "
                      f"reports/params/) above {Path.cwd()}; run from inside the clone or set "
                      f"{ROOT_ENV}=/path/to/clone")


def parse_assignment(text: str) -> tuple[str, Any]:
    """``key=value`` with the value read as YAML (numbers, lists, true/false)."""
    if "=" not in text:
        raise ReportError(f"parameter {text!r} must be written key=value")
    key, value = text.split("=", 1)
    key = key.strip()
    if not key.isidentifier():
        raise ReportError(f"parameter name {key!r} is not a valid name")
    try:
        return key, yaml.safe_load(value) if value.strip() else ""
    except yaml.YAMLError:
        return key, value


def load_params(path: Path) -> dict[str, Any]:
    if not path.exists():
        return {}
    data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    if not isinstance(data, dict):
        raise ReportError(f"{path}: expected a mapping of parameter names to values")
    return data


def notebook_parameters(nb_path: Path) -> dict[str, str]:
    """Names and comment-documented defaults of the ``parameters`` cell."""
    import jupytext

    nb = jupytext.read(nb_path)
    for cell in nb.cells:
        if "parameters" in cell.get("metadata", {}).get("tags", []):
            out = {}
            for line in cell.source.splitlines():
                if ":" in line and not line.startswith(("#", " ")):
                    out[line.split(":", 1)[0].strip()] = line.split(":", 1)[1].strip()
            return out
    return {}


def find_chromium() -> str:
    for name in CHROMIUM_CANDIDATES:
        p = shutil.which(name)
        if p:
            return p
    raise ReportError("no chromium found for the PDF (apt-get install chromium; "
                      "make setup does it)")


@dataclass
class Rendered:
    name: str
    files: dict[str, Path]  #: kind ("html", "pdf", "ipynb", ...) -> final path
    seconds: dict[str, float] = field(default_factory=dict)  #: step -> wall time


def _cell_error(exc: Exception, nb_path: Path) -> str:
    """'cell 7 ("fig = ...")' for a papermill execution error."""
    idx = getattr(exc, "cell_index", None)
    where = "a cell"
    if idx is not None:
        first = ""
        try:
            import nbformat

            nb = nbformat.read(nb_path, as_version=4)
            first = next((ln for ln in nb.cells[idx].source.splitlines() if ln.strip()), "")
        except Exception:  # the message must not fail because the notebook is odd
            pass
        where = f"cell {idx}" + (f' ("{first[:60]}")' if first else "")
    ename, evalue = getattr(exc, "ename", type(exc).__name__), getattr(exc, "evalue", str(exc))
    return f"{where} raised {ename}: {evalue}"


def stable_ids(nb: Any) -> Any:
    """Number the cells ``cell-0``, ``cell-1``, ... in place (jupytext and
    papermill give new cells random ids, which nbconvert writes into the
    HTML); returns ``nb``."""
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i}"
    return nb


def provenance_cell(name: str, root: Path, known: dict[str, str], design: str | None,
                    overrides: list[str]) -> str:
    """The source of the last cell of every report: the "How this report was
    made" block, from the parameter values the kernel actually ran with."""
    names = sorted(k for k in known if k != "output_dir")
    return ("from IPython.display import HTML as _HTML\n"
            "from tendon.reporting import provenance as _provenance\n"
            f"_HTML(_provenance.block_html(_provenance.collect({name!r}, "
            f"{{_k: globals()[_k] for _k in {names!r}}}, {str(root)!r}, design={design!r}, "
            f"overrides={sorted(overrides)!r})))")


def html_export(executed: Path, root: Path) -> str:
    import nbformat
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(template_name="lab",
                            extra_template_paths=[str(root / "reports" / "templates")],
                            exclude_input=True, exclude_input_prompt=True,
                            exclude_output_prompt=True)
    exporter.template_file = "tendon.html.j2"
    exporter.mathjax_url = MATHJAX_URL
    body, _ = exporter.from_notebook_node(stable_ids(nbformat.read(executed, as_version=4)))
    from .views import inline_bundle

    return inline_bundle(body)


def print_pdf(html_path: Path, pdf_path: Path, budget_ms: int = 15000) -> None:
    """Headless chromium prints the HTML (maths typeset by MathJax first),
    without its interactive views (:func:`.views.without_views`): the PDF
    has the static figures."""
    from .views import without_views

    page = html_path.read_text(encoding="utf-8")
    printed = without_views(page)
    if printed != page:  # print a copy beside it, so relative links still resolve
        html_path = html_path.with_name(f"{html_path.stem}.print.html")
        html_path.write_text(printed, encoding="utf-8")
    try:
        _chromium_print(html_path, pdf_path, budget_ms)
    finally:
        if html_path.name.endswith(".print.html"):
            html_path.unlink(missing_ok=True)


def _chromium_print(html_path: Path, pdf_path: Path, budget_ms: int) -> None:
    profile = html_path.parent / ".chromium-profile"
    cmd = [find_chromium(), "--headless", "--disable-gpu", "--no-pdf-header-footer",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--no-first-run", "--no-default-browser-check", "--disable-extensions",
           "--run-all-compositor-stages-before-draw", f"--user-data-dir={profile}",
           f"--virtual-time-budget={budget_ms}", f"--print-to-pdf={pdf_path}",
           html_path.resolve().as_uri()]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.insert(2, "--no-sandbox")
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if proc.returncode != 0 or not pdf_path.exists() or pdf_path.stat().st_size == 0:
        tail = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise ReportError(f"chromium could not print {html_path.name} to PDF: {tail}")


def _parameters(name: str, root: Path, src: Path, parameters: dict[str, Any] | None,
                param_file: Path | None) -> tuple[dict[str, Any], dict[str, str]]:
    """(parameters, the notebook's own parameters): notebook defaults <
    reports/params/NAME.yaml < ``param_file`` < ``parameters``. A name the
    notebook does not declare is an error here, before anything runs:
    papermill would inject it and the notebook would silently ignore it."""
    params = load_params(root / "reports" / "params" / f"{name}.yaml")
    if param_file is not None:
        if not param_file.exists():
            raise ReportError(f"{param_file}: no such parameter file")
        params.update(load_params(param_file))
    params.update(parameters or {})
    known = notebook_parameters(src)
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ReportError(f"{name}: unknown parameter {unknown[0]!r} "
                          f"(parameters: {', '.join(sorted(known))})")
    return {k: _checked_number(name, k, v, known[k]) for k, v in params.items()}, known


def _checked_number(name: str, key: str, value: Any, declared: str) -> Any:
    """A parameter declared ``int``, ``float`` or ``bool`` in the parameters
    cell must be one (text such as YAML's ``1e-3`` is read as a number), and
    at least the minimum its comment states ("(>= 2)"), so that a bad value is
    refused before anything runs, not deep in a cell."""
    kind = declared.split("=", 1)[0].strip()
    if kind not in ("int", "float", "bool"):
        return value
    comment = declared.split("#", 1)[1].strip() if "#" in declared else ""
    if isinstance(value, str) and kind != "bool":
        with contextlib.suppress(ValueError):
            value = int(value) if kind == "int" else float(value)
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if (kind == "bool" and not isinstance(value, bool)) or (kind == "float" and not number) or \
            (kind == "int" and not (number and isinstance(value, int))):
        raise ReportError(f"{name}: parameter {key!r} must be {'an' if kind == 'int' else 'a'} {kind} "
                          f"({comment}), got {value!r}")
    low = re.search(r"\(>= *(-?[0-9.]+)\)", comment)
    if low and value < float(low.group(1)):
        raise ReportError(f"{name}: parameter {key!r} = {value!r} must be >= {low.group(1)} ({comment})")
    return value


def _source_notebook(name: str, src: Path, dest: Path, root: Path, known: dict[str, str],
                     provenance: dict[str, Any] | None) -> None:
    """The jupytext notebook as .ipynb, with numbered cell ids and the
    provenance block appended as its last cell."""
    import jupytext
    import nbformat

    nb = jupytext.read(src)
    prov = provenance or {}
    nb.cells.append(nbformat.v4.new_code_cell(provenance_cell(
        name, root, known, prov.get("design"), list(prov.get("overrides", ())))))
    jupytext.write(stable_ids(nb), dest)


#: The rendering kernel's matplotlib backend: non-interactive, since the
#: figures go into the report as SVG. An interactive one would open windows,
#: and ipykernel's default (inline) would add every figure still open at the
#: end of a cell to the output. The plotting modules never choose a backend
#: themselves, so in a notebook a user's ``plt.show()`` keeps working.
KERNEL_BACKEND = "Agg"


@contextlib.contextmanager
def kernel_environment() -> Iterator[None]:
    """The environment the rendering kernel inherits, restored afterwards:
    ``MPLBACKEND`` = :data:`KERNEL_BACKEND`, and ``PYTHONHASHSEED`` 0 unless
    the caller set one, so the kernel iterates sets of strings in one order
    on every run."""
    saved = {k: os.environ.get(k) for k in ("MPLBACKEND", "PYTHONHASHSEED")}
    os.environ["MPLBACKEND"] = KERNEL_BACKEND
    os.environ.setdefault("PYTHONHASHSEED", "0")
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _execute(name: str, source_nb: Path, executed: Path, out_dir: Path, params: dict[str, Any],
             root: Path, progress_bar: bool) -> None:
    """Run the notebook with papermill. A failing cell keeps the executed
    notebook in OUT/failed/ (it shows the traceback) and says which cell."""
    import papermill as pm
    from papermill.exceptions import PapermillExecutionError

    try:
        with kernel_environment():
            pm.execute_notebook(str(source_nb), str(executed), parameters=params,
                                cwd=str(root), kernel_name="python3", language="python",
                                progress_bar=progress_bar, log_output=False,
                                extra_arguments=["--IPKernelApp.log_level=ERROR"])
    except PapermillExecutionError as exc:
        failed = out_dir / "failed"
        failed.mkdir(exist_ok=True)
        kept = failed / executed.name
        if executed.exists():
            os.replace(executed, kept)
        raise ReportError(f"{name} report failed: {_cell_error(exc, kept)}; the executed "
                          f"notebook is in {kept}; the previous report (if any) is "
                          f"unchanged") from None


def _commit(staged: dict[str, Path], out_dir: Path, result: Rendered,
            staging: dict[str, Any] | None) -> None:
    """Move the staged files into ``out_dir`` (each os.replace is atomic) and
    drop what a previous failed run kept. SIGTERM waits until all moves are
    done, so a terminated run never leaves a new HTML beside an old PDF."""
    block = hasattr(signal, "pthread_sigmask")
    if block:
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM})
    try:
        for kind, p in staged.items():
            final = out_dir / p.name
            os.replace(p, final)
            result.files[kind] = final
        if staging is not None:
            staging["committed"] = True
    finally:
        if block:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGTERM})
    stale = out_dir / "failed" / f"{result.name}.ipynb"
    if stale.exists():
        stale.unlink()
        try:
            stale.parent.rmdir()
        except OSError:
            pass


def render(name: str, out_dir: Path, parameters: dict[str, Any] | None = None, *,
           param_file: Path | None = None, root: Path | None = None, pdf: bool = True,
           extra_outputs: tuple[str, ...] = (), progress: Callable[[str], None] | None = None,
           progress_bar: bool = False, output_name: str | None = None,
           staging: dict[str, Any] | None = None,
           provenance: dict[str, Any] | None = None) -> Rendered:
    """Execute ``notebooks/NAME.py`` and write OUT.html, OUT.pdf and the
    executed OUT.ipynb into ``out_dir`` (OUT = ``output_name`` or NAME),
    atomically.

    The notebook gets an extra parameter ``output_dir`` (the temporary folder)
    for side files; those named in ``extra_outputs`` are moved along.
    ``staging``, when given, receives ``tmp`` (the temporary folder) and
    ``committed`` (True once the outputs are in place), so that a signal
    handler can clean up and exit without unwinding through papermill.
    ``provenance`` ({"design": ..., "overrides": [names]}) tells the closing
    "How this report was made" block which design and which parameters the
    regenerating command must name.
    """
    import jupytext  # noqa: F401  (without the reports extra, fail before any output)
    import papermill  # noqa: F401

    say = progress or (lambda s: None)
    root = root or find_repo_root()
    src = root / "notebooks" / f"{name}.py"
    if not src.exists():
        raise ReportError(f"no notebook {src}")
    params, known = _parameters(name, root, src, parameters, param_file)

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    base = output_name or name
    tmp = Path(tempfile.mkdtemp(prefix=f".{base}-", dir=out_dir))
    if staging is not None:
        staging.update(tmp=tmp, committed=False)
    result = Rendered(base, {})
    try:
        source_nb = tmp / f"{base}.source.ipynb"
        executed = tmp / f"{base}.ipynb"
        _source_notebook(name, src, source_nb, root, known, provenance)
        params = dict(params, output_dir=str(tmp)) if "output_dir" in known else params
        say(f"[1/3] executing {src.relative_to(root)}")
        t0 = time.perf_counter()
        _execute(name, source_nb, executed, out_dir, params, root, progress_bar)
        result.seconds["execute"] = time.perf_counter() - t0

        say("[2/3] exporting HTML")
        t0 = time.perf_counter()
        html_path = tmp / f"{base}.html"
        html_path.write_text(html_export(executed, root), encoding="utf-8")
        result.seconds["html"] = time.perf_counter() - t0

        staged = {"html": html_path, "ipynb": executed}
        if pdf:
            say("[3/3] printing PDF (chromium)")
            t0 = time.perf_counter()
            pdf_path = tmp / f"{base}.pdf"
            print_pdf(html_path, pdf_path)
            result.seconds["pdf"] = time.perf_counter() - t0
            staged["pdf"] = pdf_path
        for extra in extra_outputs:
            p = tmp / extra
            if not p.exists():
                raise ReportError(f"{name}: the notebook did not write {extra}")
            staged[extra] = p
        source_nb.unlink()
        _commit(staged, out_dir, result, staging)
        return result
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


__all__ = ["ROOT_ENV", "KERNEL_BACKEND", "ReportError", "kernel_environment", "find_repo_root",
           "parse_assignment", "load_params", "notebook_parameters", "render", "Rendered", "html_export", "print_pdf"]
