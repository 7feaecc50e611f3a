"""Design sweeps on Dask: same numbers as a serial loop, resume
after a kill, failed designs reported while the rest finishes, and the CLI
against a scheduler and two workers started here as separate processes."""

from __future__ import annotations

import itertools
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml

import tendon
from tendon.cli import main as cli_main
from tendon.cli import resolve_design
from tendon.design_file import load_design
from tendon.sweeps import load_sweep, parse_sweep

BIN = Path(sys.executable).parent
S3 = np.sqrt(3)

# 12 designs (2 x 3 x 2) of Example 1's finger, 4 blocks of 3, 15 x 20 grid.
SMALL = {
    "name": "small",
    "base": "paper_example1_k1",
    "parameters": [
        {"target": "radius[0][0]", "values": [1.8, "4/sqrt(3)"]},
        {"target": "radius[*][1]", "range": {"from": 1.5, "to": 2.5, "num": 3}},
        {"target": "s_max[1]", "values": [1, 2]},
    ],
    "grid": {"unit": "deg", "lower": [-30, 10], "upper": [90, 170], "steps": [15, 20]},
    "compute": {"threshold": 0.5},
    "rank": {"by": "va_mean", "top": 3},
    "block_size": 3,
}

# 6 designs, 3 blocks of 2; s_max[0] = -1 is an invalid limit (designs 2 and 3, block 1).
FAILING = {
    "name": "failing",
    "base": "paper_example1_k1",
    "parameters": [
        {"target": "s_max[0]", "values": [1, -1, 2]},
        {"target": "radius[0][0]", "values": [2, 2.5]},
    ],
    "grid": {"unit": "deg", "lower": [-30, 10], "upper": [90, 170], "steps": [10, 10]},
    "block_size": 2,
}

# Example 2's finger: 24 blocks of 12 designs over a 34^3 grid (~0.5 s on 2 idle cores), long enough to
# be stopped midway.
LONG = {
    "name": "long",
    "base": "paper_example2",
    "parameters": [
        {"target": "radius[0][0]", "range": {"from": 1.2, "to": 2.4, "num": 24}},
        {"target": "s_max[3]", "range": {"from": 2, "to": 5, "num": 12}},
    ],
    "grid": {"steps": 34},
    "compute": {"threshold": 1.0},
    "block_size": 12,
}


def write(tmp_path: Path, data: dict, name: str = "sweep.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def columns(table) -> dict[str, np.ndarray]:
    """The API returns a DataFrame with pandas installed, else a dict of arrays."""
    if isinstance(table, dict):
        return table
    return {c: table[c].to_numpy() for c in table.columns}


def read_results(out: Path) -> dict[str, np.ndarray]:
    t = pq.read_table(out / "results.parquet")
    return {c: np.array(t.column(c).to_pylist()) for c in t.column_names}


def assert_same(a: dict, b: dict) -> None:
    assert list(a) == list(b)
    for c in a:
        x, y = np.asarray(a[c]), np.asarray(b[c])
        if x.dtype.kind == "f":
            np.testing.assert_array_equal(x, y, err_msg=c)  # NaN == NaN here
        else:
            assert x.tolist() == y.tolist(), c


def serial_small() -> list[dict]:
    """SMALL computed independently: per-configuration calls in a Python loop."""
    base = load_design(resolve_design("paper_example1_k1"))
    model = tendon.Model(base.kinematics)
    g0 = np.linspace(np.radians(-30), np.radians(90), 15)
    g1 = np.linspace(np.radians(10), np.radians(170), 20)
    Js = [model.jacobian(q) for q in itertools.product(g0, g1)]
    rows = []
    for r00, r1, s1 in itertools.product([1.8, 4 / S3], np.linspace(1.5, 2.5, 3), [1.0, 2.0]):
        A = base.A.copy()
        A[0, 0] = r00
        A[1, 1], A[2, 1] = r1, -r1  # base signs + and -
        s = base.s_max.copy()
        s[1] = s1
        va = np.array([tendon.dexterous_velocity(A, J, s) for J in Js])
        J0 = model.jacobian(base.q)
        iso = tendon.isotropy(A, J0)
        rows.append({
            "radius[0][0]": r00, "radius[*][1]": r1, "s_max[1]": s1,
            "controllable": tendon.structure_report(A).controllable,
            "va_min": va.min(), "va_mean": va.mean(), "va_max": va.max(),
            "share_above": np.mean(va > 0.5),
            "va_work": tendon.dexterous_velocity(A, J0, s),
            "isotropy_residual": iso.residual, "c": iso.c,
        })
    return rows


def check_small(cols: dict[str, np.ndarray]) -> None:
    ref = serial_small()
    assert cols["design"].tolist() == list(range(12))
    assert cols["block"].tolist() == [i // 3 for i in range(12)]
    assert all(e == "" for e in cols["error"])
    for i, r in enumerate(ref):
        for key, want in r.items():
            got = cols[key][i]
            if isinstance(want, (bool, np.bool_)):
                assert bool(got) == bool(want), (i, key)
            else:
                assert got == pytest.approx(want, rel=1e-9, abs=1e-12), (i, key)


# ---------------------------------------------------------------- local cluster

def test_local_cluster_matches_serial_loop(tmp_path):
    res = tendon.sweep(write(tmp_path, SMALL), out=tmp_path / "out", workers=2)
    cols = columns(res)
    check_small(cols)
    assert_same(read_results(tmp_path / "out"), cols)
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert manifest["complete"] and sorted(manifest["blocks"]) == ["0", "1", "2", "3"]
    # the in-process path (workers=0) gives the same table
    assert_same(columns(tendon.sweep(write(tmp_path, SMALL), workers=0)), cols)


def test_the_sweep_extra_gives_a_dataframe(tmp_path):
    """pandas is in the sweep extra, so the README's promise holds: a DataFrame,
    one row per design, in design order."""
    import pandas as pd

    res = tendon.sweep(write(tmp_path, SMALL), workers=0)
    assert isinstance(res, pd.DataFrame)
    assert res["design"].tolist() == list(range(12))
    check_small(columns(res))


def test_isotropic_design_is_found(tmp_path):
    """A_k1 (radius 4/sqrt(3), 2) at (30, 135) deg is isotropic with c = 2.5."""
    cols = columns(tendon.sweep(write(tmp_path, SMALL), workers=0))
    i = int(np.argmin(cols["isotropy_residual"]))
    assert cols["radius[0][0]"][i] == pytest.approx(4 / S3) and cols["radius[*][1]"][i] == 2.0
    assert cols["isotropy_residual"][i] < 1e-9 and cols["c"][i] == pytest.approx(2.5)


def test_best_configuration_per_design(tmp_path):
    """compute.best_configuration: tendon.best_configuration over the grid's box."""
    data = dict(SMALL, parameters=SMALL["parameters"][:1], block_size=1,
                compute={"best_configuration": True, "seed": 3})
    path = write(tmp_path, data)
    cols = columns(tendon.sweep(path, workers=0))
    spec = load_sweep(path)
    base = load_design(resolve_design("paper_example1_k1"))
    for i, r00 in enumerate([1.8, 4 / S3]):
        A = base.A.copy()
        A[0, 0] = r00
        b = tendon.best_configuration(base.kinematics, A, base.s_max, spec.grid.lower,
                                      spec.grid.upper, seed=3)
        assert cols["va_best"][i] == b.v_a and cols["best_evaluations"][i] == b.evaluations
        assert [cols[f"q_best[{j}]"][i] for j in range(2)] == b.q.tolist()
        assert cols["va_best"][i] >= 0.99 * cols["va_max"][i]  # no worse than the 15 x 20 grid


# ---------------------------------------------------------------- kill and resume

def _start(args: list[str], **kw) -> subprocess.Popen:
    return subprocess.Popen([str(BIN / "tendon"), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True, **kw)


def _committed(out: Path) -> dict:
    try:
        return json.loads((out / "manifest.json").read_text())["blocks"]
    except (OSError, ValueError, KeyError):
        return {}


def _stop_after(proc: subprocess.Popen, out: Path, blocks: int, sig: int) -> tuple[str, str]:
    """Send ``sig`` to the sweep's process group once ``blocks`` blocks are committed."""
    while len(_committed(out)) < blocks and proc.poll() is None:
        time.sleep(0.005)
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass
    stdout, stderr = proc.communicate(timeout=120)
    if sig == signal.SIGKILL:
        return stdout, stderr
    try:  # anything of the group still alive after a graceful stop
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    return stdout, stderr


def _parts_intact(out: Path) -> None:
    """Every visible part file is whole; the manifest parses."""
    json.loads((out / "manifest.json").read_text())
    for p in (out / "parts").glob("block-*.parquet"):
        pq.read_table(p)


def test_killed_sweep_resumes_with_identical_results(tmp_path):
    path = write(tmp_path, LONG)
    spec = load_sweep(path)
    assert spec.n_blocks == 24
    out = tmp_path / "out"

    # 1. SIGTERM after 2 blocks: a clean stop, status 143, finished blocks kept
    proc = _start(["sweep", str(path), "--out", str(out), "--workers", "2"])
    _, err = _stop_after(proc, out, 2, signal.SIGTERM)
    assert proc.returncode == 143, err
    assert "--resume" in err
    first = _committed(out)
    assert 2 <= len(first) < 24
    assert not (out / "results.parquet").exists()
    _parts_intact(out)
    stamps = {b: (out / e["file"]).stat().st_mtime_ns for b, e in first.items()}

    # 2. resume, then SIGKILL (no chance to clean up) after 2 more blocks
    proc = _start(["sweep", str(path), "--out", str(out), "--workers", "2", "--resume"])
    _stop_after(proc, out, len(first) + 2, signal.SIGKILL)
    assert proc.returncode == -signal.SIGKILL
    second = _committed(out)
    assert len(first) + 2 <= len(second) < 24
    assert not (out / "results.parquet").exists()
    _parts_intact(out)

    # 3. resume to the end: only the unfinished blocks are computed
    done = subprocess.run([str(BIN / "tendon"), "sweep", str(path), "--out", str(out),
                           "--workers", "2", "--resume"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert f"{len(second)} of 24 blocks already done, computing {24 - len(second)}" in done.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["complete"] and len(manifest["runs"]) == 3
    runs = {int(b): e["run"] for b, e in manifest["blocks"].items()}
    assert {b for b, r in runs.items() if r == 0} == {int(b) for b in first}
    assert {b for b, r in runs.items() if r <= 1} == {int(b) for b in second}
    for b, stamp in stamps.items():  # blocks of the first run were not rewritten
        assert (out / first[b]["file"]).stat().st_mtime_ns == stamp
    assert not list(out.rglob(".*.tmp-*"))

    # identical to an uninterrupted run, in this process
    assert_same(read_results(out), columns(tendon.sweep(spec, workers=0)))
    assert "best 10 of 288 designs by va_min" in done.stdout


def test_resume_refuses_another_sweep(tmp_path):
    out = tmp_path / "out"
    tendon.sweep(write(tmp_path, FAILING), out=out, workers=0)
    with pytest.raises(tendon.TendonError, match="already holds a sweep"):
        tendon.sweep(write(tmp_path, FAILING), out=out, workers=0)
    changed = dict(FAILING, grid=dict(FAILING["grid"], steps=[10, 11]))
    with pytest.raises(tendon.TendonError, match="different sweep"):
        tendon.sweep(write(tmp_path, changed), out=out, workers=0, resume=True)
    # resuming a finished sweep computes nothing and returns the same table
    again = columns(tendon.sweep(write(tmp_path, FAILING), out=out, workers=0, resume=True))
    assert_same(again, read_results(out))


# ---------------------------------------------------------------- separate scheduler + workers

@pytest.fixture(scope="module")
def dask_cluster(tmp_path_factory):
    """`dask scheduler` and two `dask worker` processes on 127.0.0.1 (ports
    chosen by the OS), stopped afterwards."""
    from distributed import Client

    d = tmp_path_factory.mktemp("dask")
    sched_file = d / "scheduler.json"
    procs = [subprocess.Popen([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(sched_file)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=d)]
    try:
        while not sched_file.exists() and procs[0].poll() is None:
            time.sleep(0.05)
        assert procs[0].poll() is None, "dask scheduler did not start"
        for i in range(2):
            procs.append(subprocess.Popen(
                [str(BIN / "dask"), "worker", "--scheduler-file", str(sched_file), "--host",
                 "127.0.0.1", "--nthreads", "1", "--no-nanny", "--no-dashboard",
                 "--local-directory", str(d / f"w{i}")],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=d))
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        with Client(address, timeout="60s") as c:
            c.wait_for_workers(2, timeout=120)
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_cli_against_running_scheduler(tmp_path, dask_cluster):
    out = tmp_path / "out"
    r = subprocess.run([str(BIN / "tendon"), "sweep", str(write(tmp_path, SMALL)), "--scheduler",
                        dask_cluster, "--out", str(out), "--review-best", "--no-pdf"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"connected to {dask_cluster} (2 worker(s))" in r.stderr
    assert "sweep: 4/4 blocks" in r.stderr
    cols = read_results(out)
    check_small(cols)
    # ranking by va_mean, printed, and the winner written as a valid design file
    order = np.lexsort((cols["design"], -cols["va_mean"]))[:3]
    lines = r.stdout.splitlines()
    head = next(i for i, s in enumerate(lines) if s.startswith("best 3 of 12 designs by va_mean"))
    assert [int(s.split()[1]) for s in lines[head + 2: head + 5]] == cols["design"][order].tolist()
    best = load_design(out / "best.yaml")
    w = int(order[0])
    assert best.A[0, 0] == pytest.approx(cols["radius[0][0]"][w])
    assert best.A[2, 1] == pytest.approx(-cols["radius[*][1]"][w])
    assert best.s_max[1] == cols["s_max[1]"][w]
    assert tendon.dexterity_map(best.kinematics, best.A, best.s_max, best.q.reshape(1, -1)).v_a[0] \
        == cols["va_work"][w]


def test_failing_designs_reported_others_finish(tmp_path, dask_cluster):
    out = tmp_path / "out"
    r = subprocess.run([str(BIN / "tendon"), "sweep", str(write(tmp_path, FAILING)), "--scheduler",
                        dask_cluster, "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 1, r.stderr
    for d, radius in ((2, 2), (3, 2.5)):
        assert (f"FAILED design {d} (s_max[0]=-1, radius[0][0]={radius:g}): tendon speed limit "
                "s_max[0] = -1 must be > 0 (no s_min given: the limits are [-s_max, s_max])") in r.stderr
    assert "2 design(s) and 0 block(s) failed" in r.stderr
    cols = read_results(out)
    assert cols["design"].tolist() == list(range(6))
    bad = cols["error"] != ""
    assert bad.tolist() == [False, False, True, True, False, False]
    assert np.isnan(cols["va_min"][bad]).all() and np.isfinite(cols["va_min"][~bad]).all()
    ref = columns(tendon.sweep(write(tmp_path, FAILING), workers=0))
    assert_same(cols, ref)
    assert "best 4 of 6 designs" in r.stdout and "2 failed designs not ranked" in r.stdout


# ---------------------------------------------------------------- the sweep file

@pytest.mark.parametrize("change, key", [
    ({"base": None}, "'base'"),
    ({"base": "no_such_design"}, "'base'"),
    ({"parameters": [{"target": "radius[9][0]", "values": [1]}]}, "'parameters[0].target'"),
    ({"parameters": [{"target": "radius[0][1]", "values": [1]}]}, "'parameters[0].target'"),
    ({"parameters": [{"target": "radius[0][0]", "values": [0.5, -1]}]}, "'parameters[0].values'"),
    ({"parameters": [{"target": "pulley", "values": [1]}]}, "'parameters[0].target'"),
    ({"parameters": [{"target": "s_max[0]", "values": [1], "range": {"from": 1, "to": 2, "num": 2}}]},
     "'parameters[0]'"),
    ({"parameters": [{"target": "s_max[0]", "range": {"from": 1, "to": 2}}]}, "'parameters[0].range'"),
    ({"parameters": [{"target": "s_max[0]", "values": [1]}, {"target": "s_max[*]", "values": [1]}]},
     "'parameters[1].target'"),
    ({"parameters": [{"target": "lengths[2]", "values": [1]}]}, "'parameters[0].target'"),
    ({"parameters": [{"target": "structure_matrix[0]", "values": [[1, 0]]},
                     {"target": "radius[0][0]", "values": [1]}]}, "'parameters[1].target'"),
    ({"combine": "zip"}, "'combine'"),
    ({"grid": {"unit": "deg", "lower": [0, 0], "upper": [90, 90], "steps": 0}}, "'grid.steps'"),
    ({"grid": {"lower": [0, 0], "upper": [90, 90], "steps": 3}}, "'grid.unit'"),
    ({"grid": {"unit": "deg", "lower": [0, 0, 0], "upper": [90, 90], "steps": 3}}, "'grid.lower'"),
    ({"compute": {"treshold": 1}}, "'compute.treshold'"),
    ({"compute": {"working_configuration": {"unit": "deg", "q": [1]}}},
     "'compute.working_configuration.q'"),
    ({"rank": {"by": "speed"}}, "'rank.by'"),
    ({"block_size": 0}, "'block_size'"),
])
def test_bad_sweep_file_names_the_key(change, key):
    data = {k: v for k, v in {**SMALL, **change}.items() if v is not None}
    with pytest.raises(tendon.TendonError) as e:
        parse_sweep(data, "s.yaml")
    msg = str(e.value)
    assert msg.startswith("s.yaml: ") and key in msg and "\n" not in msg


GRID = {"unit": "deg", "lower": [0, 0], "upper": [90, 90]}


@pytest.mark.parametrize("change, message", [
    ({"grid": {**GRID, "steps": [3, 0]}}, "key 'grid.steps[1]': expected a positive integer, got 0"),
    ({"grid": {**GRID, "steps": [3, 3, 3]}},
     "key 'grid.steps': expected a positive integer or a list of 2 of them, got 3 entries"),
    ({"grid": {**GRID, "steps": "3"}},
     "key 'grid.steps': expected a positive integer or a list of 2 of them, got '3'"),
    ({"grid": {"unit": "deg", "lower": [0, 90], "upper": [90, 0], "steps": 3}},
     "key 'grid.lower[1]': must not exceed grid.upper[1]"),
    ({"block_size": -1}, "key 'block_size': expected a positive integer or 'auto', got -1"),
    ({"block_size": True}, "key 'block_size': expected a positive integer or 'auto', got True"),
    ({"parameters": [{"target": "s_max[0]", "range": {"from": 1, "to": 2}}]},
     "key 'parameters[0].range': give exactly one of 'num' (points, ends included) or 'step' "
     "(their spacing)"),
    ({"parameters": [{"target": "s_max[0]", "range": {"from": 1, "to": 2, "num": 0}}]},
     "key 'parameters[0].range.num': expected a positive integer, got 0"),
    ({"parameters": [{"target": "s_max[0]"}]},
     "key 'parameters[0]': give exactly one of 'values' (a list) or 'range' ({from, to, num} or "
     "{from, to, step})"),
    ({"combine": "all"}, "key 'combine': must be 'product' or 'zip', got 'all'"),
    ({"compute": {"seed": -1}}, "key 'compute.seed': expected a non-negative integer, got -1"),
    ({"compute": {"best_configuration": "yes"}},
     "key 'compute.best_configuration': expected true or false, got 'yes'"),
    ({"compute": {"working_configuration": {"unit": "grad", "q": [1, 2]}}},
     "key 'compute.working_configuration.unit': angle unit must be 'deg' or 'rad', got 'grad'"),
    ({"rank": {"order": "up"}}, "key 'rank.order': must be 'descending' or 'ascending', got 'up'"),
    ({"rank": {"top": 0}}, "key 'rank.top': expected a positive integer, got 0"),
    ({"name": ["x"]}, "key 'name': expected text, got ['x']"),
])
def test_sweep_files_are_read_by_the_design_files_rules(change, message):
    """The checks sweep files share with design files (tendon.validation), with their messages."""
    with pytest.raises(tendon.TendonError) as e:
        parse_sweep({**SMALL, **change}, "s.yaml")
    assert str(e.value) == f"s.yaml: {message}"
    assert e.value.code == tendon.errors.Status.INVALID_ARGUMENT


def test_parameters_make_the_design(tmp_path):
    spec = parse_sweep({"base": "paper_example1_k1", "grid": {"steps": 2}, "parameters": [
        {"target": "s_min[1]", "values": [-0.5]},
        {"target": "s_max[0]", "values": [3]},
        {"target": "structure_matrix[1]", "values": [[-1, "sqrt(2)"]]},
        {"target": "radius[2][1]", "values": [1.5]},
        {"target": "lengths[0]", "values": [12]}]})
    (kind, lengths), A, s_max, s_min = spec.design(0)
    assert kind == "planar" and lengths.tolist() == [12, 10 / np.sqrt(2)]
    assert s_max.tolist() == [3, 1, 1] and s_min.tolist() == [-3, -0.5, -1]
    assert A.tolist() == [[4 / S3, 0], [-1, np.sqrt(2)], [-2 / S3, -1.5]]
    again = load_design(write(tmp_path, spec.design_dict(0), "design.yaml"))
    assert again.A.tolist() == A.tolist() and again.s_min.tolist() == s_min.tolist()


def test_csv_parts_when_pyarrow_is_absent(tmp_path):
    """The CSV fallback of the part files round-trips every column exactly."""
    from tendon.sweeps.store import read_table, write_table

    cols = columns(tendon.sweep(write(tmp_path, FAILING), workers=0))
    dtypes = {"design": "int64", "block": "int64", "error": "str", "controllable": "bool"}
    dtypes.update({c: "float64" for c in cols if c not in dtypes})
    write_table(tmp_path / "t.csv", cols, "csv")
    assert_same(read_table(tmp_path / "t.csv", "csv", dtypes), cols)


def test_grid_from_joint_limits_and_cli_error(tmp_path, capsys):
    spec = parse_sweep({"base": "paper_example2", "parameters": [], "grid": {"steps": [3, 4, 5]}})
    base = load_design(resolve_design("paper_example2"))
    assert spec.n_designs == 1 and spec.grid.size == 60
    Q = spec.grid.points(0, 60)
    np.testing.assert_allclose(Q[0], base.q_min)
    np.testing.assert_allclose(Q[-1], base.q_max)
    bad = write(tmp_path, dict(SMALL, rank={"by": "speed"}))
    assert cli_main(["sweep", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "key 'rank.by'" in err


def test_singular_configurations_are_left_out_of_the_worst_case_and_counted():
    """A grid through the straight finger (q2 = 0 and 180 deg: J singular, v_a = 0
    for every radius) no longer gives va_min = 0 for every design: va_min and
    va_mean are over the regular configurations (singularity by numpy's rank of
    J, v_a by per-configuration calls), singular_configurations counts the rest."""
    data = {**SMALL, "grid": {"unit": "deg", "lower": [-30, 0], "upper": [90, 180], "steps": [5, 9]},
            "compute": {}, "rank": {"by": "va_min", "top": 3}}
    cols = columns(tendon.sweep(data, workers=0))
    base = load_design(resolve_design("paper_example1_k1"))
    model = tendon.Model(base.kinematics)
    Q = list(itertools.product(np.radians(np.linspace(-30, 90, 5)), np.radians(np.linspace(0, 180, 9))))
    Js = [model.jacobian(q) for q in Q]
    regular = np.array([np.linalg.matrix_rank(J, tol=1e-9 * np.abs(J).max()) == 2 for J in Js])
    assert regular.sum() == 5 * 7  # q2 = 0 and q2 = 180 deg are singular
    for k, (r00, r1, s1) in enumerate(itertools.product([1.8, 4 / S3], np.linspace(1.5, 2.5, 3), [1.0, 2.0])):
        A = base.A.copy()
        A[0, 0] = r00
        A[1, 1], A[2, 1] = r1, -r1
        s = base.s_max.copy()
        s[1] = s1
        va = np.array([tendon.dexterous_velocity(A, J, s) for J in Js])
        assert np.all(va[~regular] == 0)
        assert cols["singular_configurations"][k] == 10
        assert cols["va_min"][k] == pytest.approx(va[regular].min(), rel=1e-12) and cols["va_min"][k] > 0
        assert cols["va_mean"][k] == pytest.approx(va[regular].mean(), rel=1e-12)
        assert cols["va_max"][k] == pytest.approx(va.max(), rel=1e-12)
