"""Independent computations for the MuJoCo tests: a tendon's dL/dq from the
path points MuJoCo reports, the site Jacobian by mj_jac and by finite
differences, and the velocity and force polytopes by vertex enumeration and
scipy's ConvexHull, each without tendon.from_mujoco's own code."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the MuJoCo tests need the optional mujoco package "
                                              "(pip install '.[mujoco]'; make setup installs it)")

MODELS = Path(__file__).resolve().parent / "models"
INDEX = MODELS / "index_finger.xml"
INDEX_JOINTS = ["mcp_flexion", "mcp_abduction", "pip_flexion", "dip_flexion"]


def at_posture(m, d, joint_names, q) -> None:
    """The full position stage (mj_fwdPosition) at q on the named joints, the
    rest at qpos0."""
    d.qpos[:] = m.qpos0
    for name, value in zip(joint_names, q):
        d.qpos[m.jnt_qposadr[m.joint(name).id]] = value
    mujoco.mj_fwdPosition(m, d)


def path_points(m, d, i):
    """(position, body, wrap object) of each point of spatial tendon i's path:
    its sites (wrap_obj -1, matched in order to the sites of the model's path)
    and the tangent points on wrap geoms (wrap_obj = the geom)."""
    sites = [int(m.wrap_objid[k]) for k in range(m.tendon_adr[i], m.tendon_adr[i] + m.tendon_num[i])
             if m.wrap_type[k] == mujoco.mjtWrap.mjWRAP_SITE]
    obj = np.asarray(d.wrap_obj).reshape(-1)
    xpos = np.asarray(d.wrap_xpos).reshape(-1, 3)
    points, next_site = [], iter(sites)
    for k in range(d.ten_wrapadr[i], d.ten_wrapadr[i] + d.ten_wrapnum[i]):
        o = int(obj[k])
        assert o >= -1, "pulleys are not used by the test models"
        body = m.site_bodyid[next(next_site)] if o == -1 else m.geom_bodyid[o]
        points.append((xpos[k].copy(), int(body), o))
    return points


def segment_dLdq(m, d, i) -> np.ndarray:
    """dL/dq (nv) of spatial tendon i: sum over its straight segments of
    u . (J_b - J_a), each end's point Jacobian (mj_jac) on its own body. An arc
    between the two tangent points of one wrap lies on the geom's body and
    adds nothing: by the envelope theorem the tangent points may be held on
    the body, so this is dL/dq of the wrapped path too."""
    out = np.zeros(m.nv)
    points = path_points(m, d, i)
    ja, jb = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for (pa, ba, oa), (pb, bb, ob) in zip(points, points[1:]):
        if oa >= 0 and oa == ob:
            continue
        u = (pb - pa) / np.linalg.norm(pb - pa)
        mujoco.mj_jac(m, d, ja, None, pa, ba)
        mujoco.mj_jac(m, d, jb, None, pb, bb)
        out += u @ (jb - ja)
    return out


def site_jacobian(m, d, site) -> np.ndarray:
    """The site's translational Jacobian (3 x nv) by mj_jac at its position."""
    jac = np.zeros((3, m.nv))
    sid = m.site(site).id
    mujoco.mj_jac(m, d, jac, None, d.site_xpos[sid].copy(), m.site_bodyid[sid])
    return jac


def central_difference(m, d, joint_names, q, value, h=1e-6) -> np.ndarray:
    """d value / dq_j by central differences (value(d) after mj_fwdPosition)."""
    cols = []
    for j in range(len(q)):
        step = np.zeros(len(q))
        step[j] = h
        at_posture(m, d, joint_names, q + step)
        hi = np.array(value(d))
        at_posture(m, d, joint_names, q - step)
        lo = np.array(value(d))
        cols.append((hi - lo) / (2 * h))
    at_posture(m, d, joint_names, q)
    return np.stack(cols, axis=-1)


def velocity_vertices(A, J, s_max, s_min) -> np.ndarray:
    """Vertices of S_v = J P, P = {qd : s_min <= A qd <= s_max}, by enumerating
    the vertices of P (n active rows at a bound) and mapping them by J."""
    m, n = A.shape
    points = []
    for rows in itertools.combinations(range(m), n):
        M = A[list(rows)]
        if abs(np.linalg.det(M)) < 1e-12 * np.abs(M).max() ** n:
            continue
        for bounds in itertools.product((0, 1), repeat=n):
            b = np.array([(s_min, s_max)[k][r] for k, r in zip(bounds, rows)])
            qd = np.linalg.solve(M, b)
            s = A @ qd
            if np.all(s <= s_max + 1e-12 * np.abs(s_max)) and np.all(s >= s_min - 1e-12 * np.abs(s_min)):
                points.append(J @ qd)
    return np.array(points)


def force_vertices(A, J, t_min, t_max) -> np.ndarray:
    """Vertices of F = {f : J^T f = A^T t, t_min <= t <= t_max} for d = n - 1:
    the tensions with A^T t in range(J^T) form the box cut by the one
    hyperplane (A w) . t = 0 (w spanning null(J)); its vertices lie on the
    box's edges, and f = pinv(J^T) A^T t."""
    m, n = A.shape
    w = np.linalg.svd(J)[2][-1]
    c = A @ w
    points = []
    for free in range(m):
        others = [k for k in range(m) if k != free]
        for bounds in itertools.product((0, 1), repeat=m - 1):
            t = np.empty(m)
            for k, b in zip(others, bounds):
                t[k] = (t_min, t_max)[b][k]
            if c[free] == 0:
                continue
            t[free] = -(c[others] @ t[others]) / c[free]
            if t_min[free] - 1e-12 <= t[free] <= t_max[free] + 1e-12:
                points.append(np.linalg.pinv(J.T) @ (A.T @ t))
    return np.array(points)


def hull_radius(points) -> tuple[float, float, np.ndarray]:
    """(inscribed radius about the origin, largest vertex norm, facet planes
    [normal, offset]) of the convex hull of points (3-D)."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    planes = hull.equations  # normal . x + c <= 0 inside
    radius = float(np.min(-planes[:, 3]))
    return radius, float(np.linalg.norm(points[hull.vertices], axis=1).max()), planes
