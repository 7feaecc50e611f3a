"""The `tendon` command line.

    tendon analyze DESIGN [--json] [--max-combinations N]
    tendon report {paper,review,nightly} ...   (see tendon report --help)
    tendon sweep SWEEP_FILE --out DIR [--workers N | --scheduler ADDRESS] [--resume]
    tendon design isotropic|best-config|best-radii DESIGN [options] [--json]
    tendon import mujoco MODEL.xml --site S --joints a,b,c [--qpos ...] --out design.yaml

DESIGN is a YAML/JSON design file, or the name of a design shipped with the
package (see `tendon designs`). Errors print one line and exit with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
import warnings
from typing import Sequence

from .design_file import builtin_designs, load_design, resolve_design
from .errors import TendonError

#: Modules that add subcommands: each defines register(subparsers).
COMMAND_MODULES: tuple[str, ...] = ("tendon.reporting.command", "tendon.optimize_command",
                                  "tendon.sweeps.command", "tendon.import_command")


def _analyze(args: argparse.Namespace) -> int:
    from ._ffi import max_combinations
    from .analysis import analyze, format_text

    design = load_design(resolve_design(args.design))
    try:
        with max_combinations(args.max_combinations):
            result = analyze(design)
    except TendonError as exc:
        # The library names the quantity; say which design it came from.
        raise TendonError(f"{design.source}: {exc}", exc.code, exc.status) from None
    # Render completely before writing anything, so a failure never leaves
    # half an analysis on stdout.
    try:
        text = json.dumps(result, indent=2, allow_nan=False) if args.json else format_text(result)
    except ValueError as exc:  # NaN/inf would make invalid JSON
        raise TendonError(f"{design.source}: the analysis holds a non-finite number ({exc})") from None
    print(text)
    return 0


def _subset_count(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (0 < value < float("inf")):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number > 0 (a count of subsets)")
    return value


def _designs(args: argparse.Namespace) -> int:
    for name, path in sorted(builtin_designs().items()):
        print(f"{name:24s} {path}")
    return 0


def _register_core(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("analyze", help="print the whole analysis of a design file")
    p.add_argument("design", help="design file (YAML or JSON) or shipped design name")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.add_argument("--max-combinations", type=_subset_count, default=2e7, metavar="N",
                   help="enumerate at most N subsets per part (default 2e7); a part that "
                        "needs more is left out with a note")
    p.set_defaults(func=_analyze)
    p = sub.add_parser("designs", help="list the designs shipped with the package")
    p.set_defaults(func=_designs)


def build_parser() -> argparse.ArgumentParser:
    from ._ffi import VERSION

    parser = argparse.ArgumentParser(prog="tendon", description="Velocity dexterity of "
                                     "tendon-driven fingers (libtendon).")
    parser.add_argument("--version", action="version", version=f"tendon {VERSION}")
    sub = parser.add_subparsers(dest="command", required=True)
    _register_core(sub)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as one line of the command's own (`tendon: warning: ...`),
    not Python's `FILE:LINE: Category:` form pointing into the package."""
    print(f"tendon: warning: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            return int(args.func(args) or 0)
    except TendonError as exc:
        print(f"tendon: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("tendon: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # `tendon analyze X | head`: the reader left; no traceback, and keep
        # Python from complaining again when it flushes stdout at exit.
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
