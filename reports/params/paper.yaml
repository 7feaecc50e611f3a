# Parameters of the paper report (notebooks/paper.py); `tendon report paper -p key=value`
# overrides them. Paths are relative to the repository root.
example1_k1: paper_example1_k1
example1_k2: paper_example1_k2
example2: paper_example2
printed_values: reports/reference/paper_examples.json
tolerance: 0.001
