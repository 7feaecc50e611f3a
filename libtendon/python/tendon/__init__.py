"""libtendon: velocity dexterity of tendon-driven fingers.

Implements Li, Zhang & Zhang, "Dexterity analysis on manipulating velocities of
finger mechanisms": validity of the structure matrix A, the coordination
relation, the velocity manipulability ellipsoid and isotropy, and the exact
tendon- and fingertip-velocity polytopes with the dexterous manipulating
velocity v_a. Every function raises :class:`TendonError` on bad input.

``import tendon`` loads this core only; :func:`tendon.sweep` loads the sweeps
(and with them Dask, pyarrow, ...) on first use, :func:`tendon.from_mujoco`
the MuJoCo importer (and, when called, the optional ``mujoco`` package),
:func:`tendon.plot_finger` and :func:`tendon.plot_routing` (and the results'
``.plot`` methods) the drawing module :mod:`tendon.plotting` and matplotlib.
"""

from . import _ffi
from ._ffi import max_combinations
from .analysis import analyze
from .design_file import Design, builtin_designs, load_design
from .optimize import (
    BestConfiguration,
    BestRadii,
    IsotropicRadii,
    best_configuration,
    best_radii,
    isotropic_radii,
)
from .ellipsoid import Ellipsoid, Isotropy, isotropy, velocity_ellipsoid
from .errors import TendonError, TendonWarning
from .kinematics import (
    Model,
    dh_jacobian,
    finger3_jacobian,
    jacobian,
    joint_positions,
    planar_jacobian,
    rotation_only_joints,
    tip_position,
)
from .force import (
    ForceEllipsoid,
    ForcePolytope,
    dexterous_force,
    force_ellipsoid,
    force_polytope,
)
from .maps import DexterityMap, dexterity_map
from .polytope import Polytope, dexterous_velocity, tendon_polytope, velocity_polytope
from .posture_map import posture_map
from .structure import CoordinationMatrix, StructureReport, coordination, structure_report

__version__: str = _ffi.VERSION


def build_info() -> dict[str, str]:
    """The versions this libtendon was built with, from the C library itself
    (``tendon_build_info``), for provenance records.

    Parameters
    ----------
    None

    Returns
    -------
    dict of str to str
        ``{"libtendon": "0.1.0", "eigen": ..., "ipopt": ..., "nlopt": ...}``.

    Examples
    --------
    >>> import tendon
    >>> info = tendon.build_info()
    >>> sorted(info)
    ['eigen', 'ipopt', 'libtendon', 'nlopt']
    """
    text = _ffi.lib.tendon_build_info().decode()
    return dict(pair.split("=", 1) for pair in text.split(";") if "=" in pair)


__all__ = [
    "TendonError", "TendonWarning", "max_combinations",
    "StructureReport", "structure_report", "CoordinationMatrix", "coordination",
    "Model", "planar_jacobian", "finger3_jacobian", "dh_jacobian", "jacobian", "tip_position",
    "rotation_only_joints",
    "joint_positions",
    "Ellipsoid", "velocity_ellipsoid", "Isotropy", "isotropy",
    "Polytope", "tendon_polytope", "velocity_polytope", "dexterous_velocity",
    "ForcePolytope", "force_polytope", "dexterous_force", "ForceEllipsoid", "force_ellipsoid",
    "DexterityMap", "dexterity_map", "posture_map",
    "Design", "load_design", "builtin_designs", "analyze",
    "sweep", "from_mujoco", "mujoco_models",
    "IsotropicRadii", "isotropic_radii", "BestConfiguration", "best_configuration",
    "BestRadii", "best_radii",
    "plot_finger", "plot_routing",
    "build_info", "__version__",
]


def __getattr__(name: str) -> object:
    """``tendon.sweep`` and ``tendon.from_mujoco`` on first use: the sweeps sit
    a layer above this core (they import it), so importing them here would
    load them, and what they need, into every program that only wants the
    analysis; the MuJoCo importer is optional and imports ``mujoco``."""
    if name == "sweep":
        from .sweeps import sweep

        globals()["sweep"] = sweep
        return sweep
    if name in ("from_mujoco", "mujoco_models"):
        from . import mujoco_design

        globals()[name] = getattr(mujoco_design, name)
        return globals()[name]
    if name in ("plot_finger", "plot_routing"):
        from . import plotting

        globals()[name] = getattr(plotting, name)
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
