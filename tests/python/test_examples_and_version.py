"""The Python example prints what its C twin prints (checked by ctest), and the
version has one source: the library's, which the package metadata repeats."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import version

from conftest import REPO

import tendon


def test_python_example_output():
    out = subprocess.run([sys.executable, str(REPO / "libtendon/examples/01_velocity_polytope.py")],
                         capture_output=True, text=True, check=True).stdout
    assert out.strip() == "12 vertices, 8 facets, v_a = 7.698004, v_max = 16.329932"


def test_version_single_source():
    assert tendon.__version__ == version("tendon")
    cmake = (REPO / "CMakeLists.txt").read_text()
    assert f"project(libtendon VERSION {tendon.__version__} " in cmake


def test_citation_names_this_version_and_the_paper():
    import yaml

    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    assert cff["version"] == tendon.__version__
    assert cff["preferred-citation"]["title"].startswith("Dexterity analysis on manipulating velocities")
