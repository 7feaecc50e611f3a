"""Finger design files (YAML or JSON): kinematics, configuration with explicit
units, structure matrix, tendon speed limits.

Numbers may be written as expressions such as ``10/sqrt(2)`` or ``3*sqrt(6)/4``
(arithmetic, ``sqrt``, ``sin``, ``cos``, ``tan``, ``pi``), so the paper's exact
values can be typed as printed. Every problem raises TendonError with one line
naming the file, the key and what is wrong. The values are read by
:mod:`tendon.validation`, whose rules the sweep files share; this module knows
the sections of a design file.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from . import display
from .errors import Status, TendonError, warn
from .kinematics import (KinematicsSpec, first_non_positive, jacobian, joint_positions,
                         warn_pulleys_against_links)
from .validation import ANGLE_UNITS, Reader, did_you_mean, read_document, short

TOP_KEYS = {"name", "description", "units", "kinematics", "configuration", "structure_matrix",
            "limits", "independent", "joint_limits", "tension_limits"}


@dataclass(frozen=True)
class Design:
    """A parsed design file, or a MuJoCo model's finger (:func:`tendon.from_mujoco`).
    Angles are stored in radians."""

    name: str
    kinematics: KinematicsSpec  #: ("planar"|"finger3"|"dh"|"mujoco", params), DH angles in rad
    q: np.ndarray  #: working configuration [rad]
    A: np.ndarray  #: m x n structure matrix
    s_max: np.ndarray | None  #: None only from a MuJoCo model without every speed limit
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
    tendons: tuple[str, ...] | None = None  #: tendon names (from_mujoco); None for design files
    missing: tuple[str, ...] = ()  #: what the source model did not give (from_mujoco), one line each

    @property
    def J(self) -> np.ndarray:
        """The fingertip Jacobian (d x n) at the design's configuration q, from
        :func:`tendon.jacobian` on its kinematics."""
        return jacobian(self.kinematics, self.q)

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

    def _repr_html_(self) -> str:
        """A notebook's display: the design's numbers and the finger at q."""
        try:
            points = joint_positions(self.kinematics, self.q)
        except TendonError:  # a MuJoCo model's finger has no chain to draw
            points = None
        return display.design_html(self, points)


def _kinematics(r: Reader, x: Any) -> tuple[KinematicsSpec, int]:
    """The ``kinematics`` section and the joint count n it fixes, which every
    later section is checked against."""
    kin = r.mapping(x, "kinematics", {"model"}, {"lengths", "table", "angle_unit"})
    model = kin["model"]
    if model in ("planar", "finger3"):
        if "lengths" not in kin:
            raise r.fail("kinematics.lengths", f"is missing (model {model} needs link lengths)")
        lengths = r.vector(kin["lengths"], "kinematics.lengths", 3 if model == "finger3" else None)
        i = first_non_positive(lengths)
        if i is not None:
            raise r.fail(f"kinematics.lengths[{i}]", f"{lengths[i]:g} must be > 0: a real link has a "
                                                     f"positive length")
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
    raise r.fail("kinematics.model", f"must be 'planar', 'finger3', 'dh' or 'mujoco', got "
                                     f"{short(model)}")


def _limits(r: Reader, x: Any, m: int) -> tuple[np.ndarray, np.ndarray | None]:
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


def _independent(r: Reader, ind: Any, n: int, m: int) -> tuple[int, ...]:
    """The ``independent`` tendons: n distinct indices into the m tendons."""
    if not isinstance(ind, list):
        raise r.fail("independent", f"expected a list of {n} tendon indices, got {short(ind)}")
    if len(ind) != n:
        raise r.fail("independent", f"expected {n} tendon indices (one per joint), got {len(ind)}")
    for a, i in enumerate(ind):
        r.index(i, f"independent[{a}]", m, "tendon")
        if i in ind[:a]:
            raise r.fail(f"independent[{a}]", f"{i} repeats a tendon already chosen")
    return tuple(ind)


def _tensions(r: Reader, x: Any, key: str, m: int) -> np.ndarray:
    """m tensions: a list of m numbers, or one number for every tendon."""
    if isinstance(x, list):
        return r.vector(x, key, m)
    if isinstance(x, bool) or not isinstance(x, (int, float, str)):
        raise r.fail(key, f"expected a number (for every tendon) or a list of {m} numbers, "
                          f"got {short(x)}")
    return np.full(m, r.number(x, key))


def _tension_limits(r: Reader, x: Any, m: int) -> tuple[np.ndarray, np.ndarray | None, str]:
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


def _joint_limits(r: Reader, x: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(q_min, q_max) [rad] of the ``joint_limits`` section, each lower below its upper."""
    jl = r.mapping(x, "joint_limits", {"unit", "lower", "upper"}, set())
    s = r.unit(jl["unit"], "joint_limits.unit")
    q_min = r.vector(jl["lower"], "joint_limits.lower", n) * s
    q_max = r.vector(jl["upper"], "joint_limits.upper", n) * s
    r.bounds(q_min, q_max, "joint_limits", strict=True)
    return q_min, q_max


def _structure_matrix(r: Reader, x: Any, spec: KinematicsSpec, n: int) -> np.ndarray:
    """The m x n structure matrix. When its column count disagrees with the
    joints of the kinematics, both are named: either may be the wrong one."""
    A = r.matrix(x, "structure_matrix")
    if A.shape[1] != n:
        key = "kinematics.table" if spec[0] == "dh" else "kinematics.lengths"
        what = "DH rows" if spec[0] == "dh" else "link lengths"
        raise r.fail(key, f"{n} {what} give {n} joints, but structure_matrix has {A.shape[1]} "
                          f"columns (one per joint): make the two agree")
    return A


def warn_outside_joint_limits(where: str, Q: np.ndarray, q_min: np.ndarray, q_max: np.ndarray,
                              unit: str, name: str = "configuration.q", hint: str = "") -> None:
    """A configuration (or each row of Q) outside the design's own joint limits
    is legal but is rarely meant, and an angle in the wrong unit (radians
    under ``unit: deg``, or degrees in the radian API) lands there: say so, in
    the file's angle unit."""
    out = np.argwhere((Q < q_min) | (Q > q_max))
    if out.size:
        i, scale = tuple(int(k) for k in out[0]), 1.0 / ANGLE_UNITS[unit]
        j = i[-1]
        warn(f"{where}: {name}{''.join(f'[{k}]' for k in i)} = {Q[i] * scale:g} {unit} is outside "
             f"joint_limits [{q_min[j] * scale:g}, {q_max[j] * scale:g}] {unit}{hint}")


def parse_design(data: Any, source: str = "<design>") -> Design:
    """Validate a design given as a dict (as loaded from YAML/JSON)."""
    kin = data.get("kinematics") if isinstance(data, dict) else None
    if isinstance(kin, dict) and kin.get("model") == "mujoco":
        from .mujoco_file import parse_mujoco_design  # A(q), J(q) from a MuJoCo model

        return parse_mujoco_design(data, source)
    r = Reader(source)
    d = r.mapping(data, "", {"kinematics", "configuration", "structure_matrix", "limits"},
                  TOP_KEYS - {"kinematics", "configuration", "structure_matrix", "limits"})
    spec, n = _kinematics(r, d["kinematics"])
    A = _structure_matrix(r, d["structure_matrix"], spec, n)
    warn_pulleys_against_links(source, A, spec)
    m = A.shape[0]
    q = r.angles(d["configuration"], "configuration", n)
    s_max, s_min = _limits(r, d["limits"], m)
    independent = _independent(r, d["independent"], n, m) if "independent" in d else None
    q_min, q_max = _joint_limits(r, d["joint_limits"], n) if "joint_limits" in d else (None, None)
    if q_min is not None:
        warn_outside_joint_limits(source, q, q_min, q_max, d["configuration"]["unit"])

    t_max, t_min, t_unit = (_tension_limits(r, d["tension_limits"], m) if "tension_limits" in d
                            else (None, None, None))
    units = r.mapping(d.get("units", {}), "units", set(), {"length", "time"})
    name = r.text(d.get("name", Path(source).stem), "name", empty=True)
    length_unit = r.text(units["length"], "units.length") if "length" in units else "length units"
    time_unit = r.text(units["time"], "units.time") if "time" in units else "s"
    return Design(name=name, kinematics=spec, q=q, A=A, s_max=s_max, s_min=s_min,
                  independent=independent, q_min=q_min, q_max=q_max,
                  length_unit=length_unit, time_unit=time_unit,
                  source=source, raw=d, t_max=t_max, t_min=t_min, tension_unit=t_unit)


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
        ``.A`` (m x n), ``.J`` (d x n, the Jacobian at ``.q``), ``.kinematics``
        (a :data:`KinematicsSpec`, DH angles in rad), ``.q`` [rad], ``.s_max``,
        ``.s_min`` (None: ``-s_max``), ``.independent`` (0-based tendon indices or None), ``.q_min``/``.q_max``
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


def as_design(design: Any, what: str = "design") -> Design:
    """What a user has, as a Design: a Design itself, a shipped design's name
    or a design file's path (str or pathlib.Path), loaded by
    :func:`load_design`. Anything else raises TendonError saying what is
    accepted; an unknown name or missing file names the shipped designs."""
    if isinstance(design, Design):
        return design
    if isinstance(design, (str, Path)):
        if not Path(design).exists() and str(design) not in builtin_designs():
            raise TendonError(f"{what}: {str(design)!r}: no such design file, and no shipped design "
                              f"of that name (shipped: {', '.join(sorted(builtin_designs()))})")
        return load_design(design)
    raise TendonError(f"{what}: expected a Design, a shipped design's name or a design file's path, "
                      f"got {short(design)} (shipped designs: {', '.join(sorted(builtin_designs()))})")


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
    >>> sorted(tendon.builtin_designs())  # doctest: +NORMALIZE_WHITESPACE
    ['finger4', 'paper_example1_k1', 'paper_example1_k2', 'paper_example2',
     'paper_example2_mujoco_fixed', 'paper_example2_mujoco_spatial', 'uncontrollable']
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
                      f"({did_you_mean(arg, shipped)}shipped: {', '.join(sorted(shipped))})")
