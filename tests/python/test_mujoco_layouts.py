"""The two layouts of MuJoCo's sparse tendon Jacobian. Since MuJoCo 3.6 the
row fields ten_J_rownnz/rowadr/colind are in mjModel (compile time); before,
they were in mjData, filled at run time when the model used sparse Jacobians,
and ten_J was a dense ntendon x nv array otherwise. The installed MuJoCo has
the new layout; the older ones are played by objects that carry the row
fields on the data, built from the installed MuJoCo's own numbers."""

from __future__ import annotations

import types
import warnings

import numpy as np
import pytest

from mujoco_helpers import INDEX, INDEX_JOINTS, mujoco

import tendon
from tendon.mujoco_model import MujocoFinger, _old_sparse, _TendonJacobian

Q = np.radians([60, -15, 90, 60])


@pytest.fixture(scope="module")
def finger():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tendon.TendonWarning)
        f = MujocoFinger(str(INDEX), "fingertip", INDEX_JOINTS)
    f.evaluate(Q)  # leaves mjData at Q
    return f


def dense_ten_J(f) -> np.ndarray:
    m, d = f.model, f.data
    out = np.zeros((m.ntendon, m.nv))
    mujoco.mju_sparse2dense(out, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
    return out


def old_model(f, jacobian: int, nv: int | None = None):
    """An mjModel of before 3.6: no row fields."""
    return types.SimpleNamespace(nv=f.model.nv if nv is None else nv, ntendon=f.model.ntendon,
                                 opt=types.SimpleNamespace(jacobian=jacobian))


def old_sparse_data(f):
    """mjData of before 3.6 in sparse mode: the rows packed one after another
    into the ntendon x nv buffer, their structure in ten_J_rownnz/rowadr/colind."""
    dense = dense_ten_J(f)
    m = f.model
    values, colind = np.zeros((m.ntendon, m.nv)), np.zeros((m.ntendon, m.nv), np.int32)
    rownnz, rowadr = np.zeros(m.ntendon, np.int32), np.zeros(m.ntendon, np.int32)
    flat_v, flat_c, adr = values.reshape(-1), colind.reshape(-1), 0
    for r in range(m.ntendon):
        cols = np.flatnonzero(dense[r])
        rownnz[r], rowadr[r] = len(cols), adr
        flat_v[adr:adr + len(cols)], flat_c[adr:adr + len(cols)] = dense[r, cols], cols
        adr += len(cols)
    return types.SimpleNamespace(ten_J=values, ten_J_rownnz=rownnz, ten_J_rowadr=rowadr,
                                 ten_J_colind=colind)


def old_dense_data(f):
    m = f.model
    zeros = np.zeros(m.ntendon, np.int32)
    return types.SimpleNamespace(ten_J=dense_ten_J(f), ten_J_rownnz=zeros, ten_J_rowadr=zeros,
                                 ten_J_colind=np.zeros((m.ntendon, m.nv), np.int32))


def expected(f) -> np.ndarray:
    return dense_ten_J(f)[np.ix_(f.tendon_ids, f.dof_adr)]


def test_the_installed_mujoco_has_the_model_layout(finger):
    assert hasattr(finger.model, "ten_J_rownnz") and not hasattr(finger.data, "ten_J_rownnz")
    assert finger._ten_J.layout == "model"
    out = np.empty((finger.m, finger.n))
    finger._ten_J.read(finger.data, out)
    assert np.array_equal(out, expected(finger))


@pytest.mark.parametrize("sparse", [True, False])
def test_row_fields_on_the_data(finger, sparse):
    fake_mj = types.SimpleNamespace(mj_isSparse=lambda model: int(sparse), mjtJacobian=mujoco.mjtJacobian)
    data = old_sparse_data(finger) if sparse else old_dense_data(finger)
    reader = _TendonJacobian(fake_mj, old_model(finger, 0), data, finger.tendon_ids, finger.dof_adr)
    assert reader.layout == ("data-sparse" if sparse else "data-dense")
    out = np.full((finger.m, finger.n), np.nan)
    reader.read(data, out)
    assert np.array_equal(out, expected(finger))


def test_without_mj_isSparse_the_jacobian_option_decides(finger):
    J = mujoco.mjtJacobian
    bare = types.SimpleNamespace(mjtJacobian=J)
    assert _old_sparse(bare, old_model(finger, int(J.mjJAC_SPARSE)))
    assert not _old_sparse(bare, old_model(finger, int(J.mjJAC_DENSE)))
    assert not _old_sparse(bare, old_model(finger, int(J.mjJAC_AUTO), nv=59))
    assert _old_sparse(bare, old_model(finger, int(J.mjJAC_AUTO), nv=60))


def test_an_unknown_layout_is_refused(finger):
    fake_mj = types.SimpleNamespace(__version__="9.9")
    with pytest.raises(tendon.TendonError, match="MuJoCo 9.9 has ten_J_rownnz neither in mjModel "
                                                 "nor in mjData"):
        _TendonJacobian(fake_mj, old_model(finger, 0), types.SimpleNamespace(ten_J=None),
                        finger.tendon_ids, finger.dof_adr)
