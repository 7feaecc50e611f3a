"""The nightly report as a history (--history, slow stages) and as JUnit (--junit)."""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET

import matplotlib.pyplot as plt
import numpy as np

from tendon.reporting import golden as G
from tendon.reporting import history as H

from test_print_overflow import wider_than_their_box
from test_reports import ROOT, figures_wider_than_the_page, tendon_cli


def check(design="finger4", quantity="v_a", passed=True):
    return G.Check(design, quantity, "1", "1" if passed else "2", 0.0 if passed else 1.0, 1e-9, passed)


def test_append_adds_one_line_per_run_and_read_skips_torn_lines(tmp_path):
    f = tmp_path / "h" / "history.jsonl"
    H.append(f, {"run": 1})
    H.append(f, {"run": 2})
    assert [json.loads(x)["run"] for x in f.read_text().splitlines()] == [1, 2]
    with open(f, "a") as fh:
        fh.write('{"run": 3')  # a torn line without its newline
    H.append(f, {"run": 4})
    assert [r["run"] for r in H.read(f)] == [1, 2, 4]
    assert H.read(tmp_path / "none.jsonl") == []
    assert sorted(p.name for p in f.parent.iterdir()) == [".history.jsonl.lock", "history.jsonl"]


def test_slow_stages_against_the_median_of_recent_runs():
    runs = [{"seconds": {"execute": t, "html": 1.0}} for t in (10, 11, 9, 100)]
    slow = H.slow_stages(runs, {"execute": 16.0, "html": 1.4, "pdf": 50.0})
    assert [s.stage for s in slow] == ["execute"]
    assert slow[0].median == 10.5 and slow[0].runs == 4
    assert "1.5 x the median 10.5 s of the last 4 runs" in slow[0].message()
    assert H.slow_stages(runs, {"execute": 15.0}) == []
    assert H.slow_stages([], {"execute": 1e9}) == []


def test_junit_has_one_testcase_per_check_and_failures_state_the_numbers():
    xml = H.junit_xml([check(), check("paper_example2", "Sv_vertices", passed=False)])
    root = ET.fromstring(xml)
    cases = root.findall(".//testcase")
    assert [(c.get("classname"), c.get("name")) for c in cases] == [
        ("finger4", "v_a"), ("paper_example2", "Sv_vertices")]
    assert root.find("testsuite").get("failures") == "1"
    fail = cases[1].find("failure")
    assert fail is not None and cases[0].find("failure") is None
    assert fail.text == "golden 1, computed 2, difference 1, tolerance 1e-09"


def test_two_nightly_runs_with_history_give_two_lines_and_a_trend_figure(tmp_path):
    hist = tmp_path / "history.jsonl"
    args = ["report", "nightly", "--no-pdf", "--history", str(hist), "-p", "suite=[finger4]",
            "-p", "design_tools=false"]
    first = tendon_cli(*args, "--out", str(tmp_path / "a"))
    assert "over the 1 run, this one included" in (tmp_path / "a/nightly.html").read_text()
    second = tendon_cli(*args, "--out", str(tmp_path / "b"))
    runs = H.read(hist)
    assert len(hist.read_text().splitlines()) == 2 and len(runs) == 2
    for r in runs:
        assert r["passed"] and r["failed"] == 0 and set(r["seconds"]) == {"execute", "html"}
        assert "v_a" in r["values"]["finger4"] and len(r["commit"]) == 40
        assert r["design_seconds"]["finger4"] > 0 and r["checks"]["finger4 v_a"]["passed"]
        assert len(r["checks"]) == r["checked"]
    html = (tmp_path / "b/nightly.html").read_text()
    assert "1 earlier run recorded" in html and "over the 2 runs, this one included" in html
    assert html.count("<svg") >= 1
    # heading, paragraph and trend figure in one block that a page break cannot part
    block = re.search(r'<div class="keep-together"><h2>History</h2>(.*?)</figure></div>', html, re.S)
    assert block and "1 earlier run recorded" in block.group(1) and "<svg" in block.group(1)
    assert figures_wider_than_the_page(html) == []
    assert first.returncode == second.returncode == 0
    # as printed: no box whose content is wider than it (a scrollbar or a cut table on paper)
    assert wider_than_their_box(tmp_path / "b/nightly.html", tmp_path) == []


def test_perturbed_golden_exits_1_and_the_junit_failure_names_design_and_quantity(tmp_path):
    gold = json.loads((ROOT / "reports/golden/nightly.json").read_text())
    gold["designs"]["finger4"]["v_a"] += 1e-3
    f = tmp_path / "golden.json"
    f.write_text(json.dumps(gold))
    junit = tmp_path / "junit.xml"
    proc = tendon_cli("report", "nightly", "--no-pdf", "--out", str(tmp_path / "out"),
                      "-p", f"golden={f}", "-p", "suite=[finger4]", "-p", "design_tools=false",
                      "--junit", str(junit), check=False)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    root = ET.fromstring(junit.read_text())
    failed = [c for c in root.iter("testcase") if c.find("failure") is not None]
    assert [(c.get("classname"), c.get("name")) for c in failed] == [("finger4", "v_a")]
    text = failed[0].find("failure").text
    assert text.startswith("golden ") and ", computed " in text and ", difference " in text
    assert ", tolerance 1e-09" in text
    assert len(list(root.iter("testcase"))) == json.loads(
        (tmp_path / "out/nightly.json").read_text())["checked"]


def test_trend_draws_this_run_counts_failures_from_zero_and_keeps_the_legend_off_the_points():
    runs = [{"failed": 0, "seconds": {"execute": 5.0, "html": 1.0, "pdf": 4.0},
             "values": {"finger4": {"v_a": 158.0}}} for _ in range(2)]
    now = {"failed": 0, "values": {"finger4": {"v_a": 158.0}}}  # as H.current gives it
    fig = H.trend_figure(runs + [now])
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    failed, stages, va = fig.axes[:3]
    assert [len(line.get_xdata()) for line in failed.lines + va.lines] == [3, 3]
    assert failed.get_ylim()[0] == 0 and all(float(t).is_integer() for t in failed.get_yticks())
    box = stages.get_legend().get_window_extent(r)
    for line in stages.lines:  # no drawn point under the legend
        for x, y in stages.transData.transform(np.column_stack([line.get_xdata(), line.get_ydata()])):
            assert not (np.isfinite(y) and box.x0 <= x <= box.x1 and box.y0 <= y <= box.y1)
    plt.close(fig)
