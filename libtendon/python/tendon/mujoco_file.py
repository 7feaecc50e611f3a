"""Design files whose finger is a MuJoCo model (libtendon/docs/design-files.md):

.. code-block:: yaml

    kinematics: {model: mujoco, file: hand.xml, site: IFtip, joints: [mcp2_flexion, ...]}
    structure_matrix: {from: mujoco, tendons: [FDS, FDP, ...]}   # tendons optional
    configuration: {unit: deg, q: [30, 0, 45, 30]}

``file`` is relative to the design file. The limits sections are optional:
what they give replaces the model's, what they leave out comes from the model
(:func:`tendon.from_mujoco`'s rules). The values are read with the shared
:class:`~tendon.validation.Reader`, so a bad one is named by file and key; the
model is then compiled and checked by :func:`tendon.from_mujoco`, whose
messages (an unknown site, joint or tendon, with those that exist) get the
design file and key in front.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from .design_file import TOP_KEYS, Design, _independent
from .errors import TendonError
from .validation import Reader, short

#: The keys of a mujoco design's ``kinematics`` section.
KINEMATICS_KEYS = ({"model", "file", "site", "joints"}, set())


def _names(r: Reader, x: Any, key: str, what: str) -> list[str]:
    """A non-empty list of distinct element names."""
    if not isinstance(x, list) or not x:
        raise r.fail(key, f"expected a non-empty list of {what} names, got {short(x)}")
    names = [r.text(v, f"{key}[{i}]") for i, v in enumerate(x)]
    for i, v in enumerate(names):
        if v in names[:i]:
            raise r.fail(f"{key}[{i}]", f"{what} {v!r} is given twice")
    return names


def _model_file(r: Reader, x: Any, source: str) -> Path:
    """The MJCF path, relative to the design file's folder."""
    rel = Path(r.text(x, "kinematics.file"))
    path = rel if rel.is_absolute() else Path(source).resolve().parent / rel
    if not path.is_file():
        raise r.fail("kinematics.file", f"{str(rel)!r}: no such MJCF model file (looked for {path})")
    return path


def _values(r: Reader, x: Any, key: str) -> Any:
    """A number for every element, or a list of them (its length is checked
    against the model's tendons or joints by from_mujoco)."""
    return r.vector(x, key) if isinstance(x, list) else r.number(x, key)


def _file_limits(r: Reader, d: dict) -> dict[str, Any]:
    """from_mujoco's limit arguments from the limits, tension_limits and
    joint_limits sections (each optional; what they leave out is the model's)."""
    out: dict[str, Any] = {}
    if "limits" in d:
        lim = r.mapping(d["limits"], "limits", set(), {"s_max", "s_min"})
        out.update({k: _values(r, lim[k], f"limits.{k}") for k in lim})
    if "tension_limits" in d:
        tl = r.mapping(d["tension_limits"], "tension_limits", {"unit", "t_max"}, {"t_min"})
        r.text(tl["unit"], "tension_limits.unit")
        out.update({k: _values(r, tl[k], f"tension_limits.{k}") for k in ("t_max", "t_min") if k in tl})
        out.setdefault("t_min", 0.0)
    if "joint_limits" in d:
        jl = r.mapping(d["joint_limits"], "joint_limits", {"unit", "lower", "upper"}, set())
        scale = r.unit(jl["unit"], "joint_limits.unit")
        out["q_min"] = _values(r, jl["lower"], "joint_limits.lower") * scale
        out["q_max"] = _values(r, jl["upper"], "joint_limits.upper") * scale
    return out


#: Where in the file a from_mujoco message's subject was given.
_KEYS = (("site ", "kinematics.site"), ("joint ", "kinematics.joints"), ("q[", "configuration.q"),
         ("tendon ", "structure_matrix.tendons"), ("tendons ", "structure_matrix.tendons"),
         ("s_max", "limits.s_max"), ("s_min", "limits.s_min"), ("t_max", "tension_limits.t_max"),
         ("t_min", "tension_limits.t_min"), ("q_min", "joint_limits.lower"),
         ("q_max", "joint_limits.upper"))


def _keyed(r: Reader, exc: TendonError, path: Path) -> TendonError:
    """from_mujoco's message with the design file and, when its subject is one,
    the key in front."""
    text = str(exc)
    key = next((k for start, k in _KEYS + ((str(path), "kinematics.file"),)
                if text.startswith(start)), None)
    if key is None:
        return TendonError(f"{r.source}: {text}", exc.code)
    return r.fail(key, text, exc.code)


def parse_mujoco_design(data: dict, source: str) -> Design:
    """A design file with ``kinematics.model: mujoco``: the model's finger at
    ``configuration`` with the file's limits over the model's."""
    r = Reader(source)
    d = r.mapping(data, "", {"kinematics", "configuration", "structure_matrix"},
                  TOP_KEYS - {"kinematics", "configuration", "structure_matrix"})
    kin = r.mapping(d["kinematics"], "kinematics", *KINEMATICS_KEYS)
    path = _model_file(r, kin["file"], source)
    site = r.text(kin["site"], "kinematics.site")
    joints = _names(r, kin["joints"], "kinematics.joints", "joint")
    n = len(joints)
    sm = r.mapping(d["structure_matrix"], "structure_matrix", {"from"}, {"tendons"})
    r.choice(sm["from"], "structure_matrix.from", ("mujoco",))
    tendons = (_names(r, sm["tendons"], "structure_matrix.tendons", "tendon")
               if "tendons" in sm else None)
    q = r.angles(d["configuration"], "configuration", n)
    limits = _file_limits(r, d)
    units = r.mapping(d.get("units", {}), "units", set(), {"length", "time"})
    names = {k: r.text(v, f"units.{k}") for k, v in units.items()}
    if "tension_limits" in d:
        names["force"] = d["tension_limits"]["unit"]
    from .mujoco_design import from_mujoco

    try:
        design = from_mujoco(path, site, joints, tendons, qpos=q, units=names or None, **limits)
    except TendonError as exc:
        raise _keyed(r, exc, path) from None
    m, n = design.A.shape
    return dataclasses.replace(
        design, source=source, raw=d, name=r.text(d.get("name", Path(source).stem), "name", empty=True),
        independent=_independent(r, d["independent"], n, m) if "independent" in d else None)

