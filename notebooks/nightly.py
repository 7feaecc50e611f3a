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
suite: list = ["paper_example1_k1", "paper_example1_k2", "paper_example2", "finger4",
               "uncontrollable"]  # shipped design names checked every night
design_tools: bool = True  # also check the design tools' results (golden file's design_tools)
output_dir: str = ""  # set by `tendon report`: where nightly.json (the machine summary) goes

# %%
import json
from pathlib import Path

import numpy as np

import tendon
from tendon.reporting import golden as G
from tendon.reporting import tables as T

gold = json.loads(Path(golden).read_text())
design_checks = G.compare(gold, suite)
tool_checks = G.compare_design_tools(gold) if design_tools else []
checks = design_checks + tool_checks
failed = [c for c in checks if not c.passed]
tols = {**G.DEFAULT_TOLERANCES, **gold.get("tolerances", {})}
shown = Path(golden).resolve()
shown = shown.relative_to(Path.cwd()) if shown.is_relative_to(Path.cwd()) else shown
if output_dir:
    Path(output_dir, "nightly.json").write_text(json.dumps({
        "passed": not failed, "checked": len(checks),
        "failed": [{**c.__dict__, "difference": float(min(c.difference, 1e300))} for c in failed],
    }, indent=1))

# %%
T.md(f"""# Nightly regression report

libtendon {tendon.__version__} against the golden values in `{shown}` (written by libtendon
{gold.get('libtendon', '?')}). {len(suite)} designs and {len({c.design for c in tool_checks})} design-tool
results, {len(checks)} checks.

<div class='verdict{' bad' if failed else ''}'><b>{'REGRESSION: ' + str(len(failed)) + ' of ' + str(len(checks)) + ' checks failed' if failed else 'PASS: all ' + str(len(checks)) + ' checks agree with the golden values'}</b></div>

A quantity passes when max |computed − golden| / max(1, max |golden|) ≤ tol: relative for values
above 1, absolute below. Vertex sets compare by count and by the Hausdorff distance between the
sets (the order of the vertices does not matter); verdicts and counts must be equal. Refresh the
golden values on purpose with `tendon report nightly --update-golden` and review the diff.

The design tools (NLopt best configuration, Ipopt isotropic radii) are optimisers: their entries
carry their own tolerances in the golden file, looser than the analysis' 1e-9 (an optimum's
location moves more than its value), while seeds, algorithms and feasibility verdicts must match
exactly.""")

# %%
T.table(["quantity", "tolerance"], [[k, f"{v:g}"] for k, v in tols.items()],
        caption="Table 1. Stated tolerances of the designs' quantities (from the golden file).")

# %%
T.table(["design", "quantity", "golden", "computed", "difference", "tol", "result"],
        [[c.design, c.quantity, c.golden, c.computed,
          "inf" if not np.isfinite(c.difference) else f"{c.difference:.2e}", f"{c.tol:g}",
          T.verdict_badge(c.passed)] for c in design_checks],
        caption="Table 2. Every check of the designs, pass or fail, with its difference.",
        row_classes=["" if c.passed else "fail" for c in design_checks], css="wrap-text")

# %%
out = None
if tool_checks:
    out = T.table(["design-tool result", "quantity", "golden", "computed", "difference", "tol", "result"],
                  [[c.design, c.quantity, c.golden, c.computed,
                    "inf" if not np.isfinite(c.difference) else f"{c.difference:.2e}", f"{c.tol:g}",
                    T.verdict_badge(c.passed)] for c in tool_checks],
                  caption="Table 3. Results of the design tools on the paper's examples (seed 0) against "
                          "their golden values, at the tolerances stated per entry in the golden file.",
                  row_classes=["" if c.passed else "fail" for c in tool_checks], css="design-tools wrap-text")
out
