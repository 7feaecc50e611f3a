r"""MuJoCo (MJCF) fingers in: the structure matrix :math:`A = -\partial L/\partial q`
and the fingertip Jacobian J of a model's tendons and site, at any posture
(libtendon/docs/mujoco.md).

MuJoCo is optional (``pip install 'tendon[mujoco]'``). This module imports it on
first use, and ``import tendon`` does not import this module, so the core and
the C library never depend on it.

:class:`MujocoFinger` holds the compiled model, one ``mjData`` and the index
arrays of the finger (its site, joints, dof columns and tendons);
``finger.evaluate(q)`` gives (A, J) at a posture for the price of MuJoCo's
``mj_kinematics``, ``mj_comPos``, ``mj_tendon`` and ``mj_jacSite`` and a few
gathers. :func:`from_mujoco` wraps one in a :class:`~tendon.Design` at one
posture, with the limits the model gives.
"""

from __future__ import annotations

import difflib
import itertools
import math
import os
from pathlib import Path
from typing import Any, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

from .design_file import Design
from .errors import TendonError, warn

#: What to type to get MuJoCo, in every message that needs it.
INSTALL = "pip install 'tendon[mujoco]' (in a checkout of libtendon: pip install '.[mujoco]')"

#: A MuJoCo model: an MJCF (XML) file path, or a compiled ``mujoco.MjModel``.
ModelLike = Union[str, os.PathLike, Any]

#: A posture of the finger: its n joint values in order, or joint name -> value
#: (any hinge or slide joint of the model; the rest stays at qpos0).
PostureLike = Union[ArrayLike, dict]

#: dL/dq entries smaller than this (times the model's extent for a hinge, per
#: rad; plain for a slide) are rounding of a tendon whose path ends move
#: rigidly with the joint, and become the exact zeros the paper's routing
#: conditions read.
ZERO_TOL = 1e-9

#: At most this many postures in the grid that decides which tendons cross the
#: finger's joints.
MAX_GRID = 4096

_LISTED = 20  #: names listed in an error message before "... (k more)"


def import_mujoco() -> Any:
    """The ``mujoco`` module, or TendonError saying how to install it."""
    try:
        import mujoco
    except ImportError as exc:
        raise TendonError(f"tendon.from_mujoco needs the MuJoCo Python bindings, which are not "
                          f"installed ({exc}): {INSTALL}") from None
    return mujoco


def listing(names: Sequence[str], wanted: str | None = None) -> str:
    """Names for a message: the ones like `wanted` (close by difflib, or holding
    it) first, at most _LISTED."""
    close = difflib.get_close_matches(wanted, names, n=3, cutoff=0.5) if wanted else []
    close += [n for n in names if wanted and wanted.lower() in n.lower() and n not in close]
    ordered = close + [n for n in names if n not in close]
    more = len(ordered) - _LISTED
    text = ", ".join(ordered[:_LISTED])
    return text + (f", ... ({more} more)" if more > 0 else "") if ordered else "(none)"


def _compile(mj: Any, model: ModelLike) -> tuple[Any, Path | None]:
    """(MjModel, path or None) of an MJCF path or an already compiled model."""
    if isinstance(model, mj.MjModel):
        return model, None
    if not isinstance(model, (str, os.PathLike)):
        raise TendonError(f"model must be an MJCF file path or a mujoco.MjModel, got "
                          f"{type(model).__name__}")
    path = Path(model)
    if not path.is_file():
        raise TendonError(f"{path}: no such MJCF model file")
    try:
        return mj.MjModel.from_xml_path(str(path)), path
    except Exception as exc:  # MuJoCo raises ValueError; its text is the reason, whatever the type
        reason = " ".join(str(exc).split())
        raise TendonError(f"{path}: MuJoCo could not compile the model: {reason}") from None


def names_of(mj: Any, model: Any, kind: str) -> list[str]:
    """Every element's name of one kind ('site', 'joint', 'tendon', 'actuator'),
    '#i' for an unnamed one."""
    obj = getattr(mj.mjtObj, f"mjOBJ_{kind.upper()}")
    count = {"site": model.nsite, "joint": model.njnt, "tendon": model.ntendon,
             "actuator": model.nu}[kind]
    return [mj.mj_id2name(model, obj, i) or f"#{i}" for i in range(count)]


def element_id(mj: Any, model: Any, kind: str, name: Any) -> int:
    """The id of a named element, or TendonError naming what exists instead."""
    if not isinstance(name, str) or not name:
        raise TendonError(f"{kind} name must be non-empty text, got {name!r}")
    obj = getattr(mj.mjtObj, f"mjOBJ_{kind.upper()}")
    i = mj.mj_name2id(model, obj, name)
    if i < 0:
        raise TendonError(f"{kind} {name!r} not found; {kind}s in the model: "
                          f"{listing(names_of(mj, model, kind), name)}")
    return int(i)


def _scalar_joints(mj: Any, model: Any) -> list[str]:
    """The model's hinge and slide joints (one qpos and one dof each)."""
    kinds = (int(mj.mjtJoint.mjJNT_HINGE), int(mj.mjtJoint.mjJNT_SLIDE))
    return [n for n, t in zip(names_of(mj, model, "joint"), model.jnt_type) if int(t) in kinds]


def scalar_joint_id(mj: Any, model: Any, name: Any) -> int:
    """The id of a hinge or slide joint; TendonError for another type."""
    j = element_id(mj, model, "joint", name)
    kind = mj.mjtJoint(int(model.jnt_type[j]))
    if kind not in (mj.mjtJoint.mjJNT_HINGE, mj.mjtJoint.mjJNT_SLIDE):
        what = kind.name.replace("mjJNT_", "").lower()
        raise TendonError(f"joint {name!r} is a {what} joint: a finger joint must be a hinge or a "
                          f"slide (one dof each); hinge and slide joints in the model: "
                          f"{listing(_scalar_joints(mj, model), name)}")
    return j


def _joint_ids(mj: Any, model: Any, joints: Any) -> list[int]:
    if isinstance(joints, str) or not isinstance(joints, Sequence) or not joints:
        raise TendonError(f"joints must be a non-empty list of joint names (the finger's, in "
                          f"order), got {joints!r}")
    ids = [scalar_joint_id(mj, model, j) for j in joints]
    for k, j in enumerate(joints):
        if j in joints[:k]:
            raise TendonError(f"joint {j!r} is given twice in joints")
    return ids


class _TendonJacobian:
    """ten_J rows on the finger's dof columns, densely, from whichever sparse
    layout this MuJoCo has.

    Since MuJoCo 3.6 ``ten_J`` is always sparse with its row structure
    (``ten_J_rownnz``, ``ten_J_rowadr``, ``ten_J_colind``) in mjModel, fixed at
    compile time, so the gather is computed once. Before, the row fields were
    in mjData, filled at run time when the model used sparse Jacobians
    (``mj_isSparse``), and ``ten_J`` was a dense ntendon x nv array otherwise.
    """

    def __init__(self, mj: Any, model: Any, data: Any, rows: Sequence[int],
                 dofs: Sequence[int]) -> None:
        self.rows = np.asarray(rows, np.intp)
        self.dofs = np.asarray(dofs, np.intp)
        self.column = np.full(model.nv, -1, np.intp)  # dof -> finger column, -1 elsewhere
        self.column[self.dofs] = np.arange(len(self.dofs))
        if hasattr(model, "ten_J_rownnz"):
            self.layout = "model"
            self._gather(model)
        elif hasattr(data, "ten_J_rownnz"):
            self.layout = "data-sparse" if _old_sparse(mj, model) else "data-dense"
        else:
            raise TendonError(f"MuJoCo {getattr(mj, '__version__', '?')} has ten_J_rownnz neither "
                              f"in mjModel nor in mjData: this tendon Jacobian layout is not known; "
                              f"{INSTALL} installs a version that works")

    def _gather(self, model: Any) -> None:
        """Positions in the compile-time sparse ten_J (src) and in the m x n output (dst)."""
        src, dst = [], []
        n = len(self.dofs)
        for i, r in enumerate(self.rows):
            adr, nnz = int(model.ten_J_rowadr[r]), int(model.ten_J_rownnz[r])
            for k in range(adr, adr + nnz):
                c = self.column[int(model.ten_J_colind[k])]
                if c >= 0:
                    src.append(k)
                    dst.append(i * n + c)
        self.src = np.asarray(src, np.intp)
        self.dst = np.asarray(dst, np.intp)
        self.values = np.empty(len(src))

    def read(self, data: Any, out: np.ndarray) -> None:
        """dL/dq of the rows on the finger's dofs into out (m x n, C order)."""
        if self.layout == "model":
            out.fill(0.0)
            np.take(data.ten_J, self.src, out=self.values)
            np.put(out, self.dst, self.values)
        elif self.layout == "data-dense":
            out[:] = np.asarray(data.ten_J).reshape(-1, len(self.column))[np.ix_(self.rows, self.dofs)]
        else:
            self._read_old_sparse(data, out)

    def _read_old_sparse(self, data: Any, out: np.ndarray) -> None:
        values = np.asarray(data.ten_J).reshape(-1)
        colind = np.asarray(data.ten_J_colind).reshape(-1)
        out.fill(0.0)
        for i, r in enumerate(self.rows):
            adr, nnz = int(data.ten_J_rowadr[r]), int(data.ten_J_rownnz[r])
            cols = self.column[colind[adr:adr + nnz]]
            keep = cols >= 0
            out[i, cols[keep]] = values[adr:adr + nnz][keep]


def _old_sparse(mj: Any, model: Any) -> bool:
    """Whether a MuJoCo before 3.6 keeps this model's ten_J sparse: its own
    ``mj_isSparse``, else the documented rule of the ``jacobian`` option (auto:
    sparse from 60 dofs)."""
    if hasattr(mj, "mj_isSparse"):
        return bool(mj.mj_isSparse(model))
    option = int(model.opt.jacobian)
    return option == int(mj.mjtJacobian.mjJAC_SPARSE) or (
        option == int(mj.mjtJacobian.mjJAC_AUTO) and model.nv >= 60)


class MujocoFinger:
    r"""A finger inside a MuJoCo model: the compiled model, its own ``mjData``,
    the fingertip site, the finger's joints (their qpos addresses and dof
    columns) and the tendons that drive it, ready to give
    :math:`A(q) = -\partial L/\partial q` and :math:`J(q)` at any posture.

    ``evaluate(q)`` sets the finger's joints to q (the rest of the model at
    ``qpos`` of construction: ``qpos0`` and any other joints given there), runs
    ``mj_kinematics``, ``mj_comPos``, ``mj_tendon`` and ``mj_jacSite``, and
    gathers A (m x n) and J (3 x n, world frame) into arrays it allocates or
    the caller passes. It is not thread-safe (one mjData); ``copy()`` makes an
    independent one for another thread.

    Attributes: ``model``, ``data``, ``path`` (the MJCF file or None), ``site``,
    ``joints``, ``tendons`` (names, model order), ``site_id``, ``joint_ids``,
    ``tendon_ids``, ``qpos_adr``, ``dof_adr``, ``hinge`` (bool per joint),
    ``qpos_rest`` (the full qpos the other joints keep), ``q`` (the finger's
    posture of construction), ``n``, ``m``, ``d`` (= 3).
    """

    def __init__(self, model: ModelLike, site: str, joints: Sequence[str],
                 tendons: Sequence[str] | None = None, qpos: PostureLike | None = None) -> None:
        mj = import_mujoco()
        self.model, self.path = _compile(mj, model)
        self.data = mj.MjData(self.model)
        self.site = site
        self.site_id = element_id(mj, self.model, "site", site)
        self.joint_ids = np.asarray(_joint_ids(mj, self.model, joints), np.intp)
        self.joints = tuple(joints)
        self.qpos_adr = np.asarray(self.model.jnt_qposadr[self.joint_ids], np.intp)
        self.dof_adr = np.asarray(self.model.jnt_dofadr[self.joint_ids], np.intp)
        self.hinge = np.asarray(self.model.jnt_type[self.joint_ids]) == mj.mjtJoint.mjJNT_HINGE
        self.qpos_rest, self.q = _rest_posture(mj, self.model, self, qpos)
        self._bind(mj)
        extent = float(self.model.stat.extent) if self.model.stat.extent > 0 else 1.0
        self.zero_tol = np.where(self.hinge, ZERO_TOL * extent, ZERO_TOL)
        chosen = _chosen_tendons(mj, self, tendons)
        self.tendon_ids = np.asarray(chosen, np.intp)
        self.tendons = tuple(names_of(mj, self.model, "tendon")[i] for i in chosen)
        self._ten_J = _TendonJacobian(mj, self.model, self.data, self.tendon_ids, self.dof_adr)

    def _bind(self, mj: Any) -> None:
        """MuJoCo's functions and the work arrays, which are not pickled."""
        self._steps = (mj.mj_kinematics, mj.mj_comPos, mj.mj_tendon)
        self._jac_site = mj.mj_jacSite
        self._jacp = np.zeros((3, self.model.nv))

    def __getstate__(self) -> dict:
        """Pickled as the model, the indices and the posture (mjData is rebuilt):
        a finger can go to another process, e.g. a Dask worker."""
        return {k: v for k, v in self.__dict__.items()
                if k not in ("data", "_steps", "_jac_site", "_jacp", "_ten_J")}

    def __setstate__(self, state: dict) -> None:
        mj = import_mujoco()
        self.__dict__.update(state)
        self.data = mj.MjData(self.model)
        self._bind(mj)
        self._ten_J = _TendonJacobian(mj, self.model, self.data, self.tendon_ids, self.dof_adr)

    def copy(self) -> "MujocoFinger":
        """The same finger with its own mjData (the model is shared, read-only)."""
        twin = object.__new__(MujocoFinger)
        twin.__setstate__(self.__getstate__())
        return twin

    @property
    def n(self) -> int:
        return len(self.joint_ids)

    @property
    def m(self) -> int:
        return len(self.tendon_ids)

    @property
    def d(self) -> int:
        return 3

    def posture(self, q: PostureLike | None) -> np.ndarray:
        """The finger's n joint values for q (a sequence, or a dict of its
        joint names; None: the posture of construction), checked."""
        if q is None:
            return self.q.copy()
        if isinstance(q, dict):
            out = self.q.copy()
            for name, value in q.items():
                if name not in self.joints:
                    raise TendonError(f"joint {name!r} is not one of the finger's joints "
                                      f"({', '.join(self.joints)})")
                out[self.joints.index(name)] = _finite(value, f"q[{name!r}]")
            return out
        arr = np.asarray(q, dtype=float) if _numeric(q) else None
        if arr is None or arr.shape != (self.n,):
            raise TendonError(f"q must be {self.n} joint values (for {', '.join(self.joints)}), "
                              f"got {q!r}")
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise TendonError(f"q[{int(bad[0])}] = {arr[bad[0]]} (joint {self.joints[bad[0]]!r}) "
                              f"is not a finite number")
        return arr

    def _forward(self, q: np.ndarray) -> None:
        qpos = self.data.qpos
        qpos[:] = self.qpos_rest
        qpos[self.qpos_adr] = q
        for step in self._steps:
            step(self.model, self.data)

    def _into(self, q: np.ndarray, A: np.ndarray, J: np.ndarray) -> None:
        """A and J at a checked posture, into C-ordered arrays of their shapes."""
        self._forward(q)
        self._ten_J.read(self.data, A)
        np.negative(A, out=A)
        A[np.abs(A) <= self.zero_tol] = 0.0
        self._jac_site(self.model, self.data, self._jacp, None, self.site_id)
        np.take(self._jacp, self.dof_adr, axis=1, out=J)

    def evaluate(self, q: PostureLike | None = None, A: np.ndarray | None = None,
                 J: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        r"""(A, J) at posture q: :math:`A = -\partial L/\partial q` (m x n, pull-in
        speed per joint speed) and the site's translational Jacobian (3 x n,
        world frame), in the model's units. Pass ``A``/``J`` (C-ordered float64
        arrays of those shapes) to have them filled in place instead of
        allocated."""
        qv = self.posture(q)
        A = _out(A, (self.m, self.n), "A")
        J = _out(J, (3, self.n), "J")
        self._into(qv, A, J)
        return A, J

    def evaluate_many(self, Q: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(A, J) at each row of Q (k x n postures): arrays k x m x n and k x 3 x n.

        Per posture only MuJoCo's four calls and two gathers run in Python;
        the signs and the rounding zeros are applied to the whole batch."""
        Qa = np.asarray(Q, dtype=float) if _numeric(Q) else None
        if Qa is None or Qa.ndim != 2 or Qa.shape[1] != self.n or not np.isfinite(Qa).all():
            raise TendonError(f"Q must be a k x {self.n} array of finite joint values, got "
                              f"{getattr(Qa, 'shape', Q)!r}")
        k, J = len(Qa), np.empty((len(Qa), 3, self.n))
        if self._ten_J.layout != "model":
            A = np.empty((k, self.m, self.n))
            for i in range(k):
                self._into(Qa[i], A[i], J[i])
            return A, J
        src, dst = self._ten_J.src, self._ten_J.dst
        model, data, qpos, adr = self.model, self.data, self.data.qpos, self.qpos_adr
        kinematics, com, tendon = self._steps
        jac_site, jacp, site = self._jac_site, self._jacp, self.site_id
        # Whole rows are copied in the loop (a plain copy costs less than a
        # gather), the finger's entries picked from them once, after it. The
        # view of ten_J stays valid: mjData's buffers do not move.
        ten_J = data.ten_J
        raw, jac = np.empty((k,) + ten_J.shape), np.empty((k,) + jacp.shape)
        qpos[:] = self.qpos_rest
        for i in range(k):
            qpos[adr] = Qa[i]
            kinematics(model, data)
            com(model, data)
            tendon(model, data)
            raw[i] = ten_J
            jac_site(model, data, jacp, None, site)
            jac[i] = jacp
        J[:] = jac[:, :, self.dof_adr]
        A = np.zeros((k, self.m * self.n))
        A[:, dst] = -raw[:, src]
        A[np.abs(A) <= np.tile(self.zero_tol, self.m)] = 0.0
        return A.reshape(k, self.m, self.n), J

    def jacobian(self, q: PostureLike | None = None) -> np.ndarray:
        """J (3 x n) at posture q."""
        return self.evaluate(q)[1]

    def tip(self, q: PostureLike | None = None) -> np.ndarray:
        """The site's world position at posture q."""
        self._forward(self.posture(q))
        return np.array(self.data.site_xpos[self.site_id])

    def joint_positions(self, q: PostureLike | None = None) -> np.ndarray:
        """World positions of the finger's joints (their anchors, ``xanchor``)
        and, in the last row, of the site at posture q: (n + 1) x 3."""
        self._forward(self.posture(q))
        return np.vstack([self.data.xanchor[self.joint_ids], self.data.site_xpos[self.site_id]])

    def lengths(self, q: PostureLike | None = None) -> np.ndarray:
        """The lengths L of the finger's m tendons at posture q (model units)."""
        self._forward(self.posture(q))
        return np.array(self.data.ten_length[self.tendon_ids])

    def crossing(self, Q: np.ndarray) -> np.ndarray:
        """For every tendon of the model, whether its dL/dq is non-zero on some
        finger joint at some posture of Q (k x n)."""
        every = _TendonJacobian(import_mujoco(), self.model, self.data, range(self.model.ntendon),
                                self.dof_adr)
        rows = np.empty((self.model.ntendon, self.n))
        hit = np.zeros(self.model.ntendon, bool)
        for q in Q:
            self._forward(q)
            every.read(self.data, rows)
            hit |= (np.abs(rows) > self.zero_tol).any(axis=1)
        return hit

    def __repr__(self) -> str:
        where = self.path if self.path is not None else "a compiled MjModel"
        return (f"MujocoFinger(site {self.site!r}, joints {list(self.joints)}, "
                f"{self.m} tendons, from {where})")


def _numeric(x: Any) -> bool:
    try:
        np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def _finite(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TendonError(f"{what} must be a number, got {value!r}")
    if not math.isfinite(value):
        raise TendonError(f"{what} = {value} is not a finite number")
    return float(value)


def _out(arr: np.ndarray | None, shape: tuple[int, int], what: str) -> np.ndarray:
    if arr is None:
        return np.empty(shape)
    if (not isinstance(arr, np.ndarray) or arr.shape != shape or arr.dtype != np.float64
            or not arr.flags.c_contiguous or not arr.flags.writeable):
        raise TendonError(f"{what} must be a writeable C-ordered float64 array of shape {shape}")
    return arr


def _rest_posture(mj: Any, model: Any, finger: MujocoFinger,
                  qpos: PostureLike | None) -> tuple[np.ndarray, np.ndarray]:
    """(the model's qpos with the given joints set, the finger's q). A dict may
    name any hinge or slide joint; a sequence gives the finger's joints."""
    rest = np.array(model.qpos0, dtype=float)
    if qpos is None or isinstance(qpos, dict):
        for name, value in (qpos or {}).items():
            j = scalar_joint_id(mj, model, name)
            rest[model.jnt_qposadr[j]] = _finite(value, f"qpos[{name!r}]")
        q = rest[finger.qpos_adr].copy()
    else:
        finger.q = np.array(rest[finger.qpos_adr])
        q = finger.posture(qpos)
        rest[finger.qpos_adr] = q
    _warn_posture(model, finger, q)
    return rest, q


def _warn_posture(model: Any, finger: MujocoFinger, q: np.ndarray) -> None:
    """Hinge angles above 2*pi are degrees by mistake; a posture outside the
    joint ranges is legal but rarely meant."""
    big = np.flatnonzero(finger.hinge & (np.abs(q) > 2 * math.pi))
    if big.size:
        i = int(big[0])
        warn(f"q[{i}] = {q[i]:g} rad (joint {finger.joints[i]!r}) is more than 2*pi: MuJoCo's "
             f"qpos is in radians (np.radians(...) converts degrees)")
    limited = np.asarray(model.jnt_limited[finger.joint_ids], bool)
    lo, hi = np.asarray(model.jnt_range[finger.joint_ids]).T
    out = np.flatnonzero(limited & ((q < lo) | (q > hi)))
    if out.size:
        i = int(out[0])
        warn(f"q[{i}] = {q[i]:g} (joint {finger.joints[i]!r}) is outside the joint's range "
             f"[{lo[i]:g}, {hi[i]:g}]")


def posture_grid(model: Any, finger: MujocoFinger) -> np.ndarray:
    """Postures over the finger joints' ranges (an unlimited hinge: -pi..pi; an
    unlimited slide: qpos0 +- the model's extent): a full grid of 5 (else 3)
    values per joint when it has at most MAX_GRID points, else MAX_GRID
    seeded random postures; the posture of construction is the first row."""
    limited = np.asarray(model.jnt_limited[finger.joint_ids], bool)
    lo, hi = np.array(model.jnt_range[finger.joint_ids], dtype=float).T
    extent = float(model.stat.extent) or 1.0
    free_lo = np.where(finger.hinge, -math.pi, finger.q - extent)
    free_hi = np.where(finger.hinge, math.pi, finger.q + extent)
    lo, hi = np.where(limited, lo, free_lo), np.where(limited, hi, free_hi)
    n = finger.n
    per = next((p for p in (5, 3) if p ** n <= MAX_GRID), None)
    if per is not None:
        axes = [np.linspace(a, b, per) for a, b in zip(lo, hi)]
        grid = np.array(list(itertools.product(*axes)))
    else:
        grid = lo + (hi - lo) * np.random.default_rng(0).random((MAX_GRID, n))
    return np.vstack([finger.q, grid])


def _chosen_tendons(mj: Any, finger: MujocoFinger, tendons: Sequence[str] | None) -> list[int]:
    """Tendon ids, in model order when chosen here: every tendon that crosses
    a finger joint on the posture grid, or the given ones, each checked."""
    model = finger.model
    every = names_of(mj, model, "tendon")
    if model.ntendon == 0:
        raise TendonError("the model has no tendons: a tendon-driven finger needs <tendon> "
                          "elements (fixed or spatial)")
    crosses = finger.crossing(posture_grid(model, finger))
    joints = ", ".join(finger.joints)
    if tendons is None:
        if not crosses.any():
            raise TendonError(f"no tendon of the model crosses the joints {joints} anywhere in "
                              f"their ranges; tendons in the model: {listing(every)}")
        return [int(i) for i in np.flatnonzero(crosses)]
    if isinstance(tendons, str) or not isinstance(tendons, Sequence) or not tendons:
        raise TendonError(f"tendons must be a non-empty list of tendon names, got {tendons!r}")
    ids = [element_id(mj, model, "tendon", t) for t in tendons]
    for k, (t, i) in enumerate(zip(tendons, ids)):
        if t in tendons[:k]:
            raise TendonError(f"tendon {t!r} is given twice in tendons")
        if not crosses[i]:
            crossing = [every[j] for j in np.flatnonzero(crosses)]
            raise TendonError(f"tendon {t!r} crosses none of the joints {joints} (its dL/dq on "
                              f"them is 0 at every posture of a grid over their ranges); tendons "
                              f"that cross them: {listing(crossing)}")
    return ids
