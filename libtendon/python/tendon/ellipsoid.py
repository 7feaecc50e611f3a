r"""Velocity manipulability ellipsoid (eq. 8) and isotropy (eq. 10)."""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display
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

    def _repr_html_(self) -> str:
        return display.ellipsoid_html(self, "Velocity ellipsoid (eq. 8), per unit tendon-speed norm",
                                      "per unit tendon speed")

    def plot(self, ax=None, **kwargs):
        """Draw the ellipse (2-D, with its principal axes) or the ellipsoid
        (3-D) on ``ax`` or a new figure; returns the matplotlib axes.
        Keyword arguments: those of :func:`tendon.plotting.plot_ellipsoid`."""
        from .plotting import plot_ellipsoid

        return plot_ellipsoid(self, ax, **kwargs)


def velocity_ellipsoid(A: ArrayLike, J: ArrayLike) -> Ellipsoid:
    r"""Velocity manipulability ellipsoid (eq. 8): the fingertip velocities of tendon-speed
    norm at most 1, :math:`\{J\dot\theta : \|A\dot\theta\| \le 1\} =
    \{v : v^T S^{+} v \le 1\}` with :math:`S = J (A^TA)^{-1} J^T`.

    Eq. (8) is :math:`v^T S^{-1} v = 1`; the pseudo-inverse also covers a flat
    ellipsoid (a singular configuration). d < n (a redundant finger) is supported.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    J : array_like, shape (d, n)
        Fingertip Jacobian [L/rad], 1 <= d <= n.

    Returns
    -------
    Ellipsoid
        ``.radii`` (d semi-axes, descending, [L/s per unit tendon speed]),
        ``.axes`` (d x d, column k along ``radii[k]``), ``.shape`` (S),
        ``.volume`` (d-volume, 0 when flat), ``.condition``
        (``radii[0] / radii[-1]``, inf when flat), ``.rank`` (non-zero
        semi-axes) and ``.matrix`` (eq. 8's :math:`S^{-1}`, None when flat).

    Raises
    ------
    TendonError
        A or J is not a finite 2-D array; J has not n columns (an A passed
        transposed is named as such) or more rows than columns (``DIMENSION``);
        A has rank < n (``RANK_DEFICIENT``).

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
    >>> J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    >>> E = tendon.velocity_ellipsoid(A, J)
    >>> E.radii.shape, E.rank
    ((2,), 2)
    """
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

    def _repr_html_(self) -> str:
        return display.isotropy_html(self)


def isotropy(A: ArrayLike, J: ArrayLike, tol: float = 1e-9) -> Isotropy:
    r"""Isotropy condition :math:`c^2A^TA = J^TJ` (eq. 10): whether the velocity
    ellipsoid is a sphere of radius c.

    For square J, :math:`c^2 = \langle A^TA, J^TJ\rangle / \langle A^TA, A^TA\rangle`
    is the Frobenius least-squares fit and the residual is
    :math:`\|c^2A^TA - J^TJ\|_F/\|J^TJ\|_F`. For d < n (a redundant finger,
    supported) the ellipsoid is a sphere iff :math:`S = J(A^TA)^{-1}J^T = c^2 I`;
    then :math:`c^2 = \operatorname{tr} S / d` and the residual is
    :math:`\|S - c^2I\|_F/\|S\|_F`.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    J : array_like, shape (d, n)
        Fingertip Jacobian [L/rad], 1 <= d <= n.
    tol : float, default 1e-9
        Relative residual at or below which the finger counts as isotropic;
        finite, in (0, 1).

    Returns
    -------
    Isotropy
        ``.isotropic`` (residual <= tol), ``.c`` (fingertip speed per unit
        tendon-speed norm), ``.residual`` (relative, as above), ``.tol``.

    Raises
    ------
    TendonError
        A or J invalid as for :func:`velocity_ellipsoid` (including rank A < n);
        ``tol`` not finite and > 0, or not below 1 (``INVALID_ARGUMENT``).

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[3 * 6**.5 / 4, 0, 0], [-6**.5 / 4, 3**.5, 0], [-6**.5 / 4, -3**.5 / 2, 1.5],
    ...      [-6**.5 / 4, -3**.5 / 2, -1.5]]
    >>> J = tendon.finger3_jacobian([10 / 2**.5, 10, 10 / 2**.5], np.radians([90, 45, 135]))
    >>> iso = tendon.isotropy(A, J)
    >>> iso.isotropic, round(iso.c, 6)
    (True, 3.333333)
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
