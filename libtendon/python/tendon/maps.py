r"""Workspace maps: dexterity measures over many configurations in one C call.

For each configuration :math:`q_i` (a row of ``Q``), with :math:`J_i = J(q_i)`:

* ``v_a``: the dexterous manipulating velocity (eq. 17), the radius of the
  largest origin-centred ball inside :math:`S_v = J_i P` [L/s];
* ``volume``: the volume of the velocity ellipsoid (eq. 8) [(L/s)^d];
* ``condition``: its largest over smallest semi-axis (``inf`` when flat);
* ``isotropy_residual``: :math:`\|c^2A^TA - J^TJ\|_F / \|J^TJ\|_F` with the
  least-squares :math:`c` (eq. 10), 0 for an isotropic configuration.

Each value equals the corresponding per-configuration function
(:func:`tendon.dexterous_velocity`, :func:`tendon.velocity_ellipsoid`,
:func:`tendon.isotropy`) exactly: the same C routines compute both.
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

import numpy as np

from . import _ffi
from .errors import TendonError
from .kinematics import KinematicsSpec, Model


@dataclass(frozen=True)
class DexterityMap:
    """Measures shaped like the grid of configurations (``Q.shape[:-1]``)."""

    v_a: np.ndarray
    volume: np.ndarray
    condition: np.ndarray
    isotropy_residual: np.ndarray
    Q: np.ndarray  #: the configurations, as given (shape (..., n))

    def __repr__(self) -> str:
        computed = [k for k in ("v_a", "volume", "condition", "isotropy_residual")
                    if not np.all(np.isnan(getattr(self, k)))]
        best = f", max v_a={np.nanmax(self.v_a):.6g}" if "v_a" in computed and self.v_a.size else ""
        return (f"DexterityMap({self.v_a.size} configurations of shape {self.v_a.shape}, "
                f"measures {', '.join(computed)}{best})")

    def argmax(self) -> tuple[np.ndarray, float]:
        """The configuration of largest v_a in the map and that v_a."""
        flat = self.v_a.reshape(-1)
        i = int(np.argmax(flat))
        return self.Q.reshape(-1, self.Q.shape[-1])[i].copy(), float(flat[i])


def _model(kinematics: KinematicsSpec | Model) -> Model:
    return kinematics if isinstance(kinematics, Model) else Model(kinematics)


def dexterity_map(kinematics: KinematicsSpec | Model, A: object, s_max: object, Q: object,
                  s_min: object | None = None, threads: int = 1,
                  measures: tuple[str, ...] = ("v_a", "volume", "condition",
                                               "isotropy_residual")) -> DexterityMap:
    """Evaluate the dexterity measures over the configurations ``Q``.

    Parameters
    ----------
    kinematics: ``("planar", lengths)``, ``("finger3", lengths)`` or ``("dh", table)``
    A: m x n structure matrix.
    s_max, s_min: m tendon speed limits (``s_min`` defaults to ``-s_max``).
    Q: array of shape (k, n), or any (..., n) grid of joint angles [rad].
    threads: 1 (default), t > 1 threads, or 0 for one per core.
    measures: the subset to compute; the others come back as NaN arrays.

    Returns a :class:`DexterityMap` whose arrays have shape ``Q.shape[:-1]``.
    """
    model = _model(kinematics)
    A = _ffi.matrix(A, "A", cols=model.n)
    m = A.shape[0]
    smax = _ffi.vector(s_max, "s_max", m)
    smin = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    try:
        Qa = np.ascontiguousarray(np.asarray(Q, dtype=np.float64))
    except (TypeError, ValueError) as exc:
        raise TendonError(f"Q must be an array of joint angles: {exc}") from None
    if Qa.ndim == 1 and model.n == 1:
        Qa = Qa.reshape(-1, 1)
    if Qa.ndim < 1 or Qa.shape[-1] != model.n:
        raise TendonError(f"Q has shape {Qa.shape} but its last axis must hold the {model.n} joint "
                          "angles of one configuration")
    unknown = set(measures) - {"v_a", "volume", "condition", "isotropy_residual"}
    if unknown:
        raise TendonError(f"unknown measures {sorted(unknown)}; choose from v_a, volume, "
                          "condition, isotropy_residual")
    if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool):
        raise TendonError(f"threads must be an integer, got {threads!r}")
    grid = Qa.shape[:-1]
    k = int(np.prod(grid)) if grid else 1
    if k > 2**31 - 1:
        raise TendonError(f"{k} configurations exceed the C API's int range; split the map")
    out = {name: np.full(k, np.nan) for name in ("v_a", "volume", "condition", "isotropy_residual")}
    ptr = {name: (out[name].ctypes.data if name in measures else None) for name in out}
    _ffi.call("tendon_dexterity_map", C.byref(model.c), m, A, _ffi.address(smin),
              smax.ctypes.data, k, Qa.ctypes.data if k else None, int(threads), None,
              ptr["v_a"], ptr["volume"], ptr["condition"], ptr["isotropy_residual"])
    shaped = {name: a.reshape(grid) for name, a in out.items()}
    return DexterityMap(Q=Qa, **shaped)
