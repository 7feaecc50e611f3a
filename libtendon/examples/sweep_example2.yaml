# A design sweep of the paper's Example 2 finger (tendon sweep, issue 6):
#   tendon sweep libtendon/examples/sweep_example2.yaml --out sweep-out --workers 2
# 4 x 4 x 3 x 3 = 144 designs, each over a 20^3 grid inside its joint limits.
name: example2-radii
base: paper_example2                 # a shipped design name, or a path relative to this file
parameters:                          # combined as a Cartesian product (combine: zip pairs them)
  - target: radius[0][0]             # |A[0][0]|, the base sign kept
    range: {from: 1.4, to: 2.2, num: 4}
  - target: radius[1][1]             # tendon 2 on joint 2 (radius[*][j]: one value for all of column j)
    range: {from: 1.4, to: 2.2, num: 4}
  - target: lengths[1]               # link length, design units (mm)
    values: [8, 10, 12]
  - target: s_max[3]                 # the fourth tendon's speed limit (mm/s)
    values: [2, 3, 4]
grid:                                # omit lower/upper to use the base design's joint_limits
  steps: 20                          # or one count per joint, e.g. [10, 20, 20]
compute:
  threshold: 1.0                     # share_above: fraction of the grid with v_a > 1.0 mm/s
  working_configuration: design      # or {unit: deg, q: [90, 45, 135]}
  best_configuration: false          # true: NLopt best configuration per design (slower)
rank:
  by: va_mean                        # any numeric result column
  order: descending
  top: 10
block_size: auto                     # designs per Dask task
