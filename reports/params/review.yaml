# Parameters of the design-review report (notebooks/review.py). The design is the
# positional argument of `tendon report review DESIGN`; -p key=value overrides the rest.
map_points: 31
map_span_deg: 60.0
