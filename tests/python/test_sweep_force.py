"""Sweeps rank by the dexterous force: a base design with tension limits gives
each design fa_min / fa_mean over the grid and fa_work at the working
configuration, checked against per-configuration tendon.dexterous_force calls
in a Python loop (not the batch map the sweep uses) and Example 2's closed form
f_a = 27 sqrt(2) / 20 N (libtendon/docs/force.md)."""

from __future__ import annotations

import itertools
from math import sqrt

import numpy as np
import pytest

import tendon
from tendon.design_file import parse_design
from tendon.errors import Status
from tendon.sweeps import format_ranking, parse_sweep, ranking

S6 = sqrt(6)

# Example 2 (tensions 1..10 N) with the first tendon's pulley varied: 3 designs, a 4^3 grid.
FORCE = {
    "name": "force",
    "base": "paper_example2",
    "parameters": [{"target": "radius[0][0]", "values": ["3*sqrt(6)/4", 1.2, 2.4]}],
    "grid": {"unit": "deg", "lower": [45, 10, 30], "upper": [135, 80, 150], "steps": 4},
    "rank": {"by": "fa_min"},
    "block_size": 2,
}


def columns(table) -> dict[str, np.ndarray]:
    if isinstance(table, dict):
        return table
    return {c: table[c].to_numpy() for c in table.columns}


def test_fa_columns_and_ranking_by_fa_min():
    cols = columns(tendon.sweep(FORCE, workers=0))
    base = tendon.load_design("paper_example2")
    model = tendon.Model(base.kinematics)
    grid = [np.radians(q) for q in itertools.product(np.linspace(45, 135, 4), np.linspace(10, 80, 4),
                                                     np.linspace(30, 150, 4))]
    for i, r00 in enumerate([3 * S6 / 4, 1.2, 2.4]):
        A = base.A.copy()
        A[0, 0] = r00
        fa = np.array([tendon.dexterous_force(A, model.jacobian(q), base.t_max, base.t_min)
                       for q in grid])
        assert cols["error"][i] == ""
        assert cols["fa_min"][i] == fa.min()  # the map equals the per-configuration call
        assert cols["fa_mean"][i] == pytest.approx(fa.mean(), rel=1e-12)
        assert cols["fa_work"][i] == tendon.dexterous_force(A, model.jacobian(base.q), base.t_max,
                                                            base.t_min)
    assert cols["fa_work"][0] == pytest.approx(27 * sqrt(2) / 20, rel=1e-12)
    spec = parse_sweep(FORCE, "force.yaml")
    order = ranking(cols, spec)
    assert sorted(order, key=lambda i: (-cols["fa_min"][i], i)) == order and len(order) == 3
    text = format_ranking(cols, spec)
    assert "by fa_min (descending)" in text and "fa_min" in text.splitlines()[1]


def test_no_fa_columns_without_tension_limits():
    data = {**FORCE, "base": "paper_example1_k1", "parameters": [
        {"target": "radius[0][0]", "values": [1.8, 2.0]}],
        "grid": {"unit": "deg", "lower": [-30, 10], "upper": [90, 170], "steps": 3}}
    with pytest.raises(tendon.TendonError, match=r"key 'rank.by': 'fa_min' is not a result column"):
        parse_sweep(data, "s.yaml")
    cols = columns(tendon.sweep({**data, "rank": {"by": "va_min"}}, workers=0))
    assert "fa_min" not in cols and "fa_work" not in cols


# Tension limits as sweep parameters. F(c t_min, c t_max) = c F(t_min, t_max),
# so f_a scales linearly with a common factor on both limits: an independent
# check of the swept limits reaching every f_a column, on Example 2 (d = n = 3)
# and the 4-joint finger (d = 3 < n = 4, per-tendon t_max, a common t_min).
FACTORS = [1.0, 2.5, 0.5]


def scaled_tensions(design: str) -> list[dict]:
    base = tendon.load_design(design)
    params = [{"target": f"t_max[{i}]", "values": [float(t) * c for c in FACTORS]}
              for i, t in enumerate(base.t_max)]
    return params + [{"target": "t_min[*]", "values": [float(base.t_min[0]) * c for c in FACTORS]}]


@pytest.mark.parametrize("design, grid", [
    ("paper_example2", {"unit": "deg", "lower": [45, 10, 30], "upper": [135, 80, 150], "steps": 3}),
    ("finger4", {"steps": 2}),
])
def test_fa_follows_the_swept_tension_limits(design, grid):
    base = tendon.load_design(design)
    assert np.all(base.t_min == base.t_min[0])  # t_min[*] below scales it as a whole
    data = {"base": design, "parameters": scaled_tensions(design), "combine": "zip", "grid": grid,
            "rank": {"by": "fa_min"}}
    cols = columns(tendon.sweep(data, workers=0))
    assert list(cols["error"]) == [""] * 3
    assert cols["t_max[0]"].tolist() == [float(base.t_max[0]) * c for c in FACTORS]
    for k, c in enumerate(FACTORS):
        for col in ("fa_min", "fa_mean", "fa_work"):
            assert cols[col][0] > 0
            assert cols[col][k] == pytest.approx(c * cols[col][0], rel=1e-12)
        assert cols["va_min"][k] == cols["va_min"][0]  # the speed side does not see tensions
    # design 0 has the base design's limits: its fa_work is the direct call's
    model = tendon.Model(base.kinematics)
    assert cols["fa_work"][0] == tendon.dexterous_force(base.A, model.jacobian(base.q),
                                                        base.t_max, base.t_min)


def test_a_design_whose_swept_limits_cross_fails_alone():
    data = {**FORCE, "parameters": [{"target": "t_max[2]", "values": [10, 0.5, 4]}]}
    cols = columns(tendon.sweep(data, workers=0))
    assert cols["error"][0] == "" and cols["error"][2] == ""
    assert cols["error"][1] == "design 1 (t_max[2]=0.5): t_max[2] = 0.5 N must be above t_min[2] = 1"
    assert np.isnan(cols["fa_min"][1]) and cols["fa_min"][2] < cols["fa_min"][0]


def test_the_best_design_file_carries_its_tension_limits():
    data = {**FORCE, "parameters": [{"target": "t_max[*]", "values": [10, 20]},
                                    {"target": "t_min[1]", "values": [0, 3]}]}
    spec = parse_sweep(data, "t.yaml")
    d = parse_design(spec.design_dict(3), "best.yaml")  # t_max 20, t_min[1] 3
    assert d.t_max.tolist() == [20.0] * 4 and d.t_min.tolist() == [1.0, 3.0, 1.0, 1.0]
    assert d.tension_unit == "N"


@pytest.mark.parametrize("base, target, values, message", [
    ("paper_example2", "t_min[*]", [1, -1], r"key 'parameters\[0\]\.values\[1\]': -1 N must be >= 0 "
                                            r"\(tendons only pull\)"),
    ("paper_example2", "t_max[0]", [0], r"key 'parameters\[0\]\.values': 0 N must be > 0"),
    ("paper_example2", "t_max[4]", [5], r"t_max\[4\]: index 4 is out of range \(the finger has 4 "
                                        r"tendons\)"),
    ("paper_example1_k1", "t_max[*]", [5], r"key 'parameters\[0\]\.target': t_max\[\*\]: the base "
                                           r"design has no tension_limits"),
])
def test_bad_tension_parameters_name_the_key(base, target, values, message):
    data = {**FORCE, "base": base, "rank": {"by": "va_min"},
            "parameters": [{"target": target, "values": values}]}
    with pytest.raises(tendon.TendonError, match=message) as e:
        parse_sweep(data, "s.yaml")
    if "values" in message:
        assert e.value.code == Status.LIMITS
