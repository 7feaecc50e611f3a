"""The README and libtendon/docs/ kept current by the code they quote: the
README's Python example runs as a doctest, the C API page names every entry
point of the header, the design-file and sweep examples load, links resolve."""

from __future__ import annotations

import doctest
import re

import pytest
import yaml

import tendon
from conftest import REPO

README = REPO / "README.md"
DOCS = REPO / "libtendon" / "docs"


def fenced(text: str, lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", text, flags=re.S)


def test_readme_is_read_in_five_minutes():
    assert len(README.read_text().splitlines()) <= 200


def test_readme_python_example_runs_as_a_doctest():
    blocks = [b for b in fenced(README.read_text(), "python") if ">>>" in b]
    assert blocks, "the README has no Python example"
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for i, block in enumerate(blocks):
        test = parser.get_doctest(block, {}, f"README block {i}", str(README), 0)
        result = runner.run(test, out=lambda s: pytest.fail(s))
        assert result.attempted > 0 and result.failed == 0


def test_c_api_page_names_every_entry_point_of_the_header():
    header = (REPO / "libtendon" / "include" / "tendon" / "tendon.h").read_text()
    functions = set(re.findall(r"TENDON_API\s+[\w\s\*]*?\b(tendon_\w+)\s*\(", header))
    assert len(functions) > 15
    page = (DOCS / "c-api.md").read_text()
    missing = sorted(f for f in functions if f not in page)
    assert not missing, f"libtendon/docs/c-api.md does not mention {missing}"


def test_python_api_page_names_every_public_function():
    page = (DOCS / "python-api.md").read_text()
    public = [n for n in tendon.__all__ if n[0].islower() and not n.startswith("__")]
    missing = [n for n in public if f"{n}(" not in page]
    assert not missing, f"libtendon/docs/python-api.md does not mention {missing}"


def test_design_file_example_is_a_valid_design(tmp_path):
    yamls = [b for b in fenced((DOCS / "design-files.md").read_text(), "yaml") if "kinematics:" in b]
    assert yamls
    path = tmp_path / "example.yaml"
    path.write_text(yamls[0])
    d = tendon.load_design(path)
    assert d.A.shape == (4, 3) and tendon.analyze(d)["structure"]["controllable"]


def test_sweep_file_example_parses(tmp_path):
    from tendon.sweeps import parse_sweep

    blocks = [b for b in fenced((DOCS / "sweeps.md").read_text(), "yaml") if "parameters:" in b]
    assert blocks
    spec = parse_sweep(yaml.safe_load(blocks[0]), str(tmp_path / "s.yaml"))
    assert len(spec.parameters) == 3


@pytest.mark.parametrize("page", [README, *sorted(DOCS.glob("*.md"))], ids=lambda p: p.name)
def test_relative_links_resolve(page):
    for target in re.findall(r"\]\(([^)#]+)\)", page.read_text()):
        if "://" not in target:
            assert (page.parent / target).exists(), f"{page.name} links to missing {target}"


def test_readme_names_every_report():
    from tendon.reporting.command import REPORTS
    row = next(line for line in README.read_text().splitlines() if "(libtendon/docs/reports.md)" in line)
    missing = [r for r in REPORTS if r not in row]
    assert not missing, f"the README's reports row does not name `tendon report {missing}`"
