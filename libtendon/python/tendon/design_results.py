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

from .design import best_configuration, isotropic_radii
from .design_file import load_design
from .ellipsoid import isotropy
from .kinematics import jacobian

#: Relative tolerances for golden comparisons.
TOLERANCES = {"v_a": 1e-6, "q": 1e-4, "radii": 1e-6, "residual": 1e-8}


def _shipped(name: str):
    return load_design(resources.files("tendon") / "designs" / f"{name}.yaml")


def example2_best_configuration(seed: int = 0) -> dict[str, Any]:
    """The configuration of largest v_a of Example 2's finger within its joint limits.

    The abduction angle q[0] only rotates S_v about the abduction axis, so v_a
    does not depend on it: compare golden values on v_a and q[1:] only."""
    d = _shipped("paper_example2")
    best = best_configuration(d.kinematics, d.A, d.s_max, d.q_min, d.q_max, s_min=d.s_min, seed=seed)
    J = jacobian(d.kinematics, d.q)
    from .polytope import dexterous_velocity

    return {
        "design": d.name, "q_rad": best.q.tolist(), "q_deg": np.degrees(best.q).tolist(),
        "v_a": best.v_a, "v_a_at_paper_configuration": dexterous_velocity(d.A, J, d.s_max, d.s_min),
        "evaluations": best.evaluations, "algorithm": best.algorithm, "seed": best.seed,
        "tolerance": {"v_a": TOLERANCES["v_a"], "q[1:]": TOLERANCES["q"]},
    }


def example1_isotropic_radii(seed: int = 0, objective: str = "nominal") -> dict[str, Any]:
    """An isotropic radius set for Example 1's routing at (30, 135) deg, radii in
    [0.5, 5], closest to the radii of A_k2 (which is not isotropic)."""
    k1, k2 = _shipped("paper_example1_k1"), _shipped("paper_example1_k2")
    J = jacobian(k1.kinematics, k1.q)
    pattern = np.sign(k1.A).astype(int)
    nominal = np.abs(k2.A[k2.A != 0])
    res = isotropic_radii(J, pattern, 0.5, 5.0, r_nominal=nominal, objective=objective, seed=seed)
    return {
        "feasible": res.feasible, "A": res.A.tolist(), "radii": res.radii.tolist(),
        "nominal_radii": nominal.tolist(), "c": res.c, "residual": res.residual,
        "check_residual": isotropy(res.A, J).residual,
        "A_k2_residual": isotropy(k2.A, J).residual,
        "tension_vector": res.tension_vector.tolist(), "tension_margin": res.tension_margin,
        "seed": res.seed, "n_starts": res.n_starts, "solver_status": res.solver_status_name,
        "tolerance": {"radii": TOLERANCES["radii"], "residual": TOLERANCES["residual"]},
    }


def beyond_the_paper(seed: int = 0) -> dict[str, Any]:
    """Both results, for the paper report's "beyond the paper" section."""
    return {"example2_best_configuration": example2_best_configuration(seed),
            "example1_isotropic_radii": example1_isotropic_radii(seed)}
