# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% tags=["parameters"]
golden: str = "reports/golden/nightly.json"  # committed golden values (and tolerances)
suite: list = []  # designs checked (shipped names or design files); empty: tendon.reporting.golden.SUITE
design_tools: bool = True  # also check the design tools' results (golden file's design_tools)
history: str = ""  # JSON-lines history of earlier runs (tendon report nightly --history FILE)

# %%
from pathlib import Path

import tendon
from tendon.reporting import figures as F
from tendon.reporting import golden as G
from tendon.reporting import history as H
from tendon.reporting import tables as T

F.setup()
suite = suite or list(G.SUITE)
result = G.nightly(golden, suite, design_tools)
runs = H.read(history) if history else []
gold, checks, failed = result.golden, result.checks, result.failed
shown = Path(golden).resolve()
shown = shown.relative_to(Path.cwd()) if shown.is_relative_to(Path.cwd()) else shown

# %%
T.md(f"""# Nightly regression report

libtendon {tendon.__version__} against the golden values in `{shown}` (written by libtendon
{gold.get('libtendon', '?')}). {len(suite)} designs and {result.tool_results} design-tool
results, {len(checks)} checks.

<div class='verdict{' bad' if failed else ''}'><b>{'REGRESSION: ' + str(len(failed)) + ' of ' + str(len(checks)) + ' checks failed' if failed else 'PASS: all ' + str(len(checks)) + ' checks agree with the golden values'}</b></div>

A quantity passes when max |computed − golden| / max(1, max |golden|) ≤ tol: relative for values
above 1, absolute below. Vertex sets compare by count and by the Hausdorff distance between the
sets (the order of the vertices does not matter); verdicts and counts must be equal. Refresh the
golden values on purpose with `tendon report nightly --update-golden` and review the diff.

A MuJoCo design, whose moment arms change with the posture, is also checked at
{G.POSTURES_PER_JOINT}<sup>n</sup> postures over its joint ranges (the ends and the middle of each
range): its structure matrix A(q) (`moment_arms`), v_a and f_a there (`posture_v_a`,
`posture_f_a`), so a moment arm that moves anywhere in the ranges fails the night.

The design tools (NLopt best configuration, Ipopt isotropic radii) are optimisers: their entries
carry their own tolerances in the golden file, looser than the analysis' 1e-9 (an optimum's
location moves more than its value), while seeds, algorithms and feasibility verdicts must match
exactly.""")

# %%
T.table(["quantity", "tolerance"], [[k, f"{v:g}"] for k, v in result.tolerances.items()],
        caption="Table 1. Stated tolerances of the designs' quantities (from the golden file).")

# %%
T.check_table(result.design_checks, "design",
              caption="Table 2. Every check of the designs, pass or fail, with its difference.",
              css="wrap-text")

# %%
out = None
if result.tool_checks:
    out = T.check_table(result.tool_checks, "design-tool result",
                        caption="Table 3. Results of the design tools on the paper's examples (seed 0) "
                                "against their golden values, at the tolerances stated per entry in the "
                                "golden file.", css="design-tools wrap-text")
out

# %%
# The heading, its paragraph and the trend figure in one block, so a page break cannot part them.
trend = runs + [H.current(result)] if history else []
history_text = (f"{len(runs)} earlier run{'s' if len(runs) != 1 else ''} recorded in the history file; this "
                "run, the last point of Figure 1, is appended to it once the report is written (its "
                "render times are measured then, so the render-stage panel ends one run before). A "
                f"render stage slower than {H.SLOW_FACTOR:g} × the median of the last {H.RECENT} runs "
                "is warned about on the command line (<code>--fail-slow</code> makes it exit 1)."
                if history else
                "No history: run with <code>--history FILE</code> to record each night and to see "
                "the trends here.")
T.keep_together("<h2>History</h2>", f"<p>{history_text}</p>",
                F.show(H.trend_figure(trend), f"Failed checks, render-stage times and each design's v_a "
                       f"(relative to its first recorded value) over the {len(trend)} run{'s' if len(trend) != 1 else ''}, this one "
                       "included.", label="Figure 1").data if trend else "")
