r"""``tendon.from_mujoco``: a :class:`~tendon.Design` from a MuJoCo model, with
the limits the model gives (libtendon/docs/mujoco.md).

Limits come from the model's actuators on the finger's tendons and from its
joint ranges; what the model does not give is listed in ``Design.missing``
(and warned about), never made up, and every limit can be passed instead.

- A muscle (gaintype muscle) pulls with at most its peak force
  :math:`F_0`: ``gainprm[2]``, or, when the model says ``force="-1"``,
  ``scale / acc0`` (``gainprm[3] / actuator_acc0``) as MuJoCo's
  ``mju_muscleGain`` computes it; ``forcerange`` caps it when force-limited.
  Tension limits [0, gear * F0].
- A muscle shortens at most at ``vmax`` optimal lengths per second: the speed
  limit is :math:`v_{max} L_0 /` gear, with the optimal length
  :math:`L_0 = (l_{max} - l_{min}) / (r_{max} - r_{min})` from the actuator's
  ``lengthrange`` [l_min, l_max] and its operating range ``range`` =
  (``gainprm[0]``, ``gainprm[1]``) of normalised lengths, as in
  ``mju_muscleGain``.
- Any other actuator on the tendon (motor, position, general) gives
  tension = -gear x force, MuJoCo's force being negative when it shortens the
  tendon: the force interval is ``forcerange`` when force-limited, else
  ``gainprm[0] * ctrlrange`` for a fixed-gain actuator without bias (a
  motor); a servo without forcerange gives none. Tendons only pull, so the
  tension interval is cut at 0.
- Joint ranges (``jnt_range`` of limited joints) give q_min and q_max.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike

from .design_file import Design
from .errors import TendonError, warn
from .mujoco_model import ModelLike, MujocoFinger, PostureLike, import_mujoco, names_of

_UNIT_KEYS = {"length", "time", "force"}
_DEFAULT_UNITS = {"length": "m", "time": "s", "force": "N"}


def _muscle(mj: Any, model: Any, a: int) -> tuple[float, float, float, str]:
    """(t_min, t_max, speed limit or nan, note) on the tendon of muscle a."""
    prm = model.actuator_gainprm[a]
    gear = float(model.actuator_gear[a, 0])
    if prm[2] > 0:
        f0, how = float(prm[2]), f"force {prm[2]:g}"
    else:
        f0 = float(prm[3]) / max(mj.mjMINVAL, float(model.actuator_acc0[a]))
        how = f"force -1: scale {prm[3]:g} / acc0 {model.actuator_acc0[a]:.6g} = {f0:.6g}"
    if model.actuator_forcelimited[a] and model.actuator_forcerange[a, 0] < 0:
        f0 = min(f0, -float(model.actuator_forcerange[a, 0]))
    lo, hi = (float(x) for x in model.actuator_lengthrange[a])
    L0 = (hi - lo) / max(mj.mjMINVAL, float(prm[1] - prm[0]))
    speed = float(prm[6]) * L0 / gear if hi > lo else math.nan
    return 0.0, gear * f0, speed, f"muscle ({how}, vmax {prm[6]:g}, L0 {L0:.6g})"


def _force_interval(mj: Any, model: Any, a: int) -> tuple[float, float] | str:
    """The force interval of a non-muscle actuator, or why it has none."""
    if model.actuator_forcelimited[a]:
        return float(model.actuator_forcerange[a, 0]), float(model.actuator_forcerange[a, 1])
    motor = (model.actuator_gaintype[a] == mj.mjtGain.mjGAIN_FIXED
             and model.actuator_biastype[a] == mj.mjtBias.mjBIAS_NONE)
    if not motor:
        return "no forcerange, and its force depends on the state (a servo)"
    if not model.actuator_ctrllimited[a]:
        return "neither forcerange nor ctrlrange"
    f = float(model.actuator_gainprm[a, 0]) * np.asarray(model.actuator_ctrlrange[a], float)
    return float(f.min()), float(f.max())


def _actuator(mj: Any, model: Any, a: int) -> tuple[float, float, float, str]:
    """(t_min, t_max, speed limit, note) that actuator a gives its tendon;
    t_max nan (and the note saying why) when it gives no tension limit."""
    if model.actuator_gear[a, 0] <= 0 and model.actuator_gaintype[a] == mj.mjtGain.mjGAIN_MUSCLE:
        return math.nan, math.nan, math.nan, f"gear {model.actuator_gear[a, 0]:g} <= 0 (it cannot pull)"
    if model.actuator_gaintype[a] == mj.mjtGain.mjGAIN_MUSCLE:
        return _muscle(mj, model, a)
    forces = _force_interval(mj, model, a)
    if isinstance(forces, str):
        return math.nan, math.nan, math.nan, forces
    gear = float(model.actuator_gear[a, 0])
    tensions = (-gear * forces[0], -gear * forces[1])
    t_lo, t_hi = max(0.0, min(tensions)), max(tensions)
    if t_hi <= 0:
        return math.nan, math.nan, math.nan, (f"its force range [{forces[0]:g}, {forces[1]:g}] with "
                                              f"gear {gear:g} only pushes the tendon")
    return t_lo, t_hi, math.nan, f"force [{forces[0]:g}, {forces[1]:g}] x gear {gear:g}"


def model_limits(mj: Any, finger: MujocoFinger) -> dict[str, Any]:
    """The model's limits per tendon and joint (nan where it gives none) and,
    per tendon, how they came about or why they are missing."""
    model = finger.model
    actuators = names_of(mj, model, "actuator")
    out = {k: np.full(finger.m, math.nan) for k in ("t_min", "t_max", "s_max")}
    notes: list[str] = []
    for i, tid in enumerate(finger.tendon_ids):
        on = [a for a in range(model.nu) if model.actuator_trntype[a] == mj.mjtTrn.mjTRN_TENDON
              and model.actuator_trnid[a, 0] == tid]
        if not on:
            notes.append(f"tendon {finger.tendons[i]!r}: no actuator")
        t_lo = t_hi = 0.0
        speeds = []
        for a in on:
            lo, hi, speed, note = _actuator(mj, model, a)
            notes.append(f"tendon {finger.tendons[i]!r}: actuator {actuators[a]!r}: {note}")
            if math.isnan(hi):
                t_lo = t_hi = math.nan
            else:
                t_lo, t_hi = t_lo + lo, t_hi + hi
            if not math.isnan(speed):
                speeds.append(speed)
        if on:
            out["t_min"][i], out["t_max"][i] = t_lo, t_hi
        if speeds:
            out["s_max"][i] = max(speeds)  # beyond the fastest muscle's vmax none of them pulls
    limited = np.asarray(model.jnt_limited[finger.joint_ids], bool)
    rng = np.array(model.jnt_range[finger.joint_ids], dtype=float)
    out["q_min"] = np.where(limited, rng[:, 0], math.nan)
    out["q_max"] = np.where(limited, rng[:, 1], math.nan)
    out["notes"] = notes
    return out


def _override(key: str, given: Any, found: np.ndarray, labels: Sequence[str]) -> np.ndarray:
    """The model's values with the caller's in their place: a number for all,
    or one per element (nan keeps the model's value)."""
    if given is None:
        return found
    try:
        arr = np.asarray(given, dtype=float)
    except (TypeError, ValueError):
        raise TendonError(f"{key} must be a number or {len(found)} numbers, got {given!r}") from None
    if arr.ndim == 0:
        arr = np.full(len(found), float(arr))
    if arr.shape != found.shape:
        raise TendonError(f"{key} must be a number or {len(found)} numbers (one per "
                          f"{', '.join(labels)}), got {arr.shape[0] if arr.ndim else 1}")
    if np.isinf(arr).any():
        i = int(np.flatnonzero(np.isinf(arr))[0])
        raise TendonError(f"{key}[{i}] ({labels[i]!r}) = {arr[i]} is not finite")
    return np.where(np.isnan(arr), found, arr)


def _absent(values: np.ndarray, labels: Sequence[str]) -> list[str]:
    return [repr(labels[i]) for i in np.flatnonzero(np.isnan(values))]


def _check(s_max: Any, s_min: Any, t_min: Any, t_max: Any, q_min: Any, q_max: Any,
           tendons: Sequence[str], joints: Sequence[str]) -> None:
    """The design-file rules, with the tendon or joint named."""
    for i, t in enumerate(tendons):
        if s_max is not None and s_min is None and not s_max[i] > 0:
            raise TendonError(f"s_max[{i}] (tendon {t!r}) = {s_max[i]:g} must be > 0 "
                              f"(s_min is -s_max when not given)")
        if s_max is not None and s_min is not None and not (s_min[i] <= 0 <= s_max[i]
                                                            and s_min[i] < s_max[i]):
            raise TendonError(f"s_min[{i}], s_max[{i}] (tendon {t!r}) = [{s_min[i]:g}, "
                              f"{s_max[i]:g}] must contain 0 and have s_min < s_max")
        if t_max is not None and not 0 <= t_min[i] < t_max[i]:
            raise TendonError(f"t_min[{i}], t_max[{i}] (tendon {t!r}) = [{t_min[i]:g}, "
                              f"{t_max[i]:g}] must have 0 <= t_min < t_max (tendons only pull)")
    for i, j in enumerate(joints):
        if q_min is not None and not q_min[i] < q_max[i]:
            raise TendonError(f"q_min[{i}] (joint {j!r}) = {q_min[i]:g} must be below "
                              f"q_max[{i}] = {q_max[i]:g}")


def _units(units: dict | None) -> dict[str, str]:
    if units is None:
        return dict(_DEFAULT_UNITS)
    if not isinstance(units, dict) or set(units) - _UNIT_KEYS:
        raise TendonError(f"units must be a dict with keys among {sorted(_UNIT_KEYS)}, got {units!r}")
    for k, v in units.items():
        if not isinstance(v, str) or not v.strip():
            raise TendonError(f"units[{k!r}] must be non-empty text, got {v!r}")
    return {**_DEFAULT_UNITS, **units}


def _limits(finger: MujocoFinger, found: dict, given: dict) -> tuple[dict, list[str]]:
    """The design's limits (None where incomplete) and what is missing."""
    t, j = finger.tendons, finger.joints
    got = {k: _override(k, given[k], found[k], t if k[0] in "st" else j)
           for k in ("s_max", "t_max", "t_min", "q_min", "q_max")}
    s_min = None if given["s_min"] is None else _override("s_min", given["s_min"],
                                                          np.full(finger.m, math.nan), t)
    missing = []
    if np.isnan(got["s_max"]).any():
        missing.append(f"s_max: no speed limit for tendons {', '.join(_absent(got['s_max'], t))} "
                       f"(only muscles give one, vmax x L0); pass s_max=...")
    if s_min is not None and np.isnan(s_min).any():
        raise TendonError(f"s_min[{int(np.flatnonzero(np.isnan(s_min))[0])}] is nan: MuJoCo gives "
                          f"no lengthening-speed limit to keep")
    if np.isnan(got["t_max"]).any():
        missing.append(f"t_max: no tension limit for tendons {', '.join(_absent(got['t_max'], t))} "
                       f"(no muscle, and no motor with a force or control range, on them); "
                       f"pass t_max=...")
    for k in ("q_min", "q_max"):
        if np.isnan(got[k]).any():
            missing.append(f"{k}: joints {', '.join(_absent(got[k], j))} have no range "
                           f"(limited='false'); pass {k}=...")
    out = {k: (None if np.isnan(v).any() else v) for k, v in got.items()}
    if out["t_max"] is not None:
        out["t_min"] = np.where(np.isnan(got["t_min"]), 0.0, got["t_min"])
    if out["q_min"] is None or out["q_max"] is None:
        out["q_min"] = out["q_max"] = None
    out["s_min"] = s_min
    return out, missing


def _model_name(model: Any) -> str:
    raw = bytes(model.names)
    return raw[: raw.index(b"\0")].decode() if b"\0" in raw else raw.decode()


def _design(finger: MujocoFinger, A: np.ndarray, lim: dict, missing: list[str],
            names: dict[str, str], name: str | None) -> Design:
    """The Design of a finger at its posture, its source recorded in ``raw`` in
    the form of a design file's sections."""
    model_name = _model_name(finger.model)
    path = None if finger.path is None else str(finger.path)
    source = path if path is not None else f"<mujoco.MjModel {model_name!r}>"
    title = name if name is not None else (model_name or (Path(path).stem if path else "mujoco"))
    if missing:
        warn(f"{source}: the model does not give {', '.join(m.split(':')[0] for m in missing)} "
             f"(Design.missing says what and how to pass it)")
    raw = {"name": title, "units": {"length": names["length"], "time": names["time"]},
           "kinematics": {"model": "mujoco", "file": path, "site": finger.site,
                          "joints": list(finger.joints)},
           "structure_matrix": {"from": "mujoco", "tendons": list(finger.tendons)},
           "configuration": {"unit": "rad", "q": finger.q.tolist()}}
    return Design(name=title, kinematics=("mujoco", finger), q=finger.q.copy(), A=A,
                  s_max=lim["s_max"], s_min=lim["s_min"], independent=None,
                  q_min=lim["q_min"], q_max=lim["q_max"], length_unit=names["length"],
                  time_unit=names["time"], source=source, raw=raw, t_max=lim["t_max"],
                  t_min=lim["t_min"],
                  tension_unit=names["force"] if lim["t_max"] is not None else None,
                  tendons=finger.tendons, missing=tuple(missing))


def from_mujoco(model: ModelLike, site: str, joints: Sequence[str],
                tendons: Sequence[str] | None = None, qpos: PostureLike | None = None,
                name: str | None = None, *, s_max: ArrayLike | None = None,
                s_min: ArrayLike | None = None, t_max: ArrayLike | None = None,
                t_min: ArrayLike | None = None, q_min: ArrayLike | None = None,
                q_max: ArrayLike | None = None, units: dict | None = None) -> Design:
    r"""A finger design from a MuJoCo model at posture ``qpos``:
    :math:`A = -\partial L/\partial q` of its tendons on the finger's joints
    (pull-in speed per joint speed), J of the fingertip site, and the limits
    the model gives. Needs ``pip install 'tendon[mujoco]'``; conventions in
    ``libtendon/docs/mujoco.md``.

    Parameters
    ----------
    model : str, os.PathLike or mujoco.MjModel
        An MJCF (XML) file, or a compiled model.
    site : str
        The fingertip site (J: its world-frame translational Jacobian).
    joints : sequence of str
        The finger's hinge or slide joints in order: the columns of A and J.
    tendons : sequence of str, optional
        The rows of A. Default: every tendon with a non-zero ``ten_J`` on the
        joints somewhere on a posture grid over their ranges, in model order.
    qpos : array_like or dict, optional
        The finger's n values, or joint name -> value (any hinge or slide);
        the rest stays at ``qpos0``. Radians, or lengths for slides.
    name : str, optional
        The design's name (default: the model's).
    s_max, s_min, t_max, t_min, q_min, q_max : array_like, optional
        Limits in place of the model's: one number for all, or one per
        tendon (joint); nan keeps the model's value.
    units : dict, optional
        ``{"length", "time", "force"}`` names for the model's units (m, s, N).

    Returns
    -------
    Design
        ``.A`` (m x n), ``.J`` (3 x n) at ``.q``; ``.tendons``; limits (None
        where incomplete); ``.missing``, what the model did not give;
        ``.kinematics`` = ``("mujoco", MujocoFinger)`` for other postures.

    Raises
    ------
    TendonError
        No MuJoCo; a missing or uncompilable file (MuJoCo's message
        included); an unknown site, joint or tendon (with the names that
        exist); a joint not a hinge or slide; a tendon crossing none of the
        joints; a limit against the design-file rules.

    Warns
    -----
    TendonWarning
        A limit the model does not give; a hinge angle above :math:`2\pi`;
        a posture outside the joint ranges.

    Examples
    --------
    >>> import numpy as np, tendon, warnings
    >>> path = tendon.mujoco_models()["paper_example2_spatial"]
    >>> with warnings.catch_warnings(record=True) as caught:  # the model gives no t_max
    ...     d = tendon.from_mujoco(path, "tip", ["j1", "j2", "j3"], qpos=np.radians([90, 45, 135]),
    ...                            s_max=[2, 2, 2, 4], units={"length": "mm"})
    >>> d.tendons, d.A.round(4).tolist()[0]
    (('s1', 's2', 's3', 's4'), [1.8371, 0.0, 0.0])
    >>> [m.split(":")[0] for m in d.missing], len(caught)
    (['t_max'], 1)
    >>> round(tendon.analyze(d)["velocity_polytope"]["v_a"], 4)
    7.698
    """
    mj = import_mujoco()
    finger = MujocoFinger(model, site, joints, tendons, qpos)
    names = _units(units)
    given = {"s_max": s_max, "s_min": s_min, "t_max": t_max, "t_min": t_min,
             "q_min": q_min, "q_max": q_max}
    lim, missing = _limits(finger, model_limits(mj, finger), given)
    _check(lim["s_max"], lim["s_min"], lim["t_min"], lim["t_max"], lim["q_min"], lim["q_max"],
           finger.tendons, finger.joints)
    return _design(finger, finger.evaluate()[0], lim, missing, names, name)


def mujoco_models() -> dict[str, Path]:
    """The MuJoCo models shipped with the package, the files
    ``tendon/designs/mujoco/*.xml``, by name (they need no MuJoCo to be listed).

    Returns
    -------
    dict of str to pathlib.Path
        Name (the file's stem) -> path.

    Examples
    --------
    >>> import tendon
    >>> sorted(tendon.mujoco_models())
    ['muscle_finger', 'paper_example2_fixed', 'paper_example2_spatial']
    """
    from importlib import resources

    root = resources.files("tendon") / "designs" / "mujoco"
    return {Path(str(p)).stem: Path(str(p)) for p in root.iterdir() if str(p).endswith(".xml")}
