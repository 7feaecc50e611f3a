"""The whole analysis of one design, as one JSON-ready dict: what
`tendon analyze` prints and what the reports tabulate."""

from __future__ import annotations

import math
from typing import Any, Callable

import numpy as np

from pathlib import Path

from .design_file import Design, as_design
from .ellipsoid import isotropy, velocity_ellipsoid
from .errors import Status, TendonError
from .force import ForcePolytope, force_polytope
from .kinematics import tip_position
from .polytope import Polytope, tendon_polytope, velocity_polytope
from .structure import coordination, structure_report
from .validation import ANGLE_UNITS


def _labels(prefix: str, indices: Any) -> str:
    """0-based indices as the paper's 1-based labels: [0, 1] -> 's1, s2'."""
    return ", ".join(f"{prefix}{i + 1}" for i in indices)


def _num(x: float) -> float | str:
    """JSON has no infinity: +inf becomes the string "inf"."""
    return "inf" if math.isinf(x) else float(x)


def _signed(x: float) -> float | str:
    """JSON has no infinity: +-inf become the strings "inf" and "-inf"."""
    return ("inf" if x > 0 else "-inf") if math.isinf(x) else float(x)


def force_dict(F: ForcePolytope, unit: str, t_max: np.ndarray,
               t_min: np.ndarray | None) -> dict[str, Any]:
    """The ``"force"`` entry of :func:`analyze`: the summary keys first, then
    the vertices (with their tensions) and facets for the review tables."""
    return {
        "f_a": _signed(F.f_a), "f_max": _signed(F.f_max), "capacity_margin": _signed(F.capacity_margin),
        "origin": F.origin, "n_vertices": int(len(F.vertices)), "n_facets": int(len(F.offsets)),
        "bounded": F.bounded, "empty": F.empty, "unit": unit,
        "t_min": (np.zeros_like(t_max) if t_min is None else t_min).tolist(),
        "t_max": t_max.tolist(), "flat": F.flat,
        "vertices": F.vertices.tolist(), "tensions": F.tensions.tolist(),
        "facets": [{"normal": F.normals[f].tolist(), "offset": float(F.offsets[f]),
                    "vertices": [int(i) for i in F.facet_vertices[f]]}
                   for f in range(len(F.offsets))],
    }


def polytope_dict(P: Polytope) -> dict[str, Any]:
    return {
        "vertices": P.vertices.tolist(),
        "facets": [{"normal": P.normals[f].tolist(), "offset": float(P.offsets[f]),
                    "vertices": [int(i) for i in P.facet_vertices[f]]}
                   for f in range(len(P.offsets))],
        "flat": P.flat,
        "affine_dim": P.affine_dim,
        "v_a": P.inscribed_radius,
        "v_max": P.max_speed,
    }


def _unless_too_large(out: dict[str, Any], key: str, compute: Callable[[], Any]) -> None:
    """out[key] = compute(), or, when that part enumerates more than
    settings.max_combinations, a note in out["skipped_parts"][key] instead:
    one part out of reach does not take the rest of the analysis with it."""
    try:
        out[key] = compute()
    except TendonError as exc:
        if exc.code != Status.TOO_LARGE:
            raise
        out.setdefault("skipped_parts", {})[key] = f"skipped: {exc}"


def _velocity_and_force(design: Design, J: np.ndarray) -> dict[str, Any]:
    """The entries of :func:`analyze` that need rank A = n: B, the ellipsoid,
    isotropy, S_s, S_v and, with tension limits, the force polytope."""
    out: dict[str, Any] = {}

    def relation() -> dict[str, Any]:
        B = coordination(design.A, design.independent)
        return {"independent": list(B.independent), "dependent": list(B.dependent),
                "B": np.asarray(B).tolist()}

    def tendon_space() -> dict[str, Any]:
        Ss = tendon_polytope(design.A, design.s_max, design.s_min, design.independent)
        return dict(polytope_dict(Ss), independent=list(Ss.independent))

    _unless_too_large(out, "coordination", relation)
    ell = velocity_ellipsoid(design.A, J)
    iso = isotropy(design.A, J)
    out["ellipsoid"] = {"radii": ell.radii.tolist(), "axes": ell.axes.tolist(),
                        "volume": ell.volume, "condition": _num(ell.condition), "rank": ell.rank}
    out["isotropy"] = {"isotropic": iso.isotropic, "c": iso.c, "residual": iso.residual,
                       "tol": iso.tol}
    if design.s_max is None:  # a MuJoCo model without a speed limit for every tendon
        out["polytopes_skipped"] = "no tendon speed limits s_max: no S_s, S_v or v_a"
    else:
        _unless_too_large(out, "tendon_polytope", tendon_space)
        _unless_too_large(out, "velocity_polytope", lambda: polytope_dict(
            velocity_polytope(design.A, J, design.s_max, design.s_min)))
    if design.has_tension_limits:
        _unless_too_large(out, "force", lambda: force_dict(
            force_polytope(design.A, J, design.t_max, design.t_min), design.tension_unit,
            design.t_max, design.t_min))
    return out


def _header(design: Design, J: np.ndarray, rep: Any) -> dict[str, Any]:
    """analyze's keys every design has: the design, its configuration and the
    structure verdict."""
    return {
        "name": design.name,
        "source": design.source,
        "units": {"length": design.length_unit, "time": design.time_unit, "angle": "rad"},
        "m": int(design.A.shape[0]),
        "n": int(design.A.shape[1]),
        "d": int(J.shape[0]),
        "q": design.q.tolist(),
        "configuration": {"unit": design.angle_unit,
                          "q": (design.q / ANGLE_UNITS[design.angle_unit]).tolist()},
        "tip": tip_position(design.kinematics, design.q).tolist(),
        "jacobian": J.tolist(),
        "structure": {
            "rank": rep.rank,
            "controllable": rep.controllable,
            "pseudo_triangular": rep.pseudo_triangular,
            "contiguous": rep.contiguous,
            "tension_vector": None if rep.tension_vector is None else rep.tension_vector.tolist(),
            "tension_margin": rep.tension_margin,
            "reasons": list(rep.reasons),
        },
    }


def analyze(design: Design | str | Path) -> dict[str, Any]:
    r"""Every quantity of the paper's sections 2-4 for one design at its configuration q:
    :math:`p(q)`, :math:`J(q)`, the structure verdict, B (eq. 5), the ellipsoid (eq. 8),
    isotropy (eq. 10), :math:`S_s`, :math:`S_v = JP` and :math:`v_a` (eq. 17), as one
    JSON-ready dict (what ``tendon analyze --json`` prints). An uncontrollable design
    still gets its verdict and reasons; when rank A < n the rest is left out, with a note.

    Parameters
    ----------
    design : Design, str or pathlib.Path
        A validated design (e.g. from :func:`load_design`), a shipped design's
        name (``"finger4"``) or a design file's path.

    Returns
    -------
    dict
        Keys ``name``, ``source``, ``units``, ``m``, ``n``, ``q`` [rad],
        ``configuration`` (unit and q as in the file), ``tip``, ``jacobian``,
        ``structure``; for a MuJoCo design ``moment_arms`` (the checks over a
        posture grid, :func:`tendon.moment_arms.moment_arm_checks`); and either
        ``skipped`` (rank A < n) or ``coordination``, ``ellipsoid``,
        ``isotropy``, ``tendon_polytope``, ``velocity_polytope`` (vertices,
        facets, ``v_a``, ``v_max``, ...; ``polytopes_skipped`` in their place
        when the design has no speed limits); when the design has
        tension limits also ``force``: ``f_a``, ``f_max``, ``capacity_margin``,
        ``origin`` ('interior'|'boundary'|'exterior'), ``n_vertices``,
        ``n_facets``, ``bounded``, ``empty``, ``unit`` (the tension unit), and
        ``t_min``, ``t_max``, ``flat``, ``vertices``, ``tensions``, ``facets``
        (infinities as the strings "inf"/"-inf"). Indices are 0-based. Parts
        that would enumerate over ``settings.max_combinations`` (B, S_s, F):
        left out, each noted in ``skipped_parts`` (key -> "skipped: <why>").

    Raises
    ------
    TendonError
        Not a design, an unknown name or a missing file (the message lists the
        shipped designs); a bad design file (as :func:`load_design`); a
        computation the design's numbers do not allow (singular ``independent``).

    Warns
    -----
    TendonWarning
        An angle above :math:`2\pi` rad (a non-positive link length raises
        TendonError).

    Examples
    --------
    >>> import tendon
    >>> r = tendon.analyze(tendon.load_design("paper_example2"))
    >>> r["structure"]["controllable"], round(r["velocity_polytope"]["v_a"], 4)
    (True, 7.698)
    """
    design = as_design(design, "analyze")
    J = design.J
    rep = structure_report(design.A)
    out = _header(design, J, rep)
    if design.kinematics[0] == "mujoco":  # A changes with q: the checks over the posture grid
        from .moment_arms import moment_arm_checks

        out["moment_arms"] = moment_arm_checks(design)
    if rep.rank < design.A.shape[1]:
        out["skipped"] = "rank(A) < n: no coordination relation, ellipsoid or polytopes exist"
        return out
    out.update(_velocity_and_force(design, J))
    return out


def _fmt_vec(v: Any, prec: int = 4) -> str:
    return "(" + ", ".join(f"{x: .{prec}f}" for x in v) + ")"


def format_text(r: dict[str, Any]) -> str:
    """Human-readable rendering of analyze()'s dict."""
    u = r["units"]
    speed = f"{u['length']}/{u['time']}"
    s = r["structure"]
    lines = [f"{r['name']}  ({r['source']})",
             f"  {r['n']} joints, {r['m']} tendons; q = {_fmt_vec(r['configuration']['q'])} "
             f"{r['configuration']['unit']}",
             "",
             "Structure matrix (paper section 2)",
             f"  rank {s['rank']}, contiguous routing: {'yes' if s['contiguous'] else 'no'}, "
             f"pseudo-triangular: {'yes' if s['pseudo_triangular'] else 'no'}"]
    if s["tension_vector"] is not None:
        lines.append(f"  tension vector t = {_fmt_vec(s['tension_vector'])}  (margin min/mean = "
                     f"{s['tension_margin']:.4f})")
    lines.append(f"  controllable: {'YES' if s['controllable'] else 'NO'}")
    lines += [f"    - {why}" for why in s["reasons"]]
    if "moment_arms" in r:
        from .moment_arms import format_checks

        lines += [""] + format_checks(r["moment_arms"], u["length"], speed,
                                      r.get("force", {}).get("unit"))
    if "skipped" in r:
        lines += ["", f"  {r['skipped']}"]
        return "\n".join(lines)
    lines += _coordination_lines(r)
    e, iso = r["ellipsoid"], r["isotropy"]
    cond = e["condition"] if isinstance(e["condition"], str) else f"{e['condition']:.4f}"
    lines += ["", "Velocity manipulability ellipsoid (eq. 8), per unit tendon-speed norm",
              f"  semi-axes {_fmt_vec(e['radii'])} {speed}, volume {e['volume']:.4f}, "
              f"condition {cond}",
              f"  isotropic ({_isotropy_rule(r)}): {'YES' if iso['isotropic'] else 'no'}; c = {iso['c']:.6f}, "
              f"relative residual {iso['residual']:.2e} (tol {iso['tol']:.0e})"]
    lines += _velocity_lines(r, speed)
    if "force" in r:
        lines += _force_lines(r["force"])
    elif "force" in r.get("skipped_parts", {}):
        lines += ["", f"Force polytope F {r['skipped_parts']['force']}"]
    return "\n".join(lines)


def _coordination_lines(r: dict[str, Any]) -> list[str]:
    """The coordination section of format_text, or why it was skipped."""
    if "coordination" not in r:
        return ["", f"Coordination relation (eq. 5) {r['skipped_parts']['coordination']}"]
    c = r["coordination"]
    lines = ["", f"Coordination relation (eq. 5), independent tendons {_labels('s', c['independent'])}"]
    for k, row in zip(c["dependent"], c["B"]):
        terms = " ".join(f"{b:+.4f}*s{i + 1}" for b, i in zip(row, c["independent"]))
        lines.append(f"  s{k + 1} = {terms}")
    return lines


def _velocity_lines(r: dict[str, Any], speed: str) -> list[str]:
    """The polytope section of format_text: S_s and S_v with their vertices,
    v_a and v_max, or why there are none."""
    if "polytopes_skipped" in r:
        return ["", f"  {r['polytopes_skipped']}"]
    lines: list[str] = []
    skipped = r.get("skipped_parts", {})
    # Vertex labels as in the review report: t1.. for S_s, p1.. for S_v.
    coordinates = ("" if "tendon_polytope" not in r else
                   f", coordinates ({_labels('s', r['tendon_polytope']['independent'])})")
    for title, key, label in ((f"Tendon-velocity polytope S_s (figure 4){coordinates}",
                               "tendon_polytope", "t"),
                              ("Fingertip velocity polytope S_v (figure 6)", "velocity_polytope", "p")):
        if key in skipped:
            lines += ["", f"{title} {skipped[key]}"]
            continue
        P = r[key]
        lines += ["", f"{title}: {len(P['vertices'])} vertices, {len(P['facets'])} facets"
                  + (" - FLAT (singular configuration)" if P["flat"] else "")]
        for i, v in enumerate(P["vertices"]):
            lines.append(f"  {label + str(i + 1):<4s}{_fmt_vec(v)}")
    if "velocity_polytope" not in r:
        return lines
    v = r["velocity_polytope"]
    lines += ["", f"Dexterous manipulating velocity v_a (eq. 17) = {v['v_a']:.6f} {speed}",
              f"Largest fingertip speed v_max            = {v['v_max']:.6f} {speed}"]
    if not r["structure"]["controllable"]:
        lines.append("  (not controllable, see Structure matrix: these speeds follow from the "
                     "speed limits alone; tensions cannot keep every tendon taut, so the finger "
                     "cannot be driven at all of them)")
    return lines


def _isotropy_rule(r: dict[str, Any]) -> str:
    """The paper's eq. 10 is for a square J; for d < n the test is its
    generalisation J (A^T A)^-1 J^T = c^2 I."""
    return "eq. 10" if r["d"] == r["n"] else "J (A^T A)^-1 J^T = c^2 I, eq. 10 for d < n"


def _quantity(x: float | str, unit: str) -> str:
    return f"{x} {unit}" if isinstance(x, str) else f"{x:.6f} {unit}"


def _force_lines(f: dict[str, Any]) -> list[str]:
    """The force section of format_text: F's shape, its vertices with their
    tensions, and the force measures (docs/force.md)."""
    u = f["unit"]
    shape = ("EMPTY (no tensions within the limits balance any tip force)" if f["empty"]
             else "UNBOUNDED (singular configuration)" if not f["bounded"]
             else f"{f['n_vertices']} vertices, {f['n_facets']} facets"
             + (" - FLAT" if f["flat"] else ""))
    lines = ["", f"Force polytope F, tensions {_fmt_vec(f['t_min'], 2)} .. "
                 f"{_fmt_vec(f['t_max'], 2)} {u}: {shape}"]
    for i, (v, t) in enumerate(zip(f["vertices"], f["tensions"])):
        lines.append(f"  {'f' + str(i + 1):<4s}{_fmt_vec(v)} {u}   t = {_fmt_vec(t, 3)}")
    lines += [f"Origin of F: {f['origin']}; capacity margin = {_quantity(f['capacity_margin'], u)}",
              f"Dexterous force f_a     = {_quantity(f['f_a'], u)}",
              f"Largest tip force f_max = {_quantity(f['f_max'], u)}"]
    return lines


__all__ = ["analyze", "force_dict", "format_text", "polytope_dict", "TendonError"]
