"""The nightly regression suite: key quantities of a fixed set of designs,
compared with golden values committed in ``reports/golden/nightly.json``.

A quantity passes when ``max |computed - golden| / max(1, max |golden|) <= tol``
(relative for large values, absolute below 1), with ``tol`` from the golden
file's ``tolerances``. Vertex sets compare by count and by the Hausdorff
distance between the two sets (vertex order does not matter); booleans and
counts must be equal. ``tendon report nightly --update-golden`` rewrites the
values from the current library and keeps the tolerances.

The file's ``design_tools`` section holds the results of the design tools on
the paper's examples (:func:`tendon.reporting.paper_results.golden_entries`: NLopt's
best configuration, Ipopt's isotropic radius set and a case it must report
infeasible), each entry with its own ``tolerances`` that fit an optimiser;
seeds, algorithms and verdicts compare exactly.

A design whose structure matrix changes with the posture (a MuJoCo design) also
holds its values per posture (:func:`posture_quantities`): A(q), v_a and f_a at
each posture of a grid of ``POSTURES_PER_JOINT`` values per joint over the
joint ranges, so a moment arm that moves anywhere in the ranges (a changed
model, a changed MuJoCo) fails the night, not only one at the working
configuration.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

#: Designs of the nightly suite (shipped design names).
SUITE: tuple[str, ...] = ("paper_example1_k1", "paper_example1_k2", "paper_example2", "finger4",
                          "uncontrollable", "paper_example2_mujoco_spatial")

#: Values per joint of the posture grid of a MuJoCo design's golden values
#: (3^n postures: the ends and the middle of each joint's range).
POSTURES_PER_JOINT = 3

#: Tolerances written into a new golden file (per quantity).
DEFAULT_TOLERANCES: dict[str, float] = {
    "controllable": 0, "rank": 0, "tension_vector": 1e-9, "coordination": 1e-9,
    "ellipsoid_radii": 1e-9, "c": 1e-9, "isotropic": 0, "v_a": 1e-9, "v_max": 1e-9,
    "Ss_vertices": 1e-9, "Sv_vertices": 1e-9, "Sv_facets": 0,
    "postures": 1e-12, "moment_arms": 1e-9, "posture_v_a": 1e-9, "posture_f_a": 1e-9,
}


def quantities(name: str) -> dict[str, Any]:
    """The compared quantities of one design (JSON-ready), taken from
    :func:`tendon.analysis.analyze` so the nightly checks what `tendon analyze`
    reports."""
    from ..analysis import analyze
    from . import design

    d = design(name)
    q = quantities_of(analyze(d))
    if d.kinematics[0] == "mujoco":
        q.update(posture_quantities(d))
    return q


def posture_quantities(d: Any) -> dict[str, Any]:
    """A MuJoCo design's values per posture (JSON-ready): ``postures`` (k x n
    [rad], the grid), ``moment_arms`` (A(q) at each, k x m x n), and
    ``posture_v_a``, ``posture_f_a`` (0 where the finger is singular or
    uncontrollable) where the design has speed or tension limits."""
    import itertools

    from ..moment_arms import posture_bounds
    from ..posture_map import posture_map

    lo, hi = posture_bounds(d)
    Q = np.array(list(itertools.product(*[np.linspace(a, b, POSTURES_PER_JOINT)
                                          for a, b in zip(lo, hi)])))
    A, J = d.kinematics[1].evaluate_many(Q)
    out: dict[str, Any] = {"postures": Q.tolist(), "moment_arms": A.tolist()}
    if d.s_max is not None:
        out["posture_v_a"] = posture_map(A, J, d.s_max, d.s_min, measures=("v_a",)).v_a.tolist()
    if d.t_max is not None:
        out["posture_f_a"] = posture_map(A, J, t_max=d.t_max, t_min=d.t_min,
                                         measures=("f_a",)).f_a.tolist()
    return out


def quantities_of(result: dict[str, Any]) -> dict[str, Any]:
    """The golden file's quantities picked out of an :func:`~tendon.analysis.analyze`
    result; a design with rank(A) < n has only the structure ones."""
    s = result["structure"]
    q: dict[str, Any] = {"controllable": s["controllable"], "rank": s["rank"],
                         "tension_vector": s["tension_vector"]}
    if "skipped" in result:
        return q
    Ss, Sv = result["tendon_polytope"], result["velocity_polytope"]
    q.update({
        "coordination": result["coordination"]["B"],
        "ellipsoid_radii": result["ellipsoid"]["radii"],
        "c": result["isotropy"]["c"], "isotropic": result["isotropy"]["isotropic"],
        "v_a": Sv["v_a"], "v_max": Sv["v_max"],
        "Ss_vertices": Ss["vertices"], "Sv_vertices": Sv["vertices"],
        "Sv_facets": len(Sv["facets"]),
    })
    return q


@dataclass(frozen=True)
class Check:
    design: str
    quantity: str
    golden: str  #: short text of the golden value
    computed: str
    difference: float
    tol: float
    passed: bool


def _short(x: Any) -> str:
    if x is None:
        return "none"
    if isinstance(x, str):
        return x
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, (int, float)):
        return f"{x:.6g}" if isinstance(x, float) else str(x)
    a = np.asarray(x, dtype=float)
    if a.ndim > 2 or (a.ndim == 1 and a.size > 8):
        return f"{' x '.join(map(str, a.shape))} values"
    if a.ndim == 2 and a.shape[0] > 2:
        return f"{a.shape[0]} vertices" if a.shape[1] <= 3 or a.shape[0] > 4 else f"{a.shape} matrix"
    return "(" + ", ".join(f"{v:.4g}" for v in a.ravel()) + ")"


def difference(quantity: str, computed: Any, golden: Any) -> float:
    """The compared difference (see the module docstring); inf when the
    shapes or kinds differ."""
    if computed is None or golden is None:
        return 0.0 if computed is None and golden is None else np.inf
    if isinstance(golden, str) or isinstance(computed, str):
        return 0.0 if computed == golden else 1.0
    if isinstance(golden, (bool, int)):
        return 0.0 if computed == golden else 1.0
    c, g = np.asarray(computed, dtype=float), np.asarray(golden, dtype=float)
    scale = max(1.0, float(np.max(np.abs(g))) if g.size else 1.0)
    if quantity.endswith("_vertices"):
        if c.shape != g.shape:
            return np.inf
        D = np.linalg.norm(c[:, None, :] - g[None, :, :], axis=2)
        return float(max(D.min(axis=0).max(), D.min(axis=1).max())) / scale
    if c.shape != g.shape:
        return np.inf
    return float(np.max(np.abs(c - g))) / scale if c.size else 0.0


def compare(golden: dict[str, Any], suite: tuple[str, ...] | list[str]) -> list[Check]:
    """Every quantity of every suite design against the golden file."""
    tols = {**DEFAULT_TOLERANCES, **golden.get("tolerances", {})}
    out = []
    for name in suite:
        g = golden.get("designs", {}).get(name)
        computed = quantities(name)
        if g is None:
            out.append(Check(name, "(golden values)", "missing", "-", np.inf, 0, False))
            continue
        keys = set(g) | set(computed)
        for key in [k for k in DEFAULT_TOLERANCES if k in keys] + sorted(keys - set(DEFAULT_TOLERANCES)):
            cv, gv = computed.get(key), g.get(key)
            if key in g and key not in computed:
                cv = "(not computed)"
            diff = np.inf if isinstance(cv, str) else difference(key, cv, gv)
            tol = float(tols.get(key, 1e-9))
            out.append(Check(name, key, _short(gv), cv if isinstance(cv, str) else _short(cv),
                             diff, tol, bool(diff <= tol)))
    return out


def compare_design_tools(golden: dict[str, Any]) -> list[Check]:
    """The design-tool entries (seed 0) against the golden file's ``design_tools``;
    an entry missing on either side fails."""
    from .paper_results import golden_entries

    computed = golden_entries()
    gold = golden.get("design_tools", {})
    out = []
    for name in list(computed) + [k for k in gold if k not in computed]:
        g, c = gold.get(name), computed.get(name)
        if g is None or c is None:
            out.append(Check(name, "(golden values)" if g is None else "(not computed)",
                             "missing" if g is None else "present", "-", np.inf, 0, False))
            continue
        tols = {**c["tolerances"], **g.get("tolerances", {})}
        gv_all, cv_all = g.get("values", {}), c["values"]
        for key in list(cv_all) + [k for k in gv_all if k not in cv_all]:
            gv, cv = gv_all.get(key), cv_all.get(key, "(not computed)")
            if key not in gv_all:
                gv = "(no golden value)"
            diff = difference(key, cv, gv)
            tol = float(tols.get(key, 0.0))
            out.append(Check(name, key, _short(gv), _short(cv), diff, tol, bool(diff <= tol)))
    return out


@dataclass(frozen=True)
class Nightly:
    """One run of the nightly comparison: `tendon report nightly` takes its
    exit status from it and the nightly notebook lays it out."""

    golden: dict[str, Any]  #: the golden file's content
    suite: tuple[str, ...]
    design_checks: list[Check]
    tool_checks: list[Check]  #: empty when the design tools are not checked

    @property
    def checks(self) -> list[Check]:
        return self.design_checks + self.tool_checks

    @property
    def failed(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]

    @property
    def passed(self) -> bool:
        return not self.failed

    @property
    def tolerances(self) -> dict[str, float]:
        """The designs' tolerances in force: the defaults, then the golden file's."""
        return {**DEFAULT_TOLERANCES, **self.golden.get("tolerances", {})}

    @property
    def tool_results(self) -> int:
        """How many design-tool results were checked."""
        return len({c.design for c in self.tool_checks})

    def summary(self) -> dict[str, Any]:
        """The machine-readable summary written as ``nightly.json`` (an infinite
        difference as 1e300, since JSON has no infinity)."""
        return {"passed": self.passed, "checked": len(self.checks),
                "failed": [{**asdict(c), "difference": float(min(c.difference, 1e300))}
                           for c in self.failed]}


def nightly(golden_path: str | Path, suite: tuple[str, ...] | list[str],
            design_tools: bool = True) -> Nightly:
    """Compare the suite (and, with ``design_tools``, the design tools' results)
    with the golden file at ``golden_path``."""
    from . import repo_path

    gold = json.loads(repo_path(golden_path).read_text())
    return Nightly(gold, tuple(suite), compare(gold, suite),
                   compare_design_tools(gold) if design_tools else [])


def design_tools_golden(old: dict[str, Any]) -> dict[str, Any]:
    """Fresh design-tool entries, keeping the tolerances stated in ``old``."""
    from .paper_results import golden_entries

    new = golden_entries()
    for name, entry in new.items():
        entry["tolerances"].update(old.get(name, {}).get("tolerances", {}))
    return new


def write_golden(path: Path, suite: tuple[str, ...] | list[str]) -> dict[str, Any]:
    """Recompute the golden values of ``suite`` and write them to ``path``,
    keeping the tolerances of an existing file."""
    from .._ffi import VERSION

    old = json.loads(path.read_text()) if path.exists() else {}
    data = {
        "about": "Golden values for `tendon report nightly`; refresh on purpose with "
                 "`tendon report nightly --update-golden` and review the diff. A check passes when "
                 "max|computed - golden| / max(1, max|golden|) <= tol; each design_tools entry "
                 "(optimiser results, seed 0) states its own tolerances.",
        "libtendon": VERSION,
        "tolerances": {**DEFAULT_TOLERANCES, **old.get("tolerances", {})},
        "designs": {name: quantities(name) for name in suite},
        "design_tools": design_tools_golden(old.get("design_tools", {})),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    return data


__all__ = ["SUITE", "POSTURES_PER_JOINT", "DEFAULT_TOLERANCES", "quantities", "quantities_of",
           "posture_quantities", "Check", "difference", "compare",
           "compare_design_tools", "Nightly", "nightly", "design_tools_golden", "write_golden"]
