"""Finger design files (YAML or JSON): kinematics, configuration with explicit
units, structure matrix, tendon speed limits.

Numbers may be written as expressions such as ``10/sqrt(2)`` or ``3*sqrt(6)/4``
(arithmetic, ``sqrt``, ``sin``, ``cos``, ``tan``, ``pi``), so the paper's exact
values can be typed as printed. Every problem raises TendonError with one line
naming the file, the key and what is wrong.
"""

from __future__ import annotations

import ast
import difflib
import json
import math
import operator
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .errors import Status, TendonError, warn
from .kinematics import KinematicsSpec

_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}
_FUNCS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan}
_CONSTS = {"pi": math.pi}
_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.Div: operator.truediv, ast.Pow: operator.pow}

#: Longest expression accepted: the parser recurses, so a very long one (say
#: 100 000 characters of "----1") would exhaust the memory instead of failing
#: in one line.
MAX_EXPRESSION = 200


def _short(x: Any, limit: int = 60) -> str:
    """repr of x, cut to `limit` characters so an error stays one short line."""
    text = repr(x)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice in one mapping (PyYAML
    silently keeps the last one, hiding typos such as two `limits:`)."""


def _construct_unique(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            duplicate = key in seen
        except TypeError:  # unhashable key: let the default constructor report it
            break
        if duplicate:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {_short(key)}", key_node.start_mark)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


class _DuplicateJSONKey(ValueError):
    pass


def _unique_json_object(pairs: list) -> dict:
    """json object_pairs_hook: a key given twice is an error, as in YAML."""
    out: dict = {}
    for k, v in pairs:
        if k in out:
            raise _DuplicateJSONKey(f"duplicate key {_short(k)}")
        out[k] = v
    return out


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_unique)

TOP_KEYS = {"name", "description", "units", "kinematics", "configuration", "structure_matrix",
            "limits", "independent", "joint_limits", "tension_limits"}


@dataclass(frozen=True)
class Design:
    """A parsed design file. Angles are stored in radians."""

    name: str
    kinematics: KinematicsSpec  #: ("planar"|"finger3"|"dh", params), DH angles in rad
    q: np.ndarray  #: working configuration [rad]
    A: np.ndarray  #: m x n structure matrix
    s_max: np.ndarray
    s_min: np.ndarray | None
    independent: tuple[int, ...] | None
    q_min: np.ndarray | None  #: joint limits [rad], if given
    q_max: np.ndarray | None
    length_unit: str
    time_unit: str
    source: str
    raw: dict
    t_max: np.ndarray | None = None  #: largest tendon tensions [tension_unit], if given
    t_min: np.ndarray | None = None  #: smallest tendon tensions (None: 0)
    tension_unit: str | None = None  #: e.g. "N"; None when the design has no tension limits

    @property
    def has_tension_limits(self) -> bool:
        """Whether the design gives tension limits, so the force side can be analysed."""
        return self.t_max is not None

    @property
    def speed_unit(self) -> str:
        return f"{self.length_unit}/{self.time_unit}"

    @property
    def angle_unit(self) -> str:
        """The unit the file gave its configuration in ('deg' or 'rad'), for
        human-facing output; the arrays are always in radians."""
        conf = self.raw.get("configuration") if isinstance(self.raw, dict) else None
        return conf.get("unit", "rad") if isinstance(conf, dict) else "rad"

    def __repr__(self) -> str:
        m, n = self.A.shape
        d = 2 if self.kinematics[0] == "planar" else 3
        return (f"Design({self.name!r}: {self.kinematics[0]} finger, n={n} joints, m={m} tendons, "
                f"tip in {d}-D, from {self.source})")


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str, code: int = Status.INVALID_ARGUMENT) -> TendonError:
        return TendonError(f"{self.source}: key '{key}': {problem}", code)

    def number(self, x: Any, key: str) -> float:
        if isinstance(x, bool):
            raise self.fail(key, f"expected a number, got {x!r}")
        if isinstance(x, (int, float)):
            try:
                v = float(x)
            except OverflowError:  # an integer beyond the double range
                raise self.fail(key, f"{_short(x)} is too large for a floating-point number") from None
        elif isinstance(x, str):
            v = self.expression(x, key)
        else:
            raise self.fail(key, f"expected a number, got {_short(x)}")
        if not math.isfinite(v):
            raise self.fail(key, f"{_short(x)} is not a finite number")
        return v

    def expression(self, text: str, key: str) -> float:
        if len(text) > MAX_EXPRESSION:
            raise self.fail(key, f"expression of {len(text)} characters is longer than "
                                 f"{MAX_EXPRESSION}: {_short(text)}")
        try:
            tree = ast.parse(text, mode="eval")
        except (SyntaxError, ValueError, MemoryError, RecursionError):
            raise self.fail(key, f"{_short(text)} is not a number or arithmetic expression") from None

        def ev(node: ast.AST) -> float:
            if isinstance(node, ast.Expression):
                return ev(node.body)
            if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) \
                    and not isinstance(node.value, bool):
                return float(node.value)
            if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
                return _OPS[type(node.op)](ev(node.left), ev(node.right))
            if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
                v = ev(node.operand)
                return -v if isinstance(node.op, ast.USub) else v
            if isinstance(node, ast.Name) and node.id in _CONSTS:
                return _CONSTS[node.id]
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                    and node.func.id in _FUNCS and len(node.args) == 1 and not node.keywords):
                return _FUNCS[node.func.id](ev(node.args[0]))
            raise self.fail(key, f"{_short(text)} uses something other than numbers, + - * / **, "
                                 f"sqrt, sin, cos, tan and pi")

        try:
            v = ev(tree)
        except TendonError:  # a ValueError too: must not be wrapped a second time
            raise
        except (ZeroDivisionError, ValueError, OverflowError, RecursionError, MemoryError) as exc:
            raise self.fail(key, f"{_short(text)} cannot be evaluated: {exc}") from None
        if isinstance(v, complex):  # (-1) ** 0.5
            raise self.fail(key, f"{_short(text)} is not a real number")
        return v

    def vector(self, x: Any, key: str, length: int | None = None) -> np.ndarray:
        if not isinstance(x, list) or not x:
            raise self.fail(key, f"expected a non-empty list of numbers, got {_short(x)}")
        if length is not None and len(x) != length:
            raise self.fail(key, f"expected {length} numbers, got {len(x)}")
        return np.array([self.number(v, f"{key}[{i}]") for i, v in enumerate(x)])

    def matrix(self, x: Any, key: str, cols: int | None = None) -> np.ndarray:
        if not isinstance(x, list) or not x:
            raise self.fail(key, f"expected a non-empty list of rows, got {_short(x)}")
        rows = [self.vector(r, f"{key}[{i}]") for i, r in enumerate(x)]
        width = cols if cols is not None else len(rows[0])
        for i, r in enumerate(rows):
            if len(r) != width:
                raise self.fail(f"{key}[{i}]", f"row has {len(r)} entries but {width} are expected")
        return np.array(rows)

    def mapping(self, x: Any, key: str, required: set[str], optional: set[str]) -> dict:
        """A mapping with these keys. Unknown keys are reported first, with the
        allowed key they most resemble: a misspelt required key would otherwise
        be reported as missing, without a word about the typo."""
        if not isinstance(x, dict):
            raise self.fail(key, f"expected a mapping, got {_short(x)}")
        allowed = required | optional
        for k in x:
            if k not in allowed:
                name = f"{key}.{k}" if key else str(k)
                close = difflib.get_close_matches(str(k), sorted(allowed), n=1, cutoff=0.6)
                hint = f"did you mean '{close[0]}'? " if close else ""
                raise self.fail(_short(name, 40).strip("'"),
                                f"unknown key ({hint}allowed: {', '.join(sorted(allowed))})")
        for k in sorted(required):
            if k not in x:
                raise self.fail(f"{key}.{k}" if key else k, "is missing")
        return x

    def unit(self, x: Any, key: str) -> float:
        if not isinstance(x, str) or x not in _UNITS:  # a list is unhashable: check the type first
            raise self.fail(key, f"angle unit must be 'deg' or 'rad', got {_short(x)}")
        return _UNITS[x]

    def text(self, x: Any, key: str) -> str:
        if not isinstance(x, str) or not x.strip():
            raise self.fail(key, f"expected non-empty text, got {_short(x)}")
        return x


def _kinematics(r: _Reader, x: Any) -> tuple[KinematicsSpec, int]:
    """The ``kinematics`` section and the joint count n it fixes, which every
    later section is checked against."""
    kin = r.mapping(x, "kinematics", {"model"}, {"lengths", "table", "angle_unit"})
    model = kin["model"]
    if model in ("planar", "finger3"):
        if "lengths" not in kin:
            raise r.fail("kinematics.lengths", f"is missing (model {model} needs link lengths)")
        lengths = r.vector(kin["lengths"], "kinematics.lengths", 3 if model == "finger3" else None)
        return (model, lengths), len(lengths)
    if model == "dh":
        if "table" not in kin:
            raise r.fail("kinematics.table", "is missing (model dh needs rows [a, alpha, d, theta0])")
        if "angle_unit" not in kin:
            raise r.fail("kinematics.angle_unit", "is missing: say 'deg' or 'rad' for alpha and theta0")
        scale = r.unit(kin["angle_unit"], "kinematics.angle_unit")
        table = r.matrix(kin["table"], "kinematics.table", 4)
        table[:, 1] *= scale
        table[:, 3] *= scale
        return ("dh", table), table.shape[0]
    raise r.fail("kinematics.model", f"must be 'planar', 'finger3' or 'dh', got {_short(model)}")


def _limits(r: _Reader, x: Any, m: int) -> tuple[np.ndarray, np.ndarray | None]:
    """(s_max, s_min) of the ``limits`` section. The library's rule (every
    interval contains 0 and has positive width) is checked here so the
    message names the file and the key."""
    lim = r.mapping(x, "limits", {"s_max"}, {"s_min"})
    s_max = r.vector(lim["s_max"], "limits.s_max", m)
    s_min = r.vector(lim["s_min"], "limits.s_min", m) if "s_min" in lim else None
    for i in range(m):
        if s_min is None and not s_max[i] > 0:
            raise r.fail(f"limits.s_max[{i}]", f"{s_max[i]:g} must be > 0 (s_min is -s_max when not given)")
        if s_min is not None and not (s_min[i] <= 0 <= s_max[i] and s_min[i] < s_max[i]):
            raise r.fail(f"limits.s_min[{i}]", f"interval [{s_min[i]:g}, {s_max[i]:g}] must contain 0 "
                                               f"and have s_min < s_max")
    return s_max, s_min


def _independent(r: _Reader, ind: Any, n: int, m: int) -> tuple[int, ...]:
    """The ``independent`` tendons: n distinct indices into the m tendons."""
    if not (isinstance(ind, list) and all(isinstance(i, int) and not isinstance(i, bool) for i in ind)):
        raise r.fail("independent", f"expected a list of {n} tendon indices, got {_short(ind)}")
    if len(ind) != n:
        raise r.fail("independent", f"expected {n} tendon indices (one per joint), got {len(ind)}")
    for a, i in enumerate(ind):
        if not 0 <= i < m:
            raise r.fail(f"independent[{a}]", f"{_short(i)} is not a tendon index in 0..{m - 1}")
        if i in ind[:a]:
            raise r.fail(f"independent[{a}]", f"{i} repeats a tendon already chosen")
    return tuple(ind)


def _tensions(r: _Reader, x: Any, key: str, m: int) -> np.ndarray:
    """m tensions: a list of m numbers, or one number for every tendon."""
    if isinstance(x, list):
        return r.vector(x, key, m)
    if isinstance(x, bool) or not isinstance(x, (int, float, str)):
        raise r.fail(key, f"expected a number (for every tendon) or a list of {m} numbers, "
                          f"got {_short(x)}")
    return np.full(m, r.number(x, key))


def _tension_limits(r: _Reader, x: Any, m: int) -> tuple[np.ndarray, np.ndarray | None, str]:
    """(t_max, t_min, unit) of the ``tension_limits`` section, checked as the C
    API checks them (0 <= t_min < t_max, status LIMITS) so the message names
    the file and the key."""
    tl = r.mapping(x, "tension_limits", {"unit", "t_max"}, {"t_min"})
    unit = r.text(tl["unit"], "tension_limits.unit")
    t_max = _tensions(r, tl["t_max"], "tension_limits.t_max", m)
    t_min = _tensions(r, tl["t_min"], "tension_limits.t_min", m) if "t_min" in tl else None
    lo = np.zeros(m) if t_min is None else t_min
    scalar = {k: not isinstance(tl.get(k), list) for k in ("t_min", "t_max")}
    for i in range(m):
        at = {k: k if scalar[k] else f"{k}[{i}]" for k in scalar}
        if lo[i] < 0:
            raise r.fail(f"tension_limits.{at['t_min']}", f"{lo[i]:g} {unit} must be >= 0 "
                         "(tendons only pull)", Status.LIMITS)
        if not lo[i] < t_max[i]:
            lower = (f"tension_limits.{at['t_min']} = {lo[i]:g}" if t_min is not None
                     else "t_min (0 when not given)")
            raise r.fail(f"tension_limits.{at['t_max']}", f"{t_max[i]:g} {unit} must be above "
                         f"{lower}", Status.LIMITS)
    return t_max, t_min, unit


def _joint_limits(r: _Reader, x: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(q_min, q_max) [rad] of the ``joint_limits`` section, each lower below its upper."""
    jl = r.mapping(x, "joint_limits", {"unit", "lower", "upper"}, set())
    s = r.unit(jl["unit"], "joint_limits.unit")
    q_min = r.vector(jl["lower"], "joint_limits.lower", n) * s
    q_max = r.vector(jl["upper"], "joint_limits.upper", n) * s
    bad = np.nonzero(q_min >= q_max)[0]
    if bad.size:
        i = int(bad[0])
        raise r.fail(f"joint_limits.lower[{i}]", f"must be below joint_limits.upper[{i}]")
    return q_min, q_max


def _structure_matrix(r: _Reader, x: Any, spec: KinematicsSpec, n: int) -> np.ndarray:
    """The m x n structure matrix. When its column count disagrees with the
    joints of the kinematics, both are named: either may be the wrong one."""
    A = r.matrix(x, "structure_matrix")
    if A.shape[1] != n:
        key = "kinematics.table" if spec[0] == "dh" else "kinematics.lengths"
        what = "DH rows" if spec[0] == "dh" else "link lengths"
        raise r.fail(key, f"{n} {what} give {n} joints, but structure_matrix has {A.shape[1]} "
                          f"columns (one per joint): make the two agree")
    return A


def _warn_outside_joint_limits(source: str, q: np.ndarray, q_min: np.ndarray, q_max: np.ndarray,
                               unit: str) -> None:
    """A working configuration outside the design's own joint limits is legal
    but is rarely meant: say so, in the file's angle unit."""
    out = np.flatnonzero((q < q_min) | (q > q_max))
    if out.size:
        i, scale = int(out[0]), 1.0 / _UNITS[unit]
        warn(f"{source}: configuration.q[{i}] = {q[i] * scale:g} {unit} is outside "
             f"joint_limits [{q_min[i] * scale:g}, {q_max[i] * scale:g}] {unit}")


def parse_design(data: Any, source: str = "<design>") -> Design:
    """Validate a design given as a dict (as loaded from YAML/JSON)."""
    r = _Reader(source)
    d = r.mapping(data, "", {"kinematics", "configuration", "structure_matrix", "limits"},
                  TOP_KEYS - {"kinematics", "configuration", "structure_matrix", "limits"})
    spec, n = _kinematics(r, d["kinematics"])
    A = _structure_matrix(r, d["structure_matrix"], spec, n)
    m = A.shape[0]
    conf = r.mapping(d["configuration"], "configuration", {"unit", "q"}, set())
    q = r.vector(conf["q"], "configuration.q", n) * r.unit(conf["unit"], "configuration.unit")
    s_max, s_min = _limits(r, d["limits"], m)
    independent = _independent(r, d["independent"], n, m) if "independent" in d else None
    q_min, q_max = _joint_limits(r, d["joint_limits"], n) if "joint_limits" in d else (None, None)
    if q_min is not None:
        _warn_outside_joint_limits(source, q, q_min, q_max, d["configuration"]["unit"])

    t_max, t_min, t_unit = (_tension_limits(r, d["tension_limits"], m) if "tension_limits" in d
                            else (None, None, None))
    units = r.mapping(d.get("units", {}), "units", set(), {"length", "time"})
    name = d.get("name", Path(source).stem)
    if not isinstance(name, str):
        raise r.fail("name", f"expected text, got {_short(name)}")
    length_unit = r.text(units["length"], "units.length") if "length" in units else "length units"
    time_unit = r.text(units["time"], "units.time") if "time" in units else "s"
    return Design(name=name, kinematics=spec, q=q, A=A, s_max=s_max, s_min=s_min,
                  independent=independent, q_min=q_min, q_max=q_max,
                  length_unit=length_unit, time_unit=time_unit,
                  source=source, raw=d, t_max=t_max, t_min=t_min, tension_unit=t_unit)


def read_document(path: str | Path, what: str = "design file") -> Any:
    """The content of a YAML (.yaml/.yml) or JSON (.json) file; TendonError
    (naming the file, and the line where the syntax breaks) if unreadable or empty."""
    p = Path(path)
    source = str(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise TendonError(f"{source}: cannot read {what}: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise TendonError(f"{source}: not a text file (invalid UTF-8 at byte {exc.start})") from None
    try:
        data = (json.loads(text, object_pairs_hook=_unique_json_object) if p.suffix.lower() == ".json"
                else yaml.load(text, Loader=_UniqueKeyLoader))
    except RecursionError:
        raise TendonError(f"{source}: nested too deeply to read") from None
    except _DuplicateJSONKey as exc:
        raise TendonError(f"{source}: not valid JSON: {exc}") from None
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        where = ""
        mark = getattr(exc, "problem_mark", None)
        if mark is not None:
            where = f" at line {mark.line + 1}, column {mark.column + 1}"
        elif isinstance(exc, json.JSONDecodeError):
            where = f" at line {exc.lineno}, column {exc.colno}"
        problem = getattr(exc, "problem", None) or getattr(exc, "msg", None)
        detail = f": {problem}" if problem else ""
        raise TendonError(f"{source}: not valid {'JSON' if p.suffix.lower() == '.json' else 'YAML'}"
                          f"{where}{detail}") from None
    if data is None:
        raise TendonError(f"{source}: the {what} is empty")
    return data


def load_design(path_or_name: str | Path) -> Design:
    r"""A finger design :math:`(A, J(\cdot), q, s_{min}, s_{max})` read from a
    design file and validated: a YAML (.yaml/.yml) or JSON (.json) file, or
    the name of a design shipped with the package (``"finger4"``,
    ``"paper_example2"``, ...; see :func:`builtin_designs`).

    The file format is in ``libtendon/docs/design-files.md``; numbers may be
    expressions such as ``10/sqrt(2)``.

    Parameters
    ----------
    path_or_name : str or pathlib.Path
        A path (anything that exists or has a suffix), else a shipped
        design's name.

    Returns
    -------
    Design
        ``.A`` (m x n), ``.kinematics`` (a :data:`KinematicsSpec`, DH angles in
        rad), ``.q`` [rad], ``.s_max``, ``.s_min`` (None: ``-s_max``),
        ``.independent`` (0-based tendon indices or None), ``.q_min``/``.q_max``
        (joint limits [rad] or None), ``.t_max``/``.t_min``/``.tension_unit``
        (tension limits, or None; ``t_min`` None means 0), ``.length_unit``,
        ``.time_unit``, ``.name``, ``.source`` (the path read).

    Raises
    ------
    TendonError
        No such file and no shipped design of that name; an unreadable, non-UTF-8,
        empty or syntactically invalid file (with the line); a duplicate, unknown
        (with the key it resembles) or missing key; a bad value, named by file
        and key (e.g. ``limits.s_max[0]``), such as a joint-count mismatch or
        speed limits that do not contain 0; tension limits outside
        ``0 <= t_min < t_max`` have ``.code`` ``Status.LIMITS``.

    Warns
    -----
    TendonWarning
        The configuration lies outside the design's ``joint_limits`` (said in
        the file's angle unit).

    Examples
    --------
    >>> import tendon
    >>> d = tendon.load_design("paper_example2")
    >>> d.A.shape, d.q.round(4).tolist(), d.s_max.tolist(), d.length_unit
    ((4, 3), [1.5708, 0.7854, 2.3562], [2.0, 2.0, 2.0, 4.0], 'mm')
    """
    path = resolve_design(str(path_or_name))
    return parse_design(read_document(path, "design file"), str(path))


def builtin_designs() -> dict[str, Path]:
    """The designs shipped with the package, the files ``tendon/designs/*.yaml``,
    by name; each name can be given to :func:`load_design`.

    Returns
    -------
    dict of str to pathlib.Path
        Name (the file's stem, e.g. ``"paper_example2"``) -> path.

    Examples
    --------
    >>> import tendon
    >>> sorted(tendon.builtin_designs())
    ['finger4', 'paper_example1_k1', 'paper_example1_k2', 'paper_example2', 'uncontrollable']
    """
    root = resources.files("tendon") / "designs"
    return {Path(str(p)).stem: Path(str(p)) for p in root.iterdir() if str(p).endswith(".yaml")}


def resolve_design(arg: str) -> Path:
    """A path, or the name of a shipped design."""
    p = Path(arg)
    if p.exists() or p.suffix:
        return p
    shipped = builtin_designs()
    if arg in shipped:
        return shipped[arg]
    raise TendonError(f"{arg}: no such design file, and no shipped design of that name "
                      f"(shipped: {', '.join(sorted(shipped))})")
