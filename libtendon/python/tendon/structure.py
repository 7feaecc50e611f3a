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

from . import _ffi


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


def structure_report(A: object) -> StructureReport:
    r"""Check the conditions for full control of an n-joint finger by m tendons.

    Conditions: :math:`m \ge n+1`; :math:`\operatorname{rank} A = n`; a strictly
    positive :math:`t` with :math:`A^T t = 0` (found by an exact linear programme
    over the whole null space, right for any m); each tendon's non-zero entries
    over consecutive joints.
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


def coordination(A: object, independent: Sequence[int] | None = None) -> CoordinationMatrix:
    r"""Coordination relation (eqs. 4-5): :math:`s_D = B\,s_I`, :math:`B = A_D A_I^{-1}`.

    ``independent``: n tendon indices (0-based); by default the best-conditioned
    set (largest :math:`\sigma_{min}/\sigma_{max}` of :math:`A_I`, earliest among
    ties), stated in the result's ``.independent``. Rows of B follow
    ``.dependent`` (ascending).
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
