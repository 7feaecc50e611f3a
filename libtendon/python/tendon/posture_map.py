r"""Posture maps: the dexterity and force measures over configurations whose
structure matrix changes with the posture as well as the Jacobian.

A MuJoCo finger's spatial tendons have moment arms that depend on q, so
:math:`A_i = -\partial L/\partial q` at :math:`q_i`. The caller evaluates
:math:`A_i` and :math:`J_i` (e.g. ``MujocoFinger.evaluate_many``);
:func:`posture_map` runs one C call (``tendon_posture_map``) over the stacks
and returns the same :class:`~tendon.DexterityMap` as :func:`tendon.dexterity_map`.
Each value equals :func:`tendon.dexterous_velocity`,
:func:`tendon.velocity_ellipsoid`, :func:`tendon.isotropy` and
:func:`tendon.dexterous_force` on :math:`(A_i, J_i)` exactly.
"""

from __future__ import annotations

import ctypes as C

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi
from .errors import Status, TendonError
from .maps import _VELOCITY_MEASURES, DexterityMap, _chosen_measures


def _stack(x: ArrayLike, name: str, what: str) -> np.ndarray:
    """A C-contiguous float64 array of shape (..., rows, n), one matrix per configuration."""
    try:
        a = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
    except (TypeError, ValueError) as exc:
        raise TendonError(f"{name} must be an array of numbers: {exc}") from None
    if a.ndim < 3 or 0 in a.shape[-2:]:
        raise TendonError(f"{name} has shape {a.shape} but must be a stack of {what} matrices, "
                          f"shape (k, ..., rows, n): one matrix per configuration", Status.DIMENSION)
    return a


def _stacks(A: ArrayLike, J: ArrayLike) -> tuple[np.ndarray, np.ndarray, tuple[int, ...]]:
    """A (..., m, n) and J (..., d, n) with the same grid of configurations."""
    As = _stack(A, "A", "m x n structure")
    Js = _stack(J, "J", "d x n Jacobian")
    if As.shape[:-2] != Js.shape[:-2]:
        raise TendonError(f"A holds configurations of shape {As.shape[:-2]} but J "
                          f"{Js.shape[:-2]}: one A_i and one J_i per configuration", Status.DIMENSION)
    if As.shape[-1] != Js.shape[-1]:
        raise TendonError(f"A_i is {As.shape[-2]}x{As.shape[-1]} but J_i is "
                          f"{Js.shape[-2]}x{Js.shape[-1]}: both need one column per joint",
                          Status.DIMENSION)
    return As, Js, As.shape[:-2]


def _configurations(Q: ArrayLike | None, grid: tuple[int, ...], k: int) -> np.ndarray:
    """The postures the stacks belong to (grid + (n_q,)), or an empty (grid + (0,))."""
    if Q is None:
        return np.empty(grid + (0,))
    Qa = np.ascontiguousarray(np.asarray(Q, dtype=np.float64))
    if Qa.shape[:-1] != grid:
        raise TendonError(f"Q has shape {Qa.shape} but the stacks hold configurations of shape "
                          f"{grid}: Q must be {grid} + (joints,)", Status.DIMENSION)
    return Qa


def posture_map(A: ArrayLike, J: ArrayLike, s_max: ArrayLike | None = None,
                s_min: ArrayLike | None = None, threads: int = 1,
                measures: tuple[str, ...] | None = None, t_max: ArrayLike | None = None,
                t_min: ArrayLike | None = None, Q: ArrayLike | None = None) -> DexterityMap:
    r"""Dexterity and force measures over configurations with a structure matrix
    and a Jacobian each: for every :math:`(A_i, J_i)`, :math:`v_a`, the
    ellipsoid's volume and condition, the isotropy residual and :math:`f_a`,
    equal bit for bit to :func:`dexterous_velocity`, :func:`velocity_ellipsoid`,
    :func:`isotropy` and :func:`dexterous_force` on that pair. d < n is supported.

    Parameters
    ----------
    A : array_like, shape (k, ..., m, n)
        One structure matrix per configuration [L], each of rank n.
    J : array_like, shape (k, ..., d, n)
        One fingertip Jacobian per configuration [L/rad], 1 <= d <= n.
    s_max, s_min : array_like, shape (m,), optional
        Tendon speed limits [L/s] (``s_min`` defaults to ``-s_max``); needed for ``"v_a"``.
    threads : int, default 1
        1 (the calling thread), t in 2..256 threads, or 0 for one per core;
        every thread count gives the same values.
    measures : tuple of str, optional
        Any of ``"v_a", "volume", "condition", "isotropy_residual", "f_a"``.
        Default: the four velocity measures, and ``"f_a"`` when ``t_max`` is given.
    t_max, t_min : array_like, shape (m,), optional
        Tension limits [N], 0 <= t_min < t_max (``t_min`` defaults to 0), for ``"f_a"``.
    Q : array_like, shape (k, ..., n_q), optional
        The postures the stacks were evaluated at, kept in the result's ``.Q``
        (for ``argmax``); without it ``.Q`` has no columns.

    Returns
    -------
    DexterityMap
        Each measure of shape ``A.shape[:-2]`` (NaN where not computed; ``f_a``
        None unless computed), and ``.Q``.

    Raises
    ------
    TendonError
        Stacks of other shapes (or of different grids), a non-finite entry or a
        rank-deficient A_i (the message starts ``configuration i:``, the lowest
        such i), ``"v_a"`` without ``s_max``, ``"f_a"`` without ``t_max``, bad
        limits, ``threads`` not an integer in 0..256.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
    >>> J = tendon.jacobian(("planar", [40, 30, 20]), np.radians([30, 45, 30]))
    >>> M = tendon.posture_map([A, np.multiply(A, 2)], [J, J], [40] * 4)
    >>> M.v_a.round(3).tolist()
    [230.489, 115.245]
    """
    As, Js, grid = _stacks(A, J)
    m, n, d = As.shape[-2], As.shape[-1], Js.shape[-2]
    k = int(np.prod(grid))
    if k > 2**31 - 1:
        raise TendonError(f"{k} configurations exceed the C API's int range; split the map")
    chosen = _chosen_measures(measures, t_max)
    if "v_a" in chosen and s_max is None:
        raise TendonError("measure v_a needs the tendon speed limits: pass s_max (and s_min), "
                          "or leave v_a out of measures")
    if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool):
        raise TendonError(f"threads must be an integer, got {threads!r}")
    Qa = _configurations(Q, grid, k)
    vec = {name: (None if x is None else _ffi.vector(x, name, m))
           for name, x in (("s_min", s_min), ("s_max", s_max), ("t_min", t_min), ("t_max", t_max))}
    out = {name: np.full(k, np.nan) for name in (*_VELOCITY_MEASURES, "f_a")}
    ptr = {name: (out[name].ctypes.data if name in chosen else None) for name in out}
    _ffi.call("tendon_posture_map", m, n, d, k, As.ctypes.data if k else None,
              Js.ctypes.data if k else None, *(_ffi.address(vec[x]) for x in vec), int(threads),
              None, ptr["v_a"], ptr["volume"], ptr["condition"], ptr["isotropy_residual"],
              ptr["f_a"])
    shaped = {name: out[name].reshape(grid) for name in _VELOCITY_MEASURES}
    f_a = out["f_a"].reshape(grid) if "f_a" in chosen else None
    return DexterityMap(Q=Qa, f_a=f_a, **shaped)


def finger_map(finger, Q: ArrayLike, s_max: ArrayLike | None, s_min: ArrayLike | None = None,
               threads: int = 1, measures: tuple[str, ...] | None = None,
               t_max: ArrayLike | None = None, t_min: ArrayLike | None = None) -> DexterityMap:
    """:func:`posture_map` at postures Q (..., n) of a finger that evaluates its
    own (A, J) (``MujocoFinger.evaluate_many``): what :func:`tendon.dexterity_map`
    runs for a ``("mujoco", finger)`` kinematics."""
    Qa = np.ascontiguousarray(np.asarray(Q, dtype=np.float64))
    if Qa.ndim == 1 and finger.n == 1:
        Qa = Qa.reshape(-1, 1)
    if Qa.ndim < 1 or Qa.shape[-1] != finger.n:
        raise TendonError(f"Q has shape {Qa.shape} but its last axis must hold the {finger.n} "
                          f"joint values of one posture ({', '.join(finger.joints)})")
    grid = Qa.shape[:-1]
    A, J = finger.evaluate_many(Qa.reshape(-1, finger.n))
    return posture_map(A.reshape(grid + A.shape[1:]), J.reshape(grid + J.shape[1:]), s_max,
                       s_min, threads, measures, t_max, t_min, Q=Qa)
