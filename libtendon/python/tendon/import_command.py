"""``tendon import mujoco MODEL.xml --site S --joints a,b,c,d [--qpos ...] --out design.yaml``:
a design file that refers to a MuJoCo model (libtendon/docs/design-files.md).

The model is read first (tendon.from_mujoco: every name checked, the tendons
chosen), then the file is written with the model's path relative to it, the
finger's site, joints and tendons and the posture; the limits stay the
model's unless given here. The written file is loaded back before the command
reports success, so what it prints is what ``tendon analyze`` will read.
"""

from __future__ import annotations

import argparse
import math
import os
import warnings
from pathlib import Path

import yaml

from .errors import TendonError


def _names(text: str, option: str) -> list[str]:
    names = [t.strip() for t in text.split(",")]
    if not all(names):
        raise TendonError(f"{option} {text!r}: expected names separated by commas, e.g. a,b,c")
    return names


def _numbers(text: str, option: str) -> list[float]:
    try:
        values = [float(t) for t in text.split(",")]
    except ValueError:
        raise TendonError(f"{option} {text!r}: expected numbers separated by commas, e.g. "
                          f"30,0,45,30") from None
    bad = [v for v in values if not math.isfinite(v)]
    if bad:
        raise TendonError(f"{option} {text!r}: {bad[0]} is not a finite number")
    return values


def _document(args: argparse.Namespace, design, out: Path) -> dict:
    """The design file's content, the model's path relative to the file."""
    finger = design.kinematics[1]
    scale = 180.0 / math.pi if args.unit == "deg" else 1.0
    model = Path(os.path.relpath(Path(args.model).resolve(), out.resolve().parent)).as_posix()
    doc = {"name": args.name or design.name,
           "units": {"length": args.length_unit, "time": "s"},
           "kinematics": {"model": "mujoco", "file": model, "site": finger.site,
                          "joints": list(finger.joints)},
           "structure_matrix": {"from": "mujoco", "tendons": list(finger.tendons)},
           "configuration": {"unit": args.unit, "q": [round(float(x) * scale, 12) for x in design.q]}}
    if args.s_max is not None:
        doc["limits"] = {"s_max": args.s_max if len(args.s_max) > 1 else args.s_max[0]}
    return doc


def _import_mujoco(args: argparse.Namespace) -> int:
    from .design_file import load_design
    from .mujoco_design import from_mujoco

    out = Path(args.out)
    if out.exists() and not args.force:
        raise TendonError(f"{out} exists; pass --force to overwrite it")
    qpos = None
    if args.qpos is not None:
        qpos = [v * (math.pi / 180.0 if args.unit == "deg" else 1.0)
                for v in _numbers(args.qpos, "--qpos")]
    s_max = None if args.s_max is None else _numbers(args.s_max, "--s-max")
    tendons = None if args.tendons is None else _names(args.tendons, "--tendons")
    design = from_mujoco(args.model, args.site, _names(args.joints, "--joints"), tendons, qpos,
                         s_max=s_max, units={"length": args.length_unit})
    args.s_max = s_max
    text = (f"# Written by `tendon import mujoco` from {Path(args.model).name}: A(q) and J(q)\n"
            f"# come from the model at every configuration; its limits apply unless given here.\n"
            + yaml.safe_dump(_document(args, design, out), sort_keys=False, default_flow_style=None))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        back = load_design(out)
    print(f"{out}: {back.A.shape[1]} joints ({', '.join(back.kinematics[1].joints)}), "
          f"{back.A.shape[0]} tendons ({', '.join(back.tendons)}) from {args.model}"
          + (f"; the model does not give: {', '.join(m.split(':')[0] for m in back.missing)}"
             if back.missing else ""))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("import", help="write a design file from another tool's model")
    kinds = p.add_subparsers(dest="kind", required=True)
    m = kinds.add_parser("mujoco", help="a design file that refers to a MuJoCo (MJCF) model")
    m.add_argument("model", help="the MJCF (XML) file")
    m.add_argument("--site", required=True, help="the fingertip site")
    m.add_argument("--joints", required=True, help="the finger's hinge or slide joints, in order, "
                                                   "comma-separated")
    m.add_argument("--tendons", help="the tendons (comma-separated); default: every tendon that "
                                     "crosses the joints")
    m.add_argument("--qpos", help="the working posture, one value per joint, comma-separated "
                                  "(default: the model's qpos0)")
    m.add_argument("--unit", choices=("deg", "rad"), default="deg",
                   help="unit of --qpos and of the file's configuration (default deg; rad for "
                        "slide joints)")
    m.add_argument("--s-max", dest="s_max", help="tendon speed limits, one for all or one per "
                                                 "tendon (default: the model's muscles)")
    m.add_argument("--length-unit", default="m", help="the model's length unit (default m)")
    m.add_argument("--name", help="the design's name (default: the model's)")
    m.add_argument("--out", required=True, help="the design file to write (.yaml)")
    m.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    m.set_defaults(func=_import_mujoco)
