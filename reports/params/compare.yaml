# Parameters of the design comparison (notebooks/compare.py). The designs are the
# positional arguments of `tendon report compare D1 D2 ...`; nothing else to set.
{}
