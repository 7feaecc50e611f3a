r"""Moment-arm checks of a finger whose structure matrix changes with the posture
(a MuJoCo design): over a grid of postures within the joint ranges, where the
paper's validity conditions hold (rank A(q) = n and a strictly positive tension
vector t with :math:`A(q)^T t = 0`, section 2) and where not; moment arms that
change sign (a tendon whose path crosses a joint's axis); tendons that cross no
joint at some postures (slack there: no tension of theirs reaches a joint) or at
none; and v_a, f_a over the grid through the posture map.

``import tendon`` does not import this module; :func:`tendon.analyze` does for
a MuJoCo design.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np

from .design_file import Design
from .posture_map import posture_map
from .structure import structure_report

#: At most this many postures in the grid (5 values per joint, else 3, else
#: this many seeded random postures).
MAX_GRID = 4096
#: Postures listed where the conditions fail, at most.
LISTED = 10


def posture_bounds(design: Design) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) joint values [rad] the posture checks cover: the design's
    joint limits, or the working configuration +- 60 degrees without them."""
    q = design.q
    lo = design.q_min if design.q_min is not None else q - math.radians(60)
    hi = design.q_max if design.q_max is not None else q + math.radians(60)
    return lo, hi


def posture_grid(design: Design) -> tuple[np.ndarray, int]:
    """(postures k x n, values per joint or 0 for random) within
    :func:`posture_bounds`."""
    lo, hi = posture_bounds(design)
    n = len(lo)
    per = next((p for p in (5, 3) if p ** n <= MAX_GRID), 0)
    if per:
        return np.array(list(itertools.product(*[np.linspace(a, b, per) for a, b in zip(lo, hi)]))), per
    return lo + (hi - lo) * np.random.default_rng(0).random((MAX_GRID, n)), 0


def _names(design: Design) -> tuple[list[str], list[str]]:
    finger = design.kinematics[1]
    tendons = list(design.tendons or [f"s{i + 1}" for i in range(design.A.shape[0])])
    return tendons, list(getattr(finger, "joints", [f"q{j + 1}" for j in range(design.A.shape[1])]))


def _validity(A: np.ndarray, Q: np.ndarray) -> dict[str, Any]:
    """Per posture: rank A = n and a strictly positive tension vector."""
    n = A.shape[2]
    rank_ok, tension_ok = np.zeros(len(A), bool), np.zeros(len(A), bool)
    for i, Ai in enumerate(A):
        rep = structure_report(Ai)
        rank_ok[i], tension_ok[i] = rep.rank == n, rep.tension_vector is not None
    bad = np.flatnonzero(~(rank_ok & tension_ok))
    return {"valid": int(np.sum(rank_ok & tension_ok)), "rank_deficient": int(np.sum(~rank_ok)),
            "no_positive_tension": int(np.sum(~tension_ok)), "mask": rank_ok & tension_ok,
            "failing": [{"q_deg": np.degrees(Q[i]).round(3).tolist(),
                         "reason": "rank(A) < n" if not rank_ok[i] else "no strictly positive tension vector"}
                        for i in bad[:LISTED]]}


def _signs(A: np.ndarray, tendons: list[str], joints: list[str], tol: float) -> dict[str, Any]:
    """Sign changes of each A_ij over the grid, and rows that are zero."""
    pos, neg = (A > tol).any(axis=0), (A < -tol).any(axis=0)
    changes = [{"tendon": tendons[i], "joint": joints[j], "min": float(A[:, i, j].min()),
                "max": float(A[:, i, j].max())}
               for i, j in zip(*np.nonzero(pos & neg))]
    zero_row = ~(np.abs(A) > tol).any(axis=2)  # k x m: crosses no joint at that posture
    slack = [{"tendon": tendons[i], "postures": int(zero_row[:, i].sum())}
             for i in np.flatnonzero(zero_row.any(axis=0) & ~zero_row.all(axis=0))]
    return {"sign_changes": changes, "slack": slack,
            "no_joint": [tendons[i] for i in np.flatnonzero(zero_row.all(axis=0))]}


def _stats(x: np.ndarray | None, mask: np.ndarray) -> dict[str, Any] | None:
    if x is None or not mask.any():
        return None
    v = x[mask]
    return {"min": float(v.min()), "max": float(v.max()), "mean": float(v.mean())}


def moment_arm_checks(design: Design) -> dict[str, Any]:
    """The checks of a MuJoCo design over its posture grid, JSON-ready:
    ``grid`` (postures, values per joint, bounds [deg]), ``valid``,
    ``rank_deficient``, ``no_positive_tension``, ``failing`` (up to 10
    postures with the reason), ``sign_changes`` (tendon, joint, min, max of
    A_ij [length]), ``slack`` (tendons that cross no joint at some postures,
    with how many), ``no_joint`` (tendons that cross none anywhere), ``v_a``
    and ``f_a`` (min, max, mean over the valid postures, or None)."""
    finger = design.kinematics[1]
    Q, per = posture_grid(design)
    A, J = finger.evaluate_many(Q)
    tendons, joints = _names(design)
    lo, hi = posture_bounds(design)
    out: dict[str, Any] = {"grid": {"postures": len(Q), "per_joint": per,
                                    "q_min_deg": np.degrees(lo).tolist(),
                                    "q_max_deg": np.degrees(hi).tolist()}}
    validity = _validity(A, Q)
    mask = validity.pop("mask")
    out.update(validity)
    out.update(_signs(A, tendons, joints, tol=1e-12 * max(float(np.abs(A).max()), 1e-300)))
    maps = _maps(design, A[mask], J[mask])
    out["v_a"] = _stats(maps.get("v_a"), np.ones(int(mask.sum()), bool))
    out["f_a"] = _stats(maps.get("f_a"), np.ones(int(mask.sum()), bool))
    return out


def _maps(design: Design, A: np.ndarray, J: np.ndarray) -> dict[str, np.ndarray]:
    """v_a (with speed limits) and f_a (with tension limits) at valid postures."""
    if not len(A):
        return {}
    out = {}
    if design.s_max is not None:
        out["v_a"] = posture_map(A, J, design.s_max, design.s_min, measures=("v_a",)).v_a
    if design.t_max is not None:
        out["f_a"] = posture_map(A, J, t_max=design.t_max, t_min=design.t_min, measures=("f_a",)).f_a
    return out


def moment_arm_sweeps(design: Design, points: int = 61) -> tuple[np.ndarray, np.ndarray]:
    """(angles n x points [rad], A_ij along each sweep: n x points x m) with
    joint j swept over its range and the others at the working configuration."""
    finger = design.kinematics[1]
    lo, hi = posture_bounds(design)
    angles = np.array([np.linspace(a, b, points) for a, b in zip(lo, hi)])
    arms = np.empty((len(lo), points, design.A.shape[0]))
    for j in range(len(lo)):
        postures = np.tile(design.q, (points, 1))
        postures[:, j] = angles[j]
        arms[j] = finger.evaluate_many(postures)[0][:, :, j]
    return angles, arms


def format_checks(c: dict[str, Any], length_unit: str, speed_unit: str,
                  force_unit: str | None) -> list[str]:
    """The checks as lines of ``tendon analyze``'s text."""
    g = c["grid"]
    how = f"{g['per_joint']} per joint" if g["per_joint"] else "seeded random"
    lines = [f"moment arms over {g['postures']} postures ({how}) in the joint ranges:",
             f"  valid (rank n, positive tension) at {c['valid']}; rank < n at {c['rank_deficient']}; "
             f"no positive tension at {c['no_positive_tension']}"]
    lines += [f"  fails at q = {f['q_deg']} deg: {f['reason']}" for f in c["failing"]]
    for s in c["sign_changes"]:
        lines.append(f"  sign change: tendon {s['tendon']} at joint {s['joint']}: A from "
                     f"{s['min']:.4g} to {s['max']:.4g} {length_unit} (its path crosses the axis)")
    for s in c["slack"]:
        lines.append(f"  slack: tendon {s['tendon']} crosses no joint at {s['postures']} postures")
    if c["no_joint"]:
        lines.append(f"  crosses no joint anywhere: {', '.join(c['no_joint'])}")
    if not (c["sign_changes"] or c["slack"] or c["no_joint"]):
        lines.append("  no sign change, no slack tendon")
    for key, unit in (("v_a", speed_unit), ("f_a", force_unit)):
        if c[key] is not None:
            s = c[key]
            lines.append(f"  {key} over the valid postures: min {s['min']:.4g}, mean {s['mean']:.4g}, "
                         f"max {s['max']:.4g} {unit}")
    return lines
