"""`tendon design ...`: the optimisers (isotropic radii, best configuration, best radii) run on a design file.

    tendon design isotropic DESIGN [--r-min R] [--r-max R] [--share entry|joint]
                                   [--objective nominal|min-max] [--margin M]
                                   [--starts N] [--seed S] [--json]
    tendon design best-config DESIGN [--seed S] [--global ALG] [--local ALG] [--json]
    tendon design best-radii DESIGN [--r-min R] [--r-max R] [--aggregate min|mean]
                                    [--grid N] [--margin M] [--isotropic] [--json]

The routing is the sign pattern of the design's structure matrix, the nominal
radii its entries; joint limits come from the design's `joint_limits`.
Progress goes to stderr, results to stdout.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from .errors import TendonError


def _progress(msg: str) -> None:
    print(f"tendon design: {msg}", file=sys.stderr, flush=True)


#: Reasons no choice of radii can mend: the routing itself (its sign pattern) is at fault.
_ROUTING_REASONS = 0x01 | 0x08 | 0x10  # too few tendons, non-contiguous, a tendon on no joint


def _load(arg: str, radii_free: bool):
    """The design, refused with the structure analysis' reasons when the tool
    cannot help it: best-config keeps the design's radii, so they must give a
    controllable finger; the radius tools choose new radii (with a tension
    margin), so only a routing that no radii can make controllable is refused."""
    from .design_file import load_design, resolve_design
    from .structure import structure_report

    d = load_design(resolve_design(arg))
    rep = structure_report(d.A)
    flags = rep.reason_flags & _ROUTING_REASONS if radii_free else rep.reason_flags
    if flags:
        why = "; ".join(rep.reasons)
        fix = ("change the routing" if radii_free else
               "fix the design first (tendon analyze shows why), or choose radii with "
               "tendon design isotropic / best-radii")
        raise TendonError(f"{d.name}: not controllable, so the design tools cannot run on it: "
                          f"{why}; {fix}")
    if not rep.controllable:
        _progress(f"note: the design's own radii are not controllable ({'; '.join(rep.reasons)}); "
                  "the radii the search returns keep a positive tension vector")
    return d


def _whole(least: int, meaning: str):
    """An argparse type: a whole number >= least (argparse prints the reason
    and the usage, and exits 2, before any work starts)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if value < least:
            raise argparse.ArgumentTypeError(f"{value} must be >= {least} ({meaning})")
        return value
    return parse


def _grid_points(text: str) -> int:
    value = _whole(0, "points per joint; 0 for the working configuration only")(text)
    if value == 1:
        raise argparse.ArgumentTypeError("1 point per joint is not a grid: give 0 (the working "
                                         "configuration only) or >= 2")
    return value


def _bounds(args: argparse.Namespace, d) -> tuple[float, float]:
    nz = np.abs(d.A[d.A != 0])
    lo = args.r_min if args.r_min is not None else 0.5 * nz.min()
    hi = args.r_max if args.r_max is not None else 2.0 * nz.max()
    return float(lo), float(hi)


def _emit(result: dict[str, Any], as_json: bool) -> None:
    if as_json:
        print(json.dumps(result, indent=2))
        return
    for key, value in result.items():
        if isinstance(value, list) and all(isinstance(v, str) for v in value):
            value = "; ".join(value) if value else "none"
        elif isinstance(value, list):
            value = np.array2string(np.asarray(value), precision=6, separator=", ")
        print(f"{key:18s} {value}")


def _isotropic(args: argparse.Namespace) -> int:
    from .optimize import isotropic_radii
    from .kinematics import jacobian

    d = _load(args.design, radii_free=True)
    # d < n (a redundant finger) is synthesised with tendon.isotropy's
    # criterion J (A^T A)^-1 J^T = c^2 I.
    J = jacobian(d.kinematics, d.q)
    pattern = np.sign(d.A).astype(int)
    lo, hi = _bounds(args, d)
    share = None if args.share == "entry" else "joint"
    nominal = None
    if share is None:
        nominal = np.clip(np.abs(d.A[d.A != 0]), lo, hi)
    _progress(f"Ipopt multi-start: {args.starts} starts, seed {args.seed}, radii in [{lo:g}, {hi:g}]")
    t0 = time.perf_counter()
    r = isotropic_radii(J, pattern, lo, hi, share=share, r_nominal=nominal,
                        objective=args.objective, tension_margin=args.margin,
                        n_starts=args.starts, seed=args.seed)
    _progress(f"done in {time.perf_counter() - t0:.2f} s ({r.iterations} Ipopt iterations)")
    _emit({"design": d.name, "feasible": r.feasible, "message": r.message, "A": r.A.tolist(),
           "radii": r.radii.tolist(), "c": r.c, "residual": r.residual,
           "tension_vector": r.tension_vector.tolist(), "tension_margin": r.tension_margin,
           "seed": r.seed, "n_starts": r.n_starts, "solver_status": r.solver_status_name,
           "seconds": round(time.perf_counter() - t0, 3),
           "radii_at_bounds": _at_bounds(r.radii, lo, hi),
           "written": _write(args, d, r.feasible, A=r.A, note=f"isotropic radii: {r.message}")}, args.json)
    return 0 if r.feasible else 1


def _limits(d) -> tuple[np.ndarray, np.ndarray]:
    if d.q_min is None or d.q_max is None:
        raise TendonError(f"{d.name}: the design file has no joint_limits (needed for the search box)")
    return d.q_min, d.q_max


def _best_config(args: argparse.Namespace) -> int:
    from .optimize import best_configuration, joints_at_limits, rotation_held

    d = _load(args.design, radii_free=False)
    lo, hi = _limits(d)
    _progress(f"NLopt {args.global_algorithm} then {args.local}, seed {args.seed}")
    t0 = time.perf_counter()
    b = best_configuration(d.kinematics, d.A, d.s_max, lo, hi, s_min=d.s_min, seed=args.seed,
                           global_algorithm=args.global_algorithm, local_algorithm=args.local)
    _progress(f"done in {time.perf_counter() - t0:.3f} s ({b.evaluations} evaluations)")
    b = rotation_held(b, d.kinematics, d.q)
    at_limit = [f"q{j + 1} at its {side} limit ({np.degrees((lo if side == 'lower' else hi)[j]):g} deg): "
                f"v_a may grow beyond it" for j, side in joints_at_limits(b.q, lo, hi)]
    _emit({"design": d.name, "q_deg": np.degrees(b.q).tolist(), "q_rad": b.q.tolist(),
           "v_a": b.v_a, "speed_unit": d.speed_unit, "evaluations": b.evaluations,
           "algorithm": b.algorithm, "seed": b.seed, "message": b.message,
           "at_limits": at_limit,
           "written": _write(args, d, True, q=b.q, note=f"best configuration: {b.message}")}, args.json)
    return 0


def _writable(command):
    """The command, refused before any work when --write names an existing
    file without --force."""
    def run(args: argparse.Namespace) -> int:
        if args.write and Path(args.write).exists() and not args.force:
            raise TendonError(f"{args.write} exists; pass --force to overwrite it")
        return command(args)
    return run


def _write(args: argparse.Namespace, d, found: bool, note: str, **answer) -> str | None:
    """--write FILE: the design with the answer (A or q) at full precision;
    nothing is written when there is no answer (an infeasible search)."""
    if not args.write:
        return None
    if not found:
        _progress(f"note: {args.write} not written: no answer to write")
        return None
    from .design_writer import write_design

    write_design(d, args.write, note=note, force=args.force, **answer)
    return str(args.write)


def _at_bounds(radii: np.ndarray, lo: float, hi: float) -> list[str]:
    """What the radii at a bound say: v_a grows as the radii shrink (v_a ~ 1/r,
    f_a ~ r), so a radius at r_min is one the search wanted smaller."""
    from .optimize import radii_at_bounds

    low, high = radii_at_bounds(radii, lo, hi)
    said = []
    if low:
        said.append(f"{len(low)} of {len(radii)} radii at r_min = {lo:g} (v_a grows as radii shrink, "
                    f"f_a falls: bound them with --r-min)")
    if high:
        said.append(f"{len(high)} of {len(radii)} radii at r_max = {hi:g}")
    return said


class _Ticker:
    """A progress line on stderr at most every `every` seconds: the NLopt
    search calls back from inside one C call (every 100 evaluations), so the
    line comes from the library's callback, not from Python-side chunks."""

    def __init__(self, t0: float, every: float = 3.0) -> None:
        self.t0, self.every, self.last = t0, every, t0

    def __call__(self, evaluations: int, budget: int) -> None:
        now = time.perf_counter()
        if now - self.last >= self.every:
            self.last = now
            _progress(f"{evaluations} of at most {budget} evaluations, {now - self.t0:.1f} s")


def _best_radii(args: argparse.Namespace) -> int:
    from .optimize import best_radii

    d = _load(args.design, radii_free=True)
    pattern = np.sign(d.A).astype(int)
    lo, hi = _bounds(args, d)
    if args.grid > 0:
        ql, qh = _limits(d)
        axes = [np.linspace(a, b, args.grid) for a, b in zip(ql, qh)]
        Q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(ql))
        Q = np.vstack([d.q, Q])  # the working configuration first (index 0)
    else:
        Q = d.q[None, :]
    _progress(f"NLopt over {len(Q)} configuration(s), {args.aggregate} v_a, radii in [{lo:g}, {hi:g}]")
    t0 = time.perf_counter()
    r = best_radii(d.kinematics, pattern, lo, hi, d.s_max, Q, s_min=d.s_min, aggregate=args.aggregate,
                   tension_margin=args.margin, isotropic_at=0 if args.isotropic else None,
                   seed=args.seed, progress=_Ticker(t0))
    _progress(f"done in {time.perf_counter() - t0:.2f} s ({r.evaluations} evaluations)")
    if r.excluded_configurations:
        _progress(f"note: {r.excluded_configurations} of {len(Q)} configurations left out of the "
                  f"{args.aggregate}: J is singular there (v_a = 0 for any radii)")
    _emit({"design": d.name, "feasible": r.feasible, "A": r.A.tolist(), "radii": r.radii.tolist(),
           "v_a": r.v_a, "aggregate": args.aggregate, "configurations": len(Q),
           "excluded_configurations": r.excluded_configurations,
           "failed_evaluations": r.failed_evaluations,
           "tension_margin": r.tension_margin, "isotropy_residual": r.isotropy_residual,
           "evaluations": r.evaluations, "algorithm": r.algorithm, "seed": r.seed,
           "message": r.message, "radii_at_bounds": _at_bounds(r.radii, lo, hi),
           "written": _write(args, d, r.feasible, A=r.A, note=f"best radii: {r.message}")}, args.json)
    return 0 if r.feasible else 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("design", help="design tools: isotropic radii, best configuration, best radii")
    dsub = p.add_subparsers(dest="design_command", required=True)

    def common(q: argparse.ArgumentParser, radii: bool) -> None:
        q.add_argument("design", help="design file (YAML or JSON) or shipped design name")
        q.add_argument("--seed", type=int, default=0, help="seed (default 0)")
        q.add_argument("--json", action="store_true", help="machine-readable output")
        q.add_argument("--write", metavar="FILE",
                       help="write the design with the answer (full precision) to FILE")
        q.add_argument("--force", action="store_true", help="with --write: overwrite FILE")
        if radii:
            q.add_argument("--r-min", type=float,
                           help="smallest radius (default half the smallest |A_ij|)")
            q.add_argument("--r-max", type=float,
                           help="largest radius (default twice the largest |A_ij|)")
            q.add_argument("--margin", type=float, default=0.05,
                           help="tension margin min(t)/mean(t) (default 0.05)")

    q = dsub.add_parser("isotropic", help="radii making the finger isotropic at its configuration")
    common(q, radii=True)
    q.add_argument("--share", choices=["entry", "joint"], default="entry",
                   help="one radius per entry of A (default) or one pulley per joint")
    q.add_argument("--objective", choices=["nominal", "min-max"], default="nominal",
                   help="closest to the design's radii (default) or smallest largest radius")
    q.add_argument("--starts", type=int, default=8, help="Ipopt starts (default 8)")
    q.set_defaults(func=_writable(_isotropic))

    q = dsub.add_parser("best-config", help="configuration of largest v_a within the joint limits")
    common(q, radii=False)
    q.add_argument("--global", dest="global_algorithm", choices=["DIRECT_L", "CRS2", "ISRES"],
                   default="DIRECT_L")
    q.add_argument("--local", choices=["SBPLX", "NELDERMEAD", "BOBYQA", "none"], default="SBPLX")
    q.set_defaults(func=_writable(_best_config))

    q = dsub.add_parser("best-radii", help="radii of largest v_a at the configuration or a region")
    common(q, radii=True)
    q.add_argument("--aggregate", choices=["min", "mean"], default="min",
                   help="worst-case (default) or mean v_a over the configurations")
    q.add_argument("--grid", type=_grid_points, default=0,
                   help="also N points per joint over the joint limits (default 0: the working "
                        "configuration only)")
    q.add_argument("--isotropic", action="store_true",
                   help="keep the finger isotropic at its working configuration")
    q.set_defaults(func=_writable(_best_radii))
