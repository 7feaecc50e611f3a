r"""Fingertip kinematics: tip position, joint positions and velocity Jacobian
:math:`v = J\dot\theta`.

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
from numpy.typing import ArrayLike

from . import _ffi
from .errors import TendonError, warn

#: ("planar", lengths) | ("finger3", lengths) | ("dh", table) | ("mujoco", MujocoFinger)
KinematicsSpec = Tuple[str, Union[Sequence[float], Sequence[Sequence[float]], np.ndarray]]

_MODELS = {"planar": _ffi.MODEL_PLANAR, "finger3": _ffi.MODEL_FINGER3, "dh": _ffi.MODEL_DH}


def first_non_positive(lengths: np.ndarray) -> int | None:
    """The index of the first zero or negative link length, or None. A link
    of length <= 0 is a valid number but never a real finger: its Jacobian
    and every measure built on it would describe no mechanism."""
    bad = np.flatnonzero(~(lengths > 0))
    return int(bad[0]) if bad.size else None


def _check_positive(lengths: np.ndarray, kind: str) -> None:
    i = first_non_positive(lengths)
    if i is not None:
        raise TendonError(f"{kind} link length lengths[{i}] = {lengths[i]:g} must be > 0: a real "
                          f"link has a positive length (check the design's kinematics)")


def warn_degrees(q: np.ndarray, name: str = "q") -> None:
    """Angles above 2*pi in the radian API are almost always degrees by
    mistake: one configuration q or many (Q, one per row)."""
    big = np.argwhere(np.isfinite(q) & (np.abs(q) > 2 * math.pi))
    if big.size:
        i = tuple(int(k) for k in big[0])
        warn(f"{name}{''.join(f'[{k}]' for k in i)} = {q[i]:g} rad is more than 2*pi: the Python "
             f"API takes radians (np.radians(...) converts degrees; in a design file, give the "
             f"angles' unit: deg)")


#: A pulley this many times smaller than its link is a unit mix-up, not a design.
PULLEY_RATIO_MAX = 1000.0


def pulley_scale_problem(radius: float, length: float, link: str = "its link") -> str | None:
    """What is wrong with a pulley of ``radius`` on a link of ``length`` (the
    one rule for structure matrices and radius bounds), or None. A radius
    above its link's length, or 1000x below it, is almost always metres beside
    millimetres: the design still computes, with forces off by 1000x."""
    r, L = abs(radius), abs(length)
    if r == 0 or L == 0 or not (np.isfinite(r) and np.isfinite(L)):
        return None
    if r > L:
        return (f"is larger than {link} = {L:g}: are the link lengths in metres and the radii "
                f"in millimetres? give both in one length unit")
    if r * PULLEY_RATIO_MAX < L:
        return (f"is more than {PULLEY_RATIO_MAX:g}x smaller than {link} = {L:g}: are the radii "
                f"in metres and the link lengths in millimetres? give both in one length unit")
    return None


def warn_pulleys_against_links(where: str, A: np.ndarray, spec: KinematicsSpec) -> None:
    """Each pulley radius |A[i][j]| against link j of a planar or finger3 chain
    (the link joint j turns); the first one out of scale is named."""
    if spec[0] not in ("planar", "finger3"):
        return  # a DH table's or a MuJoCo model's links have no one length per joint
    lengths = np.asarray(spec[1], dtype=float)
    for i, j in np.argwhere(A != 0):
        problem = pulley_scale_problem(A[i, j], lengths[j], f"its link kinematics.lengths[{j}]")
        if problem:
            warn(f"{where}: pulley radius structure_matrix[{i}][{j}] = {A[i, j]:g} (tendon s{i + 1} "
                 f"at joint q{j + 1}) {problem}")
            return


class Model:
    """A validated kinematic model, ready for repeated C calls."""

    def __init__(self, spec: KinematicsSpec) -> None:
        try:
            kind, params = spec
        except (TypeError, ValueError):
            raise TendonError(f"kinematics must be a (model, parameters) pair, got {spec!r}") from None
        if kind == "mujoco":
            raise TendonError("a MuJoCo finger's A and J change with the posture: this call takes "
                              f"the constant-A models {sorted(_MODELS)}; evaluate a MuJoCo finger "
                              "posture by posture with kinematics[1].evaluate(q)")
        if kind not in _MODELS:
            raise TendonError(f"kinematics model {kind!r} is not one of {sorted(_MODELS)}")
        self.kind = kind
        if kind == "dh":
            self.params = _ffi.matrix(params, "DH table", cols=4, columns="a, alpha, d, theta0 per joint")
            n = self.params.shape[0]
        else:
            self.params = _ffi.vector(params, "link lengths")
            n = self.params.shape[0]
            _check_positive(self.params, kind)
        self.n = n
        self.c = _ffi.Kinematics(_MODELS[kind], n, self.params.ctypes.data)
        d = C.c_int()
        _ffi.call("tendon_task_dim", C.byref(self.c), C.byref(d))
        self.d = d.value

    def _q(self, q: ArrayLike) -> np.ndarray:
        qa = _ffi.vector(q, "q (joint angles, rad)", self.n)
        warn_degrees(qa)
        return qa

    def jacobian(self, q: ArrayLike) -> np.ndarray:
        J = np.zeros((self.d, self.n))
        _ffi.call("tendon_jacobian", C.byref(self.c), self._q(q), J)
        return J

    def tip(self, q: ArrayLike) -> np.ndarray:
        p = np.zeros(self.d)
        _ffi.call("tendon_tip_position", C.byref(self.c), self._q(q), p)
        return p

    def joints(self, q: ArrayLike) -> np.ndarray:
        points = np.zeros((self.n + 1, self.d))
        _ffi.call("tendon_joint_positions", C.byref(self.c), self._q(q), points)
        return points


def planar_jacobian(lengths: ArrayLike, q: ArrayLike) -> np.ndarray:
    r"""Jacobian :math:`J = \partial p/\partial\theta` (2 x n) of a planar chain
    of n revolute joints (Example 1), :math:`v = J\dot\theta`.

    The tip is :math:`p = \sum_k l_k (\cos\phi_k, \sin\phi_k)` with
    :math:`\phi_k = \theta_0 + \dots + \theta_k` (relative joint angles), so
    column j is the sum of the links from j outward, turned by 90 degrees.

    Parameters
    ----------
    lengths : array_like, shape (n,)
        Link lengths [L], n in 1..64.
    q : array_like, shape (n,)
        Joint angles [rad], 0-based: ``q[0]`` is the base joint.

    Returns
    -------
    ndarray, shape (2, n)
        J [L/rad]. For n >= 2, d = 2 <= n: with n > 2 the finger is redundant
        (d < n), which every analysis function supports.

    Raises
    ------
    TendonError
        ``lengths`` is not a 1-D array of finite numbers, n is outside 1..64,
        or ``q`` is not n finite angles (``DIMENSION``, ``NOT_FINITE``).

    Warns
    -----
    TendonWarning
        An angle of magnitude above :math:`2\pi` (degrees passed for
        radians). A link length <= 0 raises TendonError.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> tendon.planar_jacobian([1, 1], [0, np.pi / 2]).round(12) + 0.0
    array([[-1., -1.],
           [ 1.,  0.]])
    """
    return Model(("planar", lengths)).jacobian(q)


def finger3_jacobian(lengths: ArrayLike, q: ArrayLike) -> np.ndarray:
    r"""Jacobian :math:`J` (3 x 3) of the paper's 3-DOF finger (eq. 21, Example 2):
    joint 0 abduction about the base z axis, joints 1 and 2 flexion.

    With :math:`r = l_1 + l_2\cos\theta_1 + l_3\cos(\theta_1+\theta_2)` and
    :math:`h = l_2\sin\theta_1 + l_3\sin(\theta_1+\theta_2)` the tip is
    :math:`p = (r\cos\theta_0, r\sin\theta_0, h)` (0-based angles); J is
    :math:`\partial p/\partial\theta`, eq. (21) up to a correction of its
    row 2, column 1.

    Parameters
    ----------
    lengths : array_like, shape (3,)
        Link lengths :math:`(l_1, l_2, l_3)` [L].
    q : array_like, shape (3,)
        Joint angles [rad].

    Returns
    -------
    ndarray, shape (3, 3)
        J [L/rad].

    Raises
    ------
    TendonError
        ``lengths`` is not 3 finite numbers or ``q`` not 3 finite angles
        (``DIMENSION``, ``NOT_FINITE``).

    Warns
    -----
    TendonWarning
        An angle of magnitude above :math:`2\pi` (degrees passed for
        radians). A link length <= 0 raises TendonError.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> J = tendon.finger3_jacobian([10 / 2**.5, 10, 10 / 2**.5], np.radians([90, 45, 135]))
    >>> J.shape, round(float(np.linalg.det(J)), 6)
    ((3, 3), -353.553391)
    """
    return Model(("finger3", lengths)).jacobian(q)


def dh_jacobian(dh: ArrayLike, q: ArrayLike) -> np.ndarray:
    r"""Jacobian :math:`J` (3 x n) of a revolute chain in standard
    Denavit-Hartenberg form, :math:`v = J\dot\theta`.

    Frame i follows from frame i-1 by
    :math:`R_z(\theta_i + \theta_{0,i})\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i)`;
    joint i turns about :math:`z_{i-1}`, the tip is frame n's origin
    :math:`o_n`, and column i is :math:`z_{i-1} \times (o_n - o_{i-1})`.

    Parameters
    ----------
    dh : array_like, shape (n, 4)
        Rows :math:`(a, \alpha, d, \theta_0)`: lengths [L], angles [rad]; n in 1..64.
    q : array_like, shape (n,)
        Joint angles [rad], added to each row's :math:`\theta_0`.

    Returns
    -------
    ndarray, shape (3, n)
        J [L/rad]. The analysis functions need d = 3 <= n; n > 3 is a
        redundant finger (d < n), which they support.

    Raises
    ------
    TendonError
        ``dh`` is not an n x 4 array of finite numbers with n in 1..64, or
        ``q`` is not n finite angles (``DIMENSION``, ``NOT_FINITE``).

    Warns
    -----
    TendonWarning
        An angle of q of magnitude above :math:`2\pi` (degrees passed for
        radians).

    Examples
    --------
    >>> import tendon
    >>> tendon.dh_jacobian([[1, 0, 0, 0], [1, 0, 0, 0], [1, 0, 0, 0]], [0, 0, 0])
    array([[0., 0., 0.],
           [3., 2., 1.],
           [0., 0., 0.]])
    """
    return Model(("dh", dh)).jacobian(q)


def tip_position(kinematics: KinematicsSpec, q: ArrayLike) -> np.ndarray:
    r"""Fingertip position :math:`p(\theta)` in the base frame (d = 2 planar, 3 otherwise).

    Parameters
    ----------
    kinematics : KinematicsSpec
        ``("planar", lengths)``, ``("finger3", (l1, l2, l3))`` or
        ``("dh", rows of (a, alpha, d, theta0))``, as in :func:`planar_jacobian`,
        :func:`finger3_jacobian`, :func:`dh_jacobian` [L, rad]; or a
        :func:`tendon.from_mujoco` design's ``("mujoco", MujocoFinger)`` (its site).
    q : array_like, shape (n,)
        Joint angles [rad].

    Returns
    -------
    ndarray, shape (d,)
        The tip position [L].

    Raises
    ------
    TendonError
        ``kinematics`` is not a (model, parameters) pair of a known model, or
        its parameters or ``q`` are invalid as for the model's Jacobian
        function.

    Warns
    -----
    TendonWarning
        An angle of magnitude above :math:`2\pi` (degrees passed for
        radians). A planar or finger3 link length <= 0 raises TendonError.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> tendon.tip_position(("planar", [1, 1]), [0, np.pi / 2]).round(12) + 0.0
    array([1., 1.])
    """
    posture_model = _posture_model(kinematics)
    return posture_model.tip(q) if posture_model is not None else Model(kinematics).tip(q)


def joint_positions(kinematics: KinematicsSpec, q: ArrayLike) -> np.ndarray:
    r"""Positions of the joints and the fingertip at :math:`\theta`, in the base
    frame: the points a drawing of the finger joins.

    Row i is the origin of joint i's axis (0-based), row n the fingertip.
    Planar: joint 0 at the origin, joint k where link k-1 ends. finger3: the
    abduction joint at the origin, the flexions :math:`l_1` out along the
    abducted link and where link 2 ends. DH: joint i turns about
    :math:`z_{i-1}` through :math:`o_{i-1}`, so row i is :math:`o_{i-1}`.

    Parameters
    ----------
    kinematics : KinematicsSpec
        A model and its parameters, as for :func:`tip_position` [L, rad].
    q : array_like, shape (n,)
        Joint angles [rad].

    Returns
    -------
    ndarray, shape (n + 1, d)
        The points [L]; the last row equals :func:`tip_position` bit for bit.

    Raises
    ------
    TendonError
        What :func:`tip_position` rejects, with the same message and code.

    Warns
    -----
    TendonWarning
        As :func:`tip_position`.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> tendon.joint_positions(("planar", [2, 1]), [0, np.pi / 2]).round(12) + 0.0
    array([[0., 0.],
           [2., 0.],
           [2., 1.]])
    """
    posture_model = _posture_model(kinematics)
    return posture_model.joint_positions(q) if posture_model is not None else Model(kinematics).joints(q)


def jacobian(kinematics: KinematicsSpec, q: ArrayLike) -> np.ndarray:
    r"""Jacobian :math:`J = \partial p/\partial\theta` (d x n) of any of the three
    models, :math:`v = J\dot\theta`: d = 2 for ``"planar"``, 3 otherwise.

    Parameters
    ----------
    kinematics : KinematicsSpec
        ``("planar", lengths)``, ``("finger3", (l1, l2, l3))`` or
        ``("dh", rows of (a, alpha, d, theta0))`` [L, rad]; or a
        :func:`tendon.from_mujoco` design's ``("mujoco", MujocoFinger)``
        (its site's world-frame Jacobian, d = 3).
    q : array_like, shape (n,)
        Joint angles [rad].

    Returns
    -------
    ndarray, shape (d, n)
        J [L/rad], the same as the model's own function.

    Raises
    ------
    TendonError
        ``kinematics`` is not a (model, parameters) pair of a known model, or
        its parameters or ``q`` are invalid as for the model's Jacobian
        function.

    Warns
    -----
    TendonWarning
        An angle of magnitude above :math:`2\pi` (degrees passed for
        radians). A planar or finger3 link length <= 0 raises TendonError.

    Examples
    --------
    >>> import numpy as np, tendon
    >>> L, q = [40, 30, 20], np.radians([30, 45, 30])
    >>> J = tendon.jacobian(("planar", L), q)
    >>> J.shape, np.array_equal(J, tendon.planar_jacobian(L, q))
    ((2, 3), True)
    """
    posture_model = _posture_model(kinematics)
    return posture_model.jacobian(q) if posture_model is not None else Model(kinematics).jacobian(q)


def rotation_only_joints(kinematics: KinematicsSpec) -> tuple[int, ...]:
    r"""The joints that only turn the whole finger: no measure depends on them.

    In every constant-A model the first joint turns the whole chain about a
    base axis (z for ``"planar"``, the abduction axis for ``"finger3"``,
    :math:`z_0` for ``"dh"``), so :math:`J(q) = R(q_1)\,J(0, q_2, \dots)`
    with R a rotation: S_v, F and the ellipsoid turn with :math:`q_1` and
    v_a, v_max, f_a, the semi-axes and isotropy stay the same. A map over
    :math:`q_1` is constant along it and a best configuration leaves it
    arbitrary. A MuJoCo finger's moment arms change with every joint, so
    none of its joints is listed.

    Parameters
    ----------
    kinematics : (model, parameters)
        As for :func:`jacobian`.

    Returns
    -------
    tuple of int
        0-based joint indices: ``(0,)`` for the constant-A models, ``()``
        for ``("mujoco", finger)``.

    Examples
    --------
    >>> import tendon
    >>> tendon.rotation_only_joints(("planar", [40, 30, 20]))
    (0,)
    """
    return () if _posture_model(kinematics) is not None else (0,)


def _posture_model(kinematics: KinematicsSpec) -> object | None:
    """The evaluator of a ``("mujoco", MujocoFinger)`` spec (its own jacobian(q)
    and tip(q)), else None."""
    if isinstance(kinematics, tuple) and len(kinematics) == 2 and kinematics[0] == "mujoco":
        return kinematics[1]
    return None
