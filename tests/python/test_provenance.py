"""The "How this report was made" block and reproducible renders: the C API's
build information, the provenance pieces, and two renders of one checkout
giving the same HTML bytes."""

from __future__ import annotations

import hashlib
import re
import subprocess
from pathlib import Path

import pytest

import tendon
from tendon.reporting import provenance as P
from tendon.reporting import render as R

from test_reports import ROOT, tendon_cli


def head() -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True,
                          text=True, check=True).stdout.strip()


def test_build_info_names_the_libraries_it_was_built_with():
    info = tendon.build_info()
    assert list(info) == ["libtendon", "eigen", "ipopt", "nlopt"]
    assert info["libtendon"] == tendon.__version__
    for name in ("eigen", "ipopt", "nlopt"):
        assert re.fullmatch(r"\d+\.\d+(\.\d+)?", info[name]), (name, info[name])
    eigen = Path("/usr/include/eigen3/Eigen/src/Core/util/Macros.h")
    if eigen.exists():
        parts = [re.search(rf"#define EIGEN_{k}_VERSION (\d+)", eigen.read_text()).group(1)
                 for k in ("WORLD", "MAJOR", "MINOR")]
        assert info["eigen"] == ".".join(parts)


def test_commit_is_head_of_the_checkout(monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    c = P.commit(ROOT)
    assert c.sha == head() and len(c.sha) >= 12
    assert c.date and c.date.endswith("UTC")
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "0")
    assert P.commit(ROOT).date == "1970-01-01 00:00:00 UTC"


def test_input_files_hash_shipped_designs_and_repository_files():
    files = P.input_files({"design": "finger4", "printed": "reports/reference/paper_examples.json",
                           "points": 9, "suite": ["paper_example2"]}, ROOT)
    ref = ROOT / "reports/reference/paper_examples.json"
    assert files["reports/reference/paper_examples.json"] == hashlib.sha256(ref.read_bytes()).hexdigest()
    assert files["tendon/designs/finger4.yaml (shipped)"] == P.sha256(
        tendon.builtin_designs()["finger4"])
    assert "tendon/designs/paper_example2.yaml (shipped)" in files and len(files) == 3


def test_regenerate_command_names_the_design_and_the_overrides():
    path = str(tendon.builtin_designs()["finger4"])
    cmd = P.regenerate_command("review", {"design": path, "map_points": 9, "seed": 0}, ROOT,
                               design=path, overrides=["map_points"])
    assert cmd == "tendon report review finger4 -p map_points=9"
    assert P.regenerate_command("nightly", {"suite": ["a", "b"]}, ROOT, overrides=["suite"]) == \
        "tendon report nightly -p 'suite=[a, b]'"
    assert P.regenerate_command("nightly", {"history": "/tmp/h.jsonl"}, ROOT,
                                overrides=["history"]) == "tendon report nightly --history /tmp/h.jsonl"


def test_stable_ids_number_the_cells():
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1"),
                                         nbformat.v4.new_markdown_cell("x")])
    assert [c["id"] for c in R.stable_ids(nb).cells] == ["cell-0", "cell-1"]


@pytest.fixture(scope="module")
def two_reviews(tmp_path_factory):
    outs = []
    for k in range(2):
        out = tmp_path_factory.mktemp(f"repro{k}")
        tendon_cli("report", "review", "finger4", "--out", str(out), "--no-pdf",
                   "-p", "map_points=7")
        outs.append(out / "review-finger4.html")
    return outs


def test_two_renders_give_identical_html(two_reviews):
    a, b = (p.read_bytes() for p in two_reviews)
    assert a == b


def test_provenance_block_of_a_render(two_reviews):
    html = two_reviews[0].read_text()
    block = html[html.index('id="how-this-report-was-made"'):]
    assert head() in block
    info = tendon.build_info()
    for name, label in (("eigen", "Eigen"), ("ipopt", "Ipopt"), ("nlopt", "NLopt")):
        assert f"{label} {info[name]}" in block
    assert f"libtendon</th><td>{info['libtendon']}" in block
    for pkg in P.PACKAGES:
        assert pkg in block
    assert "tendon report review finger4 -p map_points=7" in block
    assert P.sha256(tendon.builtin_designs()["finger4"]) in block
    for name in ("map_points", "map_span_deg", "seed", "design"):
        assert f"<code>{name}</code>" in block
