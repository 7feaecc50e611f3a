"""`tendon report compare D1 D2 ...`: the designs side by side."""

from __future__ import annotations

import pytest

import tendon
from tendon.reporting import compare as C
from tendon.reporting import design as load_design

from test_reports import tendon_cli

NAMES = ("paper_example2", "finger4", "uncontrollable")


def test_summary_and_ranking_put_the_uncontrollable_design_last():
    rows = [C.summary(load_design(n), n) for n in NAMES]
    assert [r.name for r in C.ranking(rows)] == ["finger4", "paper_example2", "uncontrollable"]
    bad = rows[2]
    assert not bad.controllable and bad.reasons and bad.tension_margin is None
    table = C.table_rows(rows, C.STRUCTURE_COLUMNS)
    assert table[2][-1] == "not controllable" and table[0][-1] == "controllable"
    assert C.best(rows).name == "finger4"


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    proc = tendon_cli("report", "compare", *NAMES, "--out", str(out), "--no-pdf")
    return out, proc


def test_compare_report_states_each_v_a_and_v_max_and_marks_the_uncontrollable(compared):
    out, _ = compared
    html = (out / "compare.html").read_text()
    for name in NAMES:
        d = load_design(name)
        P = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
        assert f"<td>{P.v_a:.4f}</td>" in html and f"<td>{P.v_max:.4f}</td>" in html, name
    assert "<b>uncontrollable: not controllable</b>, because:" in html
    assert html.count("not controllable</td>") == 2  # structure table and ranking
    assert html.count("Tendon routing read from A") == 0 and html.count("tendon routing read") == 3
    assert "tendon report compare paper_example2 finger4 uncontrollable" in html


def test_compare_with_a_bad_design_file_is_exit_2_and_no_report(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("kinematics: {model: planar, lengths: [1, 1]}\n")
    proc = tendon_cli("report", "compare", "finger4", str(bad), "--out", str(tmp_path / "o"),
                      check=False)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert not (tmp_path / "o" / "compare.html").exists()
    proc = tendon_cli("report", "compare", "finger4", "--out", str(tmp_path / "o"), check=False)
    assert proc.returncode == 2 and "at least two designs" in proc.stderr
