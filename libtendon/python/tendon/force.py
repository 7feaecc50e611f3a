r"""Force capability (docs/force.md): the force polytope, the dexterous force
f_a and the force ellipsoid.

Tensions :math:`t_{min} \le t \le t_{max}` (:math:`0 \le t_{min} < t_{max}`,
``t_min`` omitted = 0) give joint torques :math:`\tau = A^T t`; the tip force f
balances them when :math:`\tau = J^T f`. The force polytope is
:math:`F = \{f : J^Tf = A^Tt,\ t_{min} \le t \le t_{max}\}` (a slice for
d < n, unbounded at a singular configuration).
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display
from .polytope import split_incidences

_ORIGIN = {1: "interior", 0: "boundary", -1: "exterior"}


@dataclass(frozen=True)
class ForcePolytope:
    """The set F of tip forces within the tension limits.

    Facet ``f`` is ``{x : normals[f] @ x == offsets[f]}``, F lies in
    ``normals @ x <= offsets`` (offsets signed: negative when the origin is
    beyond the facet), ``tensions[k]`` are tensions within the limits that
    produce ``vertices[k]`` (``A.T @ tensions[k] == J.T @ vertices[k]``).
    """

    vertices: np.ndarray  #: k x d, extreme points only (none when empty or unbounded)
    tensions: np.ndarray  #: k x m
    normals: np.ndarray  #: f x d outward unit normals
    offsets: np.ndarray  #: f signed distances of the facet planes from the origin
    inscribed_radius: float  #: f_a: largest origin-centred ball in F (0 unless 0 is interior)
    max_force: float  #: f_max: largest vertex norm (inf when unbounded, 0 when empty)
    capacity_margin: float  #: smallest signed distance from 0 to a facet plane
    origin: str  #: 'interior' | 'boundary' | 'exterior'
    bounded: bool
    empty: bool
    flat: bool
    affine_dim: int
    _facet_start: np.ndarray = field(default_factory=lambda: np.zeros(1, np.intp), repr=False,
                                     compare=False)
    _incidences: np.ndarray = field(default_factory=lambda: np.zeros(0, np.intp), repr=False,
                                    compare=False)

    @cached_property
    def facet_vertices(self) -> tuple[np.ndarray, ...]:
        """Indices of the vertices on each facet, one array per facet."""
        return split_incidences(self._facet_start, self._incidences)

    @property
    def f_a(self) -> float:
        return self.inscribed_radius

    @property
    def f_max(self) -> float:
        return self.max_force

    @property
    def dim(self) -> int:
        return int(self.vertices.shape[1])

    def __repr__(self) -> str:
        if self.empty:
            shape = "empty"
        elif not self.bounded:
            shape = "unbounded"
        elif self.flat:
            shape = f"flat, affine dim {self.affine_dim}"
        else:
            shape = f"{len(self.offsets)} facets"
        return (f"ForcePolytope(dim {self.dim}: {len(self.vertices)} vertices, {shape}, "
                f"origin {self.origin}, f_a={self.inscribed_radius:.6g}, "
                f"f_max={self.max_force:.6g}, margin={self.capacity_margin:.6g})")

    def _repr_html_(self) -> str:
        """A notebook's display: f_a, f_max, origin, margin, counts and F drawn."""
        return display.force_polytope_html(self)

    def plot(self, ax=None, **kwargs):
        """Draw F with the ball of radius f_a and vertex labels f1..; returns
        the matplotlib axes (see :func:`tendon.plotting.plot_polytope`)."""
        from .plotting import plot_polytope

        return plot_polytope(self, ax, **kwargs)


class _Buffers:
    """One float and one int block for a C call, carved into the arrays."""

    def __init__(self, m: int, d: int, nv: int, nf: int, ni: int) -> None:
        nv, nf, ni = max(nv, 1), max(nf, 1), max(ni, 1)
        f = np.empty(nv * d + nv * m + nf * d + nf)
        i = np.empty(nf + 1 + ni, dtype=np.int32)
        self.V = f[: nv * d].reshape(nv, d)
        self.T = f[nv * d: nv * (d + m)].reshape(nv, m)
        self.N = f[nv * (d + m): nv * (d + m) + nf * d].reshape(nf, d)
        self.b = f[nv * (d + m) + nf * d:]
        self.start = i[: nf + 1]
        self.inc = i[nf + 1:]
        fa, ia = _ffi.address_of_new(f), _ffi.address_of_new(i)
        self.c = _ffi.ForceSet(nv, nf, ni, fa, fa + 8 * nv * d, fa + 8 * nv * (d + m),
                               fa + 8 * (nv * (d + m) + nf * d), ia, ia + 4 * (nf + 1))

    def result(self) -> ForcePolytope:
        c = self.c
        return ForcePolytope(
            vertices=self.V[: c.n_vertices],
            tensions=self.T[: c.n_vertices],
            normals=self.N[: c.n_facets],
            offsets=self.b[: c.n_facets],
            _facet_start=self.start[: c.n_facets + 1],
            _incidences=self.inc[: c.n_incidences],
            inscribed_radius=c.inscribed_radius,
            max_force=c.max_force,
            capacity_margin=c.capacity_margin,
            origin=_ORIGIN[c.origin],
            bounded=bool(c.bounded),
            empty=bool(c.empty),
            flat=bool(c.flat),
            affine_dim=c.affine_dim,
        )


#: First-call capacities. Buffers are sized from what the library found, never
#: from worst-case counts (2^m tension corners is 1e15 for m = 50): a larger F
#: comes back as TENDON_E_BUFFER_TOO_SMALL with its exact counts, and the second
#: call gets exactly that much.
_FIRST_VERTICES, _FIRST_FACETS = 256, 256


def _args(A: ArrayLike, J: ArrayLike, t_max: ArrayLike, t_min: ArrayLike | None):
    """The C arguments, and t_min's array: the arguments hold only its address,
    so the caller must keep the array alive for the call."""
    a, j = _ffi.structure_and_jacobian(A, J)
    m, n = a.shape
    hi = _ffi.vector(t_max, "t_max", m)
    lo = None if t_min is None else _ffi.vector(t_min, "t_min", m)
    return (m, n, a, j.shape[0], j, _ffi.address(lo), hi, None), lo


def force_polytope(A: ArrayLike, J: ArrayLike, t_max: ArrayLike,
                   t_min: ArrayLike | None = None) -> ForcePolytope:
    r"""Force polytope :math:`F = \{f : J^Tf = A^Tt,\ t_{min} \le t \le t_{max}\}`:
    the forces the tip can exert with every tendon within its tension limits.

    For d = n and J invertible F is the zonotope :math:`J^{-T}A^T[t_{min}, t_{max}]`; for
    d < n (a redundant finger) it is the slice of the torque zonotope by range(Jᵀ); at a
    singular configuration (rank J < d) it is unbounded. Method and conventions:
    ``libtendon/docs/force.md``.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix (rank n), torque τ = Aᵀt.
    J : array_like, shape (d, n)
        Fingertip Jacobian, d <= n; τ = Jᵀf.
    t_max : array_like, shape (m,)
        Largest tension of each tendon [N], > t_min.
    t_min : array_like, shape (m,), optional
        Smallest tension of each tendon [N], >= 0 (tendons only pull); default 0.

    Returns
    -------
    ForcePolytope
        ``.vertices`` (k x d), ``.tensions`` (k x m, a tension vector producing each),
        ``.normals``, ``.offsets``, ``.facet_vertices``, ``.inscribed_radius`` (= ``.f_a``),
        ``.max_force`` (= ``.f_max``, inf when unbounded), ``.capacity_margin``,
        ``.origin``, ``.bounded``, ``.empty``, ``.flat``. An empty or unbounded F is a
        result with its flags, not an error.

    Raises
    ------
    TendonError
        Shapes that disagree, NaN, t_min < 0 or t_min >= t_max (status LIMITS or DIMENSION);
        an enumeration above ``settings.max_combinations`` (status TOO_LARGE, the message
        gives the count), so a large design (m = 50 tendons) never exhausts memory.
    """
    args, _lo = _args(A, J, t_max, t_min)
    m, d = args[0], args[3]
    first = (_FIRST_VERTICES, _FIRST_FACETS, (d + 1) * max(_FIRST_VERTICES, _FIRST_FACETS))
    return _ffi.call_sized("tendon_force_polytope", lambda nv, nf, ni: _Buffers(m, d, nv, nf, ni),
                           first, args).result()


def dexterous_force(A: ArrayLike, J: ArrayLike, t_max: ArrayLike,
                    t_min: ArrayLike | None = None) -> float:
    r"""The dexterous force :math:`f_a = \max(0, \min_k b_k / \|J N_k^T\|)`, the radius of
    the largest origin-centred ball in F, from the facets :math:`N_k\tau \le b_k` of the
    torque zonotope :math:`Z = A^T[t_{min}, t_{max}]`, without vertices (d <= n).

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix (rank n).
    J : array_like, shape (d, n)
        Fingertip Jacobian, d <= n.
    t_max : array_like, shape (m,)
        Largest tensions [N].
    t_min : array_like, shape (m,), optional
        Smallest tensions [N], default 0.

    Returns
    -------
    float
        f_a [N]; 0 unless the origin is interior to F.

    Raises
    ------
    TendonError
        As :func:`force_polytope`.
    """
    fa, origin = C.c_double(), C.c_int()
    args, _lo = _args(A, J, t_max, t_min)
    _ffi.call("tendon_dexterous_force", *args, C.byref(fa), C.byref(origin))
    return fa.value


@dataclass(frozen=True)
class ForceEllipsoid:
    r""":math:`\{f : J^Tf = A^TWu,\ \|u\| \le 1\} = \{f : f^TSf \le 1\}`,
    :math:`S = J(A^TW^2A)^{-1}J^T`."""

    radii: np.ndarray  #: semi-axes, descending (inf along null(J^T) when singular)
    axes: np.ndarray  #: d x d, column k is the direction of radii[k]
    shape: np.ndarray  #: S
    volume: float  #: inf when unbounded
    condition: float  #: radii[0] / radii[-1]; inf when unbounded
    rank: int  #: number of finite semi-axes

    def __repr__(self) -> str:
        radii = ", ".join(f"{r:.6g}" for r in self.radii)
        return (f"ForceEllipsoid(d={len(self.radii)}, rank {self.rank}, radii=[{radii}], "
                f"volume={self.volume:.6g}, condition={self.condition:.6g})")

    def _repr_html_(self) -> str:
        return display.ellipsoid_html(self, "ForceEllipsoid (per unit weighted tension norm)",
                                      display.FORCE_UNIT)


def force_ellipsoid(A: ArrayLike, J: ArrayLike, weights: ArrayLike | None = None) -> ForceEllipsoid:
    r"""Force ellipsoid :math:`\{f : J^Tf = A^TWu,\ \|u\| \le 1\} = \{f : f^TJ(A^TW^2A)^{-1}J^Tf
    \le 1\}`: the tip forces of unit weighted tension norm (d <= n).

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix (rank n).
    J : array_like, shape (d, n)
        Fingertip Jacobian, d <= n.
    weights : array_like, shape (m,), optional
        Positive tension scales, W = diag(weights); default 1.

    Returns
    -------
    ForceEllipsoid
        ``.radii`` (descending; inf along null(Jᵀ) at a singular configuration), ``.axes``,
        ``.shape``, ``.volume``, ``.condition``, ``.rank``.

    Raises
    ------
    TendonError
        Shapes that disagree, NaN, a weight <= 0.
    """
    a, j = _ffi.structure_and_jacobian(A, J)
    (m, n), d = a.shape, j.shape[0]
    w = None if weights is None else _ffi.vector(weights, "weights", m)
    radii, axes, shape = np.zeros(d), np.zeros((d, d)), np.zeros((d, d))
    s = _ffi.EllipsoidSummary()
    _ffi.call("tendon_force_ellipsoid", m, n, a, d, j, _ffi.address(w), None, radii, axes, shape,
              C.byref(s))
    return ForceEllipsoid(radii, axes, shape, s.volume, s.condition, s.rank)
