"""Sweep files: a base design, the parameters to vary, the configuration grid
and what to compute per design.

Every problem raises TendonError with one line naming the file, the key and
what is wrong. Value-level problems that only the library can judge (a speed
limit of 0 in a range, say) are not caught here: they fail that one design,
which the sweep reports with its parameters while the others go on.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..design_file import Design, _Reader, builtin_designs, load_design, parse_design, read_document
from ..errors import TendonError

TOP_KEYS = {"name", "description", "base", "parameters", "combine", "grid", "compute", "rank",
            "block_size"}
RANK_ORDERS = ("descending", "ascending")

_INDEX = r"\[(\d+|\*)\]"
_TARGETS = {
    "structure_matrix": re.compile(r"^structure_matrix\[(\d+)\](?:\[(\d+)\])?$"),
    "radius": re.compile(rf"^radius{_INDEX}{_INDEX}$"),
    "lengths": re.compile(r"^lengths\[(\d+)\]$"),
    "dh": re.compile(r"^dh\[(\d+)\]\.(a|d)$"),
    "s_max": re.compile(rf"^s_max{_INDEX}$"),
    "s_min": re.compile(rf"^s_min{_INDEX}$"),
}
TARGET_HELP = ("structure_matrix[i][j], structure_matrix[i] (a whole row), radius[i][j] / "
               "radius[*][j] / radius[i][*] (|A| entries, signs of the base kept), lengths[i], "
               "dh[i].a, dh[i].d, s_max[i] / s_max[*], s_min[i] / s_min[*]")


@dataclass(frozen=True)
class Parameter:
    """One varied quantity: ``target`` and its candidate ``values``.

    ``values`` has shape (v,) for scalar targets and (v, n) for a row of A.
    ``cells`` lists the (array, index) cells the value is written to and
    ``signs`` the factor per cell (the base signs for ``radius`` targets).
    """

    target: str
    kind: str  #: structure_matrix | radius | lengths | dh | s_max | s_min
    values: np.ndarray
    cells: tuple[tuple[int, ...], ...]
    signs: tuple[float, ...]

    @property
    def columns(self) -> tuple[str, ...]:
        if self.values.ndim == 2:
            return tuple(f"{self.target}[{j}]" for j in range(self.values.shape[1]))
        return (self.target,)


@dataclass(frozen=True)
class Grid:
    """Per-joint linspaces (both ends included) [rad]."""

    lower: np.ndarray
    upper: np.ndarray
    steps: tuple[int, ...]

    @property
    def size(self) -> int:
        return int(np.prod(self.steps))

    def axes(self) -> list[np.ndarray]:
        return [np.linspace(a, b, s) if s > 1 else np.array([a])
                for a, b, s in zip(self.lower, self.upper, self.steps)]

    def points(self, start: int, stop: int) -> np.ndarray:
        """Configurations start..stop-1 of the grid in C order, shape (stop-start, n)."""
        idx = np.unravel_index(np.arange(start, stop), self.steps)
        return np.ascontiguousarray(np.stack([ax[i] for ax, i in zip(self.axes(), idx)], axis=1))


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep (picklable: it is what every Dask task receives)."""

    name: str
    source: str
    base: Design
    parameters: tuple[Parameter, ...]
    combine: str  #: product | zip
    grid: Grid
    q_work: np.ndarray  #: working configuration [rad]
    threshold: float | None
    best_configuration: bool
    seed: int
    rank_by: str
    rank_order: str
    top: int
    block_size: int
    digest: str = field(default="")  #: fingerprint of everything that determines the results

    @property
    def n_designs(self) -> int:
        if not self.parameters:
            return 1
        lens = [len(p.values) for p in self.parameters]
        return int(np.prod(lens)) if self.combine == "product" else lens[0]

    @property
    def n_blocks(self) -> int:
        return -(-self.n_designs // self.block_size)

    def block_range(self, block: int) -> tuple[int, int]:
        lo = block * self.block_size
        return lo, min(lo + self.block_size, self.n_designs)

    @property
    def parameter_columns(self) -> tuple[str, ...]:
        return tuple(c for p in self.parameters for c in p.columns)

    def choice(self, design: int) -> tuple[int, ...]:
        """Index into each parameter's values for design number ``design``."""
        if not self.parameters:
            return ()
        if self.combine == "zip":
            return (design,) * len(self.parameters)
        return tuple(int(i) for i in np.unravel_index(design, [len(p.values) for p in self.parameters]))

    def values(self, design: int) -> dict[str, float]:
        """The parameter values of one design, by column name."""
        out: dict[str, float] = {}
        for p, i in zip(self.parameters, self.choice(design)):
            v = np.atleast_1d(p.values[i])
            out.update({c: float(x) for c, x in zip(p.columns, v)})
        return out

    def describe(self, design: int) -> str:
        vals = ", ".join(f"{k}={v:.6g}" for k, v in self.values(design).items())
        return f"design {design}" + (f" ({vals})" if vals else "")

    def design(self, design: int) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray | None]:
        """(kinematics, A, s_max, s_min) of design number ``design``."""
        base = self.base
        kind, params = base.kinematics
        kin = np.array(params, dtype=float, copy=True)
        A = base.A.copy()
        s_max = base.s_max.copy()
        s_min = None if base.s_min is None else base.s_min.copy()
        # s_min parameters last: an s_min the base design does not give starts at -s_max
        # of this design
        chosen = sorted(zip(self.parameters, self.choice(design)), key=lambda pi: pi[0].kind == "s_min")
        for p, i in chosen:
            v = p.values[i]
            if p.kind == "s_min" and s_min is None:
                s_min = -s_max
            target = {"structure_matrix": A, "radius": A, "lengths": kin, "dh": kin,
                      "s_max": s_max, "s_min": s_min}[p.kind]
            if p.values.ndim == 2:
                target[p.cells[0][0], :] = v
            else:
                for cell, sign in zip(p.cells, p.signs):
                    target[cell] = sign * v
        return (kind, kin), A, s_max, s_min

    def design_dict(self, design: int, name: str | None = None) -> dict:
        """The design file (as a dict) of design number ``design``: the base
        file with the varied quantities replaced."""
        kin, A, s_max, s_min = self.design(design)
        d = json.loads(json.dumps(self.base.raw, default=float))
        d["name"] = name or f"{self.name}-design-{design}"
        d["description"] = (f"Design {design} of sweep {self.name} ({self.source}): "
                            + ", ".join(f"{k} = {v:.6g}" for k, v in self.values(design).items()))
        d["structure_matrix"] = A.tolist()
        d["limits"] = {"s_max": s_max.tolist(), **({"s_min": s_min.tolist()} if s_min is not None else {})}
        if kin[0] in ("planar", "finger3"):
            d["kinematics"]["lengths"] = np.asarray(kin[1]).tolist()
        else:
            table = np.asarray(kin[1]).copy()
            scale = 180.0 / math.pi if d["kinematics"]["angle_unit"] == "deg" else 1.0
            table[:, 1] *= scale
            table[:, 3] *= scale
            d["kinematics"]["table"] = table.tolist()
        return d


def _parameter(r: _Reader, entry: Any, key: str, base: Design) -> Parameter:
    e = r.mapping(entry, key, {"target"}, {"values", "range"})
    target = e["target"]
    if not isinstance(target, str):
        raise r.fail(f"{key}.target", f"expected text such as 'radius[0][1]', got {target!r}")
    kind = next((k for k, rx in _TARGETS.items() if rx.match(target.replace(" ", ""))), None)
    if kind is None:
        raise r.fail(f"{key}.target", f"{target!r} is not a parameter (use {TARGET_HELP})")
    target = target.replace(" ", "")
    g = _TARGETS[kind].match(target).groups()
    A = base.A
    m, n = A.shape
    model, kparams = base.kinematics

    def index(s: str, size: int, what: str) -> list[int]:
        if s == "*":
            return list(range(size))
        i = int(s)
        if i >= size:
            raise r.fail(f"{key}.target", f"{target}: index {i} is out of range ({what} has {size})")
        return [i]

    row = False
    if kind == "structure_matrix":
        i = index(g[0], m, "the structure matrix has rows")[0]
        if g[1] is None:
            row = True
            cells = [(i, j) for j in range(n)]
        else:
            cells = [(i, index(g[1], n, "the structure matrix has columns")[0])]
        signs = [1.0] * len(cells)
    elif kind == "radius":
        rows = index(g[0], m, "the structure matrix has rows")
        cols = index(g[1], n, "the structure matrix has columns")
        if len(rows) == 1 and len(cols) == 1 and A[rows[0], cols[0]] == 0:
            raise r.fail(f"{key}.target", f"{target}: the base design's entry is 0 (no pulley); "
                                          "vary it as structure_matrix[i][j] instead")
        cells = [(i, j) for i in rows for j in cols if A[i, j] != 0]
        if not cells:
            raise r.fail(f"{key}.target", f"{target}: no nonzero entries there in the base design")
        signs = [float(np.sign(A[c])) for c in cells]
    elif kind == "lengths":
        if model not in ("planar", "finger3"):
            raise r.fail(f"{key}.target", f"{target}: the base design's model is {model}; "
                                          "vary dh[i].a or dh[i].d")
        cells = [(index(g[0], len(kparams), "the finger has links")[0],)]
        signs = [1.0]
    elif kind == "dh":
        if model != "dh":
            raise r.fail(f"{key}.target", f"{target}: the base design's model is {model}, not dh")
        i = index(g[0], np.asarray(kparams).shape[0], "the DH table has rows")[0]
        cells = [(i, 0 if g[1] == "a" else 2)]
        signs = [1.0]
    else:
        cells = [(i,) for i in index(g[0], m, "the finger has tendons")]
        signs = [1.0] * len(cells)

    if ("values" in e) == ("range" in e):
        raise r.fail(key, "give either 'values' (a list) or 'range' ({from, to, num} or {from, to, step})")
    if "values" in e:
        if row:
            values = r.matrix(e["values"], f"{key}.values", n)
        else:
            values = r.vector(e["values"], f"{key}.values")
    else:
        if row:
            raise r.fail(f"{key}.range", "a whole row takes a list of rows in 'values'")
        rg = r.mapping(e["range"], f"{key}.range", {"from", "to"}, {"num", "step"})
        a = r.number(rg["from"], f"{key}.range.from")
        b = r.number(rg["to"], f"{key}.range.to")
        if ("num" in rg) == ("step" in rg):
            raise r.fail(f"{key}.range", "give exactly one of 'num' (points, ends included) or 'step'")
        if "num" in rg:
            num = rg["num"]
            if not isinstance(num, int) or isinstance(num, bool) or num < 1:
                raise r.fail(f"{key}.range.num", f"expected a positive integer, got {num!r}")
            values = np.linspace(a, b, num) if num > 1 else np.array([a])
        else:
            step = r.number(rg["step"], f"{key}.range.step")
            if step <= 0 or b < a:
                raise r.fail(f"{key}.range.step", f"need step > 0 and to >= from (got from {a:g}, "
                                                  f"to {b:g}, step {step:g})")
            count = int(math.floor((b - a) / step * (1 + 1e-12))) + 1
            values = a + step * np.arange(count)
    if kind == "radius" and np.any(values <= 0):
        bad = float(values[values <= 0][0])
        raise r.fail(f"{key}.values", f"a pulley radius must be > 0 (got {bad:g}); the sign comes "
                                      "from the base design")
    return Parameter(target=target, kind=kind, values=values, cells=tuple(cells), signs=tuple(signs))


def _grid(r: _Reader, g: Any, base: Design) -> Grid:
    n = base.A.shape[1]
    g = r.mapping(g if g is not None else {}, "grid", {"steps"}, {"unit", "lower", "upper"})
    if ("lower" in g) != ("upper" in g):
        raise r.fail("grid.lower" if "lower" not in g else "grid.upper", "is missing (give both or neither)")
    if "lower" in g:
        if "unit" not in g:
            raise r.fail("grid.unit", "is missing: say 'deg' or 'rad' for grid.lower and grid.upper")
        s = r.unit(g["unit"], "grid.unit")
        lower = r.vector(g["lower"], "grid.lower", n) * s
        upper = r.vector(g["upper"], "grid.upper", n) * s
    else:
        if base.q_min is None:
            raise r.fail("grid.lower", "is missing and the base design has no joint_limits to use")
        lower, upper = base.q_min.copy(), base.q_max.copy()
    bad = np.nonzero(lower > upper)[0]
    if bad.size:
        raise r.fail(f"grid.lower[{int(bad[0])}]", f"must not exceed grid.upper[{int(bad[0])}]")
    steps = g["steps"]
    if isinstance(steps, int) and not isinstance(steps, bool):
        steps = [steps] * n
    if not (isinstance(steps, list) and len(steps) == n
            and all(isinstance(s, int) and not isinstance(s, bool) and s >= 1 for s in steps)):
        raise r.fail("grid.steps", f"expected a positive integer or a list of {n} of them, got {g['steps']!r}")
    size = int(np.prod(steps))
    if size > 10**10:
        raise r.fail("grid.steps", f"{size:.3g} configurations per design is more than 1e10")
    return Grid(lower=lower, upper=upper, steps=tuple(steps))


def _digest(spec_data: dict) -> str:
    blob = json.dumps({"spec": spec_data, "tendon": __version__}, sort_keys=True, default=float)
    return hashlib.sha256(blob.encode()).hexdigest()


def parse_sweep(data: Any, source: str = "<sweep>", base_dir: Path | None = None) -> SweepSpec:
    """Validate a sweep given as a dict (as loaded from YAML/JSON)."""
    r = _Reader(source)
    if data is None:
        raise TendonError(f"{source}: the sweep file is empty")
    d = r.mapping(data, "", {"base", "parameters"}, TOP_KEYS - {"base", "parameters"})

    base_arg = d["base"]
    if isinstance(base_arg, dict):
        base = parse_design(base_arg, f"{source}: base")
    elif isinstance(base_arg, str):
        p = Path(base_arg)
        if not p.is_absolute() and base_dir is not None and (base_dir / p).exists():
            p = base_dir / p
        shipped = builtin_designs()
        if not p.exists() and not p.suffix and base_arg in shipped:
            p = shipped[base_arg]
        if not p.exists():
            raise r.fail("base", f"{base_arg!r} is neither a design file nor a shipped design "
                                 f"(shipped: {', '.join(sorted(shipped))})")
        base = load_design(p)
    else:
        raise r.fail("base", f"expected a design file path, a shipped design name or a mapping, got {base_arg!r}")

    plist = d["parameters"]
    if not isinstance(plist, list):
        raise r.fail("parameters", f"expected a list of {{target, values|range}}, got {plist!r}")
    params = tuple(_parameter(r, e, f"parameters[{i}]", base) for i, e in enumerate(plist))
    seen: dict[str, int] = {}
    for i, p in enumerate(params):
        for cell in p.cells:
            key = f"{p.kind if p.kind != 'radius' else 'structure_matrix'}{cell}"
            if key in seen:
                raise r.fail(f"parameters[{i}].target", f"{p.target} changes a quantity that "
                                                        f"parameters[{seen[key]}] already varies")
            seen[key] = i

    combine = d.get("combine", "product")
    if combine not in ("product", "zip"):
        raise r.fail("combine", f"must be 'product' or 'zip', got {combine!r}")
    if combine == "zip" and len({len(p.values) for p in params}) > 1:
        raise r.fail("combine", "zip needs every parameter to have the same number of values, got "
                                + ", ".join(str(len(p.values)) for p in params))

    grid = _grid(r, d.get("grid"), base)
    n = base.A.shape[1]

    c = r.mapping(d.get("compute", {}), "compute", set(),
                  {"threshold", "working_configuration", "best_configuration", "seed"})
    threshold = r.number(c["threshold"], "compute.threshold") if "threshold" in c else None
    wc = c.get("working_configuration", "design")
    if wc == "design":
        q_work = base.q.copy()
    else:
        w = r.mapping(wc, "compute.working_configuration", {"unit", "q"}, set())
        q_work = r.vector(w["q"], "compute.working_configuration.q", n) * r.unit(
            w["unit"], "compute.working_configuration.unit")
    best = c.get("best_configuration", False)
    if not isinstance(best, bool):
        raise r.fail("compute.best_configuration", f"expected true or false, got {best!r}")
    seed = c.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise r.fail("compute.seed", f"expected a non-negative integer, got {seed!r}")

    rk = r.mapping(d.get("rank", {}), "rank", set(), {"by", "order", "top"})
    numeric = set(result_columns(threshold, best, n)) - {"error", "block", "design"}
    rank_by = rk.get("by", "va_min")
    if rank_by not in numeric:
        raise r.fail("rank.by", f"{rank_by!r} is not a result column (choose from "
                                f"{', '.join(sorted(numeric))})")
    order = rk.get("order", "ascending" if rank_by == "isotropy_residual" else "descending")
    if order not in RANK_ORDERS:
        raise r.fail("rank.order", f"must be 'descending' or 'ascending', got {order!r}")
    top = rk.get("top", 10)
    if not isinstance(top, int) or isinstance(top, bool) or top < 1:
        raise r.fail("rank.top", f"expected a positive integer, got {top!r}")

    spec_tmp = SweepSpec(name="", source=source, base=base, parameters=params, combine=combine,
                         grid=grid, q_work=q_work, threshold=threshold, best_configuration=best,
                         seed=seed, rank_by=rank_by, rank_order=order, top=top, block_size=1)
    bs = d.get("block_size", "auto")
    if bs == "auto":
        # About 2e6 configurations per task (a second or so), at most 256 designs.
        bs = max(1, min(256, (2 * 10**6) // max(grid.size, 1)))
        bs = min(bs, max(1, -(-spec_tmp.n_designs // 8)))  # and at least 8 tasks when possible
    elif not isinstance(bs, int) or isinstance(bs, bool) or bs < 1:
        raise r.fail("block_size", f"expected a positive integer or 'auto', got {bs!r}")

    name = d.get("name", Path(source).stem)
    if not isinstance(name, str):
        raise r.fail("name", f"expected text, got {name!r}")
    # The fingerprint covers what determines the numbers and the blocking, not
    # the ranking (which can change between a run and its resume).
    fingerprint = {
        "base": json.loads(json.dumps(base.raw, default=float)),
        "parameters": [[p.target, p.values.tolist()] for p in params],
        "combine": combine, "grid": [grid.lower.tolist(), grid.upper.tolist(), list(grid.steps)],
        "q_work": q_work.tolist(), "threshold": threshold, "best": best, "seed": seed,
        "block_size": bs,
    }
    return SweepSpec(name=name, source=source, base=base, parameters=params, combine=combine,
                     grid=grid, q_work=q_work, threshold=threshold, best_configuration=best,
                     seed=seed, rank_by=rank_by, rank_order=order, top=top, block_size=bs,
                     digest=_digest(fingerprint))


def result_columns(threshold: float | None, best: bool, n: int) -> list[str]:
    """Names of the result columns (parameter columns excluded)."""
    cols = ["design", "block", "error", "controllable", "tension_margin",
            "va_min", "va_mean", "va_max"]
    cols += [f"q_va_max[{j}]" for j in range(n)]
    if threshold is not None:
        cols.append("share_above")
    cols += ["va_work", "condition_work", "isotropy_residual", "c"]
    if best:
        cols += ["va_best", "best_evaluations"] + [f"q_best[{j}]" for j in range(n)]
    return cols


def load_sweep(path: str | Path) -> SweepSpec:
    """Read and validate a YAML (.yaml/.yml) or JSON (.json) sweep file."""
    return parse_sweep(read_document(path, "sweep file"), str(path), base_dir=Path(path).parent)
