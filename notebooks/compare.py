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
designs: list = ["paper_example2", "finger4"]  # design files (paths) or shipped design names
map_points: int = 21  # grid points per joint axis of each v_a map (>= 2)
map_span_deg: float = 60.0  # without joint limits: map q_work +- this many degrees

# %%
import numpy as np

from tendon.reporting import compare as C
from tendon.reporting import design as load
from tendon.reporting import drawing as D
from tendon.reporting import figures as F
from tendon.reporting import tables as T

F.setup()
ds = [load(x) for x in designs]
rows = [C.summary(d, label) for d, label in zip(ds, C.labels([d.source for d in ds]))]
tops = C.best_by_space(rows)

# %%
T.md(f"""# Design comparison

{len(ds)} designs, each analysed at its working configuration by one `tendon.analyze` call:
structure (section 2 of the paper), velocity ellipsoid and isotropy (section 3), fingertip
velocity polytope S_v and its dexterous manipulating velocity v_a (section 4). Speeds are in
each design's own unit (the axis of Figure 1, the unit column of the ranking).

<div class='verdict{'' if tops else ' bad'}'><b>{C.headline(tops) if tops else 'None of the designs is controllable'}</b></div>""")

# %%
T.table(["design", "name in the file", "file", "configuration q [deg]"],
        [[r.name, d.name, d.source if T.design_name(d.source) == d.source else "shipped with tendon",
          ", ".join(f"{q:.1f}" for q in np.degrees(d.q))] for r, d in zip(rows, ds)],
        caption="Table 1. The designs, named in this report by their file's stem, the names "
                "their files give them, the files and the working configurations.", css="wrap files")

# %%
T.table(["design"] + [h for h, _ in C.STRUCTURE_COLUMNS], C.table_rows(rows, C.STRUCTURE_COLUMNS),
        caption="Table 2. Structure (section 2 of the paper): kinematics model, joints, tendons, "
                "task dimension, rank of A, the tension margin (smallest over mean entry of the "
                "positive internal tension, when there is one) and whether the tendons can control "
                "the finger.", css="wrap")

# %%
bad = [r for r in rows if not r.controllable]
T.md("".join(f"<div class='verdict bad'><b>{r.name}: not controllable</b>, because:<ul>"
             + "".join(f"<li>{x}</li>" for x in r.reasons) + "</ul></div>" for r in bad)
     if bad else "Every design is controllable.")

# %%
T.table(["design"] + [h for h, _ in C.VELOCITY_COLUMNS], C.table_rows(rows, C.VELOCITY_COLUMNS),
        caption="Table 3. Velocities at the working configuration, each in its design's speed "
                "unit (Figure 1). v_a: radius of the largest ball inside S_v (eq. 17); v_max: "
                "largest fingertip speed; condition: largest over smallest ellipsoid semi-axis; "
                "c: the isotropy constant, of eq. 10 (c²AᵀA = JᵀJ) when d = n and of the sphere "
                "criterion J(AᵀA)⁻¹Jᵀ = c²I when d < n; when not isotropic, the least-squares fit "
                "(d = n) or c² = tr(J(AᵀA)⁻¹Jᵀ)/d (d < n). A dash: not defined for that design "
                "(rank A < n). A planar finger's v_a and v_max are speeds in its plane (d = 2, "
                "Table 2), a spatial finger's in 3-D: compare them within one task dimension only.",
        css="wrap")

# %%
force = C.force_rows(rows)
out = None
if force:
    out = T.table(["design", *C.FORCE_COLUMNS], force,
                  caption="Table 4. Force capability at the working configuration, for the designs "
                          "with tension limits: f_a, the fingertip force reachable in every "
                          "direction (radius of the largest ball inside the force polytope F), "
                          "f_max, the largest fingertip force, the capacity margin (the smallest signed "
                          "distance from the origin to a facet plane of F), whether the origin lies "
                          "inside F, whether F is bounded (or empty), and F's vertices and facets. A "
                          "dash: the design has no tension limits.", css="force")
out


# %%
F.show(C.speeds_figure(rows), "v_a and v_max of each design at its working configuration, on a "
       "linear scale, each bar labelled with its value; one panel per task space (planar fingers "
       "move the tip in 2-D, the others in 3-D: their speeds are not compared on one axis); "
       "hatched: a design whose structure cannot control the finger.", "Figure 1")

# %%
T.table(["rank", "design", "task space", "v_a", "speed unit", "verdict"], C.ranking_rows(rows),
        caption=f"Table {5 if force else 4}. Ranking by the criterion v_a, the dexterous manipulating "
                "velocity (the fingertip speed reachable in every direction), largest first, within "
                "each task space: a planar finger's v_a is a speed in its plane, a spatial finger's "
                "one in 3-D, so the two are ranked apart, never against each other (nor speeds in "
                "different units). Designs that are not controllable are not ranked.", css="wrap")

# %%
fig, shared = C.sv_figure(ds, rows)
scale_notes = C.sv_scale_notes(ds, rows)
F.show(fig, "Fingertip velocity polytopes S_v of the designs at their working configurations"
       + (", overlaid (they share one task space); dotted (planar fingers): each design's circle of radius v_a."
          if shared else ", overlaid where they share a task space (kinematics family, task "
          "dimension d and speed unit); the designs do not all share one, as the figure says.")
       + (" " + scale_notes if scale_notes else ""),
       "Figure 2")

# %%
maps = [C.compare_map(d, map_points, map_span_deg) if r.rank == r.n else None for d, r in zip(ds, rows)]
F.show(C.maps_figure(maps, rows), "v_a over the configurations of each design, one colour scale "
       "per task space (0 to the largest v_a of its maps; a planar and a spatial v_a are not one "
       "measure): the full grid of a 2-joint finger, else the slice through the working "
       "configuration over the adjacent pair of the joints v_a depends on (q1 only turns the "
       f"finger) along which v_a varies most; {map_points} points per axis over the joint limits (or q_work ± "
       f"{map_span_deg:g}° without them). Star: best point of the map; circle: the working "
       "configuration.", "Figure 3")

# %%
T.md("## The fingers and their routing")

# %%
from IPython.display import display  # noqa: E402

for k, d in enumerate(ds):
    display(F.show_row([(D.finger_figure(d), f"{rows[k].name}: the finger at its working configuration.",
                         f"Figure {4 + 2 * k}"),
                        (D.routing_figure(d.A), f"{rows[k].name}: tendon routing read from A (over: "
                         "a_ij > 0, under: a_ij < 0; pulley radius ∝ |a_ij|).", f"Figure {5 + 2 * k}")]))
