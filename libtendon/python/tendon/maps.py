r"""Workspace maps: dexterity measures over many configurations in one C call.

For each configuration :math:`q_i` (a row of ``Q``), with :math:`J_i = J(q_i)`:

* ``v_a``: the dexterous manipulating velocity (eq. 17), the radius of the
  largest origin-centred ball inside :math:`S_v = J_i P` [L/s];
* ``volume``: the volume of the velocity ellipsoid (eq. 8) [(L/s)^d];
* ``condition``: its largest over smallest semi-axis (``inf`` when flat);
* ``isotropy_residual``: :math:`\|c^2A^TA - J^TJ\|_F / \|J^TJ\|_F` with the
  least-squares :math:`c` (eq. 10), 0 for an isotropic configuration (for
  d < n, :math:`\|S - c^2I\|_F/\|S\|_F` as in :func:`tendon.isotropy`);
* ``f_a`` (with tension limits): the dexterous force, the radius of the
  largest origin-centred ball inside the force polytope F(q_i) [N].

Each value equals the corresponding per-configuration function
(:func:`tendon.dexterous_velocity`, :func:`tendon.velocity_ellipsoid`,
:func:`tendon.isotropy`, :func:`tendon.dexterous_force`) exactly: the same C routines compute both.
"""

from __future__ import annotations

import ctypes as C
import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display
from .errors import TendonError
from .kinematics import KinematicsSpec, Model, warn_degrees


@dataclass(frozen=True)
class DexterityMap:
    """Measures shaped like the grid of configurations (``Q.shape[:-1]``)."""

    v_a: np.ndarray
    volume: np.ndarray
    condition: np.ndarray
    isotropy_residual: np.ndarray
    Q: np.ndarray  #: the configurations, as given (shape (..., n))
    f_a: np.ndarray | None = None  #: dexterous force [N]; None without tension limits

    def __repr__(self) -> str:
        computed = [k for k in ("v_a", "volume", "condition", "isotropy_residual")
                    if not np.all(np.isnan(getattr(self, k)))]
        if self.f_a is not None:
            computed.append("f_a")
        best = f", max v_a={np.nanmax(self.v_a):.6g}" if "v_a" in computed and self.v_a.size else ""
        return (f"DexterityMap({self.v_a.size} configurations of shape {self.v_a.shape}, "
                f"measures {', '.join(computed)}{best})")

    def _repr_html_(self) -> str:
        """A notebook's display: each measure's range and peak, v_a as a heat map."""
        return display.map_html(self, _MEASURES)

    def plot(self, measure: str = "v_a", ax=None, **kwargs):
        """Draw a measure over the configurations: a heat map over the two
        joints a 2-D grid of Q varies, else the values against the row of Q;
        returns the matplotlib axes (see :func:`tendon.plotting.plot_dexterity_map`)."""
        from .plotting import plot_dexterity_map

        return plot_dexterity_map(self, measure, ax, **kwargs)

    def argmax(self, measure: str = "v_a") -> tuple[np.ndarray, float]:
        """The configuration where a measure of the map is largest, and its value there.

        Parameters
        ----------
        measure : str, optional
            ``"v_a"`` (default), ``"f_a"``, ``"volume"``, ``"condition"`` or
            ``"isotropy_residual"``; it must be one the map computed
            (``dexterity_map(..., measures=)``, ``t_max=`` for ``"f_a"``).
            For ``condition`` and ``isotropy_residual`` larger is worse, so
            this finds the worst configuration.

        Returns
        -------
        q : numpy.ndarray, shape (n,)
            The configuration [rad] (a copy of that row of ``Q``; the first
            one on a tie).
        value : float
            The measure there.

        Raises
        ------
        TendonError
            An unknown measure, one the map did not compute, or a map without
            configurations.
        """
        if measure not in _MEASURES:
            raise TendonError(f"argmax: {measure!r} is not a measure of a dexterity map "
                              f"(choose from {', '.join(_MEASURES)})")
        values = getattr(self, measure)
        if values is None or (values.size and np.all(np.isnan(values))):
            how = "pass t_max= (and t_min=)" if measure == "f_a" else f"include {measure!r} in measures="
            raise TendonError(f"argmax: this map did not compute {measure}; {how} to dexterity_map")
        if values.size == 0:
            raise TendonError("argmax: the map has no configurations (Q is empty)")
        flat = values.reshape(-1)
        i = int(np.argmax(flat))
        return self.Q.reshape(-1, self.Q.shape[-1])[i].copy(), float(flat[i])


def _model(kinematics: KinematicsSpec | Model) -> Model:
    return kinematics if isinstance(kinematics, Model) else Model(kinematics)


_VELOCITY_MEASURES = ("v_a", "volume", "condition", "isotropy_residual")
_MEASURES = (*_VELOCITY_MEASURES, "f_a")


def _configurations(Q: ArrayLike, n: int) -> np.ndarray:
    """Q as a C-contiguous float array whose last axis holds one configuration."""
    Qa = _ffi.real_array(Q, "Q", "array of joint angles")
    warn_degrees(Qa, "Q")
    if Qa.ndim == 1 and n == 1:
        Qa = Qa.reshape(-1, 1)
    if Qa.ndim < 1 or Qa.shape[-1] != n:
        raise TendonError(f"Q has shape {Qa.shape} but its last axis must hold the {n} joint "
                          "angles of one configuration")
    return Qa


def _chosen_measures(measures: tuple[str, ...] | None, t_max: ArrayLike | None) -> set[str]:
    """The measures to compute: all available by default (f_a when t_max is given)."""
    if measures is None:
        return set(_VELOCITY_MEASURES) | ({"f_a"} if t_max is not None else set())
    unknown = set(measures) - set(_VELOCITY_MEASURES) - {"f_a"}
    if unknown:
        raise TendonError(f"unknown measures {sorted(unknown)}; choose from v_a, volume, "
                          "condition, isotropy_residual, f_a")
    if "f_a" in measures and t_max is None:
        raise TendonError("measure f_a needs the tension limits: pass t_max (and t_min)")
    return set(measures)


def _force_map(model: Model, A: np.ndarray, t_max: ArrayLike, t_min: ArrayLike | None,
               Qa: np.ndarray, k: int, threads: int) -> np.ndarray:
    """f_a at the k configurations of Qa, one C call (tendon_force_map)."""
    m = A.shape[0]
    hi = _ffi.vector(t_max, "t_max", m)
    lo = None if t_min is None else _ffi.vector(t_min, "t_min", m)
    out = np.full(k, np.nan)
    _ffi.call("tendon_force_map", C.byref(model.c), m, A, _ffi.address(lo), hi, k,
              Qa.ctypes.data if k else None, int(threads), None, out.ctypes.data if k else None)
    return out


def _posture_dispatch(fn: Callable[..., DexterityMap]) -> Callable[..., DexterityMap]:
    """A MuJoCo design's ``("mujoco", finger)`` kinematics goes to the posture
    map (A(q) and J(q) from the finger at each posture), every other to fn."""
    @functools.wraps(fn)
    def call(kinematics: KinematicsSpec | Model, A: ArrayLike, s_max: ArrayLike, Q: ArrayLike,
             s_min: ArrayLike | None = None, threads: int = 1, measures: tuple[str, ...] | None = None,
             t_max: ArrayLike | None = None, t_min: ArrayLike | None = None) -> DexterityMap:
        if isinstance(kinematics, tuple) and len(kinematics) == 2 and kinematics[0] == "mujoco":
            from .posture_map import finger_map

            return finger_map(kinematics[1], Q, s_max, s_min, threads, measures, t_max, t_min)
        return fn(kinematics, A, s_max, Q, s_min, threads, measures, t_max, t_min)
    return call


@_posture_dispatch
def dexterity_map(kinematics: KinematicsSpec | Model, A: ArrayLike, s_max: ArrayLike,
                  Q: ArrayLike, s_min: ArrayLike | None = None, threads: int = 1,
                  measures: tuple[str, ...] | None = None, t_max: ArrayLike | None = None,
                  t_min: ArrayLike | None = None) -> DexterityMap:
    r"""Dexterity measures over many configurations in one C call: :math:`v_a(q_i)`,
    the ellipsoid's volume and condition and the isotropy residual at
    :math:`J_i = J(q_i)` for each row :math:`q_i` of ``Q``, equal bit for bit to
    :func:`dexterous_velocity`, :func:`velocity_ellipsoid` and :func:`isotropy`
    at :math:`q_i`; with tension limits also the dexterous force :math:`f_a(q_i)`,
    equal bit for bit to :func:`dexterous_force`. d < n (a redundant finger) is
    supported.

    Parameters
    ----------
    kinematics : KinematicsSpec or Model
        ``("planar", lengths)``, ``("finger3", lengths)``, ``("dh", table)`` or a :class:`Model`
        (d <= n); ``("mujoco", finger)``: A(q), J(q) per posture (:func:`posture_map`), A unread.
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    s_max, s_min : array_like, shape (m,)
        Tendon speed limits [L/s]; ``s_min`` defaults to ``-s_max``. Their
        intervals are checked only when ``"v_a"`` is among ``measures``.
    Q : array_like, shape (..., n)
        Joint angles [rad]: (k, n) or any grid whose last axis is one
        configuration (a 1-D Q when n = 1); k may be 0.
    threads : int, default 1
        1 (the calling thread), t in 2..256 threads, or 0 for one per core.
    measures : tuple of str, optional
        Any of ``"v_a", "volume", "condition", "isotropy_residual", "f_a"``;
        others are NaN (``f_a`` None). Default: all four velocity measures, and
        ``"f_a"`` when ``t_max`` is given.
    t_max, t_min : array_like, shape (m,), optional
        Tension limits [N], 0 <= t_min < t_max (``t_min`` defaults to 0): give
        ``t_max`` for the ``f_a`` measure.

    Returns
    -------
    DexterityMap
        ``.v_a`` [L/s], ``.volume`` [(L/s)^d], ``.condition`` (inf when flat),
        ``.isotropy_residual``, ``.f_a`` [N] (None unless computed), each of
        shape ``Q.shape[:-1]``, and ``.Q``.

    Raises
    ------
    TendonError
        Invalid kinematics, A without n columns or of rank < n, Q whose last
        axis is not n or non-finite, an unknown measure, ``"f_a"`` without
        ``t_max``, ``threads`` not an integer in 0..256, bad speed limits (with
        ``"v_a"``) or tension limits (status LIMITS), or k above the C int range.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> M = tendon.dexterity_map(("planar", [40, 30, 20]), [[6, 0, 0], [-5, 4, 0],
    ...     [-5, -4, 3], [-5, -4, -3]], [40] * 4, np.radians([[30, 45, 30], [0, 0, 0]]))
    >>> M.v_a.round(3).tolist(), float(M.condition[1])
    ([230.489, 0.0], inf)
    """
    model = _model(kinematics)
    A = _ffi.matrix(A, "A", cols=model.n)
    m = A.shape[0]
    smax = _ffi.vector(s_max, "s_max", m)
    smin = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    Qa = _configurations(Q, model.n)
    chosen = _chosen_measures(measures, t_max)
    if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool):
        raise TendonError(f"threads must be an integer, got {threads!r}")
    grid = Qa.shape[:-1]
    k = int(np.prod(grid)) if grid else 1
    if k > 2**31 - 1:
        raise TendonError(f"{k} configurations exceed the C API's int range; split the map")
    out = {name: np.full(k, np.nan) for name in _VELOCITY_MEASURES}
    ptr = {name: (out[name].ctypes.data if name in chosen else None) for name in out}
    if chosen & set(_VELOCITY_MEASURES):
        _ffi.call("tendon_dexterity_map", C.byref(model.c), m, A, _ffi.address(smin),
                  smax.ctypes.data, k, Qa.ctypes.data if k else None, int(threads), None,
                  ptr["v_a"], ptr["volume"], ptr["condition"], ptr["isotropy_residual"])
    f_a = _force_map(model, A, t_max, t_min, Qa, k, threads) if "f_a" in chosen else None
    shaped = {name: a.reshape(grid) for name, a in out.items()}
    return DexterityMap(Q=Qa, f_a=None if f_a is None else f_a.reshape(grid), **shaped)
