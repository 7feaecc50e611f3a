# Parameters of the nightly regression report (notebooks/nightly.py).
# suite: the designs checked (shipped names or design files); without it, the
# suite of tendon.reporting.golden.SUITE.
golden: reports/golden/nightly.json
