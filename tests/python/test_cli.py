"""`tendon analyze` on the shipped designs: text and JSON agree with the API."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from tendon.cli import builtin_designs, main

EXACT_VA = 40 / (3 * np.sqrt(3))


def run(*args):
    return subprocess.run([sys.executable, "-m", "tendon.cli", *args], capture_output=True, text=True)


def test_shipped_designs_listed():
    assert {"paper_example1_k1", "paper_example1_k2", "paper_example2", "finger4",
            "uncontrollable"} <= set(builtin_designs())


def test_analyze_example2_json():
    r = run("analyze", "paper_example2", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["structure"]["controllable"] is True
    assert out["velocity_polytope"]["v_a"] == pytest.approx(EXACT_VA, abs=1e-9)
    assert len(out["velocity_polytope"]["vertices"]) == 12
    assert len(out["velocity_polytope"]["facets"]) == 8
    np.testing.assert_allclose(out["coordination"]["B"], [[-1, -1, -1]], atol=1e-12)
    assert out["isotropy"]["isotropic"] is True


def test_analyze_text(capsys):
    assert main(["analyze", "paper_example2"]) == 0
    text = capsys.readouterr().out
    assert "Dexterous manipulating velocity v_a (eq. 17) = 7.698004 mm/s" in text
    assert "controllable: YES" in text


def test_analyze_uncontrollable_says_why(capsys):
    assert main(["analyze", "uncontrollable"]) == 0
    text = capsys.readouterr().out
    assert "controllable: NO" in text and "no strictly positive tension vector" in text
    assert "every tendon crossing joint q1 (column A[:, 0]: s1, s2, s3) turns it the same way" in text
    v_a_line = text.index("Dexterous manipulating velocity v_a")
    assert "(not controllable, see Structure matrix" in text[v_a_line:]


def test_analyze_names_the_isotropy_rule_it_applies(capsys):
    assert main(["analyze", "paper_example2"]) == 0  # d = n = 3
    assert "isotropic (eq. 10): YES" in capsys.readouterr().out
    assert main(["analyze", "finger4"]) == 0  # d = 3 < n = 4
    text = capsys.readouterr().out
    assert "isotropic (J (A^T A)^-1 J^T = c^2 I, eq. 10 for d < n): no" in text
    assert "(eq. 10)" not in text and "not controllable" not in text


def test_analyze_finger4_json():
    r = run("analyze", "finger4", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["n"] == 4 and len(out["velocity_polytope"]["vertices"][0]) == 3


def test_missing_design_is_one_line_exit_2():
    r = run("analyze", "no_such_design")
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "no such design file" in r.stderr
    assert "Traceback" not in r.stderr


def test_bad_key_is_one_line_exit_2(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("kinematics: {model: planar, lengths: [1, 1]}\n"
                 "configuration: {q: [0, 1]}\n"
                 "structure_matrix: [[1, 0], [-1, 1], [-1, -1]]\nlimits: {s_max: [1, 1, 1]}\n")
    r = run("analyze", str(p))
    assert r.returncode == 2
    assert r.stderr.strip() == f"tendon: error: {p}: key 'configuration.unit': is missing"


def test_closed_pipe_is_not_a_traceback():
    """`tendon analyze X | head -1`: the reader leaves early; no traceback."""
    p = subprocess.Popen([sys.executable, "-m", "tendon.cli", "analyze", "finger4"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # before the child (still importing) writes: its write gets EPIPE
    err = p.stderr.read().decode()
    p.wait()
    assert "Traceback" not in err and p.returncode == 0
