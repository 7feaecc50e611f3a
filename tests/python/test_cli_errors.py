"""Bad design files and command lines: one clear line naming the file, the key
and the problem on stderr, exit status 2, nothing on stdout, no traceback and
no file left behind. Each case here is a row of tests/BAD_INPUTS.md."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tendon import cli

GOOD = {
    "name": "probe",
    "units": {"length": "mm", "time": "s"},
    "kinematics": {"model": "planar", "lengths": [10, "10/sqrt(2)"]},
    "configuration": {"unit": "deg", "q": [30, 135]},
    "structure_matrix": [["4/sqrt(3)", 0], ["-2/sqrt(3)", 2], ["-2/sqrt(3)", -2]],
    "limits": {"s_max": [1, 1, 1]},
}


def variant(path: tuple, value) -> dict:
    """GOOD with the entry at `path` replaced (value DELETE removes it)."""
    d = json.loads(json.dumps(GOOD))
    node = d
    for k in path[:-1]:
        node = node[k]
    if value is DELETE:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


DELETE = object()

# id: (file name, content: str | bytes | dict, substrings the message must hold)
CASES = {
    # --- not a readable design file
    "yaml_syntax": ("d.yaml", "kinematics: [planar\nlimits: {", ["not valid YAML at line"]),
    "json_syntax": ("d.json", '{"kinematics": {"model": "planar",}', ["not valid JSON at line 1"]),
    "empty_file": ("d.yaml", "", ["the design file is empty"]),
    "binary_file": ("d.yaml", b"\xff\xfe\x00\x01", ["not a text file (invalid UTF-8 at byte 0)"]),
    "top_level_list": ("d.yaml", "- 1\n- 2\n", ["expected a mapping, got [1, 2]"]),
    "yaml_duplicate_key": ("d.yaml", "limits: {s_max: [1]}\nlimits: {s_max: [2]}\n",
                           ["not valid YAML at line 2", "duplicate key 'limits'"]),
    "json_duplicate_key": ("d.json", '{"limits": 1, "limits": 2}', ["not valid JSON: duplicate key 'limits'"]),
    "json_nan": ("d.json", json.dumps(variant(("limits", "s_max"), [1, float("nan"), 1])),
                 ["key 'limits.s_max[1]'", "nan is not a finite number"]),
    # --- missing and unknown keys
    "missing_key": ("d.yaml", variant(("limits",), DELETE), ["key 'limits': is missing"]),
    "missing_nested_key": ("d.yaml", variant(("limits", "s_max"), DELETE), ["key 'limits.s_max': is missing"]),
    "unknown_key": ("d.yaml", {**GOOD, "limit": {"s_max": [1, 1, 1]}}, ["key 'limit': unknown key (did you mean 'limits'? allowed:"]),
    "unknown_nested_key": ("d.yaml", variant(("kinematics", "length"), [1, 2]),
                           ["key 'kinematics.length': unknown key"]),
    "missing_lengths": ("d.yaml", variant(("kinematics", "lengths"), DELETE),
                        ["key 'kinematics.lengths': is missing (model planar needs link lengths)"]),
    "unknown_model": ("d.yaml", variant(("kinematics", "model"), "scara"),
                      ["key 'kinematics.model': must be 'planar', 'finger3', 'dh' or 'mujoco', got 'scara'"]),
    # --- units
    "missing_angle_unit": ("d.yaml", variant(("configuration", "unit"), DELETE),
                           ["key 'configuration.unit': is missing"]),
    "bad_angle_unit": ("d.yaml", variant(("configuration", "unit"), "degrees"),
                       ["key 'configuration.unit': angle unit must be 'deg' or 'rad', got 'degrees'"]),
    "angle_unit_list": ("d.yaml", variant(("configuration", "unit"), ["deg"]),
                        ["key 'configuration.unit': angle unit must be 'deg' or 'rad', got ['deg']"]),
    "length_unit_not_text": ("d.yaml", variant(("units", "length"), ["mm"]),
                             ["key 'units.length': expected non-empty text"]),
    "dh_without_angle_unit": ("d.yaml", variant(("kinematics",), {"model": "dh", "table": [[1, 0, 0, 0], [1, 0, 0, 0]]}),
                              ["key 'kinematics.angle_unit': is missing"]),
    # --- wrong shapes
    "matrix_row_too_long": ("d.yaml", variant(("structure_matrix", 1), [1, 2, 3]),
                            ["key 'structure_matrix[1]': row has 3 entries but 2 are expected"]),
    "matrix_not_list": ("d.yaml", variant(("structure_matrix",), 5),
                        ["key 'structure_matrix': expected a non-empty list of rows, got 5"]),
    "q_wrong_length": ("d.yaml", variant(("configuration", "q"), [30]),
                       ["key 'configuration.q': expected 2 numbers, got 1"]),
    "limits_wrong_length": ("d.yaml", variant(("limits", "s_max"), [1, 1]),
                            ["key 'limits.s_max': expected 3 numbers, got 2"]),
    "empty_matrix": ("d.yaml", variant(("structure_matrix",), []),
                     ["key 'structure_matrix': expected a non-empty list of rows"]),
    "independent_wrong_count": ("d.yaml", {**GOOD, "independent": [0]},
                                ["key 'independent': expected 2 tendon indices (one per joint), got 1"]),
    "independent_out_of_range": ("d.yaml", {**GOOD, "independent": [0, 99999999999]},
                                 ["key 'independent[1]': 99999999999 is not a tendon index in 0..2"]),
    "independent_repeated": ("d.yaml", {**GOOD, "independent": [1, 1]},
                             ["key 'independent[1]': 1 repeats a tendon already chosen"]),
    # --- strings where numbers belong, and non-finite numbers
    "string_for_number": ("d.yaml", variant(("limits", "s_max"), [1, "fast", 1]),
                          ["key 'limits.s_max[1]'", "uses something other than numbers"]),
    "bool_for_number": ("d.yaml", variant(("configuration", "q"), [30, True]),
                        ["key 'configuration.q[1]': expected a number, got True"]),
    "syntax_error_expression": ("d.yaml", variant(("kinematics", "lengths"), [10, "10/"]),
                                ["key 'kinematics.lengths[1]': '10/' is not a number or arithmetic expression"]),
    "function_call_expression": ("d.yaml", variant(("kinematics", "lengths"), [10, "__import__('os')"]),
                                 ["key 'kinematics.lengths[1]'", "uses something other than numbers"]),
    "division_by_zero": ("d.yaml", variant(("kinematics", "lengths"), [10, "1/0"]),
                         ["key 'kinematics.lengths[1]': '1/0' cannot be evaluated"]),
    "overflowing_expression": ("d.yaml", variant(("kinematics", "lengths"), [10, "10.0**10**10"]),
                               ["key 'kinematics.lengths[1]'", "cannot be evaluated"]),
    "complex_expression": ("d.yaml", variant(("kinematics", "lengths"), [10, "(-1)**0.5"]),
                           ["key 'kinematics.lengths[1]': '(-1)**0.5' is not a real number"]),
    "huge_expression": ("d.yaml", variant(("configuration", "q"), [30, "-" * 100000 + "1"]),
                        ["key 'configuration.q[1]': expression of 100001 characters is longer than 200"]),
    "yaml_inf": ("d.yaml", "\n".join(["kinematics: {model: planar, lengths: [10, .inf]}",
                                      "configuration: {unit: deg, q: [30, 135]}",
                                      "structure_matrix: [[1, 0], [-1, 1], [-1, -1]]",
                                      "limits: {s_max: [1, 1, 1]}"]),
                 ["key 'kinematics.lengths[1]': inf is not a finite number"]),
    "expression_to_inf": ("d.yaml", variant(("limits", "s_max"), [1, "1e308*10", 1]),
                          ["key 'limits.s_max[1]': '1e308*10' is not a finite number"]),
    "integer_beyond_double": ("d.json", json.dumps(variant(("limits", "s_max"), [1, 10 ** 400, 1])),
                              ["key 'limits.s_max[1]'", "too large for a floating-point number"]),
    # --- values the library would reject, caught with the file and key
    "negative_speed_limit": ("d.yaml", variant(("limits", "s_max"), [1, -1, 1]),
                             ["key 'limits.s_max[1]': -1 must be > 0"]),
    "limits_not_containing_zero": ("d.yaml", variant(("limits",), {"s_max": [1, 1, 1], "s_min": [0.5, -1, -1]}),
                                   ["key 'limits.s_min[0]': interval [0.5, 1] must contain 0"]),
    "joint_limits_inverted": ("d.yaml", {**GOOD, "joint_limits": {"unit": "deg", "lower": [90, 0], "upper": [0, 90]}},
                              ["key 'joint_limits.lower[0]': must be below joint_limits.upper[0]"]),
    "name_not_text": ("d.yaml", {**GOOD, "name": [1]}, ["key 'name': expected text, got [1]"]),
}


def _write(tmp_path: Path, name: str, content) -> Path:
    p = tmp_path / name
    if isinstance(content, bytes):
        p.write_bytes(content)
    elif isinstance(content, dict):
        p.write_text(json.dumps(content) if name.endswith(".json") else _yaml(content))
    else:
        p.write_text(content)
    return p


def _yaml(d: dict) -> str:
    import yaml

    return yaml.safe_dump(d, sort_keys=False)


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_design_gives_one_line_and_status_2(case, tmp_path, capsys, monkeypatch):
    name, content, expected = CASES[case]
    path = _write(tmp_path, name, content)
    monkeypatch.chdir(tmp_path)
    before = sorted(tmp_path.iterdir())
    for extra in ([], ["--json"]):
        rc = cli.main(["analyze", str(path), *extra])
        out, err = capsys.readouterr()
        assert rc == 2, err
        assert out == "", "no partial output on stdout"
        lines = err.splitlines()
        assert len(lines) == 1, err
        assert lines[0].startswith(f"tendon: error: {path}: "), lines[0]
        assert len(lines[0]) < 300, "one short line"
        for s in expected:
            assert s in lines[0], lines[0]
    assert sorted(tmp_path.iterdir()) == before, "no file left behind"


def test_missing_file_and_directory(tmp_path, capsys):
    assert cli.main(["analyze", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml: cannot read design file: No such file or directory" in capsys.readouterr().err
    assert cli.main(["analyze", str(tmp_path)]) == 2
    assert "cannot read design file: Is a directory" in capsys.readouterr().err
    assert cli.main(["analyze", "no_such_shipped_design"]) == 2
    assert "no such design file, and no shipped design of that name" in capsys.readouterr().err
    assert cli.main(["analyze", "finger5"]) == 2
    assert "(did you mean 'finger4'? shipped: finger4, " in capsys.readouterr().err


def test_warnings_print_as_the_commands_own_lines(tmp_path):
    """A TendonWarning reaches a CLI user as `tendon: warning: ...`, not as
    Python's FILE:LINE form pointing into the installed package."""
    d = variant(("joint_limits",), {"unit": "deg", "lower": [0, 140], "upper": [90, 180]})
    path = tmp_path / "d.json"
    path.write_text(json.dumps(d))
    r = subprocess.run([sys.executable, "-m", "tendon.cli", "analyze", str(path)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.splitlines()
    assert lines and all(line.startswith("tendon: warning: ") for line in lines), r.stderr
    assert "configuration.q[1] = 135 deg is outside joint_limits [140, 180] deg" in r.stderr
    assert "TendonWarning" not in r.stderr and ".py:" not in r.stderr


def test_library_errors_name_the_file(tmp_path, capsys):
    """An error raised inside libtendon during the analysis is prefixed with
    the design file: a structure matrix with a NaN reached via an expression
    is caught earlier, so use a finite but non-square DH table leading to a
    valid parse and a library-side rejection of the link count (65 joints)."""
    d = variant(("kinematics",), {"model": "planar", "lengths": [1] * 65})
    d["configuration"]["q"] = [0] * 65
    d["structure_matrix"] = [[1] * 65 for _ in range(66)]
    d["limits"]["s_max"] = [1] * 66
    p = _write(tmp_path, "big.yaml", d)
    assert cli.main(["analyze", str(p)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1
    assert err.startswith(f"tendon: error: {p}: ") and "n_joints = 65" in err


def test_real_process_exit_status_and_no_traceback(tmp_path):
    """The installed entry point, in a separate process."""
    p = _write(tmp_path, "d.yaml", variant(("configuration", "unit"), ["deg"]))
    r = subprocess.run([sys.executable, "-m", "tendon.cli", "analyze", str(p)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stdout == ""
    assert "Traceback" not in r.stderr and len(r.stderr.splitlines()) == 1


def test_unknown_command_line_option_is_status_2(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["analyze", "paper_example2", "--bogus"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "unrecognized arguments: --bogus" in err and "Traceback" not in err
