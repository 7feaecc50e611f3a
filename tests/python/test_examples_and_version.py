"""The Python example prints what its C twin prints (checked by ctest), and the
version has one source: the library's, which the package metadata repeats."""

from __future__ import annotations

import ast
import subprocess
import sys
from importlib.metadata import version

from conftest import REPO

import tendon
from tendon import _ffi


def test_python_example_output():
    out = subprocess.run([sys.executable, str(REPO / "libtendon/examples/01_velocity_polytope.py")],
                         capture_output=True, text=True, check=True).stdout
    assert out.strip() == "12 vertices, 8 facets, v_a = 7.698004, v_max = 16.329932"


def test_version_single_source():
    assert tendon.__version__ == version("tendon")
    cmake = (REPO / "CMakeLists.txt").read_text()
    assert f"project(libtendon VERSION {tendon.__version__} " in cmake


def test_the_version_is_read_in_one_place():
    """_ffi reads the loaded library's tendon_version() once; tendon.__version__
    and every module that records the version (sweep fingerprints, golden
    files, --version) take it from there, none from the package root, which
    sits above the sweeps it loads on first use."""
    package = REPO / "libtendon" / "python" / "tendon"
    sources = {p.relative_to(package).as_posix(): p.read_text() for p in package.rglob("*.py")}
    assert [name for name, text in sources.items() if "tendon_version()" in text] == ["_ffi.py"]
    imports_version = [name for name, text in sources.items() for node in ast.walk(ast.parse(text))
                       if isinstance(node, ast.ImportFrom)
                       and any(a.name == "__version__" for a in node.names)]
    assert imports_version == []
    assert tendon.__version__ == _ffi.VERSION == _ffi.lib.tendon_version().decode()


def test_citation_names_this_version_and_the_paper():
    import yaml

    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    assert cff["version"] == tendon.__version__
    assert cff["preferred-citation"]["title"].startswith("Dexterity analysis on manipulating velocities")
