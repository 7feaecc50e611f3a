r"""Fingertip kinematics: tip position and velocity Jacobian :math:`v = J\dot\theta`.

Three models: a planar chain of any number of revolute joints (Example 1), the
paper's 3-DOF finger (eq. 21, abduction + two flexions, Example 2), and a
revolute chain given by standard Denavit-Hartenberg rows
``(a, alpha, d, theta0)`` (joint i turns about z_{i-1}; the tip is frame n's
origin). Angles in radians; lengths in the caller's unit L, so J is in L/rad.
"""

from __future__ import annotations

import ctypes as C
import math
from typing import Sequence, Tuple, Union

import numpy as np

from . import _ffi
from .errors import TendonError, warn

#: ("planar", lengths) | ("finger3", lengths) | ("dh", table)
KinematicsSpec = Tuple[str, Union[Sequence[float], Sequence[Sequence[float]], np.ndarray]]

_MODELS = {"planar": _ffi.MODEL_PLANAR, "finger3": _ffi.MODEL_FINGER3, "dh": _ffi.MODEL_DH}


def _warn_non_positive(lengths: np.ndarray, kind: str) -> None:
    """A zero or negative link length is a valid number but never a real finger."""
    bad = np.flatnonzero(~(lengths > 0))
    if bad.size:
        i = int(bad[0])
        warn(f"{kind} link length lengths[{i}] = {lengths[i]:g} is not positive: a real link "
             f"has a length > 0 (check the design's kinematics)")


def _warn_degrees(q: np.ndarray) -> None:
    """Angles above 2*pi in the radian API are almost always degrees by mistake."""
    big = np.flatnonzero(np.isfinite(q) & (np.abs(q) > 2 * math.pi))
    if big.size:
        i = int(big[0])
        warn(f"q[{i}] = {q[i]:g} rad is more than 2*pi: the Python API takes radians "
             f"(np.radians(...) converts degrees)")


class Model:
    """A validated kinematic model, ready for repeated C calls."""

    def __init__(self, spec: KinematicsSpec) -> None:
        try:
            kind, params = spec
        except (TypeError, ValueError):
            raise TendonError(f"kinematics must be a (model, parameters) pair, got {spec!r}") from None
        if kind not in _MODELS:
            raise TendonError(f"kinematics model {kind!r} is not one of {sorted(_MODELS)}")
        self.kind = kind
        if kind == "dh":
            self.params = _ffi.matrix(params, "DH table", cols=4)
            n = self.params.shape[0]
        else:
            self.params = _ffi.vector(params, "link lengths")
            n = self.params.shape[0]
            _warn_non_positive(self.params, kind)
        self.n = n
        self.c = _ffi.Kinematics(_MODELS[kind], n, self.params.ctypes.data)
        d = C.c_int()
        _ffi.call("tendon_task_dim", C.byref(self.c), C.byref(d))
        self.d = d.value

    def _q(self, q: object) -> np.ndarray:
        qa = _ffi.vector(q, "q (joint angles, rad)", self.n)
        _warn_degrees(qa)
        return qa


    def jacobian(self, q: object) -> np.ndarray:
        J = np.zeros((self.d, self.n))
        _ffi.call("tendon_jacobian", C.byref(self.c), self._q(q), J)
        return J

    def tip(self, q: object) -> np.ndarray:
        p = np.zeros(self.d)
        _ffi.call("tendon_tip_position", C.byref(self.c), self._q(q), p)
        return p


def planar_jacobian(lengths: Sequence[float], q: Sequence[float]) -> np.ndarray:
    """2 x n Jacobian of a planar chain with link ``lengths`` at angles ``q`` [rad]."""
    return Model(("planar", lengths)).jacobian(q)


def finger3_jacobian(lengths: Sequence[float], q: Sequence[float]) -> np.ndarray:
    """3 x 3 Jacobian of the paper's finger (eq. 21), lengths (l1, l2, l3), q [rad]."""
    return Model(("finger3", lengths)).jacobian(q)


def dh_jacobian(dh: object, q: Sequence[float]) -> np.ndarray:
    """3 x n Jacobian of a revolute chain with DH rows (a, alpha, d, theta0), q [rad]."""
    return Model(("dh", dh)).jacobian(q)


def tip_position(kinematics: KinematicsSpec, q: Sequence[float]) -> np.ndarray:
    """Fingertip position in the base frame."""
    return Model(kinematics).tip(q)


def jacobian(kinematics: KinematicsSpec, q: Sequence[float]) -> np.ndarray:
    """Jacobian of any of the three models."""
    return Model(kinematics).jacobian(q)
