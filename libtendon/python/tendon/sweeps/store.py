"""The on-disk state of a sweep: one part file per finished block and a
manifest, each written to a temporary name and renamed into place, so a sweep
stopped at any moment (even by SIGKILL) leaves only whole files and resumes
from the blocks the manifest lists.

    OUT/manifest.json          what the sweep is (fingerprint) and which blocks are done
    OUT/parts/block-000007.parquet
    OUT/results.parquet        all blocks, one row per design, written at the end

Parquet via pyarrow; CSV (same names, .csv) when pyarrow is not installed.
"""

from __future__ import annotations

import csv
import json
import os
import socket
import time
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import TendonError
from .spec import SweepSpec

MANIFEST_FORMAT = "tendon-sweep/1"


def have_pyarrow() -> bool:
    try:
        import pyarrow  # noqa: F401
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        return False
    return True


def _dtype(a: np.ndarray) -> str:
    if a.dtype == bool:
        return "bool"
    if a.dtype.kind in "iu":
        return "int64"
    if a.dtype.kind == "f":
        return "float64"
    return "str"


def _fsync_write(path: Path, write: Any) -> None:
    """write(tmp_path) then fsync and atomically rename onto ``path``."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        write(tmp)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    try:  # make the rename itself durable
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass


def write_table(path: Path, cols: dict[str, np.ndarray], fmt: str) -> None:
    if fmt == "parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        arrays = {c: (pa.array([str(x) for x in v], type=pa.string()) if _dtype(v) == "str"
                      else pa.array(v)) for c, v in cols.items()}
        _fsync_write(path, lambda p: pq.write_table(pa.table(arrays), p))
        return

    def write_csv(p: Path) -> None:
        with open(p, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(list(cols))
            kinds = [_dtype(v) for v in cols.values()]
            for i in range(len(next(iter(cols.values()))) if cols else 0):
                row = []
                for kind, v in zip(kinds, cols.values()):
                    x = v[i]
                    row.append(repr(float(x)) if kind == "float64" else
                               ("true" if x else "false") if kind == "bool" else str(x))
                w.writerow(row)

    _fsync_write(path, write_csv)


def read_table(path: Path, fmt: str, dtypes: dict[str, str]) -> dict[str, np.ndarray]:
    if fmt == "parquet":
        import pyarrow.parquet as pq

        t = pq.read_table(path)
        out = {}
        for c in t.column_names:
            v = t.column(c).to_pylist()
            out[c] = np.array(v, dtype=object if dtypes.get(c) == "str" else None)
        return out
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = {}
    for j, c in enumerate(header):
        vals = [r[j] for r in body]
        kind = dtypes.get(c, "str")
        if kind == "float64":
            out[c] = np.array([float(x) for x in vals], dtype=np.float64)
        elif kind == "int64":
            out[c] = np.array([int(x) for x in vals], dtype=np.int64)
        elif kind == "bool":
            out[c] = np.array([x == "true" for x in vals], dtype=bool)
        else:
            out[c] = np.array(vals, dtype=object)
    return out


def concat(parts: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    if not parts:
        return {}
    return {c: np.concatenate([p[c] for p in parts]) for c in parts[0]}


class Store:
    """The output folder of one sweep."""

    def __init__(self, out: str | os.PathLike, spec: SweepSpec, resume: bool) -> None:
        self.dir = Path(out)
        self.parts = self.dir / "parts"
        self.spec = spec
        self.manifest_path = self.dir / "manifest.json"
        self.fmt = "parquet" if have_pyarrow() else "csv"
        self.ext = "parquet" if self.fmt == "parquet" else "csv"
        if self.manifest_path.exists():
            if not resume:
                raise TendonError(f"{self.dir}: already holds a sweep (manifest.json); pass --resume "
                                  "to finish it, or choose another --out")
            self.manifest = self._load()
        else:
            if self.dir.exists() and any(self.dir.iterdir()) and not resume:
                raise TendonError(f"{self.dir}: exists and is not empty; choose another --out")
            self.manifest = {
                "format": MANIFEST_FORMAT, "name": spec.name, "source": spec.source,
                "digest": spec.digest, "n_designs": spec.n_designs, "n_blocks": spec.n_blocks,
                "block_size": spec.block_size, "grid_size": spec.grid.size,
                "file_format": self.fmt, "dtypes": {}, "runs": [], "blocks": {}, "complete": False,
            }
        self.parts.mkdir(parents=True, exist_ok=True)
        for stale in list(self.parts.glob(".*.tmp-*")) + list(self.dir.glob(".*.tmp-*")):
            stale.unlink(missing_ok=True)  # from a run that was killed mid-write
        self.run = len(self.manifest["runs"])
        self.manifest["runs"].append({"started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                                      "host": socket.gethostname(), "pid": os.getpid()})
        self.manifest["complete"] = False
        self._save()

    def _load(self) -> dict:
        try:
            m = json.loads(self.manifest_path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise TendonError(f"{self.manifest_path}: unreadable manifest ({exc})") from None
        if m.get("format") != MANIFEST_FORMAT:
            raise TendonError(f"{self.manifest_path}: not a tendon sweep manifest")
        if m.get("digest") != self.spec.digest:
            raise TendonError(f"{self.manifest_path}: was written by a different sweep (sweep file, base "
                              "design, block size or tendon version changed); use another --out")
        if m.get("file_format") != self.fmt:
            raise TendonError(f"{self.manifest_path}: parts are {m.get('file_format')} but this "
                              f"installation writes {self.fmt}")
        return m

    def _save(self) -> None:
        text = json.dumps(self.manifest, indent=1, sort_keys=True)
        _fsync_write(self.manifest_path, lambda p: p.write_text(text))

    def done_blocks(self) -> set[int]:
        """Blocks listed in the manifest whose part file is present."""
        return {int(b) for b, e in self.manifest["blocks"].items() if (self.dir / e["file"]).is_file()}

    def commit(self, block: int, cols: dict[str, np.ndarray], seconds: float) -> None:
        rel = f"parts/block-{block:06d}.{self.ext}"
        if not self.manifest["dtypes"]:
            self.manifest["dtypes"] = {c: _dtype(v) for c, v in cols.items()}
        write_table(self.dir / rel, cols, self.fmt)
        self.manifest["blocks"][str(block)] = {"file": rel, "rows": int(len(cols["design"])),
                                               "run": self.run, "seconds": round(seconds, 6)}
        self._save()

    def read_block(self, block: int) -> dict[str, np.ndarray]:
        e = self.manifest["blocks"][str(block)]
        return read_table(self.dir / e["file"], self.fmt, self.manifest["dtypes"])

    def finish(self, table: dict[str, np.ndarray]) -> Path:
        path = self.dir / f"results.{self.ext}"
        write_table(path, table, self.fmt)
        self.manifest["complete"] = True
        self.manifest["results"] = path.name
        self._save()
        return path
