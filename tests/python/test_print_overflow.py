"""The printed reports have no box whose content is wider than the box: such a
box prints a scrollbar under it (the output area scrolls on screen) and cuts
its content at the right edge.

Each report's HTML is laid out by headless Chromium (driven as in test_views:
``--dump-dom`` on a copy of the page with a probe script) as it prints it: the
copy the PDF is printed from (views.without_views), its ``@media print`` rules
made unconditional and its screen-only rules void, in a window as wide as the
A4 text column (184 mm)."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest

from tendon.reporting import views

from test_reports import tendon_cli
from test_review_shapes import PLANAR_3R
from test_views import _chromium

#: The A4 text width, 210 mm less the 13 mm margins of the template's @page, in CSS px.
TEXT_WIDTH_PX = round((210 - 2 * 13) / 25.4 * 96)

#: Put first in the page's head: once the page (and MathJax) has settled, lists
#: every table, pre and div whose content is wider than its box.
PROBE = """<script>
window.addEventListener('load',function(){setTimeout(function(){
  var wide=[];
  document.querySelectorAll('table, pre, div').forEach(function(e){
    if(e.scrollWidth>e.clientWidth+1 && e.clientWidth>0)
      wide.push(e.tagName.toLowerCase()+'.'+(e.className||'')+' '+e.scrollWidth+'>'+e.clientWidth+
                ': '+e.textContent.replace(/\\s+/g,' ').trim().slice(0,70));});
  document.documentElement.setAttribute('data-wide',JSON.stringify(wide));},4000)});
</script>"""


def as_printed(html: str) -> str:
    """The page the PDF is printed from, with print media emulated: ``@media
    print`` applies, ``@media screen`` does not (``tv`` matches no browser)."""
    page = views.without_views(html)
    page = re.sub(r"@media\s+print\b", "@media all", page)
    page = re.sub(r"@media\s+(only\s+)?screen\b", "@media tv", page)
    at = page.index("<head>") + len("<head>")
    return page[:at] + PROBE + page[at:]


def wider_than_their_box(html_path: Path, tmp_path: Path) -> list[str]:
    """Each element of the printed page whose content overflows its box."""
    probe = tmp_path / f"print-{html_path.stem}.html"
    probe.write_text(as_printed(html_path.read_text()))
    cmd = [_chromium(), "--headless", "--no-sandbox", "--disable-gpu",
           "--disable-background-networking", "--no-first-run",
           f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=30000",
           f"--window-size={TEXT_WIDTH_PX},1000", "--hide-scrollbars", "--dump-dom", probe.as_uri()]
    dom = subprocess.run(cmd, capture_output=True, text=True, timeout=240).stdout
    found = re.search(r'data-wide="([^"]*)"', dom)
    assert found, "the probe did not run: " + dom[:200]
    return json.loads(found.group(1).replace("&quot;", '"').replace("&gt;", ">").replace("&amp;", "&"))


needs_chromium = pytest.mark.skipif(_chromium() is None, reason="chromium is not installed")


@needs_chromium
def test_probe_finds_a_table_wider_than_the_page(tmp_path):
    """The check itself: a report page with one table too wide for A4 fails it."""
    row = "".join(f"<td>{'x' * 30}{k}</td>" for k in range(8))
    page = (f"<html><head></head><body><div class='jp-OutputArea-output' style='overflow-x:auto'>"
            f"<table><tr>{row}</tr></table></div></body></html>")
    (tmp_path / "wide.html").write_text(page)
    wide = wider_than_their_box(tmp_path / "wide.html", tmp_path)
    assert len(wide) == 1 and wide[0].startswith("div.jp-OutputArea-output")


#: 2n = 6 tendons, an antagonistic pair per joint group, for PLANAR_3R's kinematics.
SIX_TENDONS = """structure_matrix:
  - [5, 0, 0]
  - [-5, 0, 0]
  - [4, 4, 0]
  - [-4, -4, 0]
  - [3, 3, 3]
  - [-3, -3, -3]
limits: {s_max: [10, 10, 10, 10, 10, 10]}
joint_limits: {unit: deg, lower: [0, 0, 0], upper: [90, 100, 80]}
"""


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """compare (a planar 3R with 2n = 6 tendons and one with n + 1 = 4, both named
    by long file paths, finger4, Example 1) and the reviews of finger4 and both 3Rs."""
    out = tmp_path_factory.mktemp("overflow")
    deep = out / "a folder with a long name" / "of designs to compare"
    deep.mkdir(parents=True)
    six = deep / "planar_3r_six_tendons_antagonistic.yaml"
    six.write_text(PLANAR_3R.split("structure_matrix:")[0] + SIX_TENDONS)
    four = deep / "planar_3r_four_tendons.yaml"
    four.write_text(PLANAR_3R)
    tendon_cli("report", "compare", str(six), str(four), "finger4", "paper_example1_k1",
               "--out", str(out), "--no-pdf", "-p", "map_points=5")
    tendon_cli("report", "review", "finger4", "--out", str(out), "--no-pdf", "-p", "map_points=5")
    tendon_cli("report", "review", str(six), "--out", str(out), "--no-pdf", "-p", "map_points=5")
    tendon_cli("report", "review", str(four), "--out", str(out), "--no-pdf", "-p", "map_points=5")
    return out


@needs_chromium
@pytest.mark.parametrize("page", ["compare", "review-finger4",
                                  "review-planar_3r_six_tendons_antagonistic",
                                  "review-planar_3r_four_tendons"])
def test_no_printed_box_is_wider_than_its_content_allows(rendered, tmp_path, page):
    assert wider_than_their_box(rendered / f"{page}.html", tmp_path) == []
