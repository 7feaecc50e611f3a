r"""The most dexterous posture of a finger whose A changes with the posture (a
MuJoCo finger): :func:`tendon.best_configuration` for a ``("mujoco", finger)``
kinematics.

The C optimiser (NLopt) evaluates J(q) of the library's own kinematic models;
a MuJoCo finger's A(q) and J(q) come from MuJoCo, in Python. So the search is
done here, on the same v_a: a seeded global sample of the box evaluated as one
posture map (``tendon_posture_map``), then a compass search from its best
posture (each step :func:`tendon.dexterous_velocity` at the finger's A(q),
J(q)), kept only where it improves. Deterministic for a given seed.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi
from .errors import TendonError
from .optimize import BestConfiguration
from .polytope import dexterous_velocity
from .posture_map import posture_map

#: Default budgets, as the C optimiser's.
GLOBAL_EVALUATIONS = 3000
LOCAL_EVALUATIONS = 2000
#: The compass search stops when its step is below this fraction of the box.
XTOL_REL = 1e-10


def _box(finger, q_min: ArrayLike, q_max: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    lo = _ffi.vector(q_min, "q_min", finger.n)
    hi = _ffi.vector(q_max, "q_max", finger.n)
    bad = np.flatnonzero(~(lo < hi))
    if bad.size:
        i = int(bad[0])
        raise TendonError(f"q_min[{i}] = {lo[i]:g} must be below q_max[{i}] = {hi[i]:g} (joint "
                          f"{finger.joints[i]!r})")
    return lo, hi


def _compass(va, q: np.ndarray, best: float, lo: np.ndarray, hi: np.ndarray,
             budget: int) -> tuple[np.ndarray, float, int]:
    """Coordinate steps of +-step along each joint, halved when none improves:
    (posture, v_a, evaluations)."""
    step = 0.1 * (hi - lo)
    used = 0
    while used < budget and np.all(step >= XTOL_REL * (hi - lo)):
        improved = False
        for j in range(len(q)):
            for sign in (1.0, -1.0):
                if used >= budget:
                    break
                trial = q.copy()
                trial[j] = np.clip(q[j] + sign * step[j], lo[j], hi[j])
                value = va(trial)
                used += 1
                if value > best:
                    q, best, improved = trial, value, True
        if not improved:
            step = step / 2
    return q, best, used


def finger_best_configuration(finger, s_max: ArrayLike, q_min: ArrayLike, q_max: ArrayLike,
                              s_min: ArrayLike | None = None, seed: int = 0,
                              global_evaluations: int | None = None,
                              local_evaluations: int | None = None) -> BestConfiguration:
    """argmax v_a(q) over the box for a finger that evaluates its own (A, J)."""
    lo, hi = _box(finger, q_min, q_max)
    n_global = GLOBAL_EVALUATIONS if global_evaluations is None else int(global_evaluations)
    n_local = LOCAL_EVALUATIONS if local_evaluations is None else int(local_evaluations)
    if n_global < 1 or n_local < 0:
        raise TendonError(f"global_evaluations = {n_global} must be >= 1 and local_evaluations = "
                          f"{n_local} >= 0")
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or not 0 <= seed < 2**32:
        raise TendonError(f"seed = {seed!r} must be an integer in 0..2**32-1")
    rng = np.random.default_rng(int(seed))
    Q = np.vstack([(lo + hi) / 2, lo + (hi - lo) * rng.random((n_global - 1, finger.n))])
    A, J = finger.evaluate_many(Q)
    values = posture_map(A, J, s_max, s_min, measures=("v_a",)).v_a
    i = int(np.argmax(values))

    def va(q: np.ndarray) -> float:
        Aq, Jq = finger.evaluate(q)
        return dexterous_velocity(Aq, Jq, s_max, s_min)

    q, best, used = _compass(va, Q[i].copy(), float(values[i]), lo, hi, n_local)
    status = 5 if used >= n_local else 4  # nlopt_result MAXEVAL_REACHED / XTOL_REACHED
    return BestConfiguration(
        q=q, v_a=best, evaluations=n_global + used, global_evaluations=n_global,
        algorithm="SAMPLE (posture map) + COMPASS", global_status=1, local_status=status,
        seed=int(seed),
        message=f"best of {n_global} seeded postures, then {used} compass steps (MuJoCo finger: "
                f"A(q) and J(q) at every posture)")
