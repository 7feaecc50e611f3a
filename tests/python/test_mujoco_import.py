"""`tendon import mujoco`: the design file it writes refers to the model (its
path relative to the file), names the site, joints, tendons and posture, loads
back to MuJoCo's A and J (against central differences of the tendon lengths),
and `tendon report review` renders it: the spatial Example 2 (d = n, the
paper's v_a) and the index finger (d = 3 < n = 4)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from mujoco_helpers import INDEX, INDEX_JOINTS, central_difference, mujoco

import tendon

ROOT = Path(__file__).resolve().parents[2]
SPATIAL = tendon.mujoco_models()["paper_example2_spatial"]


def cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tendon.cli", *args], cwd=cwd,
                          env=dict(os.environ, TENDON_REPO=str(ROOT)), capture_output=True,
                          text=True, timeout=600)


def load(path: Path) -> tendon.Design:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        return tendon.load_design(path)


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    """Both fingers imported into a folder of their own, then reviewed (HTML)."""
    out = tmp_path_factory.mktemp("import")
    r = cli("import", "mujoco", str(SPATIAL), "--site", "tip", "--joints", "j1,j2,j3",
            "--qpos", "90,45,135", "--s-max", "2,2,2,4", "--length-unit", "mm",
            "--out", "designs/ex2.yaml", cwd=out)
    assert r.returncode == 0, r.stderr
    r = cli("import", "mujoco", str(INDEX), "--site", "fingertip", "--joints", ",".join(INDEX_JOINTS),
            "--qpos", "30,10,45,30", "--out", "designs/index.yaml", cwd=out)
    assert r.returncode == 0, r.stderr
    for name in ("ex2", "index"):
        r = cli("report", "review", f"designs/{name}.yaml", "--out", "reports", "--no-pdf", cwd=out)
        assert r.returncode == 0, r.stderr
    return out


def test_the_file_refers_to_the_model(imported):
    doc = yaml.safe_load((imported / "designs" / "ex2.yaml").read_text())
    assert not Path(doc["kinematics"]["file"]).is_absolute()
    assert (imported / "designs" / doc["kinematics"]["file"]).resolve() == SPATIAL.resolve()
    assert doc["kinematics"] == {"model": "mujoco", "file": doc["kinematics"]["file"], "site": "tip",
                                 "joints": ["j1", "j2", "j3"]}
    assert doc["structure_matrix"] == {"from": "mujoco", "tendons": ["s1", "s2", "s3", "s4"]}
    assert doc["configuration"] == {"unit": "deg", "q": [90.0, 45.0, 135.0]}
    assert doc["limits"] == {"s_max": [2.0, 2.0, 2.0, 4.0]}


def test_the_index_file_loads_to_mujocos_moment_arms(imported):
    d = load(imported / "designs" / "index.yaml")
    assert d.tendons == tuple(f"{m}_tendon" for m in ["FDS", "FDP", "EDC", "EIP", "LU", "RI", "UI"])
    assert np.allclose(np.degrees(d.q), [30, 10, 45, 30], rtol=0, atol=1e-9)
    model = mujoco.MjModel.from_xml_path(str(INDEX))
    data = mujoco.MjData(model)
    ids = [model.tendon(t).id for t in d.tendons]
    fd = -central_difference(model, data, INDEX_JOINTS, d.q, lambda x: x.ten_length[ids])
    assert np.abs(d.A - fd).max() <= 1e-6 * np.abs(d.A).max()
    assert d.s_max is not None and d.t_max is not None  # the model's muscles give them


def test_review_of_the_imported_spatial_example2(imported):
    html = (imported / "reports" / "review-ex2.html").read_text()
    assert re.search(r"v<sub>a</sub> = 7\.698004 mm/s", html)  # 40 / (3 sqrt 3), the paper's
    assert "Table 2b." in html and "Figure 2b." in html and "Figure 2c." in html
    assert "125 of 125" in html


def test_review_of_the_imported_index_finger(imported):
    html = (imported / "reports" / "review-index.html").read_text().replace("<wbr>", "").replace("<wbr/>", "")  # break hints in names
    assert "Table 2b." in html and "sign change: RI_tendon at mcp_flexion" in html
    assert "233 of 625" in html


@pytest.mark.parametrize("args, message", [
    (["--site", "tp", "--joints", "j1,j2,j3"], "site 'tp' not found; sites in the model: tip, "),
    (["--site", "tip", "--joints", "j1,,j3"], "--joints 'j1,,j3': expected names separated by commas"),
    (["--site", "tip", "--joints", "j1,j2,j3", "--qpos", "90,x,1"], "--qpos '90,x,1': expected numbers"),
    (["--site", "tip", "--joints", "j1,j2,j3", "--qpos", "90,45"], "q must be 3 joint values"),
])
def test_bad_arguments_are_one_line(tmp_path, args, message):
    r = cli("import", "mujoco", str(SPATIAL), *args, "--out", "x.yaml", cwd=tmp_path)
    assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "x.yaml").exists()


def test_an_existing_file_needs_force(tmp_path):
    (tmp_path / "x.yaml").write_text("keep")
    args = ["import", "mujoco", str(SPATIAL), "--site", "tip", "--joints", "j1,j2,j3", "--out", "x.yaml"]
    r = cli(*args, cwd=tmp_path)
    assert r.returncode == 2 and "pass --force" in r.stderr
    assert (tmp_path / "x.yaml").read_text() == "keep"
    assert cli(*args, "--force", cwd=tmp_path).returncode == 0
