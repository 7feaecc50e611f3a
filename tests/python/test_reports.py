"""The reports: each notebook rendered through `tendon report`, on its defaults
and on a second design, and its content checked (not only that it ran).

Renders are shared between assertions through module-scoped fixtures."""

from __future__ import annotations

import html as htmllib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import tendon
from tendon.reporting import design as load_design

ROOT = Path(__file__).resolve().parents[2]
PRINTED = json.loads((ROOT / "reports" / "reference" / "paper_examples.json").read_text())["example2"]
ENV = dict(os.environ, TENDON_REPO=str(ROOT))


def tendon_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, "-m", "tendon.cli", *args], cwd=ROOT, env=ENV,
                          capture_output=True, text=True, timeout=300)
    if check and proc.returncode != 0:
        raise AssertionError(f"tendon {' '.join(args)} exited {proc.returncode}:\n{proc.stderr}")
    return proc


def table_rows(html: str, css: str) -> list[list[str]]:
    """Cell texts of the rows of the table with class ``css``."""
    m = re.search(rf'<table class="tendon-table {css}">(.*?)</table>', html, re.S)
    assert m, f"no table {css}"
    body = m.group(1).split("<tbody>", 1)[1]
    rows = re.findall(r"<tr[^>]*>(.*?)</tr>", body, re.S)
    return [[htmllib.unescape(re.sub("<[^>]+>", "", c)).strip()
             for c in re.findall(r"<td>(.*?)</td>", r, re.S)] for r in rows]


#: The text width of the A4 page the reports print on (210 mm less 2 x 13 mm margins) [pt].
A4_TEXT_WIDTH_PT = (210 - 26) / 25.4 * 72


def figures_wider_than_the_page(html: str) -> list[str]:
    """The captions' labels of the inline SVG figures wider than the printed text
    width: those are shrunk to fit, and their 8 pt text prints smaller."""
    wide = []
    for m in re.finditer(r'<figure class="tendon-figure"><svg([^>]*)>', html):
        width = float(re.search(r'width="([\d.]+)pt"', m.group(1)).group(1))
        if width > A4_TEXT_WIDTH_PT:
            wide.append(re.search(r"<figcaption>(?:<b>(.*?)</b>)?", html[m.end():]).group(1))
    return wide


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    proc = tendon_cli("report", "paper", "--out", str(out))
    return out, proc


@pytest.fixture(scope="module")
def paper_text(paper):
    out, _ = paper
    return subprocess.run(["pdftotext", "-layout", str(out / "paper.pdf"), "-"],
                          capture_output=True, text=True, check=True).stdout


def test_paper_command_says_where_and_how_long(paper):
    out, proc = paper
    for name in ("paper.html", "paper.pdf", "paper.ipynb"):
        assert (out / name).stat().st_size > 0
        assert str(out / name) in proc.stdout
    m = re.search(r"render time (\d+\.\d) s \(execute [\d.]+ s, html [\d.]+ s, pdf [\d.]+ s\)", proc.stdout)
    assert m, proc.stdout
    assert "[1/3] executing" in proc.stderr and "[3/3] printing PDF" in proc.stderr
    assert not list(out.glob(".paper-*")), "temporary folder left behind"


def test_paper_html_has_all_twelve_vertices_matching_the_printed_ones(paper):
    html = (paper[0] / "paper.html").read_text()
    rows = table_rows(html, "comparison")
    assert [r[0] for r in rows] == [f"p{k}" for k in range(1, 13)]
    printed = np.array(PRINTED["printed_vertices_p1_to_p12"])
    computed = np.array([[float(x) for x in r[1:4]] for r in rows])
    shown_printed = np.array([[float(x) for x in r[4:7]] for r in rows])
    np.testing.assert_allclose(shown_printed, printed, atol=1e-12)
    np.testing.assert_allclose(computed, printed, atol=1e-3)
    # ... and they are the library's vertices, not copies of the printed ones
    d = load_design("paper_example2")
    Sv = tendon.velocity_polytope(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max)
    for v in computed:
        assert np.min(np.linalg.norm(Sv.vertices - v, axis=1)) < 1e-4


def test_paper_html_states_va_and_vmax(paper):
    html = (paper[0] / "paper.html").read_text()
    va = re.search(r"Dexterous manipulating velocity v<sub>a</sub> = ([\d.]+) mm/s computed, ([\d.]+) printed", html)
    vm = re.search(r"Largest fingertip speed v<sub>max</sub> = ([\d.]+) mm/s computed, ([\d.]+) printed", html)
    assert va and vm
    assert abs(float(va.group(1)) - PRINTED["exact_v_a"]) < 1e-6
    assert abs(float(va.group(1)) - float(va.group(2))) < 1e-3
    assert abs(float(vm.group(1)) - PRINTED["exact_v_max"]) < 1e-6
    assert abs(float(vm.group(1)) - float(vm.group(2))) < 1e-3
    assert "AᵀA" in html or "A_k^TA_k" in html  # the isotropy of Example 2 section
    assert "4.5000\\,I" in html


def test_paper_html_is_self_contained(paper):
    html = (paper[0] / "paper.html").read_text()
    assert not re.search(r"""<(script|link|img)[^>]+(src|href)=["']https?:""", html)
    assert "file:///usr/share/javascript/mathjax/MathJax.js" in html
    # Only a reader without the local MathJax loads a network copy.
    assert '<script onerror="tendonMathjaxFallback()" src="file:///usr/share/javascript/mathjax/' in html
    assert "import tendon" not in html and "F.show(" not in html  # readers see no code
    assert html.count('<figure class="tendon-figure"><svg') == 11
    for k in range(1, 12):
        assert f"Figure R{k}." in html


def test_paper_html_has_a_view_for_each_3d_figure(paper):
    from tendon.reporting import views

    if not views.available():
        pytest.skip("plotly (the views extra) is not installed: static figures only")
    path = paper[0] / "paper.html"
    html = path.read_text()
    figures = re.findall(r'<div class="tendon-3d"[^>]* id="tendon-3d-\d+-(figure-r\d+)-\d+-view"', html)
    # R3 the finger, R6 S_s, R7 S_s and S_v, R8 the ellipsoid in S_v, R11 F and S_v.
    assert figures == ["figure-r3", "figure-r6", "figure-r7", "figure-r7", "figure-r8",
                       "figure-r11", "figure-r11"]
    assert html.count('<script type="text/javascript" id="tendon-plotly">') == 1
    assert path.stat().st_size < 8 * 2**20


def test_paper_figures_fit_the_page_width(paper):
    assert figures_wider_than_the_page((paper[0] / "paper.html").read_text()) == []


def test_review_figures_fit_the_page_width(reviews):
    for name in ("paper_example2", "finger4", "uncontrollable", "paper_example1_k2"):
        assert figures_wider_than_the_page((reviews[0] / f"review-{name}.html").read_text()) == [], name


def test_paper_captions_name_figures_1_to_6(paper):
    html = (paper[0] / "paper.html").read_text()
    captions = re.findall(r"<figcaption>(.*?)</figcaption>", html, re.S)
    for k in range(1, 7):
        assert sum(f"Regenerates paper figure {k}:" in c for c in captions) == 1, k


def test_paper_beyond_the_paper_best_configuration(paper):
    """Section 6.1's numbers are those of a direct best_configuration call."""
    html = " ".join((paper[0] / "paper.html").read_text().split())
    d = load_design("paper_example2")
    best = tendon.best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, s_min=d.s_min, seed=0)
    at_paper = tendon.dexterous_velocity(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    assert best.v_a > at_paper
    q = ", ".join(f"{x:.2f}°" for x in np.degrees(best.q))
    assert (f"best configuration q = ({q}) with v<sub>a</sub> = {best.v_a:.6f} mm/s" in html)
    assert f"{best.algorithm}, seed 0, {best.evaluations} evaluations" in html
    rows = table_rows(html, "beyond-config")
    assert [r[0] for r in rows] == ["paper (Example 2)", f"best: {best.algorithm}, seed 0", "difference"]
    assert float(rows[0][4]) == pytest.approx(at_paper, abs=1e-6)
    assert float(rows[1][4]) == pytest.approx(best.v_a, abs=1e-6)
    np.testing.assert_allclose([float(x) for x in rows[1][2:4]], np.degrees(best.q[1:]), atol=5e-3)
    assert "Figure R9." in html and "NLopt's optimum" in html


def test_paper_beyond_the_paper_isotropic_radii(paper):
    """Section 6.2/6.3 show the set a direct isotropic_radii call finds, which
    passes the independent check, and the tight bounds reported infeasible."""
    html = flat = " ".join((paper[0] / "paper.html").read_text().split())
    k1, k2 = load_design("paper_example1_k1"), load_design("paper_example1_k2")
    J = tendon.jacobian(k1.kinematics, k1.q)
    pattern = np.sign(k1.A).astype(int)
    res = tendon.isotropic_radii(J, pattern, 0.5, 5.0, r_nominal=np.abs(k2.A[k2.A != 0]), seed=0)
    assert res.feasible
    W, G = res.A.T @ res.A, J.T @ J
    assert np.linalg.norm(res.c ** 2 * W - G) / np.linalg.norm(G) <= 1e-8
    assert np.all(res.tension_vector > 0) and np.allclose(res.A.T @ res.tension_vector, 0, atol=1e-9)
    rows = table_rows(html, "beyond-radii")
    shown = [float(r[3]) for r in rows[:5]]
    np.testing.assert_allclose(shown, res.A[pattern != 0], atol=5e-5)
    assert rows[5][0] == "c" and float(rows[5][3]) == pytest.approx(res.c, abs=5e-5)
    assert f"c = {res.c:.6f}" in html
    t = "(" + ", ".join(f"{x:.4f}" for x in res.tension_vector) + ")"
    assert f"tension vector $t = {t}$" in html
    assert "<strong>passes</strong> the check" in html and "From 8 starts (seed 0; Ipopt Solve_Succeeded)" in html
    tight = tendon.isotropic_radii(J, pattern, 0.5, 0.6, seed=0)
    assert not tight.feasible
    assert "the tool reports <strong>infeasible</strong>" in flat
    assert htmllib.escape(tight.message, quote=False) in flat
    assert f"no lower than Ipopt's {tight.residual:.3e}" in flat


def test_paper_pdf_has_the_same_vertex_table(paper_text):
    printed = PRINTED["printed_vertices_p1_to_p12"]
    for k, p in enumerate(printed, start=1):
        line = next((ln for ln in paper_text.splitlines() if re.match(rf"\s*p{k}\s+-?\d", ln)
                     and "ok" in ln), None)
        assert line, f"no row p{k} in the PDF's vertex table"
        nums = [float(x) for x in re.findall(r"-?\d+\.\d+(?:e-?\d+)?", line)]
        np.testing.assert_allclose(nums[0:3], p, atol=1e-3)
        np.testing.assert_allclose(nums[3:6], p, atol=1e-12)
    assert re.search(r"v\s*a\s*=\s*7\.698004 mm/s computed, 7\.6976 printed", paper_text)
    assert re.search(r"v\s*max\s*=\s*16\.329932 mm/s computed, 16\.329 printed", paper_text)
    assert "\\begin" not in paper_text and "$$" not in paper_text, "raw TeX in the PDF"


def test_paper_on_a_second_design_reports_the_mismatch(tmp_path):
    """Example 2 with doubled speed limits: the report still renders and marks
    every vertex as differing from the printed one."""
    src = (ROOT / "libtendon/python/tendon/designs/paper_example2.yaml").read_text()
    f = tmp_path / "doubled.yaml"
    f.write_text(src.replace("s_max: [2, 2, 2, 4]", "s_max: [4, 4, 4, 8]"))
    out = tmp_path / "out"
    tendon_cli("report", "paper", "--out", str(out), "--no-pdf", "-p", f"example2={f}")
    html = (out / "paper.html").read_text()
    rows = table_rows(html, "comparison")
    assert len(rows) == 12 and all(r[-1] == "differs" for r in rows)
    assert re.search(r"v<sub>a</sub> = 15\.396007 mm/s computed", html)


@pytest.fixture(scope="module")
def reviews(tmp_path_factory):
    out = tmp_path_factory.mktemp("review")
    procs = {"paper_example2": tendon_cli("report", "review", "paper_example2", "--out", str(out))}
    for name in ("finger4", "uncontrollable", "paper_example1_k2"):
        procs[name] = tendon_cli("report", "review", name, "--out", str(out), "--no-pdf",
                                 "-p", "map_points=9")
    return out, procs


def test_review_default_design(reviews):
    out, _ = reviews
    html = (out / "review-paper_example2.html").read_text()
    assert (out / "review-paper_example2.pdf").stat().st_size > 0
    assert "Verdict: the structure matrix is valid" in html
    assert re.search(r"v<sub>a</sub> = 7\.698004 mm/s", html)
    assert re.search(r"v<sub>max</sub> = 16\.329932 mm/s", html)
    assert html.count('class="tendon-table vertices"') == 3  # S_s, S_v and the force polytope F
    assert len(table_rows(html, "vertices")) == 12
    assert len(table_rows(html, "facets")) == 8
    assert "Best sampled configuration" in html and "Figure 5." in html
    # The optimiser's optimum within the joint limits, from a direct call.
    d = load_design("paper_example2")
    opt = tendon.best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, s_min=d.s_min, seed=0)
    rows = table_rows(html, "optimum")
    assert rows[-1][0] == f"optimiser: {opt.algorithm}, seed 0"
    assert rows[-1][2] == f"{opt.v_a:.6f}" and rows[-1][3] == str(opt.evaluations)
    assert float(rows[-1][2]) >= max(float(r[2]) for r in rows[:-1]) - 1e-9  # no worse than the grids
    assert f"v<sub>a</sub> = {opt.v_a:.6f} mm/s" in html
    assert "Diamond: the optimum found by NLopt" in html
    # The force side (tensions 1..10 N): docs/force.md's closed form f_a = 27 sqrt(2) / 20 N.
    assert "6. Force capability" in html and "Figure 6." in html and "Figure 7." in html
    assert f"f<sub>a</sub> = {27 * np.sqrt(2) / 20:.6f} N" in html


def test_every_review_draws_the_finger_and_its_routing(reviews):
    out, _ = reviews
    for name in ("paper_example2", "finger4", "uncontrollable", "paper_example1_k2"):
        html = (out / f"review-{name}.html").read_text()
        assert "The finger and its tendon routing" in html, name
        assert "<b>Figure 1.</b> The " in html and "<b>Figure 2.</b> Tendon routing read from A" in html
        planar = load_design(name).kinematics[0] == "planar"
        assert ("drawn in 3-D" in html) != planar, name


def test_review_of_the_four_joint_finger(reviews):
    out, _ = reviews
    html = (out / "review-finger4.html").read_text()
    d = load_design("finger4")
    va = tendon.dexterous_velocity(d.A, tendon.jacobian(d.kinematics, d.q), d.s_max, d.s_min)
    assert f"v<sub>a</sub> = {va:.6f} mm/s" in html
    assert "over the joint limits of the design file" in html
    # finger, routing, ellipsoid, S_v, v_a map, then the force side: F beside S_v, f_a map
    assert html.count('<figure class="tendon-figure">') == 7
    assert "The dh finger at its working configuration" in html and "drawn in 3-D" in html
    assert "4-dimensional" in html
    assert len(table_rows(html, "facets")) == 14
    rows = table_rows(html, "optimum")
    assert rows[-1][0].startswith("optimiser: GN_DIRECT_L + LN_SBPLX, seed 0")
    assert float(rows[-1][2]) >= float(rows[1][2])  # at least the best sampled point


def test_review_of_an_uncontrollable_design_says_why(reviews):
    out, procs = reviews
    html = (out / "review-uncontrollable.html").read_text()
    assert "Verdict: NOT controllable." in html
    assert "no strictly positive tension vector" in html
    assert "kinematic only" in html
    assert "the design file has no joint limits" in html


def test_review_of_a_planar_design(reviews):
    html = (reviews[0] / "review-paper_example1_k2.html").read_text()
    assert "does not hold" in html  # A_k2 is not isotropic
    assert "a full grid" in html
    assert "Force capability" not in html  # the design has no tension limits


def test_design_file_error_is_one_line_naming_the_key(tmp_path):
    src = (ROOT / "libtendon/python/tendon/designs/paper_example2.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(src.replace("[-sqrt(6)/4, sqrt(3), 0]", "[-sqrt(6)/4, sqrt(3)]"))
    out = tmp_path / "out"
    proc = tendon_cli("report", "review", str(bad), "--out", str(out), check=False)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "structure_matrix[1]" in lines[0], proc.stderr
    assert not out.exists() or not any(out.rglob("*"))


@pytest.fixture(scope="module")
def nightly(tmp_path_factory):
    out = tmp_path_factory.mktemp("nightly")
    return out, tendon_cli("report", "nightly", "--out", str(out), check=False)


def test_nightly_passes_on_the_golden_suite(nightly):
    out, proc = nightly
    assert proc.returncode == 0, proc.stdout + proc.stderr
    summary = json.loads((out / "nightly.json").read_text())
    assert summary["passed"] and summary["checked"] >= 50
    html = (out / "nightly.html").read_text()
    assert "PASS: all" in html and (out / "nightly.pdf").exists()


def test_nightly_checks_the_design_tools(nightly):
    """The golden file holds the design tools' results with per-entry tolerances,
    and the nightly report checks each of them (and they pass)."""
    from tendon.reporting.paper_results import golden_entries

    out, proc = nightly
    gold = json.loads((ROOT / "reports/golden/nightly.json").read_text())["design_tools"]
    computed = golden_entries()
    assert set(gold) == set(computed) == {"paper_example2 best_configuration (NLopt)",
                                          "paper_example1 isotropic_radii (Ipopt)",
                                          "paper_example1 tight bounds (Ipopt)"}
    for name, entry in gold.items():
        assert set(entry["values"]) == set(entry["tolerances"]) == set(computed[name]["values"])
    best = gold["paper_example2 best_configuration (NLopt)"]
    assert best["tolerances"]["v_a"] == 1e-6 and best["tolerances"]["q[1:]"] == 1e-4
    assert len(best["values"]["q[1:]"]) == 2  # q[0] does not change v_a: not compared
    iso = gold["paper_example1 isotropic_radii (Ipopt)"]["values"]
    assert iso["feasible"] and iso["tension_positive"] and iso["residual"] <= 1e-8
    assert gold["paper_example1 tight bounds (Ipopt)"]["values"]["feasible"] is False
    rows = table_rows((out / "nightly.html").read_text(), "design-tools wrap-text")
    assert len(rows) == sum(len(e["values"]) for e in gold.values())
    assert {r[0] for r in rows} == set(gold) and all(r[-1] == "PASS" for r in rows)


def test_nightly_fails_when_a_design_tool_golden_value_is_perturbed(tmp_path):
    gold = json.loads((ROOT / "reports/golden/nightly.json").read_text())
    gold["design_tools"]["paper_example2 best_configuration (NLopt)"]["values"]["v_a"] += 1e-4
    gold["design_tools"]["paper_example1 tight bounds (Ipopt)"]["values"]["feasible"] = True
    f = tmp_path / "golden.json"
    f.write_text(json.dumps(gold))
    proc = tendon_cli("report", "nightly", "--out", str(tmp_path / "out"), "--no-pdf",
                      "-p", f"golden={f}", "-p", "suite=[paper_example2]", check=False)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "REGRESSION paper_example2 best_configuration (NLopt) v_a" in proc.stdout
    assert "REGRESSION paper_example1 tight bounds (Ipopt) feasible" in proc.stdout
    assert "2 of" in proc.stdout


def test_nightly_fails_when_a_golden_value_is_perturbed(tmp_path):
    gold = json.loads((ROOT / "reports/golden/nightly.json").read_text())
    gold["designs"]["paper_example2"]["v_a"] += 1e-6
    gold["designs"]["finger4"]["Sv_vertices"][3][1] += 1e-3
    f = tmp_path / "golden.json"
    f.write_text(json.dumps(gold))
    out = tmp_path / "out"
    proc = tendon_cli("report", "nightly", "--out", str(out), "--no-pdf", "-p", f"golden={f}",
                      check=False)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "REGRESSION paper_example2 v_a" in proc.stdout
    assert "REGRESSION finger4 Sv_vertices" in proc.stdout
    assert "2 of" in proc.stdout
    html = (out / "nightly.html").read_text()
    assert "REGRESSION: 2 of" in html


def test_update_golden_rewrites_on_purpose(tmp_path):
    gold = json.loads((ROOT / "reports/golden/nightly.json").read_text())
    gold["designs"]["paper_example2"]["v_a"] = 1.0
    gold["tolerances"]["v_a"] = 1e-8
    f = tmp_path / "golden.json"
    f.write_text(json.dumps(gold))
    proc = tendon_cli("report", "nightly", "--out", str(tmp_path / "out"), "--no-pdf",
                      "-p", f"golden={f}", "-p", "suite=[paper_example2]", "--update-golden")
    new = json.loads(f.read_text())
    assert abs(new["designs"]["paper_example2"]["v_a"] - PRINTED["exact_v_a"]) < 1e-12
    assert new["tolerances"]["v_a"] == 1e-8  # tolerances are kept
    assert "nightly: all" in proc.stdout


def test_failing_cell_keeps_the_notebook_and_the_previous_report(nightly, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(nightly[0], out)
    before = (out / "nightly.html").read_bytes()
    proc = tendon_cli("report", "nightly", "--out", str(out), "-p", "golden=/nonexistent.json",
                      check=False)
    assert proc.returncode == 2
    msg = proc.stderr.strip().splitlines()[-1]
    assert re.search(r"nightly report failed: cell \d+ \(.*\) raised FileNotFoundError", msg), msg
    assert (out / "failed" / "nightly.ipynb").exists()
    assert (out / "nightly.html").read_bytes() == before
    assert not list(out.glob(".nightly-*"))


def _children(pid):
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat[stat.rindex(")") + 2:].split()[1]) == pid:
                out.append(int(d.name))
    return out


def _alive(pid):
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat[stat.rindex(")") + 2] != "Z"


def test_sigterm_leaves_the_previous_report_intact(nightly, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(nightly[0], out)
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    proc = subprocess.Popen([sys.executable, "-m", "tendon.cli", "report", "nightly", "--out", str(out)],
                            cwd=ROOT, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not list(out.glob(".nightly-*/nightly.source.ipynb")) and time.time() < deadline:
        time.sleep(0.05)
    while not _children(proc.pid) and time.time() < deadline:  # the kernel is starting
        time.sleep(0.05)
    time.sleep(0.3)  # inside execution
    kids = _children(proc.pid)
    proc.send_signal(signal.SIGTERM)
    # Promptly: raising into papermill used to hang here for over a minute
    # while nbclient waited for a kernel that was still starting.
    _, err = proc.communicate(timeout=20)
    assert proc.returncode == 143, err
    assert "nothing in" in err
    time.sleep(0.2)
    assert kids and not [k for k in kids if _alive(k)], "the kernel outlived the terminated report"
    after = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert after == before
    assert not list(out.glob(".nightly-*"))


def test_review_of_a_rank_deficient_design_stops_after_the_structure(tmp_path):
    f = tmp_path / "rank1.yaml"
    f.write_text("kinematics: {model: planar, lengths: [10, 7]}\n"
                 "configuration: {unit: deg, q: [30, 60]}\n"
                 "structure_matrix: [[1, 1], [-1, -1], [2, 2]]\n"
                 "limits: {s_max: [1, 1, 1]}\n")
    out = tmp_path / "out"
    tendon_cli("report", "review", str(f), "--out", str(out), "--no-pdf")
    html = (out / "review-rank1.html").read_text()
    assert "Verdict: NOT controllable." in html and "rank(A) = 1 &lt; n = 2" in html
    assert "the report stops after the structure section" in html
    # The drawings of the finger and its routing only: no ellipse, polytope or map.
    assert html.count('<figure class="tendon-figure">') == 2
    assert "Figure 1." in html and "Figure 2." in html and "Figure 3." not in html
