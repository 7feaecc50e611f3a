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

from .._ffi import VERSION
from ..design_file import Design, builtin_designs, load_design, parse_design
from ..errors import Status, TendonError
from ..validation import Reader, read_document, short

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
    "t_max": re.compile(rf"^t_max{_INDEX}$"),
    "t_min": re.compile(rf"^t_min{_INDEX}$"),
}
#: Kinds written to the tension limits rather than to (kinematics, A, s_max, s_min).
TENSION_KINDS = ("t_max", "t_min")
TARGET_HELP = ("structure_matrix[i][j], structure_matrix[i] (a whole row), radius[i][j] / "
               "radius[*][j] / radius[i][*] (|A| entries, signs of the base kept), lengths[i], "
               "dh[i].a, dh[i].d, s_max[i] / s_max[*], s_min[i] / s_min[*], t_max[i] / t_max[*], "
               "t_min[i] / t_min[*] (base with tension_limits)")


def _n_designs(parameters: tuple[Parameter, ...], combine: str) -> int:
    """Designs of a sweep: the product of the value counts, or (zip) the common count."""
    if not parameters:
        return 1
    lens = [len(p.values) for p in parameters]
    return int(np.prod(lens)) if combine == "product" else lens[0]


@dataclass(frozen=True)
class Parameter:
    """One varied quantity: ``target`` and its candidate ``values``.

    ``values`` has shape (v,) for scalar targets and (v, n) for a row of A.
    ``cells`` lists the (array, index) cells the value is written to and
    ``signs`` the factor per cell (the base signs for ``radius`` targets).
    """

    target: str
    kind: str  #: structure_matrix | radius | lengths | dh | s_max | s_min | t_max | t_min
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
        return _n_designs(self.parameters, self.combine)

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

    def _write(self, design: int, arrays: dict[str, np.ndarray | None]) -> None:
        """Write design number ``design``'s parameter values into ``arrays`` (by
        kind; kinds not given are left alone). A lower limit the base design does
        not give starts at the default of this design: -s_max, or a tension of 0."""
        # lower-limit parameters last, so that -s_max is this design's
        chosen = sorted(zip(self.parameters, self.choice(design)),
                        key=lambda pi: pi[0].kind in ("s_min", "t_min"))
        for p, i in chosen:
            if p.kind not in arrays:
                continue
            if arrays[p.kind] is None:
                arrays[p.kind] = -arrays["s_max"] if p.kind == "s_min" else np.zeros(self.base.A.shape[0])
            target, v = arrays[p.kind], p.values[i]
            if p.values.ndim == 2:
                target[p.cells[0][0], :] = v
            else:
                for cell, sign in zip(p.cells, p.signs):
                    target[cell] = sign * v

    def design(self, design: int) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray | None]:
        """(kinematics, A, s_max, s_min) of design number ``design``."""
        base = self.base
        kind, params = base.kinematics
        kin = np.array(params, dtype=float, copy=True)
        arrays = {"structure_matrix": base.A.copy(), "lengths": kin, "dh": kin,
                  "s_max": base.s_max.copy(), "s_min": None if base.s_min is None else base.s_min.copy()}
        arrays["radius"] = arrays["structure_matrix"]
        self._write(design, arrays)
        return (kind, kin), arrays["structure_matrix"], arrays["s_max"], arrays["s_min"]

    @property
    def has_tension_limits(self) -> bool:
        """Whether the designs have tension limits (the base design's), so f_a is computed."""
        return self.base.has_tension_limits

    def tensions(self, design: int) -> tuple[np.ndarray | None, np.ndarray | None]:
        """(t_max, t_min) of design number ``design`` (t_min None: 0; both None
        without tension limits). Raises TendonError (status LIMITS) when a
        tendon's swept limits leave no range, t_min >= t_max."""
        base = self.base
        if not base.has_tension_limits:
            return None, None
        arrays = {"t_max": base.t_max.copy(), "t_min": None if base.t_min is None else base.t_min.copy()}
        self._write(design, arrays)
        hi, lo = arrays["t_max"], arrays["t_min"]
        bad = np.nonzero(~(hi > (0.0 if lo is None else lo)))[0]
        if bad.size:
            i = int(bad[0])
            low = f"t_min[{i}] = {lo[i]:g}" if lo is not None else "t_min (0 when not given)"
            raise TendonError(f"t_max[{i}] = {hi[i]:g} {base.tension_unit} must be above {low}",
                              Status.LIMITS)
        return hi, lo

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
        t_max, t_min = self.tensions(design)
        if t_max is not None:
            d["tension_limits"] = {"unit": self.base.tension_unit, "t_max": t_max.tolist(),
                                   **({"t_min": t_min.tolist()} if t_min is not None else {})}
        if kin[0] in ("planar", "finger3"):
            d["kinematics"]["lengths"] = np.asarray(kin[1]).tolist()
        else:
            table = np.asarray(kin[1]).copy()
            scale = 180.0 / math.pi if d["kinematics"]["angle_unit"] == "deg" else 1.0
            table[:, 1] *= scale
            table[:, 3] *= scale
            d["kinematics"]["table"] = table.tolist()
        return d


def _target(r: Reader, e: dict, key: str) -> tuple[str, str, tuple[str | None, ...]]:
    """(target without spaces, its kind, the bracket contents) of a parameter entry."""
    target = e["target"]
    if not isinstance(target, str):
        raise r.fail(f"{key}.target", f"expected text such as 'radius[0][1]', got {short(target)}")
    kind = next((k for k, rx in _TARGETS.items() if rx.match(target.replace(" ", ""))), None)
    if kind is None:
        raise r.fail(f"{key}.target", f"{target!r} is not a parameter (use {TARGET_HELP})")
    target = target.replace(" ", "")
    return target, kind, _TARGETS[kind].match(target).groups()


def _index(r: Reader, key: str, target: str, s: str, size: int, what: str) -> list[int]:
    """The indices one bracket of ``target`` names: ``*`` is all of 0..size-1.
    ``what`` says what the bracket counts, with ``{}`` for the size."""
    if s == "*":
        return list(range(size))
    i = int(s)
    if i >= size:
        raise r.fail(f"{key}.target", f"{target}: index {i} is out of range ({what.format(size)})")
    return [i]


def _cells(r: Reader, key: str, target: str, kind: str, g: tuple[str | None, ...],
           base: Design) -> tuple[list[tuple[int, ...]], list[float], bool]:
    """(cells, signs, whole row) of a target in the base design. The cells are
    indices into the array the kind writes to (A, the kinematics parameters,
    s_max or s_min). A radius is |A[i, j]|: it keeps the base design's sign, so
    it needs a nonzero entry there. A whole row of A takes rows as values."""
    A = base.A
    m, n = A.shape
    model, kparams = base.kinematics
    rows_what, cols_what = "the structure matrix has {} rows", "the structure matrix has {} columns"
    if kind == "structure_matrix":
        i = _index(r, key, target, g[0], m, rows_what)[0]
        if g[1] is None:
            cells = [(i, j) for j in range(n)]
            return cells, [1.0] * len(cells), True
        return [(i, _index(r, key, target, g[1], n, cols_what)[0])], [1.0], False
    if kind == "radius":
        rows = _index(r, key, target, g[0], m, rows_what)
        cols = _index(r, key, target, g[1], n, cols_what)
        if len(rows) == 1 and len(cols) == 1 and A[rows[0], cols[0]] == 0:
            raise r.fail(f"{key}.target", f"{target}: the base design's entry is 0 (no pulley); "
                                          "vary it as structure_matrix[i][j] instead")
        cells = [(i, j) for i in rows for j in cols if A[i, j] != 0]
        if not cells:
            raise r.fail(f"{key}.target", f"{target}: no nonzero entries there in the base design")
        return cells, [float(np.sign(A[c])) for c in cells], False
    if kind == "lengths":
        if model not in ("planar", "finger3"):
            raise r.fail(f"{key}.target", f"{target}: the base design's model is {model}; "
                                          "vary dh[i].a or dh[i].d")
        return [(_index(r, key, target, g[0], len(kparams), "the finger has {} links")[0],)], [1.0], False
    if kind == "dh":
        if model != "dh":
            raise r.fail(f"{key}.target", f"{target}: the base design's model is {model}, not dh")
        i = _index(r, key, target, g[0], np.asarray(kparams).shape[0], "the DH table has {} rows")[0]
        return [(i, 0 if g[1] == "a" else 2)], [1.0], False
    if kind in TENSION_KINDS and not base.has_tension_limits:
        raise r.fail(f"{key}.target", f"{target}: the base design has no tension_limits; give it "
                                      "a tension_limits section (design-files.md) to vary them")
    cells = [(i,) for i in _index(r, key, target, g[0], m, "the finger has {} tendons")]
    return cells, [1.0] * len(cells), False


def _range(r: Reader, x: Any, key: str) -> np.ndarray:
    """The values of ``range``: {from, to, num} (ends included) or {from, to,
    step}; a step that lands on ``to`` up to rounding includes it."""
    rg = r.mapping(x, f"{key}.range", {"from", "to"}, {"num", "step"})
    a = r.number(rg["from"], f"{key}.range.from")
    b = r.number(rg["to"], f"{key}.range.to")
    spacing = r.exactly_one(rg, f"{key}.range", {"num": "points, ends included", "step": "their spacing"})
    if spacing == "num":
        num = r.integer(rg["num"], f"{key}.range.num")
        return np.linspace(a, b, num) if num > 1 else np.array([a])
    step = r.number(rg["step"], f"{key}.range.step")
    if step <= 0 or b < a:
        raise r.fail(f"{key}.range.step", f"need step > 0 and to >= from (got from {a:g}, "
                                          f"to {b:g}, step {step:g})")
    count = int(math.floor((b - a) / step * (1 + 1e-12))) + 1
    return a + step * np.arange(count)


def _values(r: Reader, e: dict, key: str, row: bool, n: int) -> np.ndarray:
    """A parameter's candidate values, shape (v,), or (v, n) for a whole row of A."""
    given = r.exactly_one(e, key, {"values": "a list", "range": "{from, to, num} or {from, to, step}"})
    if given == "values":
        return r.matrix(e["values"], f"{key}.values", n) if row else r.vector(e["values"], f"{key}.values")
    if row:
        raise r.fail(f"{key}.range", "a whole row takes a list of rows in 'values'")
    return _range(r, e["range"], key)


def _parameter(r: Reader, entry: Any, key: str, base: Design) -> Parameter:
    """One entry of ``parameters``: where its target is in the base design, then its values."""
    e = r.mapping(entry, key, {"target"}, {"values", "range"})
    target, kind, g = _target(r, e, key)
    cells, signs, row = _cells(r, key, target, kind, g, base)
    values = _values(r, e, key, row, base.A.shape[1])
    if kind == "radius" and np.any(values <= 0):
        bad = float(values[values <= 0][0])
        raise r.fail(f"{key}.values", f"a pulley radius must be > 0 (got {bad:g}); the sign comes "
                                      "from the base design")
    if kind in TENSION_KINDS:
        _check_tensions(r, f"{key}.values", kind, values, base.tension_unit)
    return Parameter(target=target, kind=kind, values=values, cells=tuple(cells), signs=tuple(signs))


def _check_tensions(r: Reader, key: str, kind: str, values: np.ndarray, unit: str) -> None:
    """Tension values that no design could use (status LIMITS, as in design
    files): t_min < 0 or t_max <= 0. Whether t_min < t_max depends on the
    combination, so that is checked per design and fails that design alone."""
    bad = np.nonzero(values < 0 if kind == "t_min" else ~(values > 0))[0]
    if bad.size:
        i = int(bad[0])
        need = "must be >= 0 (tendons only pull)" if kind == "t_min" else "must be > 0 (above t_min >= 0)"
        raise r.fail(f"{key}[{i}]" if len(values) > 1 else key, f"{values[i]:g} {unit} {need}",
                     Status.LIMITS)


def _grid(r: Reader, g: Any, base: Design) -> Grid:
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
    r.bounds(lower, upper, "grid", strict=False)
    steps = r.integers(g["steps"], "grid.steps", n)
    size = int(np.prod(steps))
    if size > 10**10:
        raise r.fail("grid.steps", f"{size:.3g} configurations per design is more than 1e10")
    return Grid(lower=lower, upper=upper, steps=tuple(steps))


def _digest(spec_data: dict) -> str:
    blob = json.dumps({"spec": spec_data, "tendon": VERSION}, sort_keys=True, default=float)
    return hashlib.sha256(blob.encode()).hexdigest()


def _base(r: Reader, x: Any, source: str, base_dir: Path | None) -> Design:
    """The base design: a mapping in the sweep file, a design file (a relative
    path is looked up beside the sweep file first, then from the cwd) or the
    name of a shipped design."""
    if isinstance(x, dict):
        return parse_design(x, f"{source}: base")
    if not isinstance(x, str):
        raise r.fail("base", f"expected a design file path, a shipped design name or a mapping, "
                             f"got {short(x)}")
    p = Path(x)
    if not p.is_absolute() and base_dir is not None and (base_dir / p).exists():
        p = base_dir / p
    shipped = builtin_designs()
    if not p.exists() and not p.suffix and x in shipped:
        p = shipped[x]
    if not p.exists():
        raise r.fail("base", f"{x!r} is neither a design file nor a shipped design "
                             f"(shipped: {', '.join(sorted(shipped))})")
    return load_design(p)


def _parameters(r: Reader, plist: Any, base: Design) -> tuple[Parameter, ...]:
    """The ``parameters`` list. No two may write the same cell (radius[i][j]
    and structure_matrix[i][j] are the same entry of A): the later would
    silently win."""
    if not isinstance(plist, list):
        raise r.fail("parameters", f"expected a list of {{target, values|range}}, got {short(plist)}")
    params = tuple(_parameter(r, e, f"parameters[{i}]", base) for i, e in enumerate(plist))
    seen: dict[str, int] = {}
    for i, p in enumerate(params):
        for cell in p.cells:
            key = f"{p.kind if p.kind != 'radius' else 'structure_matrix'}{cell}"
            if key in seen:
                raise r.fail(f"parameters[{i}].target", f"{p.target} changes a quantity that "
                                                        f"parameters[{seen[key]}] already varies")
            seen[key] = i
    return params


def _combine(r: Reader, combine: Any, params: tuple[Parameter, ...]) -> str:
    """``product`` (every combination) or ``zip`` (the i-th value of each
    parameter together, so they need equally many)."""
    r.choice(combine, "combine", ("product", "zip"))
    if combine == "zip" and len({len(p.values) for p in params}) > 1:
        raise r.fail("combine", "zip needs every parameter to have the same number of values, got "
                                + ", ".join(str(len(p.values)) for p in params))
    return combine


def _compute(r: Reader, x: Any, base: Design) -> tuple[float | None, np.ndarray, bool, int]:
    """(threshold, working configuration [rad], best_configuration, seed) of
    the ``compute`` section."""
    c = r.mapping(x, "compute", set(), {"threshold", "working_configuration", "best_configuration", "seed"})
    threshold = r.number(c["threshold"], "compute.threshold") if "threshold" in c else None
    wc = c.get("working_configuration", "design")
    q_work = (base.q.copy() if wc == "design"
              else r.angles(wc, "compute.working_configuration", base.A.shape[1]))
    best = r.flag(c.get("best_configuration", False), "compute.best_configuration")
    seed = r.integer(c.get("seed", 0), "compute.seed", minimum=0)
    return threshold, q_work, best, seed


def _rank(r: Reader, x: Any, numeric: set[str]) -> tuple[str, str, int]:
    """(by, order, top) of the ``rank`` section; ``by`` is one of the numeric
    result columns, and the isotropy residual ranks smallest first."""
    rk = r.mapping(x, "rank", set(), {"by", "order", "top"})
    rank_by = rk.get("by", "va_min")
    if not isinstance(rank_by, str) or rank_by not in numeric:  # a list is unhashable
        raise r.fail("rank.by", f"{short(rank_by)} is not a result column (choose from "
                                f"{', '.join(sorted(numeric))})")
    order = r.choice(rk.get("order", "ascending" if rank_by == "isotropy_residual" else "descending"),
                     "rank.order", RANK_ORDERS)
    top = r.integer(rk.get("top", 10), "rank.top")
    return rank_by, order, top


def _block_size(r: Reader, bs: Any, grid: Grid, n_designs: int) -> int:
    """Designs per block. ``auto``: about 2e6 configurations per task (a
    second or so), at most 256 designs, and at least 8 tasks when possible so
    that every worker gets some."""
    if bs == "auto":
        bs = max(1, min(256, (2 * 10**6) // max(grid.size, 1)))
        return min(bs, max(1, -(-n_designs // 8)))
    return r.integer(bs, "block_size", alternative=" or 'auto'")


def parse_sweep(data: Any, source: str = "<sweep>", base_dir: Path | None = None) -> SweepSpec:
    """Validate a sweep given as a dict (as loaded from YAML/JSON)."""
    r = Reader(source)
    if data is None:
        raise TendonError(f"{source}: the sweep file is empty")
    d = r.mapping(data, "", {"base", "parameters"}, TOP_KEYS - {"base", "parameters"})
    base = _base(r, d["base"], source, base_dir)
    params = _parameters(r, d["parameters"], base)
    combine = _combine(r, d.get("combine", "product"), params)
    grid = _grid(r, d.get("grid"), base)
    threshold, q_work, best, seed = _compute(r, d.get("compute", {}), base)
    numeric = set(result_columns(threshold, best, base.A.shape[1], base.has_tension_limits)) \
        - {"error", "block", "design"}
    rank_by, order, top = _rank(r, d.get("rank", {}), numeric)
    bs = _block_size(r, d.get("block_size", "auto"), grid, _n_designs(params, combine))
    name = r.text(d.get("name", Path(source).stem), "name", empty=True)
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


def result_columns(threshold: float | None, best: bool, n: int, force: bool = False) -> list[str]:
    """Names of the result columns (parameter columns excluded); ``force``:
    the base design has tension limits (f_a columns)."""
    cols = ["design", "block", "error", "controllable", "tension_margin",
            "va_min", "va_mean", "va_max", "singular_configurations"]
    cols += [f"q_va_max[{j}]" for j in range(n)]
    if threshold is not None:
        cols.append("share_above")
    cols += ["va_work", "condition_work", "isotropy_residual", "c"]
    if force:
        cols += ["fa_min", "fa_mean", "fa_work"]
    if best:
        cols += ["va_best", "best_evaluations"] + [f"q_best[{j}]" for j in range(n)]
    return cols


def load_sweep(path: str | Path) -> SweepSpec:
    """Read and validate a YAML (.yaml/.yml) or JSON (.json) sweep file."""
    return parse_sweep(read_document(path, "sweep file"), str(path), base_dir=Path(path).parent)
