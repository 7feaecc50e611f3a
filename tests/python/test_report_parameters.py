"""Report parameters against their declared types: a value that does not fit
is refused before the notebook runs, naming the parameter, its meaning and the
rule, and nothing is written."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tendon.reporting import render as R


def report(tmp_path, *args):
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "tendon.cli", "report", *args, "--out", str(out),
                           "--no-pdf"], capture_output=True, text=True, timeout=120)
    return proc, out


@pytest.mark.parametrize("value, words", [
    ("-3", ["parameter 'map_points' = -3 must be >= 2", "grid points per joint axis"]),
    ("1", ["parameter 'map_points' = 1 must be >= 2"]),
    ("2.5", ["parameter 'map_points' must be an int", "got 2.5"]),
    ("many", ["parameter 'map_points' must be an int", "got 'many'"]),
])
def test_a_bad_map_points_is_refused_before_anything_runs(tmp_path, value, words):
    proc, out = report(tmp_path, "review", "finger4", "-p", f"map_points={value}")
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and all(w in proc.stderr for w in words), proc.stderr
    assert not out.exists() or not any(out.iterdir())


def test_numbers_given_as_text_are_read_as_the_declared_type(tmp_path):
    root = R.find_repo_root()
    src = root / "notebooks" / "paper.py"
    # PyYAML reads 1e-3 (no dot) as text; the parameter is declared float.
    params, _ = R._parameters("paper", root, src, {"tolerance": "1e-3", "circle_points": "361"}, None)
    assert params["tolerance"] == 1e-3 and isinstance(params["tolerance"], float)
    assert params["circle_points"] == 361 and isinstance(params["circle_points"], int)
    with pytest.raises(R.ReportError, match=r"'design_tools' must be a bool"):
        R._parameters("nightly", root, root / "notebooks" / "nightly.py", {"design_tools": "yes please"}, None)
    with pytest.raises(R.ReportError, match=r"'circle_points' = 2 must be >= 3"):
        R._parameters("paper", root, src, {"circle_points": 2}, None)
