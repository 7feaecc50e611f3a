"""ctypes binding of libtendon's C API: loads the library, declares every
argtype/restype once, converts arrays, and turns status codes into TendonError.

Only this module touches ctypes; the other modules call `call()` with numpy
arrays made by `matrix()` / `vector()`.
"""

from __future__ import annotations

import contextlib
import contextvars
import ctypes as C
import numbers
import os
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

import numpy as np

from .errors import Status, TendonError

class _ArrayArg:
    """argtype for a ``double*`` / ``int*`` parameter: a C-contiguous ndarray
    of the right dtype (``matrix()`` / ``vector()`` / ``indices()`` make them),
    passed by address.

    numpy's ``ndpointer`` does the same checks but costs ~2.5 us per array
    (it builds an ``ndarray.ctypes`` object); for Example 2's velocity polytope
    that was half of the Python call. A writable array is passed through
    ``from_buffer`` (0.3 us); a read-only one by its ``ctypes.data`` address.
    """

    dtype: np.dtype = np.dtype(np.float64)

    @classmethod
    def from_param(cls, a: Any) -> Any:
        if type(a) is not np.ndarray or a.dtype != cls.dtype or not a.flags.c_contiguous:
            raise TypeError(f"expected a C-contiguous {cls.dtype} ndarray, got {type(a).__name__}")
        if a.flags.writeable and a.nbytes:
            return C.byref(C.c_char.from_buffer(a))
        return C.c_void_p(a.ctypes.data)


class _DoubleArray(_ArrayArg):
    dtype = np.dtype(np.float64)


class _IntArray(_ArrayArg):
    dtype = np.dtype(np.int32)


_dbl_p = _DoubleArray
_int_p = _IntArray
_opt_dbl = C.c_void_p  # optional double* (None or an address)
_opt_int = C.c_void_p


# The C API's structs, field for field in the order of tendon.h; _c_name_ is
# the C type (tests/python/test_layout.py checks every size, offset and field
# type against the C compiler).
class Error(C.Structure):
    _c_name_ = "tendon_error"
    _fields_ = [("code", C.c_int), ("message", C.c_char * 256)]


class Settings(C.Structure):
    _c_name_ = "tendon_settings"
    _fields_ = [
        ("rank_tol", C.c_double),
        ("vertex_tol", C.c_double),
        ("isotropy_tol", C.c_double),
        ("max_combinations", C.c_double),
    ]


class StructureReport(C.Structure):
    _c_name_ = "tendon_structure_report"
    _fields_ = [
        ("rank", C.c_int),
        ("has_tension_vector", C.c_int),
        ("tension_margin", C.c_double),
        ("contiguous", C.c_int),
        ("pseudo_triangular", C.c_int),
        ("controllable", C.c_int),
        ("reasons", C.c_uint),
        ("reason_text", C.c_char * 512),
    ]


class Kinematics(C.Structure):
    _c_name_ = "tendon_kinematics"
    _fields_ = [("model", C.c_int), ("n_joints", C.c_int), ("params", C.c_void_p)]


class EllipsoidSummary(C.Structure):
    _c_name_ = "tendon_ellipsoid_summary"
    _fields_ = [("rank", C.c_int), ("volume", C.c_double), ("condition", C.c_double)]


class IsotropyResult(C.Structure):
    _c_name_ = "tendon_isotropy_result"
    _fields_ = [("isotropic", C.c_int), ("c", C.c_double), ("residual", C.c_double)]


class Polytope(C.Structure):
    _c_name_ = "tendon_polytope"
    _fields_ = [
        ("cap_vertices", C.c_int),
        ("cap_facets", C.c_int),
        ("cap_incidences", C.c_int),
        ("vertices", C.c_void_p),
        ("normals", C.c_void_p),
        ("offsets", C.c_void_p),
        ("facet_start", C.c_void_p),
        ("facet_vertices", C.c_void_p),
        ("dim", C.c_int),
        ("n_vertices", C.c_int),
        ("n_facets", C.c_int),
        ("n_incidences", C.c_int),
        ("affine_dim", C.c_int),
        ("flat", C.c_int),
        ("inscribed_radius", C.c_double),
        ("max_speed", C.c_double),
    ]


class Routing(C.Structure):
    _c_name_ = "tendon_routing"
    _fields_ = [
        ("m", C.c_int),
        ("n", C.c_int),
        ("pattern", C.c_void_p),
        ("share", C.c_void_p),
        ("n_radii", C.c_int),
    ]


class IsotropicProblem(C.Structure):
    _c_name_ = "tendon_isotropic_problem"
    _fields_ = [
        ("routing", Routing),
        ("J", C.c_void_p),
        ("kin", C.c_void_p),
        ("q", C.c_void_p),
        ("length_min", C.c_void_p),
        ("length_max", C.c_void_p),
        ("r_min", C.c_void_p),
        ("r_max", C.c_void_p),
        ("r_nominal", C.c_void_p),
        ("J_rows", C.c_int),
    ]


class ForceSet(C.Structure):
    _c_name_ = "tendon_force_set"
    _fields_ = [
        ("cap_vertices", C.c_int),
        ("cap_facets", C.c_int),
        ("cap_incidences", C.c_int),
        ("vertices", C.c_void_p),
        ("tensions", C.c_void_p),
        ("normals", C.c_void_p),
        ("offsets", C.c_void_p),
        ("facet_start", C.c_void_p),
        ("facet_vertices", C.c_void_p),
        ("dim", C.c_int),
        ("n_vertices", C.c_int),
        ("n_facets", C.c_int),
        ("n_incidences", C.c_int),
        ("affine_dim", C.c_int),
        ("flat", C.c_int),
        ("bounded", C.c_int),
        ("empty", C.c_int),
        ("origin", C.c_int),
        ("capacity_margin", C.c_double),
        ("inscribed_radius", C.c_double),
        ("max_force", C.c_double),
    ]


class IsotropicOptions(C.Structure):
    _c_name_ = "tendon_isotropic_options"
    _fields_ = [
        ("objective", C.c_int),
        ("tension_margin", C.c_double),
        ("n_starts", C.c_int),
        ("seed", C.c_uint),
        ("max_iter", C.c_int),
        ("residual_tol", C.c_double),
    ]


class IsotropicResult(C.Structure):
    _c_name_ = "tendon_isotropic_result"
    _fields_ = [
        ("feasible", C.c_int),
        ("c", C.c_double),
        ("residual", C.c_double),
        ("tension_margin", C.c_double),
        ("objective", C.c_double),
        ("best_start", C.c_int),
        ("n_starts", C.c_int),
        ("seed", C.c_uint),
        ("solver_status", C.c_int),
        ("solver_status_name", C.c_char * 64),
        ("iterations", C.c_int),
        ("message", C.c_char * 256),
    ]


class OptimizeOptions(C.Structure):
    _c_name_ = "tendon_optimize_options"
    _fields_ = [
        ("global_algorithm", C.c_int),
        ("local_algorithm", C.c_int),
        ("global_evaluations", C.c_int),
        ("local_evaluations", C.c_int),
        ("xtol_rel", C.c_double),
        ("seed", C.c_uint),
        ("progress", C.c_void_p),
        ("progress_data", C.c_void_p),
        ("progress_every", C.c_int),
    ]


#: void (*tendon_progress_fn)(int evaluations, int budget, void *data)
PROGRESS_FN = C.CFUNCTYPE(None, C.c_int, C.c_int, C.c_void_p)


class BestRadiiProblem(C.Structure):
    _c_name_ = "tendon_best_radii_problem"
    _fields_ = [
        ("kin", C.c_void_p),
        ("routing", Routing),
        ("r_min", C.c_void_p),
        ("r_max", C.c_void_p),
        ("s_min", C.c_void_p),
        ("s_max", C.c_void_p),
        ("k", C.c_int),
        ("Q", C.c_void_p),
        ("aggregate", C.c_int),
        ("tension_margin", C.c_double),
        ("isotropic_at", C.c_int),
    ]


class Optimum(C.Structure):
    _c_name_ = "tendon_optimum"
    _fields_ = [
        ("v_a", C.c_double),
        ("evaluations", C.c_int),
        ("global_evaluations", C.c_int),
        ("global_status", C.c_int),
        ("local_status", C.c_int),
        ("seed", C.c_uint),
        ("global_algorithm", C.c_char * 64),
        ("local_algorithm", C.c_char * 64),
        ("feasible", C.c_int),
        ("tension_margin", C.c_double),
        ("isotropy_residual", C.c_double),
        ("message", C.c_char * 256),
        ("excluded_configurations", C.c_int),
        ("failed_evaluations", C.c_int),
    ]


MODEL_PLANAR, MODEL_FINGER3, MODEL_DH = 1, 2, 3
E_BUFFER_TOO_SMALL = -108

_ERR = C.POINTER(Error)
class _SET(C.c_void_p):
    """const tendon_settings* (None = defaults): its own type, so the
    position of each function's settings is found from SIGNATURES."""

# name: (restype, argtypes). The single declaration of the C API's signatures.
SIGNATURES: dict[str, tuple[Any, list[Any]]] = {
    "tendon_status_string": (C.c_char_p, [C.c_int]),
    "tendon_version": (C.c_char_p, []),
    "tendon_build_info": (C.c_char_p, []),
    "tendon_settings_default": (None, [C.POINTER(Settings)]),
    "tendon_structure_analyze": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, _SET, _dbl_p, C.POINTER(StructureReport), _ERR]),
    "tendon_coordination": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, _opt_int, _SET, _int_p, _int_p, _dbl_p, _ERR]),
    "tendon_task_dim": (C.c_int, [C.POINTER(Kinematics), C.POINTER(C.c_int), _ERR]),
    "tendon_jacobian": (C.c_int, [C.POINTER(Kinematics), _dbl_p, _dbl_p, _ERR]),
    "tendon_tip_position": (C.c_int, [C.POINTER(Kinematics), _dbl_p, _dbl_p, _ERR]),
    "tendon_joint_positions": (C.c_int, [C.POINTER(Kinematics), _dbl_p, _dbl_p, _ERR]),
    "tendon_velocity_ellipsoid": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _SET, _dbl_p, _dbl_p, _dbl_p,
                  C.POINTER(EllipsoidSummary), _ERR]),
    "tendon_isotropy": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _SET, C.POINTER(IsotropyResult), _ERR]),
    "tendon_tendon_polytope": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, _opt_dbl, _dbl_p, _opt_int, _SET, _int_p,
                  C.POINTER(Polytope), _ERR]),
    "tendon_velocity_polytope": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _opt_dbl, _dbl_p, _SET,
                  C.POINTER(Polytope), _ERR]),
    "tendon_dexterous_velocity": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _opt_dbl, _dbl_p, _SET,
                  C.POINTER(C.c_double), C.POINTER(C.c_int), _ERR]),
    "tendon_isotropic_problem_default": (None, [C.POINTER(IsotropicProblem)]),
    "tendon_force_polytope": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _opt_dbl, _dbl_p, _SET,
                  C.POINTER(ForceSet), _ERR]),
    "tendon_dexterous_force": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _opt_dbl, _dbl_p, _SET,
                  C.POINTER(C.c_double), C.POINTER(C.c_int), _ERR]),
    "tendon_force_ellipsoid": (
        C.c_int, [C.c_int, C.c_int, _dbl_p, C.c_int, _dbl_p, _opt_dbl, _SET, _dbl_p, _dbl_p, _dbl_p,
                  C.POINTER(EllipsoidSummary), _ERR]),
    "tendon_isotropic_options_default": (None, [C.POINTER(IsotropicOptions)]),
    "tendon_isotropic_radii": (
        C.c_int, [C.POINTER(IsotropicProblem), C.POINTER(IsotropicOptions), _dbl_p, _dbl_p,
                  _opt_dbl, _dbl_p, C.POINTER(IsotropicResult), _ERR]),
    "tendon_optimize_options_default": (None, [C.POINTER(OptimizeOptions)]),
    "tendon_best_configuration": (
        C.c_int, [C.POINTER(Kinematics), C.c_int, _dbl_p, _opt_dbl, _dbl_p, _dbl_p, _dbl_p,
                  C.POINTER(OptimizeOptions), _dbl_p, C.POINTER(Optimum), _ERR]),
    "tendon_best_radii_problem_default": (None, [C.POINTER(BestRadiiProblem)]),
    "tendon_best_radii": (
        C.c_int, [C.POINTER(BestRadiiProblem), C.POINTER(OptimizeOptions), _dbl_p, _dbl_p,
                  C.POINTER(Optimum), _ERR]),
    "tendon_dexterity_map": (
        C.c_int, [C.POINTER(Kinematics), C.c_int, _dbl_p, _opt_dbl, _opt_dbl, C.c_int, _opt_dbl,
                  C.c_int, _SET, _opt_dbl, _opt_dbl, _opt_dbl, _opt_dbl, _ERR]),
    "tendon_force_map": (
        C.c_int, [C.POINTER(Kinematics), C.c_int, _dbl_p, _opt_dbl, _dbl_p, C.c_int, _opt_dbl,
                  C.c_int, _SET, _opt_dbl, _ERR]),
    "tendon_posture_map": (
        C.c_int, [C.c_int, C.c_int, C.c_int, C.c_int, _opt_dbl, _opt_dbl, _opt_dbl, _opt_dbl,
                  _opt_dbl, _opt_dbl, C.c_int, _SET, _opt_dbl, _opt_dbl, _opt_dbl, _opt_dbl,
                  _opt_dbl, _ERR]),
}


def _candidates() -> list[Path]:
    """Where the shared library may be: $TENDON_LIBRARY first, then each
    directory of the package's __path__ (editable installs have several)."""
    out = []
    env = os.environ.get("TENDON_LIBRARY")
    if env:
        out.append(Path(env))
    from . import __path__ as pkg_path  # type: ignore[attr-defined]

    for d in pkg_path:
        out.append(Path(d) / "libtendon.so")
    return out


def _load() -> C.CDLL:
    tried = []
    for path in _candidates():
        if path.is_file():
            lib = C.CDLL(str(path))
            for name, (res, args) in SIGNATURES.items():
                fn = getattr(lib, name)
                fn.restype = res
                fn.argtypes = args
            return lib
        tried.append(str(path))
    raise ImportError("libtendon shared library not found; looked in: " + ", ".join(tried))


lib = _load()

#: The loaded library's version (``tendon_version()``): what ``tendon.__version__``
#: says and what results and fingerprints record.
VERSION: str = lib.tendon_version().decode()


def status_string(code: int) -> str:
    return lib.tendon_status_string(code).decode()


_FUNCS: dict[str, Any] = {name: getattr(lib, name) for name in SIGNATURES}


#: Where each function takes its const tendon_settings* (None: the defaults).
_SETTINGS_AT = {name: args.index(_SET) for name, (_, args) in SIGNATURES.items() if _SET in args}
_MAX_COMBINATIONS: contextvars.ContextVar[float | None] = contextvars.ContextVar(
    "max_combinations", default=None)


@contextlib.contextmanager
def max_combinations(cap: float) -> Iterator[None]:
    """Within the ``with`` block (this thread or task only), every call that
    takes the library's default settings enumerates at most ``cap`` subsets
    (``settings.max_combinations``, default 2e7) before it answers
    ``TOO_LARGE``; :func:`tendon.analyze` then leaves that part out with a note.

    Parameters
    ----------
    cap : float
        The largest number of subsets (bases, corners, tendon choices) one
        enumeration may visit; finite and > 0.

    Returns
    -------
    contextmanager
        For a ``with`` statement; the cap ends with the block.

    Raises
    ------
    TendonError
        ``cap`` is not a finite number > 0.

    Examples
    --------
    >>> import tendon
    >>> with tendon.max_combinations(1):
    ...     sorted(tendon.analyze("paper_example2")["skipped_parts"])
    ['force', 'tendon_polytope']
    """
    if isinstance(cap, bool) or not isinstance(cap, numbers.Real) or not (0 < cap < float("inf")):
        raise TendonError(f"max_combinations = {cap!r} must be a finite number > 0 (a count of "
                          f"subsets; the default is 2e7)")
    token = _MAX_COMBINATIONS.set(float(cap))
    try:
        yield
    finally:
        _MAX_COMBINATIONS.reset(token)


def _with_settings(name: str, args: tuple) -> tuple:
    """args with the default settings replaced by ones holding the cap of
    max_combinations, when one is in force."""
    cap, at = _MAX_COMBINATIONS.get(), _SETTINGS_AT.get(name)
    if cap is None or at is None or args[at] is not None:
        return args
    st = Settings()
    lib.tendon_settings_default(C.byref(st))
    st.max_combinations = cap
    return args[:at] + (C.byref(st),) + args[at + 1:]


def call(name: str, *args: Any) -> int:
    """Call a C function whose last argument is tendon_error*; raise on failure
    (except a buffer-too-small status, returned for the caller to retry)."""
    args = _with_settings(name, args)
    err = Error()
    rc = _FUNCS[name](*args, C.byref(err))
    if rc != 0 and rc != E_BUFFER_TOO_SMALL:
        raise TendonError(err.message.decode(errors="replace"), rc, status_string(rc))
    return rc


def call_sized(name: str, make: Callable[[int, int, int], Any], first: tuple[int, int, int],
               args: tuple, tail: tuple = ()) -> Any:
    """Call ``name(*args, &buffers.c, *tail)`` with ``make(*first)`` (vertex, facet and
    incidence capacities); on buffer-too-small, once more with ``make`` of the exact
    counts the library reported: output sized from the answer, not the worst case."""
    buf = make(*first)
    if call(name, *args, C.byref(buf.c), *tail) == E_BUFFER_TOO_SMALL:
        c = buf.c
        buf = make(c.n_vertices, c.n_facets, c.n_incidences)
        call(name, *args, C.byref(buf.c), *tail)
    return buf


_NOT_REAL = {"c": "complex", "b": "boolean", "U": "text", "S": "text", "V": "structured",
             "M": "date", "m": "time-interval"}


def _entry(name: str, raw: np.ndarray, where: np.ndarray) -> str:
    """'A[1][2] = (1+2j)': the first entry where `where` holds (else the first)."""
    hits = np.argwhere(where) if where.any() else np.argwhere(np.ones(raw.shape, bool))
    index = tuple(int(i) for i in hits[0]) if hits.size else ()
    value = raw[index]
    value = value.item() if isinstance(value, np.generic) else value
    return f"{name}{''.join(f'[{i}]' for i in index)} = {value!r}"


def real_array(x: Any, name: str, what: str) -> np.ndarray:
    """x as a C-contiguous float64 array, or TendonError naming `name`. Complex,
    boolean and text arrays are refused rather than cast: numpy drops an
    imaginary part with at most a ComplexWarning and reads True as 1.0 and
    '2' as 2.0, none of which is a structure matrix, Jacobian or limit."""
    try:
        raw = np.asarray(x)
    except (TypeError, ValueError) as exc:
        raise TendonError(f"{name} must be a {what} of numbers: {exc}") from None
    kind = raw.dtype.kind
    if kind == "O":
        bad = np.vectorize(lambda v: isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real),
                           otypes=[bool])(raw) if raw.size else np.zeros(raw.shape, bool)
        if bad.any():
            raise TendonError(f"{name} has entries that are not real numbers: {_entry(name, raw, bad)}; "
                              f"pass a {what} of real numbers")
    elif kind in _NOT_REAL:
        where = raw.imag != 0 if kind == "c" else np.zeros(raw.shape, bool)
        fix = ("; pass the real part (np.real) if the imaginary parts are rounding" if kind == "c"
               else f"; pass a {what} of real numbers")
        raise TendonError(f"{name} has {_NOT_REAL[kind]} entries: {_entry(name, raw, where)}{fix}")
    try:
        return np.asarray(raw, dtype=np.float64, order="C")  # a 0-d x stays 0-d
    except (TypeError, ValueError) as exc:
        raise TendonError(f"{name} must be a {what} of numbers: {exc}") from None


def matrix(x: Any, name: str, cols: int | None = None, columns: str = "one per joint") -> np.ndarray:
    """A C-contiguous float64 2-D array, or TendonError naming `name`."""
    a = real_array(x, name, "matrix")
    if a.ndim != 2:
        raise TendonError(f"{name} must be a 2-D matrix, got an array of shape {a.shape}", Status.DIMENSION)
    if a.size == 0:
        raise TendonError(f"{name} is empty (shape {a.shape})", Status.DIMENSION)
    if cols is not None and a.shape[1] != cols:
        hint = (f"; it looks transposed: pass its transpose, a {cols}-column matrix"
                if a.shape[0] == cols else "")
        raise TendonError(f"{name} is {a.shape[0]}x{a.shape[1]} but must have {cols} columns "
                          f"({columns}){hint}", Status.DIMENSION)
    return a


def structure_and_jacobian(A: Any, J: Any) -> tuple[np.ndarray, np.ndarray]:
    """A (m x n) and J (d x n) as C arrays, or TendonError. When J's columns
    match A's rows instead of its columns, A is the one at fault: it was passed
    transposed (one row per joint instead of one per tendon)."""
    a = matrix(A, "A")
    j = matrix(J, "J")
    m, n = a.shape
    if j.shape[1] != n:
        if j.shape[1] == m and m < n:
            raise TendonError(f"A is {m}x{n} but J has {j.shape[1]} columns: A looks transposed; "
                              f"pass the {n}x{m} structure matrix (one row per tendon, one column "
                              f"per joint), e.g. A.T", Status.DIMENSION)
        matrix(j, "J", cols=n)  # raises, naming J's shape
    return a, j


def vector(x: Any, name: str, length: int | None = None) -> np.ndarray:
    """A C-contiguous float64 1-D array, or TendonError naming `name`."""
    a = real_array(x, name, "vector")
    if a.ndim == 0:
        a = a.reshape(1)
    if a.ndim != 1:
        raise TendonError(f"{name} must be a 1-D vector, got an array of shape {a.shape}", Status.DIMENSION)
    if length is not None and a.shape[0] != length:
        raise TendonError(f"{name} has {a.shape[0]} entries but {length} are expected", Status.DIMENSION)
    return a


def indices(x: Sequence[int] | None, name: str, length: int) -> np.ndarray | None:
    if x is None:
        return None
    try:
        raw = np.asarray(x)
    except (TypeError, ValueError, OverflowError) as exc:
        raise TendonError(f"{name} must be a list of tendon indices: {exc}") from None
    if raw.dtype.kind not in "iu" or raw.ndim != 1 or raw.shape[0] != length:
        raise TendonError(f"{name} must be {length} integer tendon indices, got {list(np.ravel(raw))}")
    # Range-check before narrowing to C int: 99999999999 would wrap to
    # 1215752191 and the library would then report that value instead.
    bad = [int(i) for i in raw if not -2**31 <= int(i) < 2**31]
    if bad:
        raise TendonError(f"{name}[{list(raw).index(bad[0])}] = {bad[0]} is not a tendon index")
    return np.ascontiguousarray(raw, dtype=np.int32)


def address_of_new(a: np.ndarray) -> int:
    """Address of a freshly allocated, writable, non-empty array (an output
    block): through the buffer protocol, a third of ``a.ctypes.data``'s cost."""
    return C.addressof(C.c_char.from_buffer(a))


def address(a: np.ndarray | None) -> int | None:
    return None if a is None else a.ctypes.data
