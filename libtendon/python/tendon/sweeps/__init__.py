"""Design sweeps: many candidate designs, each over a grid of configurations,
evaluated in blocks on Dask (a local cluster or an existing one).

    tendon.sweep("my_sweep.yaml", out="sweep-out", workers=2)

See :mod:`tendon.sweeps.spec` for the sweep-file format and
:mod:`tendon.sweeps.store` for the files written.
"""

from .api import format_ranking, ranking, run, sweep, to_frame
from .engine import evaluate_block, evaluate_design
from .spec import Grid, Parameter, SweepSpec, load_sweep, parse_sweep

__all__ = ["sweep", "run", "ranking", "format_ranking", "to_frame", "evaluate_block",
           "evaluate_design", "SweepSpec", "Parameter", "Grid", "load_sweep", "parse_sweep"]
