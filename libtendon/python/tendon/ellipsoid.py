r"""Velocity manipulability ellipsoid (eq. 8) and isotropy (eq. 10)."""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

import numpy as np

from . import _ffi
from .errors import TendonError


@dataclass(frozen=True)
class Ellipsoid:
    r"""Fingertip velocities reachable with :math:`\|\dot s\| \le 1`:
    :math:`\{v : v^T S^{+} v \le 1\}`, :math:`S = J (A^TA)^{-1} J^T`."""

    radii: np.ndarray  #: semi-axis lengths, descending [L/s per unit tendon speed]
    axes: np.ndarray  #: d x d, column k is the direction of radii[k]
    shape: np.ndarray  #: S = J (A^T A)^-1 J^T
    volume: float  #: d-volume (area for d = 2); 0 when flat
    condition: float  #: radii[0] / radii[-1]; inf when flat
    rank: int

    @property
    def matrix(self) -> np.ndarray | None:
        """The matrix of eq. (8), :math:`J^{-T}A^TAJ^{-1} = S^{-1}`; None when flat."""
        return None if self.rank < self.shape.shape[0] else np.linalg.inv(self.shape)

    def __repr__(self) -> str:
        radii = ", ".join(f"{r:.6g}" for r in self.radii)
        return (f"Ellipsoid(d={len(self.radii)}, rank {self.rank}, radii=[{radii}], "
                f"volume={self.volume:.6g}, condition={self.condition:.6g})")


def velocity_ellipsoid(A: object, J: object) -> Ellipsoid:
    r"""The velocity manipulability ellipsoid of eq. (8) for structure matrix A
    (m x n) and Jacobian J (d x n, d <= n): the image of unit tendon-speed norm."""
    a, j = _ffi.structure_and_jacobian(A, J)
    (m, n), d = a.shape, j.shape[0]
    radii, axes, shape = np.zeros(d), np.zeros((d, d)), np.zeros((d, d))
    s = _ffi.EllipsoidSummary()
    _ffi.call("tendon_velocity_ellipsoid", m, n, a, d, j, None, radii, axes, shape, C.byref(s))
    return Ellipsoid(radii, axes, shape, s.volume, s.condition, s.rank)


@dataclass(frozen=True)
class Isotropy:
    isotropic: bool  #: residual <= tol
    c: float  #: fingertip speed per unit tendon-speed norm
    residual: float  #: relative residual of c^2 A^T A = J^T J
    tol: float

    def __repr__(self) -> str:
        verdict = "isotropic" if self.isotropic else "not isotropic"
        return f"Isotropy({verdict}: c={self.c:.6g}, residual={self.residual:.3g}, tol={self.tol:g})"


def isotropy(A: object, J: object, tol: float = 1e-9) -> Isotropy:
    r"""Isotropy condition :math:`c^2A^TA = J^TJ` (eq. 10).

    For square J, :math:`c^2` is the least-squares fit and the residual is
    :math:`\|c^2A^TA - J^TJ\|_F/\|J^TJ\|_F`. For d < n (a redundant finger) the
    ellipsoid is a sphere iff :math:`S = c^2 I`; the residual is then
    :math:`\|S - c^2I\|_F/\|S\|_F`.
    """
    a, j = _ffi.structure_and_jacobian(A, J)
    (m, n), d = a.shape, j.shape[0]
    if not (np.isfinite(tol) and tol > 0):
        raise TendonError(f"isotropy tolerance tol = {tol} must be finite and > 0")
    st = _ffi.Settings()
    _ffi.lib.tendon_settings_default(C.byref(st))
    st.isotropy_tol = tol
    out = _ffi.IsotropyResult()
    _ffi.call("tendon_isotropy", m, n, a, d, j, C.addressof(st), C.byref(out))
    return Isotropy(bool(out.isotropic), out.c, out.residual, tol)
