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
