"""A design file written back with a tool's answer: the design's own document
(kinematics, limits, names as read) with a new structure matrix or working
configuration, every number at full precision (YAML writes each float's
shortest exact repr), so what is read back is the answer bit for bit."""

from __future__ import annotations

import copy
import os
import tempfile
import warnings
from pathlib import Path

import numpy as np
import yaml

from .design_file import Design, load_design
from .errors import TendonError


def write_design(design: Design, out: str | Path, *, A: np.ndarray | None = None,
                 q: np.ndarray | None = None, note: str = "", force: bool = False) -> Design:
    """Writes ``design`` to ``out`` with ``A`` as its structure_matrix and/or
    ``q`` [rad] as its configuration, and returns the design read back.

    The file appears whole or not at all (written beside it, then renamed).
    ``note`` becomes the file's first comment line. Raises TendonError when
    ``out`` exists and ``force`` is false, for a design whose A comes from a
    MuJoCo model (it has no structure_matrix to replace) or a MuJoCo design
    written outside its model's folder, or when the file read back differs
    from what was written."""
    out = Path(out)
    if out.exists() and not force:
        raise TendonError(f"{out} exists; pass --force to overwrite it")
    if design.kinematics[0] == "mujoco" and out.parent.resolve() != Path(design.source).parent.resolve():
        raise TendonError(f"{out}: a MuJoCo design names its model relative to its own folder; "
                          f"write it into {Path(design.source).parent}")
    doc = copy.deepcopy(design.raw)
    if A is not None:
        if "structure_matrix" not in doc:
            raise TendonError(f"{design.source}: its structure matrix comes from its model, "
                              "so there is none to write; change the model's tendons instead")
        doc["structure_matrix"] = [[float(x) for x in row] for row in np.asarray(A, dtype=float)]
    if q is not None:
        doc["configuration"] = {"unit": "rad", "q": [float(x) for x in np.asarray(q, dtype=float)]}
    text = (f"# {note}\n" if note else "") + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.stem}.", suffix=out.suffix or ".yaml", dir=out.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        _check_read_back(tmp, A, q)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_design(out)


def _check_read_back(path: str, A: np.ndarray | None, q: np.ndarray | None) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        back = load_design(path)
    if A is not None and not np.array_equal(back.A, np.asarray(A, dtype=float)):
        raise TendonError(f"{path}: the structure matrix read back differs from the one written")
    if q is not None and not np.array_equal(back.q, np.asarray(q, dtype=float)):
        raise TendonError(f"{path}: the configuration read back differs from the one written")
