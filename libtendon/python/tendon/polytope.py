r"""Velocity polytopes (paper section 4) and the dexterous manipulating velocity.

With speed limits :math:`s_{min} \le \dot s \le s_{max}` (symmetric,
:math:`s_{min} = -s_{max}`, when ``s_min`` is omitted; each interval must contain
0), the joint-velocity polytope is
:math:`P = \{\dot\theta : s_{min} \le A\dot\theta \le s_{max}\}`, the
tendon-velocity polytope :math:`S_s` is P in the coordinates of n independent
tendons (figure 4), and the fingertip velocity polytope is :math:`S_v = J P`
(figure 6, eq. 16). :math:`v_a` (eq. 17) is the radius of the largest
origin-centred ball inside :math:`S_v`; :math:`v_{max}` its largest vertex norm.
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass, field
from functools import cached_property
from math import comb
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display


def split_incidences(facet_start: np.ndarray, incidences: np.ndarray) -> tuple[np.ndarray, ...]:
    """The C API's compressed facet-vertex rows, one index array per facet."""
    bounds = facet_start.tolist()
    inc = incidences.astype(np.intp)
    return tuple(inc[a:b] for a, b in zip(bounds[:-1], bounds[1:]))


@dataclass(frozen=True)
class Polytope:
    """A convex polytope in V- and H-representation.

    Facet ``f`` is ``{x : normals[f] @ x == offsets[f]}``, the polytope lies in
    ``normals @ x <= offsets``, and ``facet_vertices[f]`` lists the indices of
    the vertices on it.
    """

    vertices: np.ndarray  #: k x dim, extreme points only
    normals: np.ndarray  #: f x dim outward unit normals
    offsets: np.ndarray  #: f distances of the facet planes from the origin
    inscribed_radius: float  #: v_a, eq. (17); 0 when flat or the origin is on a facet
    max_speed: float  #: v_max, the largest vertex norm
    flat: bool  #: affine hull of lower dimension (singular configuration)
    affine_dim: int
    independent: tuple[int, ...] = field(default=())  #: tendon coordinates of S_s
    # Facet-vertex incidences as the C API returns them (compressed rows:
    # facet f's vertices are _incidences[_facet_start[f]:_facet_start[f+1]]);
    # facet_vertices splits them on first use, which is most of a small
    # polytope's Python cost when only v_a or the vertices are wanted.
    _facet_start: np.ndarray = field(default_factory=lambda: np.zeros(1, np.intp), repr=False,
                                     compare=False)
    _incidences: np.ndarray = field(default_factory=lambda: np.zeros(0, np.intp), repr=False,
                                    compare=False)

    @cached_property
    def facet_vertices(self) -> tuple[np.ndarray, ...]:
        """Indices of the vertices on each facet, one array per facet."""
        return split_incidences(self._facet_start, self._incidences)

    @property
    def v_a(self) -> float:
        return self.inscribed_radius

    @property
    def v_max(self) -> float:
        return self.max_speed

    @property
    def dim(self) -> int:
        return int(self.vertices.shape[1])

    def __repr__(self) -> str:
        shape = f"flat, affine dim {self.affine_dim}" if self.flat else f"{len(self.offsets)} facets"
        return (f"Polytope(dim {self.dim}: {len(self.vertices)} vertices, {shape}, "
                f"v_a={self.inscribed_radius:.6g}, v_max={self.max_speed:.6g})")

    def _repr_html_(self) -> str:
        """A notebook's display: v_a, v_max, the counts, and the polytope drawn."""
        return display.polytope_html(self)

    def plot(self, ax=None, **kwargs):
        """Draw the polytope as the reports do (2-D: polygon and the circle of
        v_a; 3-D: facets, vertex labels t1.. (S_s) or p1.. (S_v) and the
        ball of v_a) on ``ax`` or a new figure; returns the matplotlib axes.
        Keyword arguments: those of :func:`tendon.plotting.plot_polytope`
        (``color``, ``vertex_labels``, ``ball``, ``unit``, ``alpha``)."""
        from .plotting import plot_polytope

        return plot_polytope(self, ax, **kwargs)

    def contains(self, x: ArrayLike, tol: float = 1e-9) -> bool:
        """Whether point x satisfies every facet inequality (full-dimensional only)."""
        p = np.asarray(x, dtype=float)
        return bool(np.all(self.normals @ p <= self.offsets + tol))


class _Buffers:
    """Output storage for one C call: one float and one int block, carved into
    the polytope's arrays (two allocations and two address look-ups per call,
    which is most of the Python overhead for a small polytope)."""

    def __init__(self, dim: int, nv: int, nf: int, ni: int) -> None:
        nv, nf, ni = max(nv, 1), max(nf, 1), max(ni, 1)
        f = np.empty(nv * dim + nf * dim + nf)
        i = np.empty(nf + 1 + ni, dtype=np.int32)
        self.V = f[: nv * dim].reshape(nv, dim)
        self.N = f[nv * dim: (nv + nf) * dim].reshape(nf, dim)
        self.b = f[(nv + nf) * dim:]
        self.start = i[: nf + 1]
        self.inc = i[nf + 1:]
        fa, ia = _ffi.address_of_new(f), _ffi.address_of_new(i)
        self.c = _ffi.Polytope(nv, nf, ni, fa, fa + 8 * nv * dim, fa + 8 * (nv + nf) * dim,
                               ia, ia + 4 * (nf + 1))

    def result(self, independent: tuple[int, ...] = ()) -> Polytope:
        c = self.c
        # Views into blocks owned by this result alone: no copies needed.
        return Polytope(
            vertices=self.V[: c.n_vertices],
            normals=self.N[: c.n_facets],
            offsets=self.b[: c.n_facets],
            _facet_start=self.start[: c.n_facets + 1],
            _incidences=self.inc[: c.n_incidences],
            inscribed_radius=c.inscribed_radius,
            max_speed=c.max_speed,
            flat=bool(c.flat),
            affine_dim=c.affine_dim,
            independent=independent,
        )


def _limits(s_max: ArrayLike, s_min: ArrayLike | None, m: int) -> tuple[np.ndarray, np.ndarray | None]:
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    return hi, lo


#: First-call capacities. Buffers are sized from what the library found, never
#: from worst-case counts (C(m, n) 2^n vertices is 1e13 for m = 50, n = 7): a
#: larger answer comes back as TENDON_E_BUFFER_TOO_SMALL with its exact counts,
#: and the second call gets exactly that much.
_FIRST_VERTICES, _FIRST_FACETS = 4096, 4096


def _solve(fn: str, dim: int, guess_v: int, guess_f: int, args: tuple, tail: tuple = ()) -> _Buffers:
    """Call fn with buffers of at most the first-call capacities; on
    buffer-too-small, once more with the exact counts the library reported."""
    guess_v, guess_f = min(guess_v, _FIRST_VERTICES), min(guess_f, _FIRST_FACETS)
    first = (guess_v, guess_f, min(guess_v * guess_f, (dim + 1) * max(guess_v, guess_f)))
    return _ffi.call_sized(fn, lambda nv, nf, ni: _Buffers(dim, nv, nf, ni), first, args, tail)


def tendon_polytope(A: ArrayLike, s_max: ArrayLike, s_min: ArrayLike | None = None,
                    independent: Sequence[int] | None = None) -> Polytope:
    r"""Tendon-velocity polytope (figure 4) in the coordinates of n independent tendons I:
    :math:`S_s = \{s_I : s_{min,I} \le s_I \le s_{max,I},\ s_{min,D} \le B s_I \le s_{max,D}\}`,
    the box of their limits cut by the coordination relation :math:`s_D = B s_I`
    (eq. 5) of the other tendons D; it is P of :func:`velocity_polytope` seen
    through :math:`s_I = A_I\dot\theta`.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    s_max : array_like, shape (m,)
        Upper tendon speed limits [L/s].
    s_min : array_like, shape (m,), optional
        Lower limits [L/s]; default ``-s_max``. Each interval
        ``[s_min[i], s_max[i]]`` must have positive width and contain 0
        (``s_min[i] = 0`` is a one-way tendon).
    independent : sequence of int, optional
        The n tendons I (0-based), as in :func:`coordination`; by default the
        best-conditioned set.

    Returns
    -------
    Polytope
        n-dimensional, in the order of ``.independent`` (the tendons used):
        ``.vertices``, ``.normals``, ``.offsets``, ``.facet_vertices``,
        ``.inscribed_radius`` and ``.max_speed`` (in tendon-speed units).

    Raises
    ------
    TendonError
        A not a finite 2-D array (``DIMENSION``, ``NOT_FINITE``) or of rank
        < n (``RANK_DEFICIENT``); limits of the wrong length, non-finite, or
        an interval empty or not containing 0 (``LIMITS``); ``independent``
        not n distinct tendon indices, or singular (``SINGULAR_SUBSET``); the
        vertex enumeration above the C API's cap (``TOO_LARGE``).

    Examples
    --------
    >>> import tendon
    >>> A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
    >>> Ss = tendon.tendon_polytope(A, s_max=[40] * 4)
    >>> Ss.independent, Ss.v_a
    ((1, 2, 3), 40.0)
    """
    a = _ffi.matrix(A, "A")
    m, n = a.shape
    hi, lo = _limits(s_max, s_min, m)
    ind = _ffi.indices(independent, "independent", n)
    used = np.zeros(n, dtype=np.int32)
    bound = comb(m, n) * 2 ** n
    args = (m, n, a, _ffi.address(lo), hi, _ffi.address(ind), None, used)
    buf = _solve("tendon_tendon_polytope", n, bound, 2 * m, args)
    return buf.result(tuple(int(i) for i in used))


def velocity_polytope(A: ArrayLike, J: ArrayLike, s_max: ArrayLike,
                      s_min: ArrayLike | None = None) -> Polytope:
    r"""Fingertip velocity polytope (figure 6, eq. 16):
    :math:`S_v = J P = \{J\dot\theta : s_{min} \le A\dot\theta \le s_{max}\}`.

    For a square invertible J, :math:`S_v = \{v : s_{min} \le AJ^{-1}v \le s_{max}\}`;
    otherwise, including d < n (a redundant finger, supported), the convex hull
    of the images of P's vertices. At a singular configuration (a square J
    whose 1-norm condition number reaches 1/rank_tol, or a wide J of lower
    rank by its singular values) :math:`S_v` is flat: ``.flat`` is True,
    ``.inscribed_radius`` 0, there are no facets, and the vertices are its
    extreme points within its affine hull.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    J : array_like, shape (d, n)
        Fingertip Jacobian [L/rad], 1 <= d <= n.
    s_max : array_like, shape (m,)
        Upper tendon speed limits [L/s].
    s_min : array_like, shape (m,), optional
        Lower limits [L/s]; default ``-s_max``. Each interval must have
        positive width and contain 0; ``s_min[i] = 0`` (a one-way tendon) puts
        the origin on a facet of P, so v_a = 0 for a square J (a redundant
        finger's projection may still surround the origin).

    Returns
    -------
    Polytope
        d-dimensional: ``.vertices`` (k x d, extreme points only), ``.normals``
        (outward, unit), ``.offsets``, ``.facet_vertices`` (0-based vertex
        indices), ``.inscribed_radius`` (= ``.v_a``, eq. 17, [L/s]),
        ``.max_speed`` (= ``.v_max``, largest vertex norm), ``.flat``,
        ``.affine_dim``.

    Raises
    ------
    TendonError
        A or J not a finite 2-D array, J without n columns (a transposed A is
        named as such) or with more rows than columns (``DIMENSION``); A of
        rank < n (``RANK_DEFICIENT``); bad limits as in
        :func:`tendon_polytope` (``LIMITS``); the enumeration above the C
        API's cap (``TOO_LARGE``) or numerically degenerate (``NUMERICAL``).

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[3 * 6**.5 / 4, 0, 0], [-6**.5 / 4, 3**.5, 0], [-6**.5 / 4, -3**.5 / 2, 1.5],
    ...      [-6**.5 / 4, -3**.5 / 2, -1.5]]
    >>> J = tendon.finger3_jacobian([10 / 2**.5, 10, 10 / 2**.5], np.radians([90, 45, 135]))
    >>> tendon.velocity_polytope(A, J, s_max=[2, 2, 2, 4])
    Polytope(dim 3: 12 vertices, 8 facets, v_a=7.698, v_max=16.3299)
    """
    a, j = _ffi.structure_and_jacobian(A, J)
    m, n = a.shape
    d = j.shape[0]
    hi, lo = _limits(s_max, s_min, m)
    bound = comb(m, n) * 2 ** n
    args = (m, n, a, d, j, _ffi.address(lo), hi, None)
    return _solve("tendon_velocity_polytope", d, bound, 2 * m if d == n else 2 * bound, args).result()


def dexterous_velocity(A: ArrayLike, J: ArrayLike, s_max: ArrayLike,
                       s_min: ArrayLike | None = None) -> float:
    r"""Dexterous manipulating velocity (eq. 17): :math:`v_a = \max\{r : \|v\| \le r
    \Rightarrow v \in S_v\}`, the radius of the largest origin-centred ball in
    :math:`S_v = JP`, without computing the vertices.

    For a square J the closed form
    :math:`v_a = \min_i \min(s_{max,i}, -s_{min,i}) / \|(AJ^{-1})_i\|` (row i),
    0 when J is singular; for d < n (a redundant finger, supported) through
    the exact polytope, 0 when it is flat. The same quantity as
    ``velocity_polytope(A, J, s_max, s_min).v_a``.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L], rank n.
    J : array_like, shape (d, n)
        Fingertip Jacobian [L/rad], 1 <= d <= n.
    s_max : array_like, shape (m,)
        Upper tendon speed limits [L/s].
    s_min : array_like, shape (m,), optional
        Lower limits [L/s]; default ``-s_max``; each interval must have
        positive width and contain 0.

    Returns
    -------
    float
        :math:`v_a` [L/s], >= 0.

    Raises
    ------
    TendonError
        As :func:`velocity_polytope`: bad shapes (``DIMENSION``), non-finite
        entries, rank A < n (``RANK_DEFICIENT``), bad limits (``LIMITS``).

    Examples
    --------
    >>> import numpy as np, tendon
    >>> A = [[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]]
    >>> J = tendon.planar_jacobian([40, 30, 20], np.radians([30, 45, 30]))
    >>> round(tendon.dexterous_velocity(A, J, s_max=[40] * 4), 3)
    230.489
    """
    a, j = _ffi.structure_and_jacobian(A, J)
    m, n = a.shape
    hi, lo = _limits(s_max, s_min, m)
    va, flat = C.c_double(), C.c_int()
    _ffi.call("tendon_dexterous_velocity", m, n, a, j.shape[0], j, _ffi.address(lo), hi, None,
              C.byref(va), C.byref(flat))
    return va.value
