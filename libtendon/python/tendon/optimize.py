r"""Optimisers of a routing: isotropic radius sets (Ipopt), the most dexterous configuration
and the best radii (NLopt).

* :func:`isotropic_radii`: pulley radii :math:`r \in [r_{min}, r_{max}]` for a
  fixed routing (the sign pattern of A) such that the finger is isotropic for
  some :math:`c > 0` by :func:`tendon.isotropy`'s criterion: :math:`c^2A^TA = J^TJ`
  (eq. 10) for a square J, :math:`J(A^TA)^{-1}J^T = c^2I_d` for a redundant
  finger (d < n, where eq. 10 cannot hold), with a tension vector :math:`t > 0`,
  :math:`A^Tt = 0`, :math:`\min t/\mathrm{mean}\, t \ge` ``tension_margin``.
  Every returned set is re-checked by :func:`tendon.isotropy` and the
  structure analysis before ``feasible`` is set; "none in these bounds" is a
  result (``feasible = False``, smallest residual found), not an exception.
  ``objective="nominal"`` minimises :math:`\sum_p ((r_p - r_{nom,p})/r_{nom,p})^2`
  (``r_nominal``, default the midpoints of the bounds), ``"min-max"`` the
  largest radius; start 0 of ``n_starts`` is the nominal point, start s > 0 is
  drawn from ``std::mt19937_64(seed + s)``. ``share`` is None (each non-zero
  entry of ``pattern`` its own radius, numbered row-major), ``"joint"`` (one
  radius per joint) or an m x n array of radius indices. J is d x n, d <= n;
  with ``kinematics`` and ``q`` it is :math:`J(q)`, and with
  ``length_min``/``length_max`` (planar, finger3) the link lengths are unknowns too.
* :func:`best_configuration`: :math:`\arg\max_{q_{min} \le q \le q_{max}} v_a(q)`.
* :func:`best_radii`: radii maximising the worst-case or mean :math:`v_a` over
  a set of configurations, keeping controllability and optionally isotropy.

Deterministic: fixed seeds, reported in the results. Ipopt solves are
serialised inside libtendon (Ipopt 3.11 with MUMPS is not thread-safe), so
these functions may be called from several Python threads.
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display
from .design_file import Design, as_design, warn_outside_joint_limits
from .errors import Status, TendonError
from .kinematics import KinematicsSpec, Model, rotation_only_joints, warn_degrees

_OBJECTIVES = {"nominal": 0, "min-max": 1}
_GLOBAL = {"DIRECT_L": 0, "CRS2": 1, "ISRES": 2}
_LOCAL = {"SBPLX": 0, "NELDERMEAD": 1, "BOBYQA": 2, "none": 3}
_AGGREGATE = {"min": 0, "mean": 1}


#: What each optimiser's argument is, read from a design given in its place.
_FROM_DESIGN: dict[str, Callable[[Design], Any]] = {
    "A": lambda d: d.A, "s_max": lambda d: d.s_max, "s_min": lambda d: d.s_min,
    "q_min": lambda d: d.q_min, "q_max": lambda d: d.q_max,
    "pattern": lambda d: np.sign(d.A).astype(np.int32), "Q": lambda d: d.q[None, :],
}


def _from_design(source: Any, what: str, given: dict[str, Any],
                 required: int) -> tuple[Any, list[Any], Design | None]:
    """(kinematics, the arguments' values in the order given, design): when
    ``source`` is a Design, a shipped design's name or a design file, its
    kinematics and each argument left None read from it (:data:`_FROM_DESIGN`);
    otherwise ``source`` as given. Any of the first ``required`` arguments
    still None is an error naming it (but A, which a MuJoCo finger brings as
    A(q) of each posture)."""
    d = as_design(source, what) if isinstance(source, (Design, str, Path)) else None
    if d is not None:
        given = {k: (_FROM_DESIGN[k](d) if v is None and k in _FROM_DESIGN else v)
                 for k, v in given.items()}
    kinematics = source if d is None else d.kinematics
    own_A = isinstance(kinematics, tuple) and len(kinematics) == 2 and kinematics[0] == "mujoco"
    missing = [k for k in list(given)[:required] if given[k] is None and not (own_A and k == "A")]
    if missing:
        names = " and ".join(f"{k}=" for k in missing)
        why = (f"design {d.name!r} has no {', '.join(missing)}" if d is not None
               else f"{', '.join(missing)} not given")
        raise TendonError(f"{what}: {why}; pass {names} (or a Design that has "
                          f"{'them' if len(missing) > 1 else 'it'})")
    return kinematics, list(given.values()), d


def _choice(value: str, table: dict, name: str) -> int:
    if value not in table:
        raise TendonError(f"{name} = {value!r} must be one of {sorted(table)}")
    return table[value]


def _model(kinematics: KinematicsSpec | Model) -> Model:
    return kinematics if isinstance(kinematics, Model) else Model(kinematics)


def _routing(pattern: ArrayLike, share: ArrayLike | str | None) -> tuple[np.ndarray, np.ndarray | None, int]:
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


def _per_radius(x: ArrayLike, count: int, name: str) -> np.ndarray:
    a = _ffi.real_array(x, name, "vector")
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
    residual: float  #: tendon.isotropy's residual of A (smallest found if infeasible)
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

    def __repr__(self) -> str:
        return (f"IsotropicRadii(feasible={self.feasible}, c={self.c:.6g}, "
                f"residual={self.residual:.3g}, radii=[{', '.join(f'{r:.6g}' for r in self.radii)}])")

    def _repr_html_(self) -> str:
        return display.result_html("IsotropicRadii (Ipopt)", [
            ("radii", self.radii, "[L]"), ("c (eq. 10)", self.c, "speed per unit tendon-speed norm"),
            ("isotropy residual", self.residual, None), ("tension vector t", self.tension_vector, None),
            ("tension margin min t / mean t", self.tension_margin, None),
            ("link lengths", self.lengths, "[L]"), ("structure matrix A", self.A, "[L]"),
            ("objective", self.objective, None),
            ("starts (best, seed)", f"{self.n_starts} ({self.best_start}, seed {self.seed})", None),
            ("Ipopt", f"{self.solver_status_name}, {self.iterations} iterations", None),
            ("message", self.message, None)], feasible=self.feasible)


def _jacobian_source(J: ArrayLike | None, kinematics: KinematicsSpec | Model | None,
                     q: ArrayLike | None, n: int) -> tuple[Model | None, np.ndarray | None,
                                                           np.ndarray | None]:
    """(model, J, q) for the isotropic synthesis: a model and angles, or an
    explicit d x n J with d <= n."""
    if kinematics is not None:
        model = _model(kinematics)
        qv = _ffi.vector(q, "q (joint angles, rad)", model.n)
        warn_degrees(qv)
        if model.n != n:
            raise TendonError(f"kinematics has {model.n} joints but pattern has {n} columns")
        return model, None, qv
    if J is None:
        raise TendonError("give the Jacobian J, or kinematics and q")
    jm = _ffi.matrix(J, "J", cols=n)
    if jm.shape[0] > n:
        raise TendonError(f"J is {jm.shape[0]}x{n}: a Jacobian with more task rows than joints "
                          f"(d > n = {n}) cannot be isotropic; J has one column per joint and "
                          f"one row per task direction", Status.DIMENSION)
    return None, jm, None


def isotropic_radii(J: ArrayLike | Design | str | Path | None, pattern: ArrayLike | None = None,
                    r_min: ArrayLike | None = None, r_max: ArrayLike | None = None,
                    *, share: ArrayLike | str | None = None, r_nominal: ArrayLike | None = None,
                    objective: str = "nominal", tension_margin: float = 0.05, n_starts: int = 8,
                    seed: int = 0, max_iter: int = 500, residual_tol: float = 1e-8,
                    kinematics: KinematicsSpec | Model | None = None, q: ArrayLike | None = None,
                    length_min: ArrayLike | None = None, length_max: ArrayLike | None = None,
                    ) -> IsotropicRadii:
    r"""Radii :math:`r \in [r_{min}, r_{max}]` of a routing making the finger isotropic,
    :math:`c^2A^TA = J^TJ` (eq. 10; d < n: :math:`J(A^TA)^{-1}J^T = c^2I`), :math:`c > 0`,
    and :math:`t > 0`, :math:`A^Tt = 0`, :math:`\min t/\bar t \ge` ``tension_margin``.

    Parameters
    ----------
    J, pattern : array_like, shapes (d, n) and (m, n)
        J [L/rad], d <= n (None: from ``kinematics``, ``q``); pattern: signs of A, m > n.
        J may be a Design, a shipped design's name or a design file: then its
        kinematics and q (or, for a MuJoCo finger, its J) and, unless given, the
        signs of its A as the pattern.
    r_min, r_max, r_nominal, share : float or array_like, one per radius [L]; share (m, n)
        Bounds; radii ``"nominal"`` stays near (midpoints); share: None, ``"joint"`` or indices.
    objective, tension_margin, residual_tol, n_starts, seed, max_iter : str, float, int
        ``"nominal"`` or ``"min-max"``; 0.05, 1e-8 (in (0, 1)); 8 Ipopt starts; 500 iterations.
    kinematics, q, length_min, length_max : optional
        Model and angles [rad] giving J (then J is ignored); free link lengths [L].

    Returns
    -------
    IsotropicRadii
        ``.feasible`` False is a result, not an error (more: :mod:`tendon.optimize`).

    Raises
    ------
    TendonError
        Bad routing, bounds, options or shapes; J with d > n; Ipopt failed (OPTIMIZER).
    """
    J, pattern, kinematics, q, r_min, r_max = _isotropic_source(J, pattern, kinematics, q, r_min, r_max)
    pat, sh, n_radii = _routing(pattern, share)
    m, n = pat.shape
    rmin = _per_radius(r_min, n_radii, "r_min")
    rmax = _per_radius(r_max, n_radii, "r_max")
    rnom = None if r_nominal is None else _per_radius(r_nominal, n_radii, "r_nominal")
    opts = _isotropic_options(objective, tension_margin, n_starts, seed, max_iter, residual_tol)
    model, jm, qv = _jacobian_source(J, kinematics, q, n)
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
    prob.J_rows = 0 if jm is None else jm.shape[0]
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


def check_configurations(what: str, Q: np.ndarray, d: Design | None, name: str,
                         degrees: bool = True) -> None:
    """Configurations given in radians: degrees by mistake (above 2*pi), or,
    beside a design with joint limits, outside them (a unit mix-up either way:
    radians read under a file's ``unit: deg`` land near 0)."""
    if np.any(np.abs(Q) > 2 * np.pi):  # one warning for one mistake: the degrees one
        if degrees:
            warn_degrees(Q, name)
    elif d is not None and d.q_min is not None:
        warn_outside_joint_limits(f"{what}: design {d.name!r}", Q, d.q_min, d.q_max, d.angle_unit,
                                  name, f" ({name} is in radians: np.radians converts degrees)")


def _radii_configurations(Q: ArrayLike, n: int, d: Design | None) -> np.ndarray:
    """best_radii's Q (k x n, radians) checked as a single configuration is;
    against the joint limits of ``d`` when the caller gave Q beside it."""
    Qa = _ffi.matrix(np.atleast_2d(_ffi.real_array(Q, "Q", "matrix")), "Q", cols=n)
    check_configurations("best_radii", Qa, d, "Q")
    return Qa


def _isotropic_source(J: Any, pattern: Any, kinematics: Any, q: Any, r_min: Any,
                      r_max: Any) -> tuple[Any, Any, Any, Any, Any, Any]:
    """(J, pattern, kinematics, q, r_min, r_max) of :func:`isotropic_radii`,
    read from a design given as J."""
    if not isinstance(J, (Design, str, Path)):
        return J, pattern, kinematics, q, r_min, r_max
    _, (pattern, r_min, r_max), d = _from_design(J, "isotropic_radii", dict(
        pattern=pattern, r_min=r_min, r_max=r_max), 3)
    if kinematics is None and d.kinematics[0] in ("planar", "finger3", "dh"):
        if q is not None:
            qv = _ffi.vector(q, "q (joint angles, rad)", len(d.q))
            check_configurations("isotropic_radii", qv, d, "q", degrees=False)  # _jacobian_source does
        kinematics, q, J = d.kinematics, d.q if q is None else q, None
    elif kinematics is None:
        J = d.J
    else:
        J = None
    return J, pattern, kinematics, q, r_min, r_max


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

    def __repr__(self) -> str:
        q = ", ".join(f"{x:.6g}" for x in self.q)
        return (f"BestConfiguration(v_a={self.v_a:.6g}, q=[{q}] rad, {self.algorithm}, "
                f"{self.evaluations} evaluations)")

    def _repr_html_(self) -> str:
        return display.result_html("BestConfiguration (NLopt)", [
            ("v_a (eq. 17) at q", self.v_a, "[L/s], units of the speed limits"),
            ("q", display.vec(np.degrees(self.q), 6) + " deg = " + display.vec(self.q, 6), "rad"),
            ("algorithm", self.algorithm, None),
            ("evaluations (global)", f"{self.evaluations} ({self.global_evaluations})", None),
            ("NLopt status global, local", f"{self.global_status}, {self.local_status}", None),
            ("seed", str(self.seed), None), ("message", self.message, None)])


def best_configuration(kinematics: KinematicsSpec | Model | Design | str | Path,
                       A: ArrayLike | None = None, s_max: ArrayLike | None = None,
                       q_min: ArrayLike | None = None, q_max: ArrayLike | None = None,
                       s_min: ArrayLike | None = None,
                       seed: int = 0, *, global_algorithm: str = "DIRECT_L",
                       local_algorithm: str = "SBPLX", global_evaluations: int | None = None,
                       local_evaluations: int | None = None) -> BestConfiguration:
    r"""The most dexterous configuration in a box of joint angles:
    :math:`q^* = \arg\max_{q_{min} \le q \le q_{max}} v_a(q)`, with :math:`v_a`
    of :func:`dexterous_velocity` at :math:`J(q)`.

    NLopt's global derivative-free search, then a local polish kept only if it
    improves. d < n (a redundant finger) is supported. In the constant-A models
    v_a does not depend on the first joint (:func:`rotation_only_joints`), so
    ``q[0]`` is wherever the search stopped; :func:`rotation_held` puts it at a
    working configuration's value.

    Parameters
    ----------
    kinematics : KinematicsSpec, Model, Design, str or pathlib.Path
        The finger's model (see :func:`jacobian`), task dimension d <= n; or a
        design (a Design, a shipped design's name, a design file), whose A,
        limits and joint limits are used for the arguments not given.
        ``("mujoco", finger)`` (a MuJoCo design's kinematics): A(q), J(q) per
        posture, a seeded sample as one :func:`posture_map`, then a compass search.
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    s_max, s_min : array_like, shape (m,)
        Tendon speed limits [L/s]; ``s_min`` defaults to ``-s_max``.
    q_min, q_max : array_like, shape (n,)
        The box [rad], ``q_min < q_max`` in every joint (a design's joint_limits).
    seed : int, default 0
        In 0..2**32-1; seeds the stochastic global searches (CRS2, ISRES).
    global_algorithm : {"DIRECT_L", "CRS2", "ISRES"}, default "DIRECT_L"
        NLopt's GN_DIRECT_L (deterministic), GN_CRS2_LM or GN_ISRES.
    local_algorithm : {"SBPLX", "NELDERMEAD", "BOBYQA", "none"}, default "SBPLX"
        The polish (LN_*), or none.
    global_evaluations, local_evaluations : int, optional
        Evaluation budgets; the C defaults are 3000 and 2000. Reaching a
        budget is a normal outcome (see the status fields).

    Returns
    -------
    BestConfiguration
        ``.q`` [rad], ``.v_a`` [L/s] (re-evaluated at q), ``.evaluations``,
        ``.global_evaluations``, ``.algorithm`` (e.g. "GN_DIRECT_L + LN_SBPLX"),
        ``.global_status``, ``.local_status`` (nlopt_result, > 0 success),
        ``.seed``, ``.message``.

    Raises
    ------
    TendonError
        Invalid kinematics, A, limits or box (e.g. ``q_min[0] >= q_max[0]``); an
        unknown algorithm name; a seed outside 0..2**32-1; an NLopt failure
        (``OPTIMIZER``).

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
    >>> best = tendon.best_configuration(("planar", [40, 30, 20]), A, [40] * 4,
    ...                                  np.radians([0, 0, 0]), np.radians([90, 90, 90]))
    >>> best.algorithm, bool(best.v_a >= 230.489)
    ('GN_DIRECT_L + LN_SBPLX', True)
    """
    kinematics, (A, s_max, q_min, q_max, s_min), _ = _from_design(kinematics, "best_configuration", dict(
        A=A, s_max=s_max, q_min=q_min, q_max=q_max, s_min=s_min), 4)
    if isinstance(kinematics, tuple) and len(kinematics) == 2 and kinematics[0] == "mujoco":
        from .posture_optimize import finger_best_configuration  # A(q) changes with q

        return finger_best_configuration(kinematics[1], s_max, q_min, q_max, s_min, seed,
                                         global_evaluations, local_evaluations)
    opts = _optimize_options(seed, global_algorithm, local_algorithm, global_evaluations,
                             local_evaluations)
    return _best_configuration(_model(kinematics), A, s_max, q_min, q_max, s_min, opts)


def _best_configuration(model: Model, A: ArrayLike, s_max: ArrayLike, q_min: ArrayLike,
                        q_max: ArrayLike, s_min: ArrayLike | None, opts: Any) -> BestConfiguration:
    """tendon_best_configuration on a constant A (the arguments checked in C)."""
    a = _ffi.matrix(A, "A", cols=model.n)
    m = a.shape[0]
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    ql = _ffi.vector(q_min, "q_min", model.n)
    qh = _ffi.vector(q_max, "q_max", model.n)
    q = np.zeros(model.n)
    r = _ffi.Optimum()
    _ffi.call("tendon_best_configuration", C.byref(model.c), m, a, _ffi.address(lo), hi, ql, qh,
              C.byref(opts), q, C.byref(r))
    return BestConfiguration(
        q=q, v_a=r.v_a, evaluations=r.evaluations, global_evaluations=r.global_evaluations,
        algorithm=f"{r.global_algorithm.decode()} + {r.local_algorithm.decode()}",
        global_status=r.global_status, local_status=r.local_status, seed=r.seed,
        message=r.message.decode(errors="replace"))


def rotation_held(best: BestConfiguration, kinematics: KinematicsSpec,
                  q_work: ArrayLike) -> BestConfiguration:
    """``best`` with each joint that only turns the whole finger
    (:func:`tendon.rotation_only_joints`) at its value in ``q_work``: v_a is the
    same for every value of such a joint, so where the search stopped along it
    says nothing; the working configuration's value does. The message says so."""
    still = rotation_only_joints(kinematics)
    if not still:
        return best
    q = np.array(best.q, dtype=float)
    q[list(still)] = np.asarray(q_work, dtype=float)[list(still)]
    names = ", ".join(f"q{j + 1}" for j in still)
    return replace(best, q=q, message=f"{best.message}; {names} turns the whole finger (v_a is the "
                   f"same for every {names}): shown at the working configuration's value")


def joints_at_limits(q: ArrayLike, q_min: ArrayLike, q_max: ArrayLike,
                     tol: float = 1e-3) -> list[tuple[int, str]]:
    """(joint, "lower" | "upper") for each joint of ``q`` within ``tol`` [rad]
    of its limit: the best v_a may lie beyond that limit."""
    q, lo, hi = (np.asarray(x, dtype=float) for x in (q, q_min, q_max))
    return [(j, "lower" if q[j] - lo[j] <= tol else "upper") for j in range(len(q))
            if q[j] - lo[j] <= tol or hi[j] - q[j] <= tol]


def radii_at_bounds(radii: ArrayLike, r_min: float, r_max: float,
                    rel: float = 1e-6) -> tuple[list[int], list[int]]:
    """(indices at r_min, indices at r_max) of ``radii``, within ``rel`` of the
    bound: v_a scales as 1/r and f_a as r, so a search for v_a alone ends with
    radii at r_min."""
    r = np.asarray(radii, dtype=float)
    low = [int(k) for k in np.flatnonzero(r <= r_min * (1 + rel))]
    high = [int(k) for k in np.flatnonzero(r >= r_max * (1 - rel))]
    return low, high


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
    #: configurations left out of the aggregate: J singular there, v_a = 0 for any radii
    excluded_configurations: int = 0
    #: v_a evaluations that raised an error inside the search (counted as 0)
    failed_evaluations: int = 0

    def __repr__(self) -> str:
        extra = (f", {self.excluded_configurations} singular configurations excluded"
                 if self.excluded_configurations else "")
        return (f"BestRadii(v_a={self.v_a:.6g}, feasible={self.feasible}, "
                f"{self.evaluations} evaluations{extra})")

    def _repr_html_(self) -> str:
        return display.result_html("BestRadii (NLopt)", [
            ("v_a, worst case or mean (eq. 17)", self.v_a, "[L/s], units of the speed limits"),
            ("radii", self.radii, "[L]"), ("structure matrix A", self.A, "[L]"),
            ("tension margin min t / mean t", self.tension_margin, None),
            ("isotropy residual", self.isotropy_residual, None),
            ("evaluations", str(self.evaluations), None), ("algorithm", self.algorithm, None),
            ("seed", str(self.seed), None),
            ("singular configurations excluded", str(self.excluded_configurations), None),
            ("failed evaluations", str(self.failed_evaluations), None),
            ("message", self.message, None)], feasible=self.feasible)


def _progress_callback(progress):
    """The C callback of a Python progress(evaluations, budget), or None."""
    if progress is None:
        return None
    if not callable(progress):
        raise TendonError(f"progress = {progress!r} must be a callable (evaluations, budget) or None")
    return _ffi.PROGRESS_FN(lambda done, budget, _data: progress(int(done), int(budget)))


def _best_radii_problem(model: Model, routing: _ffi.Routing, arrays: tuple) -> _ffi.BestRadiiProblem:
    """The C problem of (r_min, r_max, s_min, s_max, Q); the arrays must outlive the call."""
    rmin, rmax, lo, hi, Qa = arrays
    prob = _ffi.BestRadiiProblem()
    _ffi.lib.tendon_best_radii_problem_default(C.byref(prob))
    prob.kin, prob.routing = C.addressof(model.c), routing
    prob.r_min, prob.r_max = _ffi.address(rmin), _ffi.address(rmax)
    prob.s_min, prob.s_max = _ffi.address(lo), _ffi.address(hi)
    prob.k, prob.Q = Qa.shape[0], _ffi.address(Qa)
    return prob


def best_radii(kinematics: KinematicsSpec | Model | Design | str | Path,
               pattern: ArrayLike | None = None, r_min: ArrayLike | None = None,
               r_max: ArrayLike | None = None, s_max: ArrayLike | None = None,
               Q: ArrayLike | None = None, s_min: ArrayLike | None = None,
               *, share: ArrayLike | str | None = None, aggregate: str = "min",
               tension_margin: float = 0.05, isotropic_at: int | None = None, seed: int = 0,
               global_algorithm: str = "DIRECT_L", local_algorithm: str = "SBPLX",
               global_evaluations: int | None = None,
               local_evaluations: int | None = None, progress=None,
               progress_every: int = 100) -> BestRadii:
    r"""Radii maximising dexterity over configurations: :math:`\arg\max_{r_{min} \le r \le r_{max}}
    \min_i v_a(q_i; r)` (or the mean over i), keeping :math:`\min t/\mathrm{mean}\,t \ge`
    ``tension_margin`` and, with ``isotropic_at=i``, isotropy at ``Q[i]`` (then the polish
    is LN_COBYLA under both constraints). NLopt, as :func:`best_configuration`; d < n is
    supported, isotropy then by :func:`tendon.isotropy`'s criterion :math:`J(A^TA)^{-1}J^T = c^2I`.

    Parameters
    ----------
    kinematics : KinematicsSpec, Model, Design, str or pathlib.Path
        The finger's model, n joints, d <= n; or a design (a Design, a shipped
        design's name, a design file): then, unless given, the pattern is the
        signs of its A, the limits its own and Q its working configuration.
    pattern, share : array_like of int, shape (m, n); share also None or ``"joint"``
        The routing's signs +1/-1/0 and radius sharing, as in :func:`isotropic_radii`.
    r_min, r_max : float or array_like, one per radius
        Bounds [L], ``r_min < r_max``; v_a scales as 1/r, so ratios are searched.
    s_max, s_min : array_like, shape (m,)
        Tendon speed limits [L/s]; ``s_min`` defaults to ``-s_max``.
    Q : array_like, shape (k, n)
        The configurations [rad]; a 1-D Q is one configuration.
    aggregate, tension_margin, isotropic_at : str, float in (0, 1), int or None
        ``"min"`` (worst case) or ``"mean"``; default 0.05; a 0-based row of Q.
    seed, global_algorithm, local_algorithm, global_evaluations, local_evaluations
        As in :func:`best_configuration`.
    progress, progress_every : callable(evaluations, budget) or None, int
        Called every ``progress_every`` (default 100, >= 1) objective evaluations,
        from the calling thread (the library prints nothing; the CLI prints here).

    Returns
    -------
    BestRadii
        ``.radii``, ``.A``, ``.v_a`` (the aggregate [L/s]), ``.feasible`` (the
        constraints hold), ``.tension_margin``, ``.isotropy_residual`` (None
        without ``isotropic_at``), ``.evaluations``, ``.algorithm``, ``.seed``,
        ``.excluded_configurations`` (rows of Q where J is singular: v_a = 0 for
        any radii, left out of the aggregate), ``.failed_evaluations``.

    Raises
    ------
    TendonError
        Pattern columns != n joints, bad bounds, limits, Q or names;
        ``isotropic_at`` not a row of Q; every configuration singular; an NLopt failure.
    """
    given_Q = Q
    kinematics, (pattern, r_min, r_max, s_max, Q, s_min), d = _from_design(kinematics, "best_radii", dict(
        pattern=pattern, r_min=r_min, r_max=r_max, s_max=s_max, Q=Q, s_min=s_min), 5)
    model = _model(kinematics)
    pat, sh, n_radii = _routing(pattern, share)
    m, n = pat.shape
    if n != model.n:
        raise TendonError(f"pattern has {n} columns but the kinematics has {model.n} joints")
    rmin = _per_radius(r_min, n_radii, "r_min")
    rmax = _per_radius(r_max, n_radii, "r_max")
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    Qa = _radii_configurations(Q, n, d if given_Q is not None else None)
    opts = _optimize_options(seed, global_algorithm, local_algorithm, global_evaluations,
                             local_evaluations)
    callback = _progress_callback(progress)  # referenced until the call returns
    opts.progress = C.cast(callback, C.c_void_p) if callback is not None else None
    opts.progress_every = int(progress_every)
    prob = _best_radii_problem(model, _routing_struct(pat, sh, n_radii), (rmin, rmax, lo, hi, Qa))
    prob.aggregate = _choice(aggregate, _AGGREGATE, "aggregate")
    prob.tension_margin = float(tension_margin)
    prob.isotropic_at = -1 if isotropic_at is None else int(isotropic_at)
    radii = np.zeros(n_radii)
    A = np.zeros((m, n))
    r = _ffi.Optimum()
    _ffi.call("tendon_best_radii", C.byref(prob), C.byref(opts), radii, A, C.byref(r))
    return _best_radii_result(radii, A, r, isotropic_at is not None)


def _best_radii_result(radii: np.ndarray, A: np.ndarray, r: _ffi.Optimum,
                       isotropic: bool) -> BestRadii:
    return BestRadii(
        radii=radii, A=A, v_a=r.v_a, feasible=bool(r.feasible), tension_margin=r.tension_margin,
        isotropy_residual=r.isotropy_residual if isotropic else None, evaluations=r.evaluations,
        algorithm=f"{r.global_algorithm.decode()} + {r.local_algorithm.decode()}", seed=r.seed,
        message=r.message.decode(errors="replace"),
        excluded_configurations=r.excluded_configurations, failed_evaluations=r.failed_evaluations)
