r"""Structure matrix analysis (paper section 2).

The structure matrix :math:`A \in \mathbb{R}^{m\times n}` maps joint to tendon
velocities, :math:`\dot s = A\dot\theta` (eq. 1); tensions :math:`f` give joint
torques :math:`\tau = A^T f`.
"""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import _ffi, display


@dataclass(frozen=True)
class StructureReport:
    """Validity of a structure matrix for full control (paper section 2)."""

    rank: int
    tension_vector: np.ndarray | None  #: t > 0 with A^T t = 0, min entry 1; None if none exists
    tension_margin: float  #: max over null vectors of min(t)/mean(t), in (0, 1]; 0 if none
    contiguous: bool  #: every tendon wraps consecutive joints
    pseudo_triangular: bool  #: m = n+1 rows orderable into the form of eq. (3)
    controllable: bool
    reasons: tuple[str, ...]  #: why not controllable (empty when it is)
    reason_flags: int  #: TENDON_REASON_* bits

    def __repr__(self) -> str:
        if self.controllable:
            return (f"StructureReport(controllable: rank {self.rank}, "
                    f"tension margin {self.tension_margin:.4g})")
        return f"StructureReport(not controllable: {'; '.join(self.reasons)})"

    def _repr_html_(self) -> str:
        return display.structure_html(self)


def structure_report(A: ArrayLike) -> StructureReport:
    r"""Validity of :math:`A` for full control (paper section 2): :math:`m \ge n+1`,
    :math:`\operatorname{rank} A = n`, a tension vector :math:`t > 0` with
    :math:`A^T t = 0`, and each tendon wrapping consecutive joints.

    The tension vector maximises :math:`\min_i t_i` subject to :math:`A^T t = 0`,
    :math:`\sum_i t_i = 1`, solved exactly over the whole null space (right for
    any m). Pseudo-triangularity (eq. 3) is reported but not required.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix [L]: row i is tendon i, column j joint j, so that
        :math:`\dot s = A\dot\theta` (eq. 1); m, n in 1..64.

    Returns
    -------
    StructureReport
        ``.rank``; ``.tension_vector`` (shape (m,), all > 0 with smallest entry
        1, or None); ``.tension_margin`` (max of min(t)/mean(t), in (0, 1], 0
        if none); ``.contiguous``; ``.pseudo_triangular``; ``.controllable``;
        ``.reasons`` (one line each, empty when controllable); ``.reason_flags``
        (``TENDON_REASON_*`` bits). An uncontrollable A is a result, not an error.

    Raises
    ------
    TendonError
        A is not a non-empty 2-D array of numbers, an entry is NaN or inf, m
        or n exceeds 64, or the tension search is too large (``TOO_LARGE``).

    Examples
    --------
    >>> import tendon
    >>> rep = tendon.structure_report([[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]])
    >>> rep.controllable, rep.rank, rep.pseudo_triangular
    (True, 3, True)
    >>> bad = tendon.structure_report([[1, 0], [0, 1]])
    >>> bad.controllable, bad.tension_vector, bad.reasons[0]
    (False, None, 'm = 2 tendons cannot fully control n = 2 joints: ...')
    """
    a = _ffi.matrix(A, "A")
    m, n = a.shape
    t = np.zeros(m)
    rep = _ffi.StructureReport()
    _ffi.call("tendon_structure_analyze", m, n, a, None, t, C.byref(rep))
    text = rep.reason_text.decode()
    return StructureReport(
        rank=rep.rank,
        tension_vector=t if rep.has_tension_vector else None,
        tension_margin=rep.tension_margin,
        contiguous=bool(rep.contiguous),
        pseudo_triangular=bool(rep.pseudo_triangular),
        controllable=bool(rep.controllable),
        reasons=tuple(line for line in text.splitlines() if line),
        reason_flags=rep.reasons,
    )


class CoordinationMatrix(np.ndarray):
    """The matrix B of the coordination relation s_dependent = B s_independent,
    with the tendon indices it relates in ``.independent`` and ``.dependent``."""

    independent: tuple[int, ...]
    dependent: tuple[int, ...]

    def __array_finalize__(self, obj: object) -> None:
        self.independent = getattr(obj, "independent", ())
        self.dependent = getattr(obj, "dependent", ())


def coordination(A: ArrayLike, independent: Sequence[int] | None = None) -> CoordinationMatrix:
    r"""Coordination relation (eqs. 4-5): :math:`s_D = B\,s_I`, :math:`B = A_D A_I^{-1}`.

    The speeds of the m - n dependent tendons D follow from those of n
    independent tendons I, whose rows :math:`A_I` of A must be non-singular.

    Parameters
    ----------
    A : array_like, shape (m, n)
        Structure matrix, m >= n.
    independent : sequence of int, optional
        n distinct tendon indices (0-based) for I. By default the
        best-conditioned set (largest :math:`\sigma_{min}/\sigma_{max}` of
        :math:`A_I`, earliest in lexicographic order among ties).

    Returns
    -------
    CoordinationMatrix
        B, an ndarray of shape (m - n, n) (empty when m = n), with the tendons
        it relates in ``.independent`` (the n used, in the order of B's
        columns) and ``.dependent`` (ascending, one per row of B).

    Raises
    ------
    TendonError
        A is not a finite 2-D array or m < n (``DIMENSION``); ``independent``
        is not n distinct indices in 0..m-1; the chosen :math:`A_I` is singular
        (``SINGULAR_SUBSET``), or with the default choice A has rank < n
        (``RANK_DEFICIENT``).

    Examples
    --------
    >>> import tendon
    >>> B = tendon.coordination([[6, 0, 0], [-5, 4, 0], [-5, -4, 3], [-5, -4, -3]],
    ...                         independent=[0, 1, 2])
    >>> B.dependent, B.round(4).tolist()
    ((3,), [[-3.3333, -2.0, -1.0]])
    """
    a = _ffi.matrix(A, "A")
    m, n = a.shape
    ind = _ffi.indices(independent, "independent", n)
    ind_out = np.zeros(n, dtype=np.int32)
    dep_out = np.zeros(max(m - n, 1), dtype=np.int32)
    B = np.zeros((max(m - n, 1), n))
    _ffi.call("tendon_coordination", m, n, a, _ffi.address(ind), None, ind_out, dep_out, B)
    out = B[: m - n].view(CoordinationMatrix)
    out.independent = tuple(int(i) for i in ind_out)
    out.dependent = tuple(int(i) for i in dep_out[: m - n])
    return out
