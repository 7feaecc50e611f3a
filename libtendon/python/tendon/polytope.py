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

from . import _ffi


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

    def contains(self, x: object, tol: float = 1e-9) -> bool:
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


def _limits(s_max: object, s_min: object | None, m: int) -> tuple[np.ndarray, np.ndarray | None]:
    hi = _ffi.vector(s_max, "s_max", m)
    lo = None if s_min is None else _ffi.vector(s_min, "s_min", m)
    return hi, lo


def _solve(fn: str, dim: int, guess_v: int, guess_f: int, args: tuple, tail: tuple = ()) -> _Buffers:
    """Call fn with buffers of the guessed size; on buffer-too-small, once more
    with the exact counts the library reported."""
    buf = _Buffers(dim, guess_v, guess_f, guess_v * guess_f)
    if _ffi.call(fn, *args, C.byref(buf.c), *tail) == _ffi.E_BUFFER_TOO_SMALL:
        c = buf.c
        buf = _Buffers(dim, c.n_vertices, c.n_facets, c.n_incidences)
        _ffi.call(fn, *args, C.byref(buf.c), *tail)
    return buf


def tendon_polytope(A: object, s_max: object, s_min: object | None = None,
                    independent: Sequence[int] | None = None) -> Polytope:
    r"""Tendon-velocity polytope :math:`S_s` (figure 4) in the coordinates of n
    independent tendons: the box of their limits cut by the coordination
    relation of the others (:math:`s_{min,D} \le B s_I \le s_{max,D}`).
    ``.independent`` says which tendons the coordinates are."""
    a = _ffi.matrix(A, "A")
    m, n = a.shape
    hi, lo = _limits(s_max, s_min, m)
    ind = _ffi.indices(independent, "independent", n)
    used = np.zeros(n, dtype=np.int32)
    bound = comb(m, n) * 2 ** n
    args = (m, n, a, _ffi.address(lo), hi, _ffi.address(ind), None, used)
    buf = _solve("tendon_tendon_polytope", n, bound, 2 * m, args)
    return buf.result(tuple(int(i) for i in used))


def velocity_polytope(A: object, J: object, s_max: object, s_min: object | None = None) -> Polytope:
    r"""Fingertip velocity polytope :math:`S_v = J P` (figure 6, eq. 16) for
    structure matrix A (m x n) and Jacobian J (d x n, d <= n). At a singular
    configuration ``flat`` is True and ``inscribed_radius`` is 0."""
    a, j = _ffi.structure_and_jacobian(A, J)
    m, n = a.shape
    d = j.shape[0]
    hi, lo = _limits(s_max, s_min, m)
    bound = comb(m, n) * 2 ** n
    args = (m, n, a, d, j, _ffi.address(lo), hi, None)
    return _solve("tendon_velocity_polytope", d, bound, 2 * m if d == n else 2 * bound, args).result()


def dexterous_velocity(A: object, J: object, s_max: object, s_min: object | None = None) -> float:
    r""":math:`v_a` alone (eq. 17), without vertices:
    :math:`\min_i \min(s_{max,i}, -s_{min,i}) / \|(AJ^{-1})_i\|` for square J."""
    a, j = _ffi.structure_and_jacobian(A, J)
    m, n = a.shape
    hi, lo = _limits(s_max, s_min, m)
    va, flat = C.c_double(), C.c_int()
    _ffi.call("tendon_dexterous_velocity", m, n, a, j.shape[0], j, _ffi.address(lo), hi, None,
              C.byref(va), C.byref(flat))
    return va.value
