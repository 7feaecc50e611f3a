# Parameters of the nightly regression report (notebooks/nightly.py).
golden: reports/golden/nightly.json
suite: [paper_example1_k1, paper_example1_k2, paper_example2, finger4, uncontrollable]
