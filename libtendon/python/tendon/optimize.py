r"""Optimisers of a routing: isotropic radius sets (Ipopt), the most dexterous configuration
and the best radii (NLopt).

* :func:`isotropic_radii`: pulley radii :math:`r \in [r_{min}, r_{max}]` for a
  fixed routing (the sign pattern of A) such that :math:`c^2A^TA = J^TJ`
  (eq. 10) for some :math:`c > 0`, with a tension vector :math:`t > 0`,
  :math:`A^Tt = 0`, :math:`\min t/\mathrm{mean}\, t \ge` ``tension_margin``.
  Every returned set is re-checked by :func:`tendon.isotropy` and the
  structure analysis before ``feasible`` is set; "none in these bounds" is a
  result (``feasible = False``, smallest residual found), not an exception.
* :func:`best_configuration`: :math:`\arg\max_{q_{min} \le q \le q_{max}} v_a(q)`.
* :func:`best_radii`: radii maximising the worst-case or mean :math:`v_a` over
  a set of configurations, keeping controllability and optionally isotropy.

Deterministic: fixed seeds, reported in the results. Ipopt solves are
serialised inside libtendon (Ipopt 3.11 with MUMPS is not thread-safe), so
these functions may be called from several Python threads.
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

import numpy as np

from . import _ffi
from .errors import TendonError
from .kinematics import KinematicsSpec, Model

_OBJECTIVES = {"nominal": 0, "min-max": 1}
_GLOBAL = {"DIRECT_L": 0, "CRS2": 1, "ISRES": 2}
_LOCAL = {"SBPLX": 0, "NELDERMEAD": 1, "BOBYQA": 2, "none": 3}
_AGGREGATE = {"min": 0, "mean": 1}


def _choice(value: str, table: dict, name: str) -> int:
    if value not in table:
        raise TendonError(f"{name} = {value!r} must be one of {sorted(table)}")
    return table[value]


def _model(kinematics: KinematicsSpec | Model) -> Model:
    return kinematics if isinstance(kinematics, Model) else Model(kinematics)


def _routing(pattern: object, share: object | None) -> tuple[np.ndarray, np.ndarray | None, int]:
    """The sign pattern as int32, the share map (or None) and the radius count."""
    try:
        raw = np.asarray(pattern)
        pat = np.ascontiguousarray(raw, dtype=np.int32)
    except (TypeError, ValueError, OverflowError) as exc:
        raise TendonError(f"pattern must be an m x n array of +1/-1/0: {exc}") from None
    if pat.ndim != 2 or pat.size == 0 or not np.array_equal(pat, raw):
        raise TendonError(f"pattern must be an m x n integer array of +1/-1/0, got {raw!r}")
    if share is None:
        return pat, None, int(np.count_nonzero(pat))
    if isinstance(share, str):
        if share != "joint":
            raise TendonError(f"share = {share!r}: pass 'joint' (one radius per joint) or an m x n "
                              "array of radius indices")
        sh = np.ascontiguousarray(np.broadcast_to(np.arange(pat.shape[1]), pat.shape), dtype=np.int32)
        sh = np.where(pat != 0, sh, 0).astype(np.int32)
        used = sorted(set(sh[pat != 0].tolist()))
        remap = {v: i for i, v in enumerate(used)}
        sh = np.vectorize(lambda v: remap.get(v, 0))(sh).astype(np.int32)
        return pat, np.ascontiguousarray(sh), len(used)
    try:
        sraw = np.asarray(share)
        sh = np.ascontiguousarray(sraw, dtype=np.int32)
    except (TypeError, ValueError, OverflowError) as exc:
        raise TendonError(f"share must be an m x n array of radius indices: {exc}") from None
    if sh.shape != pat.shape:
        raise TendonError(f"share has shape {sh.shape} but pattern has shape {pat.shape}")
    nz = sh[pat != 0]
    return pat, sh, int(nz.max()) + 1 if nz.size else 0


def _routing_struct(pat: np.ndarray, sh: np.ndarray | None, n_radii: int) -> _ffi.Routing:
    """The C routing of (pattern, share); the arrays must outlive the call."""
    m, n = pat.shape
    return _ffi.Routing(m, n, _ffi.address(pat), _ffi.address(sh), n_radii)


def _per_radius(x: object, count: int, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 0:
        a = np.full(count, float(a))
    return _ffi.vector(a, name, count)


@dataclass(frozen=True)
class IsotropicRadii:
    """Result of :func:`isotropic_radii`."""

    feasible: bool  #: True only when the set passed the independent check
    A: np.ndarray  #: m x n structure matrix of the returned radii
    radii: np.ndarray  #: one per radius (shared radii once)
    c: float  #: fingertip speed per unit tendon-speed norm
    residual: float  #: ||c^2 A^T A - J^T J||_F / ||J^T J||_F (smallest found if infeasible)
    tension_vector: np.ndarray  #: positive t with A^T t = 0, smallest entry 1 (zeros if none)
    tension_margin: float  #: min(t)/mean(t) of the best tension vector
    lengths: np.ndarray | None  #: link lengths used (free or fixed), None when J was given
    objective: float
    seed: int
    n_starts: int
    best_start: int
    solver_status: int  #: Ipopt ApplicationReturnStatus of the returned start
    solver_status_name: str  #: its name, from libtendon (e.g. "Solve_Succeeded")
    iterations: int  #: Ipopt iterations over all starts
    message: str


def isotropic_radii(J: object | None, pattern: object, r_min: object, r_max: object, *,
                    share: object | None = None, r_nominal: object | None = None,
                    objective: str = "nominal", tension_margin: float = 0.05,
                    n_starts: int = 8, seed: int = 0, max_iter: int = 500,
                    residual_tol: float = 1e-8, kinematics: KinematicsSpec | Model | None = None,
                    q: object | None = None, length_min: object | None = None,
                    length_max: object | None = None) -> IsotropicRadii:
    r"""Find pulley radii that make the finger isotropic, :math:`c^2A^TA = J^TJ`.

    Parameters
    ----------
    J: n x n Jacobian at the working configuration, or None with ``kinematics`` and ``q``.
    pattern: m x n array of +1/-1/0, the routing (signs of A; zeros stay zero).
    r_min, r_max: radius bounds [L], scalars or one per radius.
    share: None (each non-zero entry its own radius, row-major), ``"joint"``
        (one pulley radius per joint) or an m x n array of radius indices.
    r_nominal: radii to stay close to (``objective="nominal"``); default the midpoints.
    objective: ``"nominal"`` (closest to r_nominal, relative) or ``"min-max"``
        (smallest largest radius).
    tension_margin: required min(t)/mean(t) of a tension vector, in (0, 1).
    n_starts, seed: multi-start; start 0 at the nominal point, start s > 0 from
        ``std::mt19937_64(seed + s)``.
    kinematics, q: the model and configuration giving J (instead of ``J``);
        with ``length_min``/``length_max`` the link lengths are unknowns too.
    """
    pat, sh, n_radii = _routing(pattern, share)
    m, n = pat.shape
    rmin = _per_radius(r_min, n_radii, "r_min")
    rmax = _per_radius(r_max, n_radii, "r_max")
    rnom = None if r_nominal is None else _per_radius(r_nominal, n_radii, "r_nominal")
    opts = _isotropic_options(objective, tension_margin, n_starts, seed, max_iter, residual_tol)
    model = None
    jm = None
    if kinematics is not None:
        model = _model(kinematics)
        qv = _ffi.vector(q, "q (joint angles, rad)", model.n)
        if model.n != n:
            raise TendonError(f"kinematics has {model.n} joints but pattern has {n} columns")
    elif J is None:
        raise TendonError("give the Jacobian J, or kinematics and q")
    else:
        jm = _ffi.matrix(J, "J", cols=n)
        qv = None
    lmin = lmax = None
    n_len = 0
    if model is not None:
        n_len = 3 if model.kind == "finger3" else (model.n if model.kind == "planar" else 0)
        if length_min is not None or length_max is not None:
            if length_min is None or length_max is None:
                raise TendonError("give both length_min and length_max to make link lengths unknowns")
            lmin = _per_radius(length_min, n_len, "length_min")
            lmax = _per_radius(length_max, n_len, "length_max")
    prob = _ffi.IsotropicProblem()
    _ffi.lib.tendon_isotropic_problem_default(C.byref(prob))
    prob.routing = _routing_struct(pat, sh, n_radii)
    prob.J, prob.q = _ffi.address(jm), _ffi.address(qv)
    prob.kin = C.addressof(model.c) if model is not None else None
    prob.length_min, prob.length_max = _ffi.address(lmin), _ffi.address(lmax)
    prob.r_min, prob.r_max, prob.r_nominal = _ffi.address(rmin), _ffi.address(rmax), _ffi.address(rnom)
    A = np.zeros((m, n))
    radii = np.zeros(max(n_radii, 1))
    lengths = np.zeros(max(n_len, 1))
    t = np.zeros(m)
    res = _ffi.IsotropicResult()
    _ffi.call("tendon_isotropic_radii", C.byref(prob), C.byref(opts), A, radii,
              lengths.ctypes.data if model is not None else None, t, C.byref(res))
    return IsotropicRadii(
        feasible=bool(res.feasible), A=A, radii=radii[:n_radii], c=res.c, residual=res.residual,
        tension_vector=t, tension_margin=res.tension_margin,
        lengths=lengths[:n_len] if model is not None and n_len else None, objective=res.objective,
        seed=res.seed, n_starts=res.n_starts, best_start=res.best_start,
        solver_status=res.solver_status, solver_status_name=res.solver_status_name.decode(),
        iterations=res.iterations, message=res.message.decode(errors="replace"))


def _isotropic_options(objective: str, tension_margin: float, n_starts: int, seed: int,
                       max_iter: int, residual_tol: float) -> _ffi.IsotropicOptions:
    opts = _ffi.IsotropicOptions()
    _ffi.lib.tendon_isotropic_options_default(C.byref(opts))
    opts.objective = _choice(objective, _OBJECTIVES, "objective")
    opts.tension_margin = float(tension_margin)
    opts.n_starts = int(n_starts)
    opts.seed = int(seed)
    opts.max_iter = int(max_iter)
    opts.residual_tol = float(residual_tol)
    return opts


def _optimize_options(seed: int, global_algorithm: str, local_algorithm: str,
                      global_evaluations: int | None, local_evaluations: int | None,
                      ) -> _ffi.OptimizeOptions:
    o = _ffi.OptimizeOptions()
    _ffi.lib.tendon_optimize_options_default(C.byref(o))
    o.global_algorithm = _choice(global_algorithm, _GLOBAL, "global_algorithm")
    o.local_algorithm = _choice(local_algorithm, _LOCAL, "local_algorithm")
    if global_evaluations is not None:
        o.global_evaluations = int(global_evaluations)
    if local_evaluations is not None:
        o.local_evaluations = int(local_evaluations)
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or not 0 <= seed < 2**32:
        raise TendonError(f"seed = {seed!r} must be an integer in 0..2**32-1")
    o.seed = int(seed)
    return o


@dataclass(frozen=True)
class BestConfiguration:
    """Result of :func:`best_configuration`."""

    q: np.ndarray  #: joint angles [rad]
    v_a: float  #: v_a at q [L/s]
    evaluations: int  #: objective evaluations, global + polish
    global_evaluations: int
    algorithm: str  #: e.g. "GN_DIRECT_L + LN_SBPLX"
    global_status: int  #: nlopt_result codes (> 0 success)
    local_status: int
    seed: int
    message: str


def best_configuration(kinematics: KinematicsSpec | Model, A: object, s_max: object,
                       q_min: object, q_max: object, s_min: object | None = None, seed: int = 0,
                       *, global_algorithm: str = "DIRECT_L", local_algorithm: str = "SBPLX",
                       global_evaluations: int | None = None,
                       local_evaluations: int | None = None) -> BestConfiguration:
    r""":math:`\arg\max v_a(q)` over :math:`q_{min} \le q \le q_{max}` [rad]: NLopt's
    global derivative-free search (GN_DIRECT_L by default; CRS2 and ISRES are
    seeded with ``seed``) then a local polish (LN_SBPLX by default)."""
    model = _model(kinematics)
    a = _ffi.matrix(A, "A", cols=model.n)
    m = a.shape[0]
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    ql = _ffi.vector(q_min, "q_min", model.n)
    qh = _ffi.vector(q_max, "q_max", model.n)
    opts = _optimize_options(seed, global_algorithm, local_algorithm, global_evaluations,
                             local_evaluations)
    q = np.zeros(model.n)
    r = _ffi.Optimum()
    _ffi.call("tendon_best_configuration", C.byref(model.c), m, a, _ffi.address(lo), hi, ql, qh,
              C.byref(opts), q, C.byref(r))
    return BestConfiguration(
        q=q, v_a=r.v_a, evaluations=r.evaluations, global_evaluations=r.global_evaluations,
        algorithm=f"{r.global_algorithm.decode()} + {r.local_algorithm.decode()}",
        global_status=r.global_status, local_status=r.local_status, seed=r.seed,
        message=r.message.decode(errors="replace"))


@dataclass(frozen=True)
class BestRadii:
    """Result of :func:`best_radii`."""

    radii: np.ndarray
    A: np.ndarray
    v_a: float  #: worst-case or mean v_a over the configurations [L/s]
    feasible: bool  #: tension margin (and isotropy, if asked) hold at the radii
    tension_margin: float
    isotropy_residual: float | None
    evaluations: int
    algorithm: str
    seed: int
    message: str


def best_radii(kinematics: KinematicsSpec | Model, pattern: object, r_min: object,
               r_max: object, s_max: object, Q: object, s_min: object | None = None, *,
               share: object | None = None, aggregate: str = "min",
               tension_margin: float = 0.05, isotropic_at: int | None = None, seed: int = 0,
               global_algorithm: str = "DIRECT_L", local_algorithm: str = "SBPLX",
               global_evaluations: int | None = None,
               local_evaluations: int | None = None) -> BestRadii:
    r"""Radii in :math:`[r_{min}, r_{max}]` maximising the worst-case
    (``aggregate="min"``) or mean v_a over the configurations ``Q`` (k x n, rad),
    keeping min(t)/mean(t) >= ``tension_margin`` and, with ``isotropic_at=i``,
    isotropy at ``Q[i]`` (then the polish is LN_COBYLA under both constraints)."""
    model = _model(kinematics)
    pat, sh, n_radii = _routing(pattern, share)
    m, n = pat.shape
    if n != model.n:
        raise TendonError(f"pattern has {n} columns but the kinematics has {model.n} joints")
    rmin = _per_radius(r_min, n_radii, "r_min")
    rmax = _per_radius(r_max, n_radii, "r_max")
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    Qa = _ffi.matrix(np.atleast_2d(np.asarray(Q, dtype=float)), "Q", cols=n)
    opts = _optimize_options(seed, global_algorithm, local_algorithm, global_evaluations,
                             local_evaluations)
    prob = _ffi.BestRadiiProblem()
    _ffi.lib.tendon_best_radii_problem_default(C.byref(prob))
    prob.kin = C.addressof(model.c)
    prob.routing = _routing_struct(pat, sh, n_radii)
    prob.r_min, prob.r_max = _ffi.address(rmin), _ffi.address(rmax)
    prob.s_min, prob.s_max = _ffi.address(lo), _ffi.address(hi)
    prob.k, prob.Q = Qa.shape[0], _ffi.address(Qa)
    prob.aggregate = _choice(aggregate, _AGGREGATE, "aggregate")
    prob.tension_margin = float(tension_margin)
    prob.isotropic_at = -1 if isotropic_at is None else int(isotropic_at)
    radii = np.zeros(n_radii)
    A = np.zeros((m, n))
    r = _ffi.Optimum()
    _ffi.call("tendon_best_radii", C.byref(prob), C.byref(opts), radii, A, C.byref(r))
    return BestRadii(
        radii=radii, A=A, v_a=r.v_a, feasible=bool(r.feasible), tension_margin=r.tension_margin,
        isotropy_residual=None if isotropic_at is None else r.isotropy_residual,
        evaluations=r.evaluations,
        algorithm=f"{r.global_algorithm.decode()} + {r.local_algorithm.decode()}", seed=r.seed,
        message=r.message.decode(errors="replace"))
