"""Results of the design tools on the paper's examples, as plain dicts: for the
reports ("beyond the paper") and the nightly suite's golden values.

Each entry carries the numbers, the seed and algorithm that produced them, and
a tolerance that fits an optimiser (not bit-exactness): compare golden values
with ``abs(new - old) <= tol * max(1, abs(old))``.
"""

from __future__ import annotations

from importlib import resources
from typing import Any

import numpy as np

from .optimize import best_configuration, isotropic_radii
from .design_file import load_design
from .ellipsoid import isotropy
from .kinematics import jacobian

#: Relative tolerances for golden comparisons.
TOLERANCES = {"v_a": 1e-6, "q": 1e-4, "radii": 1e-6, "residual": 1e-8}

#: Radius bounds of Example 1 too tight for isotropy: c absorbs the scale of
#: the radii, so only their ratios matter, and [0.5, 0.6] allows ratios up to
#: 1.2 while A_k1's are 2 (2.309 / 1.155).
TIGHT_BOUNDS = (0.5, 0.6)


def _shipped(name: str):
    return load_design(resources.files("tendon") / "designs" / f"{name}.yaml")


def example2_best_configuration(seed: int = 0, design: Any = None) -> dict[str, Any]:
    """The configuration of largest v_a of Example 2's finger within its joint limits
    (``design``: a loaded design instead of the shipped ``paper_example2``).

    The abduction angle q[0] only rotates S_v about the abduction axis, so v_a
    does not depend on it: compare golden values on v_a and q[1:] only."""
    d = _shipped("paper_example2") if design is None else design
    if d.q_min is None or d.q_max is None:
        raise ValueError(f"design {d.name!r} has no joint limits to search within")
    best = best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, s_min=d.s_min, seed=seed)
    J = jacobian(d.kinematics, d.q)
    from .polytope import dexterous_velocity

    return {
        "design": d.name, "q_rad": best.q.tolist(), "q_deg": np.degrees(best.q).tolist(),
        "v_a": best.v_a, "v_a_at_paper_configuration": dexterous_velocity(d.A, J, d.s_max, d.s_min),
        "q_paper_rad": np.asarray(d.q, float).tolist(),
        "q_min_rad": np.asarray(d.q_min, float).tolist(), "q_max_rad": np.asarray(d.q_max, float).tolist(),
        "evaluations": best.evaluations, "algorithm": best.algorithm, "seed": best.seed,
        "message": best.message,
        "tolerance": {"v_a": TOLERANCES["v_a"], "q[1:]": TOLERANCES["q"]},
    }


def example1_isotropic_radii(seed: int = 0, objective: str = "nominal", k1: Any = None,
                             k2: Any = None, bounds: tuple[float, float] = (0.5, 5.0)) -> dict[str, Any]:
    """An isotropic radius set for Example 1's routing at (30, 135) deg, radii in
    ``bounds`` (default [0.5, 5]), closest to the radii of A_k2 (which is not
    isotropic). ``k1``, ``k2``: loaded designs instead of the shipped ones."""
    k1 = _shipped("paper_example1_k1") if k1 is None else k1
    k2 = _shipped("paper_example1_k2") if k2 is None else k2
    J = jacobian(k1.kinematics, k1.q)
    pattern = np.sign(k1.A).astype(int)
    nominal = np.abs(k2.A[k2.A != 0])
    res = isotropic_radii(J, pattern, bounds[0], bounds[1], r_nominal=nominal, objective=objective,
                          seed=seed)
    return {
        "feasible": res.feasible, "A": res.A.tolist(), "radii": res.radii.tolist(),
        "nominal_radii": nominal.tolist(), "c": res.c, "residual": res.residual,
        "check_residual": isotropy(res.A, J).residual,
        "A_k2_residual": isotropy(k2.A, J).residual,
        "tension_vector": res.tension_vector.tolist(), "tension_margin": res.tension_margin,
        "seed": res.seed, "n_starts": res.n_starts, "solver_status": res.solver_status_name,
        "iterations": res.iterations, "bounds": list(bounds), "objective": objective,
        "message": res.message, "J": J.tolist(),
        "tolerance": {"radii": TOLERANCES["radii"], "residual": TOLERANCES["residual"]},
    }


def smallest_residual_on_grid(J: np.ndarray, pattern: np.ndarray, r_min: float, r_max: float,
                              points: int = 9) -> float:
    """Independent evidence for an infeasible case: the smallest isotropy
    residual ||c^2 A^T A - J^T J||_F / ||J^T J||_F (best c for each set) over
    a grid of ``points`` values per radius in [r_min, r_max], ignoring the
    tension margin (so a bound for the constrained problem too)."""
    pattern = np.asarray(pattern)
    nz = np.flatnonzero(pattern)
    vals = np.linspace(r_min, r_max, points)
    R = np.stack(np.meshgrid(*[vals] * len(nz), indexing="ij"), axis=-1).reshape(-1, len(nz))
    A = np.zeros((len(R), pattern.size))
    A[:, nz] = R * pattern.ravel()[nz]
    A = A.reshape(len(R), *pattern.shape)
    W = np.einsum("kij,kil->kjl", A, A)
    G = J.T @ J
    c2 = np.einsum("kjl,jl->k", W, G) / np.einsum("kjl,kjl->k", W, W)
    res = np.linalg.norm(c2[:, None, None] * W - G, axis=(1, 2)) / np.linalg.norm(G)
    return float(res.min())


def example1_tight_bounds(seed: int = 0, k1: Any = None,
                          bounds: tuple[float, float] = TIGHT_BOUNDS) -> dict[str, Any]:
    """Example 1's routing with radii in ``bounds`` (:data:`TIGHT_BOUNDS`): reported infeasible."""
    k1 = _shipped("paper_example1_k1") if k1 is None else k1
    J = jacobian(k1.kinematics, k1.q)
    pattern = np.sign(k1.A).astype(int)
    lo, hi = bounds
    res = isotropic_radii(J, pattern, lo, hi, seed=seed)
    return {
        "feasible": res.feasible, "bounds": [lo, hi], "residual": res.residual,
        "radii": res.radii.tolist(), "message": res.message, "seed": res.seed,
        "n_starts": res.n_starts, "solver_status": res.solver_status_name,
        "grid_points": 9, "grid_smallest_residual": smallest_residual_on_grid(J, pattern, lo, hi, 9),
        "tolerance": {"residual": 1e-4},
    }


def beyond_the_paper(seed: int = 0) -> dict[str, Any]:
    """All three results, for the paper report's "beyond the paper" section."""
    return {"example2_best_configuration": example2_best_configuration(seed),
            "example1_isotropic_radii": example1_isotropic_radii(seed),
            "example1_tight_bounds": example1_tight_bounds(seed)}


def golden_entries(seed: int = 0) -> dict[str, dict[str, Any]]:
    """The design-tool results the nightly suite compares with golden values:
    per entry ``values`` (only what a fixed seed makes deterministic, plus the
    seed and algorithm, compared exactly) and ``tolerances`` that fit an
    optimiser (``abs(new - old) <= tol * max(1, abs(old))``)."""
    b = example2_best_configuration(seed)
    r = example1_isotropic_radii(seed)
    t = example1_tight_bounds(seed)
    t_pos = bool(np.all(np.asarray(r["tension_vector"]) > 0))
    return {
        "paper_example2 best_configuration (NLopt)": {
            "values": {"v_a": b["v_a"], "q[1:]": b["q_rad"][1:], "algorithm": b["algorithm"],
                       "seed": b["seed"]},
            "tolerances": {"v_a": TOLERANCES["v_a"], "q[1:]": TOLERANCES["q"], "algorithm": 0,
                           "seed": 0},
            "note": "q[0] (abduction) does not change v_a, so it is not compared; q in rad",
        },
        "paper_example1 isotropic_radii (Ipopt)": {
            "values": {"feasible": r["feasible"], "c": r["c"], "radii": r["radii"],
                       "residual": r["residual"], "check_residual": r["check_residual"],
                       "tension_vector": r["tension_vector"], "tension_positive": t_pos,
                       "seed": r["seed"], "n_starts": r["n_starts"]},
            "tolerances": {"feasible": 0, "c": TOLERANCES["radii"], "radii": TOLERANCES["radii"],
                           "residual": TOLERANCES["residual"], "check_residual": TOLERANCES["residual"],
                           "tension_vector": TOLERANCES["radii"], "tension_positive": 0, "seed": 0,
                           "n_starts": 0},
            "note": "routing of A_k1 at (30, 135) deg, radii in [0.5, 5] closest to A_k2's",
        },
        "paper_example1 tight bounds (Ipopt)": {
            "values": {"feasible": t["feasible"], "residual": t["residual"], "seed": t["seed"],
                       "n_starts": t["n_starts"]},
            "tolerances": {"feasible": 0, "residual": t["tolerance"]["residual"], "seed": 0,
                           "n_starts": 0},
            "note": f"radii in {list(TIGHT_BOUNDS)}: must stay infeasible; residual = smallest found",
        },
    }
