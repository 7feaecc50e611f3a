"""Shared fixtures: the paper's numbers from reports/reference/paper_examples.json,
the one in-repository source of the paper's data for the C++ tests, pytest and
the reports. The tests draw with matplotlib's non-interactive Agg backend (the
package never chooses one), also on a machine with a display."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

REPO = Path(__file__).resolve().parents[2]
REFERENCE = REPO / "reports" / "reference" / "paper_examples.json"

S2, S3, S6 = np.sqrt(2), np.sqrt(3), np.sqrt(6)


@pytest.fixture(scope="session")
def ref() -> dict:
    assert REFERENCE.is_file(), f"reference data missing: {REFERENCE}"
    return json.loads(REFERENCE.read_text())


@pytest.fixture(scope="session")
def ex1(ref):
    e = ref["example1"]
    return {
        "lengths": np.array(e["link_lengths_value"]),
        "q": np.radians(e["configuration_deg"]),
        "A_k1": np.array(e["A_k1"]["value"]),
        "A_k2": np.array(e["A_k2"]["value"]),
        "JtJ": np.array(e["JtJ"]),
    }


@pytest.fixture(scope="session")
def ex2(ref):
    e = ref["example2"]
    return {
        "lengths": np.array(e["link_lengths_value"]),
        "q": np.radians(e["configuration_deg"]),
        "A": np.array(e["A_k"]["value"]),
        "s_max": np.array(e["tendon_speed_limits"]),
        "printed": np.array(e["printed_vertices_p1_to_p12"]),
        "printed_v_a": e["printed_v_a"],
        "printed_v_max": e["printed_v_max"],
        "J": np.array(e["jacobian_at_configuration"]),
    }
