"""The package's layers point down only: the core (``import tendon``) <-
reporting and sweeps <- the command line (cli.py and the *command* modules).

A library module that reached up into the command line would drag argparse
and every subcommand (Dask, papermill, ...) into programs that only want the
numbers, and the cycles it makes are what forces imports inside functions.
Inside reporting, the drawing every report uses knows no report's content:
only the paper report's modules use the paper's examples. And importing any
module leaves matplotlib's backend alone, so a notebook's ``plt.show()``
still shows.
"""

from __future__ import annotations

import ast
import fnmatch
import os
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "libtendon" / "python" / "tendon"

#: Modules `import tendon` must not load: the layers above the core, the
#: optional MuJoCo importer and the heavy optional dependencies they use.
NOT_ON_IMPORT = ("tendon.sweeps*", "tendon.reporting*", "tendon.cli*", "tendon.*command*",
                 "tendon.mujoco*", "dask*", "distributed*", "matplotlib*", "papermill*", "pandas*",
                 "pyarrow*", "mujoco*")


def _is_command_line(module: str) -> bool:
    """cli.py and the *command* modules are the command line."""
    parts = module.split(".")
    return parts[0] == "tendon" and (parts[1:2] == ["cli"] or any("command" in p for p in parts[1:]))


def _modules() -> list[tuple[str, Path]]:
    """(dotted name, file) of every module under tendon/."""
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = ["tendon", *path.relative_to(PACKAGE).with_suffix("").parts]
        if parts[-1] == "__init__":
            parts.pop()
        out.append((".".join(parts), path))
    return out


def _library_modules() -> list[tuple[str, Path]]:
    return [(name, path) for name, path in _modules() if not _is_command_line(name)]


def _command_modules() -> list[tuple[str, Path]]:
    """The modules that add subcommands (cli.py imports them)."""
    return [(name, path) for name, path in _modules() if _is_command_line(name) and name != "tendon.cli"]


def _imported(module: str, path: Path) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import in the file, at any depth
    (imports inside functions too). ``from X import y`` counts as X and X.y,
    since y may be a submodule; ``importlib.import_module("...")`` counts too."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(base + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            found.append((node.lineno, base))
            found += [(node.lineno, f"{base}.{a.name}") for a in node.names]
        elif (isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module"
              and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)):
            found.append((node.lineno, node.args[0].value))
    return found


#: The paper report's own modules (the paper's examples, its figures and results).
PAPER = "tendon.reporting.paper_*"
#: Other modules that use the paper's content, and why.
PAPER_USERS = {"tendon.reporting.golden": "the nightly suite's golden values include the paper's examples"}
#: The drawing every report uses: of the reporting modules it imports only these.
DRAWING = ("tendon.reporting.figures", "tendon.reporting.drawing", "tendon.reporting.views")


def _is_module(name: str, modules: set[str]) -> str | None:
    """The module of ``modules`` that ``name`` (a module, or a name inside one) is."""
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or None


def _paper_imports(module: str, path: Path) -> list[str]:
    return [f"{path.name}:{line}: {name}" for line, name in _imported(module, path)
            if fnmatch.fnmatchcase(name, PAPER)]


def _report_imports_of_drawing(module: str, path: Path) -> list[str]:
    """Reporting modules other than the general drawing that ``module`` imports."""
    reporting = {name for name, _ in _modules() if name.startswith("tendon.reporting.")}
    out = []
    for line, name in _imported(module, path):
        target = _is_module(name, reporting)
        if target is not None and target not in DRAWING:
            out.append(f"{path.name}:{line}: {name}")
    return out


def test_import_tendon_loads_only_the_core():
    code = "import sys, tendon; print('\\n'.join(sorted(sys.modules)))"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = proc.stdout.split()
    assert "tendon" in loaded
    upward = [m for m in loaded if any(fnmatch.fnmatchcase(m, p) for p in NOT_ON_IMPORT)]
    assert upward == [], f"import tendon loads {upward}"


def test_sweep_is_still_reachable_from_the_package():
    code = ("import sys, tendon; assert 'sweep' in tendon.__all__; "
            "assert 'tendon.sweeps' not in sys.modules; "
            "from tendon import sweep; import tendon.sweeps.api as api; "
            "assert sweep is api.sweep is tendon.sweep; assert 'sweep' in dir(tendon)")
    subprocess.run([sys.executable, "-c", code], check=True)
    import tendon

    with pytest.raises(AttributeError, match="no_such_name"):
        tendon.no_such_name  # noqa: B018


def test_the_walk_sees_the_whole_package():
    names = {name for name, _ in _library_modules()}
    assert {"tendon", "tendon.design_file", "tendon.sweeps.spec", "tendon.reporting.render"} <= names
    assert not names & {"tendon.cli", "tendon.optimize_command", "tendon.sweeps.command",
                        "tendon.reporting.command"}


@pytest.mark.parametrize("module,path", _library_modules(), ids=[m for m, _ in _library_modules()])
def test_library_modules_do_not_import_the_command_line(module, path):
    upward = [f"{path.name}:{line}: {name}" for line, name in _imported(module, path)
              if _is_command_line(name)]
    assert upward == [], f"{module} imports the command line: {upward}"


@pytest.mark.parametrize("module,path", _command_modules(), ids=[m for m, _ in _command_modules()])
def test_command_modules_do_not_go_back_through_the_cli(module, path):
    """cli.py imports the command modules; one that imported cli (to call
    main, or to build the parser) would close a cycle. A command that needs
    another one's work calls that module's function."""
    back = [f"{path.name}:{line}: {name}" for line, name in _imported(module, path)
            if name == "tendon.cli" or name.startswith("tendon.cli.")]
    assert back == [], f"{module} imports the cli: {back}"


def test_review_best_calls_the_review_renderer(tmp_path, monkeypatch, capsys):
    import yaml

    from tendon.cli import main
    from tendon.sweeps import command

    calls = []
    monkeypatch.setattr(command, "render_report",
                        lambda *a, **k: calls.append((a, k)) or 0)
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(yaml.safe_dump({
        "base": "paper_example1_k1",
        "parameters": [{"target": "radius[0][0]", "values": [1.8, 2.0]}],
        "grid": {"unit": "deg", "lower": [-30, 10], "upper": [90, 170], "steps": [3, 3]}}))
    out = tmp_path / "out"
    assert main(["sweep", str(sweep), "--workers", "0", "--out", str(out), "--review-best",
                 "--no-pdf"]) == 0
    assert calls == [(("review", out / "review"), {"design": str(out / "best.yaml"), "pdf": False})]
    assert f"best design: {out / 'best.yaml'}" in capsys.readouterr().out


_GENERAL = [(m, p) for m, p in _library_modules()
            if not fnmatch.fnmatchcase(m, PAPER) and m not in PAPER_USERS]


@pytest.mark.parametrize("module,path", _GENERAL, ids=[m for m, _ in _GENERAL])
def test_only_the_paper_report_uses_the_paper_content(module, path):
    used = _paper_imports(module, path)
    assert used == [], f"{module} imports the paper report's content: {used}"


@pytest.mark.parametrize("module", DRAWING)
def test_general_drawing_imports_no_report(module):
    path = dict(_modules())[module]
    assert _report_imports_of_drawing(module, path) == []


def test_the_layer_checks_catch_drawing_that_imports_the_paper(tmp_path):
    """The two checks above, given a figures.py that imports the paper's
    examples (at the top or inside a function), fail it."""
    fake = tmp_path / "figures.py"
    fake.write_text("import numpy\nfrom .tables import num\n\n"
                    "def f():\n    from .paper_examples import unit_circle_tendon_speeds\n")
    assert _paper_imports("tendon.reporting.figures", fake) == [
        "figures.py:5: tendon.reporting.paper_examples",
        "figures.py:5: tendon.reporting.paper_examples.unit_circle_tendon_speeds"]
    assert _report_imports_of_drawing("tendon.reporting.figures", fake) == [
        "figures.py:2: tendon.reporting.tables", "figures.py:2: tendon.reporting.tables.num",
        "figures.py:5: tendon.reporting.paper_examples",
        "figures.py:5: tendon.reporting.paper_examples.unit_circle_tendon_speeds"]


_EVERY_MODULE = [m for m, _ in _modules()]


@pytest.mark.parametrize("backend", ["template", "module://matplotlib_inline.backend_inline"])
def test_importing_the_package_keeps_the_matplotlib_backend(backend):
    """A backend chosen before (by the caller, or by ipykernel through
    MPLBACKEND, which is how a notebook gets its inline one) is still the
    backend after every module of the package, and pyplot, are imported."""
    code = ("import importlib, matplotlib\n"
            "import matplotlib.pyplot\n"
            f"for m in {_EVERY_MODULE!r}:\n"
            "    importlib.import_module(m)\n"
            "print(matplotlib.get_backend())\n")
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["MPLBACKEND"] = backend
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[-1] == backend


def test_importing_the_reporting_modules_chooses_no_backend():
    """With no backend chosen yet, importing the reporting modules leaves the
    choice open (matplotlib resolves it on first drawing, as without them)."""
    reporting = [m for m in _EVERY_MODULE if m.startswith("tendon.reporting")]
    code = ("import importlib, matplotlib\n"
            f"for m in {reporting!r}:\n"
            "    importlib.import_module(m)\n"
            "print(matplotlib.rcParams._get_backend_or_none())\n")
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[-1] == "None"
