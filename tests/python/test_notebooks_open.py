"""The report notebooks open and run as they are in a notebook front end
(JupyterLab with jupytext): executed by nbclient from the notebooks/ folder,
with ipykernel's own inline matplotlib backend, each runs to its end, and its
results show as HTML; the parameters cell is the first code cell."""

from __future__ import annotations

from pathlib import Path

import pytest

jupytext = pytest.importorskip("jupytext", reason="the reports extra is not installed")
nbclient = pytest.importorskip("nbclient", reason="the reports extra is not installed")

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


@pytest.mark.parametrize("name", ["paper", "review"])
def test_a_report_notebook_runs_where_jupyterlab_runs_it(name, monkeypatch):
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's own default, as in JupyterLab
    monkeypatch.delenv("TENDON_REPO", raising=False)
    nb = jupytext.read(NOTEBOOKS / f"{name}.py")
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert "parameters" in code[0].metadata.get("tags", [])
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(NOTEBOOKS)}}).execute()
    errors = [o for c in nb.cells for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert errors == []
    html = [o["data"]["text/html"] for c in nb.cells for o in c.get("outputs", [])
            if "text/html" in o.get("data", {})]
    assert sum('<figure class="tendon-figure"><svg' in h for h in html) >= 5
