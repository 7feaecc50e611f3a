"""tendon.validation, the rules design files and sweep files share: each
check's value and its one-line message naming the file and the key (the
files' own tests, test_cli_errors and test_sweep, check them in place)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tendon.errors import Status, TendonError
from tendon.validation import Reader, alternatives, read_document

R = Reader("f.yaml")


def message(fn, *args, **kwargs) -> str:
    with pytest.raises(TendonError) as e:
        fn(*args, **kwargs)
    assert e.value.code == Status.INVALID_ARGUMENT
    return str(e.value)


def test_numbers_and_expressions():
    assert R.number("3*sqrt(6)/4", "k") == 3 * math.sqrt(6) / 4
    assert R.number(2, "k") == 2.0 and isinstance(R.number(2, "k"), float)
    assert message(R.number, True, "a.b") == "f.yaml: key 'a.b': expected a number, got True"
    assert message(R.number, "2**2000.0", "k").startswith("f.yaml: key 'k': '2**2000.0' cannot be evaluated")
    assert message(R.number, "pi*x", "k") == ("f.yaml: key 'k': 'pi*x' uses something other than "
                                              "numbers, + - * / **, sqrt, sin, cos, tan and pi")


def test_integers():
    assert R.integer(3, "k") == 3 and R.integer(0, "k", minimum=0) == 0
    for bad in (0, -1, 2.0, True, "3"):
        assert message(R.integer, bad, "n") == f"f.yaml: key 'n': expected a positive integer, got {bad!r}"
    assert message(R.integer, -1, "seed", minimum=0) == \
        "f.yaml: key 'seed': expected a non-negative integer, got -1"
    assert message(R.integer, 1, "k", minimum=2) == "f.yaml: key 'k': expected an integer >= 2, got 1"
    assert R.integers(4, "s", 3) == [4, 4, 4] and R.integers([1, 2], "s", 2) == [1, 2]
    assert message(R.integers, [1, True], "s", 2) == \
        "f.yaml: key 's[1]': expected a positive integer, got True"
    assert message(R.integers, False, "s", 2) == \
        "f.yaml: key 's': expected a positive integer or a list of 2 of them, got False"


def test_choices_flags_text_and_indices():
    assert alternatives(["a"]) == "'a'" and alternatives(["a", "b", "c"]) == "'a', 'b' or 'c'"
    assert R.choice("zip", "c", ("product", "zip")) == "zip"
    assert message(R.choice, ["zip"], "c", ("product", "zip")) == \
        "f.yaml: key 'c': must be 'product' or 'zip', got ['zip']"  # unhashable: no TypeError
    assert R.unit("deg", "u") == math.pi / 180
    assert message(R.flag, 1, "b") == "f.yaml: key 'b': expected true or false, got 1"
    assert R.text("", "name", empty=True) == ""
    assert message(R.text, " ", "t") == "f.yaml: key 't': expected non-empty text, got ' '"
    assert message(R.text, 5, "name", empty=True) == "f.yaml: key 'name': expected text, got 5"
    assert R.index(2, "i", 3, "tendon") == 2
    assert message(R.index, 3, "i[0]", 3, "tendon") == "f.yaml: key 'i[0]': 3 is not a tendon index in 0..2"


def test_mappings_angles_and_bounds():
    assert R.exactly_one({"num": 3}, "r", {"num": "points", "step": "spacing"}) == "num"
    assert message(R.exactly_one, {"num": 3, "step": 1}, "r", {"num": "points", "step": "spacing"}) == \
        "f.yaml: key 'r': give exactly one of 'num' (points) or 'step' (spacing)"
    q = R.angles({"unit": "deg", "q": [90, "45"]}, "c", 2)
    np.testing.assert_array_equal(q, np.array([90.0, 45.0]) * math.pi / 180)
    assert message(R.angles, {"unit": "deg", "q": [90]}, "c", 2) == \
        "f.yaml: key 'c.q': expected 2 numbers, got 1"
    R.bounds(np.array([0.0, 1.0]), np.array([0.0, 2.0]), "grid", strict=False)
    assert message(R.bounds, np.array([0.0, 1.0]), np.array([0.0, 2.0]), "jl", strict=True) == \
        "f.yaml: key 'jl.lower[0]': must be below jl.upper[0]"
    assert message(R.mapping, {"limts": 1}, "", {"limits"}, set()) == \
        "f.yaml: key 'limts': unknown key (did you mean 'limits'? allowed: limits)"


def test_documents(tmp_path):
    p = tmp_path / "d.json"
    p.write_text('{"a": 1, "a": 2}')
    assert message(read_document, p) == f"{p}: not valid JSON: duplicate key 'a'"
    p = tmp_path / "d.yaml"
    p.write_text("a: [1, 2\n")
    assert message(read_document, p).startswith(f"{p}: not valid YAML at line 2, column 1")
    p.write_text("a: {b: 1}\n")
    assert read_document(p) == {"a": {"b": 1}}
