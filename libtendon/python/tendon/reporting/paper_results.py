"""Results of libtendon's design tools on the paper's examples: section 6 of
the paper report ("beyond the paper") and the ``design_tools`` section of the
nightly golden file (:func:`golden_entries`).

Each result carries its numbers with the seed and algorithm that produced
them. :data:`TOLERANCES` fit an optimiser, not bit-exactness: golden values
compare with ``abs(new - old) <= tol * max(1, abs(old))``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..design_file import Design
from ..ellipsoid import isotropy
from ..kinematics import jacobian
from ..maps import dexterity_map
from ..optimize import best_configuration, isotropic_radii
from ..polytope import dexterous_velocity

#: Relative tolerances for golden comparisons.
TOLERANCES = {"v_a": 1e-6, "q": 1e-4, "radii": 1e-6, "residual": 1e-8}

#: Radius bounds of Example 1 too tight for isotropy: c absorbs the scale of
#: the radii, so only their ratios matter, and [0.5, 0.6] allows ratios up to
#: 1.2 while A_k1's are 2 (2.309 / 1.155).
TIGHT_BOUNDS = (0.5, 0.6)

#: Tolerance of the tight case's residual: the smallest one an optimiser
#: found, so only roughly reproducible.
TIGHT_RESIDUAL_TOL = 1e-4

#: Largest relative residual of c^2 A^T A = J^T J that the independent check accepts.
CHECK_TOL = 1e-8


def _shipped(name: str) -> Design:
    from . import design

    return design(name)


@dataclass(frozen=True)
class BestConfigurationResult:
    """NLopt's configuration of largest v_a within the design's joint limits,
    beside v_a at the paper's configuration. Angles in rad."""

    design: str
    q: np.ndarray
    v_a: float
    q_paper: np.ndarray
    v_a_at_paper_configuration: float
    q_min: np.ndarray
    q_max: np.ndarray
    evaluations: int
    algorithm: str
    seed: int
    message: str

    @property
    def gain(self) -> float:
        """v_a at the optimum minus v_a at the paper's configuration."""
        return self.v_a - self.v_a_at_paper_configuration

    @property
    def gain_percent(self) -> float:
        return 100 * self.gain / self.v_a_at_paper_configuration

    @property
    def q_change(self) -> np.ndarray:
        """Optimum minus the paper's configuration [rad]."""
        return self.q - self.q_paper

    def joints_at_limit(self, tol: float = 1e-9) -> list[tuple[int, str]]:
        """(0-based joint, "lower" or "upper") of each joint after the first
        that ends within ``tol`` of a limit; the first, the abduction, does
        not change v_a, so where it ends means nothing."""
        out = []
        for j in range(1, len(self.q)):
            lo, hi = abs(self.q[j] - self.q_min[j]), abs(self.q[j] - self.q_max[j])
            if min(lo, hi) < tol:
                out.append((j, "lower" if lo < tol else "upper"))
        return out


def example2_best_configuration(seed: int = 0, design: Design | None = None) -> BestConfigurationResult:
    """The configuration of largest v_a of Example 2's finger within its joint limits
    (``design``: a loaded design instead of the shipped ``paper_example2``).

    The abduction angle q[0] only rotates S_v about the abduction axis, so v_a
    does not depend on it: compare golden values on v_a and q[1:] only."""
    d = _shipped("paper_example2") if design is None else design
    if d.q_min is None or d.q_max is None:
        raise ValueError(f"design {d.name!r} has no joint limits to search within")
    best = best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, s_min=d.s_min, seed=seed)
    J = jacobian(d.kinematics, d.q)
    return BestConfigurationResult(
        design=d.name, q=np.asarray(best.q, float), v_a=best.v_a,
        q_paper=np.asarray(d.q, float), v_a_at_paper_configuration=dexterous_velocity(d.A, J, d.s_max, d.s_min),
        q_min=np.asarray(d.q_min, float), q_max=np.asarray(d.q_max, float),
        evaluations=best.evaluations, algorithm=best.algorithm, seed=best.seed, message=best.message)


def abduction_spread(design: Design, q: np.ndarray, points: int = 91) -> float:
    """max - min of v_a while only the first joint (the abduction) moves over
    its joint range, the others held at ``q``: zero up to rounding, since the
    abduction turns S_v rigidly."""
    Q = np.tile(np.asarray(q, float), (points, 1))
    Q[:, 0] = np.linspace(design.q_min[0], design.q_max[0], points)
    va = dexterity_map(design.kinematics, design.A, design.s_max, Q, s_min=design.s_min,
                       measures=("v_a",)).v_a
    return float(np.ptp(va))


@dataclass(frozen=True)
class IsotropyCheck:
    """c^2 A^T A = J^T J and A^T t = 0 checked with numpy alone from a
    returned A, c and tension vector t (not the library's isotropy test)."""

    lhs: np.ndarray  #: c^2 A^T A
    JtJ: np.ndarray
    residual: float  #: ||c^2 A^T A - J^T J||_F / ||J^T J||_F
    At_t: float  #: ||A^T t||_inf
    passes: bool  #: residual <= CHECK_TOL, t > 0 and ||A^T t||_inf <= 1e-9 max |t|


def independent_isotropy_check(A: np.ndarray, c: float, t: np.ndarray, J: np.ndarray) -> IsotropyCheck:
    A, t, J = np.asarray(A, float), np.asarray(t, float), np.asarray(J, float)
    lhs, G = c ** 2 * A.T @ A, J.T @ J
    residual = float(np.linalg.norm(lhs - G) / np.linalg.norm(G))
    At_t = float(np.abs(A.T @ t).max())
    passes = bool(residual <= CHECK_TOL and t.min() > 0 and At_t <= 1e-9 * np.abs(t).max())
    return IsotropyCheck(lhs, G, residual, At_t, passes)


@dataclass(frozen=True)
class IsotropicRadiiResult:
    """Ipopt's isotropic radius set for Example 1's routing, with the checks."""

    feasible: bool
    A: np.ndarray
    radii: np.ndarray
    nominal_radii: np.ndarray  #: the radii of A_k2 it is drawn towards
    c: float
    residual: float
    check_residual: float  #: the library's isotropy test of the returned A
    A_k2_residual: float
    tension_vector: np.ndarray
    tension_margin: float
    seed: int
    n_starts: int
    solver_status: str
    iterations: int
    bounds: tuple[float, float]
    objective: str
    message: str
    J: np.ndarray
    check: IsotropyCheck

    @property
    def tension_positive(self) -> bool:
        return bool(np.all(self.tension_vector > 0))


def example1_isotropic_radii(seed: int = 0, objective: str = "nominal", k1: Design | None = None,
                             k2: Design | None = None,
                             bounds: tuple[float, float] = (0.5, 5.0)) -> IsotropicRadiiResult:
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
    return IsotropicRadiiResult(
        feasible=res.feasible, A=res.A, radii=res.radii, nominal_radii=nominal, c=res.c,
        residual=res.residual, check_residual=isotropy(res.A, J).residual,
        A_k2_residual=isotropy(k2.A, J).residual, tension_vector=res.tension_vector,
        tension_margin=res.tension_margin, seed=res.seed, n_starts=res.n_starts,
        solver_status=res.solver_status_name, iterations=res.iterations, bounds=tuple(bounds),
        objective=objective, message=res.message, J=J,
        check=independent_isotropy_check(res.A, res.c, res.tension_vector, J))


def pulleys(A: np.ndarray) -> list[tuple[str, int]]:
    """("s<tendon>, joint <joint>", flat index into A) of each nonzero entry
    of A (each pulley), 1-based names, row by row."""
    A = np.asarray(A)
    n = A.shape[1]
    return [(f"s{k // n + 1}, joint {k % n + 1}", int(k)) for k in np.flatnonzero(np.sign(A))]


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


@dataclass(frozen=True)
class TightBoundsResult:
    """Example 1's routing with radius bounds that admit no isotropic set."""

    feasible: bool
    bounds: tuple[float, float]
    residual: float  #: the smallest residual Ipopt found
    radii: np.ndarray
    message: str
    seed: int
    n_starts: int
    solver_status: str
    grid_points: int
    grid_smallest_residual: float  #: :func:`smallest_residual_on_grid`

    @property
    def max_ratio(self) -> float:
        """The largest ratio of two radii the bounds allow."""
        return self.bounds[1] / self.bounds[0]


def example1_tight_bounds(seed: int = 0, k1: Design | None = None,
                          bounds: tuple[float, float] = TIGHT_BOUNDS) -> TightBoundsResult:
    """Example 1's routing with radii in ``bounds`` (:data:`TIGHT_BOUNDS`): reported infeasible."""
    k1 = _shipped("paper_example1_k1") if k1 is None else k1
    J = jacobian(k1.kinematics, k1.q)
    pattern = np.sign(k1.A).astype(int)
    lo, hi = bounds
    res = isotropic_radii(J, pattern, lo, hi, seed=seed)
    return TightBoundsResult(
        feasible=res.feasible, bounds=(lo, hi), residual=res.residual, radii=res.radii,
        message=res.message, seed=res.seed, n_starts=res.n_starts, solver_status=res.solver_status_name,
        grid_points=9, grid_smallest_residual=smallest_residual_on_grid(J, pattern, lo, hi, 9))


def golden_entries(seed: int = 0) -> dict[str, dict[str, Any]]:
    """The design-tool results the nightly suite compares with golden values,
    JSON-ready as the golden file's ``design_tools`` section: per entry
    ``values`` (only what a fixed seed makes deterministic, plus the seed and
    algorithm, compared exactly) and ``tolerances`` that fit an optimiser."""
    b = example2_best_configuration(seed)
    r = example1_isotropic_radii(seed)
    t = example1_tight_bounds(seed)
    return {
        "paper_example2 best_configuration (NLopt)": {
            "values": {"v_a": b.v_a, "q[1:]": b.q[1:].tolist(), "algorithm": b.algorithm,
                       "seed": b.seed},
            "tolerances": {"v_a": TOLERANCES["v_a"], "q[1:]": TOLERANCES["q"], "algorithm": 0,
                           "seed": 0},
            "note": "q[0] (abduction) does not change v_a, so it is not compared; q in rad",
        },
        "paper_example1 isotropic_radii (Ipopt)": {
            "values": {"feasible": r.feasible, "c": r.c, "radii": r.radii.tolist(),
                       "residual": r.residual, "check_residual": r.check_residual,
                       "tension_vector": r.tension_vector.tolist(), "tension_positive": r.tension_positive,
                       "seed": r.seed, "n_starts": r.n_starts},
            "tolerances": {"feasible": 0, "c": TOLERANCES["radii"], "radii": TOLERANCES["radii"],
                           "residual": TOLERANCES["residual"], "check_residual": TOLERANCES["residual"],
                           "tension_vector": TOLERANCES["radii"], "tension_positive": 0, "seed": 0,
                           "n_starts": 0},
            "note": "routing of A_k1 at (30, 135) deg, radii in [0.5, 5] closest to A_k2's",
        },
        "paper_example1 tight bounds (Ipopt)": {
            "values": {"feasible": t.feasible, "residual": t.residual, "seed": t.seed,
                       "n_starts": t.n_starts},
            "tolerances": {"feasible": 0, "residual": TIGHT_RESIDUAL_TOL, "seed": 0, "n_starts": 0},
            "note": f"radii in {list(TIGHT_BOUNDS)}: must stay infeasible; residual = smallest found",
        },
    }


__all__ = ["TOLERANCES", "TIGHT_BOUNDS", "TIGHT_RESIDUAL_TOL", "CHECK_TOL", "BestConfigurationResult",
           "example2_best_configuration", "abduction_spread", "IsotropyCheck",
           "independent_isotropy_check", "IsotropicRadiiResult", "example1_isotropic_radii", "pulleys",
           "smallest_residual_on_grid", "TightBoundsResult", "example1_tight_bounds", "golden_entries"]
