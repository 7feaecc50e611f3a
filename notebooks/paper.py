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

# %% [markdown]
# # Dexterity analysis on manipulating velocities of finger mechanisms — regenerated
#
# Li Jianfeng, Zhang Yuru and Zhang Qixian (Robotics Institute, Beijing University of
# Aeronautics and Astronautics). Every number, table and figure below is computed by
# libtendon from the design files named in the parameters and compared with the values
# printed in the paper. Figures are numbered R1, R2, … in this report; each caption names
# the paper's figure it regenerates. Indices follow the paper (tendons $s_1 … s_m$,
# vertices $p_1 … p_{12}$).

# %% tags=["parameters"]
example1_k1: str = "paper_example1_k1"  # design of Example 1 with the isotropic structure A_k1
example1_k2: str = "paper_example1_k2"  # same finger with structure A_k2
example2: str = "paper_example2"  # design of Example 2 (figures 4-6)
printed_values: str = "reports/reference/paper_examples.json"  # values printed in the paper
tolerance: float = 1e-3  # largest accepted |computed - printed| per coordinate
circle_points: int = 721  # samples of the unit circle in figure 3 (>= 3)
seed: int = 0  # seed of the design tools' multi-start / stochastic phases (section 6)
radius_bounds: list = [0.5, 5.0]  # pulley radius bounds of the isotropic set of section 6 [mm]
tight_bounds: list = [0.5, 0.6]  # radius bounds too tight for isotropy (section 6) [mm]

# %%
import json

import numpy as np

import tendon
from tendon.reporting import design, repo_path
from tendon.reporting import drawing as D
from tendon.reporting import figures as F
from tendon.reporting import paper_examples as PE
from tendon.reporting import paper_figures as PF
from tendon.reporting import paper_results as PR
from tendon.reporting import tables as T

F.setup()
printed = json.loads(repo_path(printed_values).read_text())
P1, P2 = printed["example1"], printed["example2"]

d_k1, d_k2, d2 = design(example1_k1), design(example1_k2), design(example2)
k1, k2 = PE.at_configuration(d_k1), PE.at_configuration(d_k2)
J1, iso_k1, iso_k2, ell_k1, ell_k2 = k1.J, k1.isotropy, k2.isotropy, k1.ellipsoid, k2.ellipsoid
unit1 = d_k1.speed_unit

ex2 = PE.at_configuration(d2)
J2 = ex2.J
B = tendon.coordination(d2.A, d2.independent)
Ss = tendon.tendon_polytope(d2.A, d2.s_max, d2.s_min, d2.independent)
Sv = tendon.velocity_polytope(d2.A, J2, d2.s_max, d2.s_min)
unit2 = d2.speed_unit
V = PE.label_vertices(d2.A, J2, Ss, Sv, P2["printed_vertices_p1_to_p12"])
s_names = [f"s{i + 1}" for i in Ss.independent]
v_names = ["vx", "vy", "vz"]

# %%
T.md(f"""## The fingers and their tendon routing (paper figures 1, 2 and 5)

Drawn from the design files, not copied from the paper. In a routing figure joint j is the
column q_j; tendon s_i runs from its actuator (left) over (a_ij > 0) or under (a_ij < 0) a
pulley of radius ∝ |a_ij| at each joint it acts on (the number is a_ij [{d2.length_unit}]) and is
anchored (square) after the last one.""")

# %%
# The reading key is in the paragraph above, not in Figure R1's caption: in the narrow
# caption column it made the row so tall that Figure R3 would not fit the first page.
F.show_row([(D.routing_figure(d2.A), "Regenerates paper figure 1: the open-end tendon transmission of "
             "an n-joint finger, here Example 2's, read from its structure matrix A_k: the "
             "pseudo-triangular n + 1 routing of eq. 3, in which tendon s_1 acts on joint 1 only.",
             "Figure R1"),
            (D.finger_figure(d_k1), "Regenerates paper figure 2: the planar 2-DOF finger of Example 1 "
             f"with links l1 = {d_k1.kinematics[1][0]:.4g} and l2 = {d_k1.kinematics[1][1]:.4g} "
             f"{d_k1.length_unit} at θ = ({', '.join(f'{np.degrees(x):.0f}°' for x in d_k1.q)}): base, "
             "joints (open circles) and fingertip (orange). Its three tendons route as A_k1 and A_k2 "
             "say (section 1).", "Figure R2")])

# %%
F.show(D.finger_figure(d2), "Regenerates paper figure 5: the spatial 3-DOF finger of Example 2 "
       "(joint 1 abduction about the vertical axis, joints 2 and 3 flexion) at θ = "
       f"({', '.join(f'{np.degrees(x):.0f}°' for x in d2.q)}), drawn in 3-D [{d2.length_unit}].",
       "Figure R3")

# %% [markdown]
# ## 1. Example 1: isotropy of a planar 2-DOF finger (paper figure 2)

# %%
T.md(f"""The finger has links $l_1 = {d_k1.kinematics[1][0]:.4f}$ and
$l_2 = {d_k1.kinematics[1][1]:.4f}$ ({d_k1.length_unit}; the paper's $10/\\sqrt{{2}}$) and is
studied at $\\theta = ({np.degrees(d_k1.q[0]):.0f}°, {np.degrees(d_k1.q[1]):.0f}°)$. There

$$J^TJ = {T.latex_matrix(k1.JtJ)}\\qquad\\text{{(paper: }} 50\\,I\\text{{)}}.$$

Both structures have the same routing and differ in pulley radii:

$$A_{{k1}} = {T.latex_matrix(d_k1.A)},\\quad A_{{k1}}^TA_{{k1}} = {T.latex_matrix(k1.AtA)};
\\qquad A_{{k2}} = {T.latex_matrix(d_k2.A)},\\quad A_{{k2}}^TA_{{k2}} = {T.latex_matrix(k2.AtA)}.$$
""")

# %%
T.table(["structure", "isotropic (eq. 10)", "c computed", "c printed", "relative residual",
         "ellipse semi-axes [" + unit1 + "]"],
        [["A_k1", "yes" if iso_k1.isotropic else "no", T.num(iso_k1.c, 6), T.num(P1["A_k1"]["c"], 4),
          f"{iso_k1.residual:.1e}", T.vec(ell_k1.radii)],
         ["A_k2", "yes" if iso_k2.isotropic else "no", T.num(iso_k2.c, 6), "- (not isotropic)",
          f"{iso_k2.residual:.1e}", T.vec(ell_k2.radii)]],
        caption="Table R1. Isotropy condition c²AᵀA = JᵀJ (eq. 10) at θ = (30°, 135°). "
                "For A_k2, c is the least-squares fit and the residual shows the condition fails.",
        css="wrap")

# %%
F.show(F.ellipse_figure([("A_k1", ell_k1), ("A_k2", ell_k2)], unit1),
       "Velocity manipulability ellipses (eq. 8) of Example 1: fingertip velocities reached with "
       "tendon velocities of unit norm. With A_k1 the ellipse is a circle of radius "
       f"c = {iso_k1.c:.4f} (isotropic); with A_k2 it is elongated (condition number "
       f"{ell_k2.condition:.3f}). Thin lines are the principal axes. The paper draws no such figure; "
       "it states the isotropy of A_k1 in the text of Example 1.", "Figure R4")

# %% [markdown]
# ## 2. Tendon velocities round the unit circle (paper figure 3)

# %%
amp1, amp2 = k1.amplitudes(circle_points), k2.amplitudes(circle_points)
F.show(PF.tendon_speed_figure([("structure A_k1 (isotropic)", d_k1.A, J1),
                              ("structure A_k2", d_k2.A, k2.J)], unit1, circle_points),
       "Regenerates paper figure 3: the tendon velocities ṡ = A J⁻¹ v of Example 1 while the "
       f"fingertip velocity v (1 {unit1}) turns once round the unit circle. With A_k1 the three "
       f"curves are sinusoids of one amplitude ({amp1.max():.4f} {unit1}, the paper's "
       f"(4/√3)/√50 = {PE.EXACT_K1_AMPLITUDE:.4f}); with A_k2 the amplitudes differ and the "
       f"largest tendon speed is {amp2.max():.4f} {unit1}. Dashed lines: ± the largest "
       "tendon speed; dot: where it occurs.", "Figure R5")

# %%
T.table(["structure", "amplitude of s1", "amplitude of s2", "amplitude of s3", "largest tendon speed"],
        [[name] + [T.num(a) for a in amp] + [T.num(amp.max())] for name, amp in (("A_k1", amp1), ("A_k2", amp2))],
        caption=f"Table R2. Tendon-velocity amplitudes in figure R5 [{unit1}] for |v| = 1 {unit1}.")

# %% [markdown]
# ## 3. Example 2: the tendon-velocity polytope $S_s$ (paper figure 4)

# %%
terms = T.linear_combination(B[0], [f"\\dot s_{{{i + 1}}}" for i in B.independent])
lim = ", ".join(f"\\dot s_{{{i + 1},0}} = {v:g}" for i, v in enumerate(d2.s_max))
T.md(f"""The spatial 3-DOF finger (joint 1 abduction, joints 2–3 flexion) is studied at
$\\theta = ({', '.join(f'{np.degrees(x):.0f}°' for x in d2.q)})$, where

$$J = {T.latex_matrix(J2)},\\qquad A_k = {T.latex_matrix(d2.A)}.$$

Tendon speed limits ${lim}$ [{unit2}]. With the independent tendons
$s_{Ss.independent[0] + 1}, s_{Ss.independent[1] + 1}, s_{Ss.independent[2] + 1}$ the coordination
relation (eq. 5) computed from $A_k$ is

$$\\dot s_{{{B.dependent[0] + 1}}} = {terms}$$

(the paper: $\\dot s_4 = -(\\dot s_1 + \\dot s_2 + \\dot s_3)$). Its limit $|\\dot s_4| \\le {d2.s_max[3]:g}$ adds two
parallel planes that cut corners off the box $|\\dot s_i| \\le {d2.s_max[0]:g}$: $S_s$ has
{len(Ss.vertices)} vertices and {len(Ss.offsets)} facets.""")

# %%
F.show(PF.tendon_polytope_figure(Ss, B, d2.s_max, unit2, V.ss_labels),
       "Regenerates paper figure 4: the tendon-velocity polytope S_s of Example 2 in the "
       "coordinates (ṡ1, ṡ2, ṡ3). Dashed: the box of the speed limits |ṡi| ≤ 2; orange: the two "
       f"cutting planes ṡ1 + ṡ2 + ṡ3 = ±{d2.s_max[3]:g} of the coordination relation; blue: S_s, its "
       f"{len(Ss.vertices)} vertices marked, those of the outline labelled by the fingertip vertex p_k "
       "they map to (figure R7; Table R3 lists all).", "Figure R6")

# %%
T.vertex_table(Ss.vertices[V.ss_order], s_names, labels=[V.ss_labels[i] for i in V.ss_order],
               caption=f"Table R3. Vertices of S_s [{unit2}], labelled by their images in S_v.")

# %% [markdown]
# ## 4. The fingertip velocity polytope $S_v$ and $v_a$ (paper figure 6)

# %%
F.show(F.velocity_polytopes_figure_3d(Ss, Sv, unit2, V.ss_labels, V.sv_labels, figsize=(7.2, 4.0),
                                      adjust=dict(wspace=0.12, left=0.02, right=0.98)),
       "Regenerates paper figure 6: S_s (left) and its image S_v = J A_I⁻¹ S_s (right, eq. 16) "
       "side by side. Vertices of S_v carry the paper's labels p1…p12 (each computed vertex matched "
       "to the nearest printed one); the vertices of S_s carry the label of their image; only the "
       "vertices of each outline are labelled, where the labels stay readable. Orange: "
       f"the largest origin-centred ball inside S_v, radius v_a = {Sv.v_a:.4f} {unit2} (eq. 17).",
       "Figure R7")

# %%
T.comparison_table(V.in_paper_order, V.printed, V.labels, v_names, tolerance,
                   caption=f"Table R4. Vertices of S_v [{unit2}]: computed by libtendon and printed in "
                           "the paper (figure 6), in the paper's order. Each computed vertex is matched to "
                           "the nearest printed one.")

# %%
va, vm = PE.speeds_against_printed(Sv, P2)
T.table(["quantity", "computed", "printed", "difference", f"within {tolerance:g}"],
        [[T.sub("v", "a"), f"{va.computed:.6f}", f"{va.printed:.4f}", f"{va.difference:.1e}",
          T.verdict_badge(va.within(tolerance), "ok", "differs")],
         [T.sub("v", "max"), f"{vm.computed:.6f}", f"{vm.printed:.3f}", f"{vm.difference:.1e}",
          T.verdict_badge(vm.within(tolerance), "ok", "differs")]],
        caption=f"Table R5. Dexterous manipulating velocity v_a = min_i h_i (eq. 17) and the largest "
                f"fingertip speed v_max (largest vertex norm) of Example 2 [{unit2}].")

# %%
T.md(f"""Dexterous manipulating velocity v<sub>a</sub> = {va.computed:.6f} {unit2} computed, {va.printed:.4f} printed.<br>
Largest fingertip speed v<sub>max</sub> = {vm.computed:.6f} {unit2} computed, {vm.printed:.3f} printed.<br>
The exact values for this structure are $v_a = 40/(3\\sqrt3) = {PE.EXACT_V_A:.6f}$ and
$v_{{max}} = \\sqrt{{800/3}} = {PE.EXACT_V_MAX:.6f}$; the largest vertex distance from its printed
value is {V.max_distance:.1e}, {'within' if V.within(tolerance) else 'NOT within'} the rounding of the printed
figures. $S_v$ has {len(Sv.vertices)} vertices and {len(Sv.offsets)} facets:""")

# %%
T.facet_table(Sv, v_names, labels=V.sv_labels,
              caption=f"Table R6. Facets of S_v: outward unit normal, distance h from the origin "
                      f"[{unit2}] and the vertices on the facet. Highlighted: the closest facets, "
                      "whose distance is v_a.")

# %% [markdown]
# ## 5. What the paper does not say

# %%
iso2, ell2 = ex2.isotropy, ex2.ellipsoid
h = PE.facet_pair_distances(d2.A, J2, d2.s_max)
T.md(f"""**Example 2's structure is isotropic too.** The paper uses Example 2 only for the polytope,
but at its configuration

$$A_k^TA_k = {T.latex_matrix(ex2.AtA)} = {ex2.AtA[0, 0]:.4f}\\,I,\\qquad J^TJ = {T.latex_matrix(ex2.JtJ)},$$

so eq. (10) holds with $c = {iso2.c:.6f}$ (relative residual {iso2.residual:.1e}): the velocity
ellipsoid is a sphere of radius {ell2.radii[0]:.4f} {unit2} per unit tendon-speed norm.
Because it is a sphere, scaling it by $v_a / c = {Sv.v_a / iso2.c:.4f}$ gives exactly the inscribed ball
of $S_v$ — here the paper's two criteria (isotropy and a large $v_a$) point the same way.

**Which limits set $v_a$.** With $S_v = \\{{v : |(AJ^{{-1}}v)_i| \\le s_{{i0}}\\}}$ the distance of tendon $i$'s
facet pair is $h_i = s_{{i0}} / \\|(AJ^{{-1}})_i\\|$: {', '.join(f'$h_{i + 1} = {x:.4f}$' for i, x in enumerate(h))}.
Tendons 1–3 set $v_a$; tendon 4's cutting planes lie twice as far away, so a weaker limit on tendon 4
would not lower $v_a$ until $s_{{40}} < {PE.limit_keeping_va(h, d2.s_max, 3):.4f}$.

**The printed vertices are rounded.** They differ from the exact ones by up to {V.max_coordinate_difference:.1e}
per coordinate, inconsistently (p8's $z$ is printed 9.4282, the other vertices 9.4278; p2's $y$ −8.1649,
p6's 8.1646): read them as four significant digits.""")

# %%
F.show(F.ellipsoid_in_polytope_figure(ell2, Sv, unit2, V.sv_labels),
       "Not in the paper: the velocity manipulability ellipsoid of Example 2 (eq. 8, blue, a "
       f"sphere of radius c = {iso2.c:.4f} {unit2} for unit tendon-speed norm) inside S_v (green), "
       f"with the inscribed ball of radius v_a = {Sv.v_a:.4f} (orange, translucent).", "Figure R8")

# %% [markdown]
# ## 6. Beyond the paper: the design tools
#
# The paper checks a given design; libtendon's design tools also *search* for one. Below, NLopt
# finds the configuration of largest $v_a$ of Example 2's finger within its joint limits, and
# Ipopt finds pulley radii that make Example 1's routing isotropic — and reports when the radius
# bounds admit none.

# %%
best2 = PR.example2_best_configuration(seed, design=d2)
q_best, q_paper, q_lo, q_hi = best2.q, best2.q_paper, best2.q_min, best2.q_max
at_bound = [f"$q_{j + 1}$ at its {side} limit" for j, side in best2.joints_at_limit()]
limits_tex = ", ".join(f"${np.degrees(a):.0f}° \\le q_{j + 1} \\le {np.degrees(b):.0f}°$"
                       for j, (a, b) in enumerate(zip(q_lo, q_hi)))
deg3 = lambda q: "(" + ", ".join(f"{x:.2f}°" for x in np.degrees(q)) + ")"  # noqa: E731
T.md(f"""### 6.1 The best configuration of Example 2's finger (NLopt)

Within the joint limits of the design file,
{limits_tex},
NLopt's global search followed by a local polish ({best2.algorithm}, seed {best2.seed},
{best2.evaluations} evaluations of $v_a$) finds the **best configuration q = {deg3(q_best)}
with v<sub>a</sub> = {best2.v_a:.6f} {unit2}**, against {best2.v_a_at_paper_configuration:.6f} {unit2}
at the paper's configuration {deg3(q_paper)}: {best2.gain:+.4f} {unit2} ({best2.gain_percent:+.2f} %).
{('The optimum lies on the boundary: ' + ', '.join(at_bound) + '. ') if at_bound else ''}The abduction
angle $q_1$ only turns $S_v$ about the abduction axis, so $v_a$ does not depend on it (over
$q_1$'s range it varies by {PR.abduction_spread(d2, q_best):.1e} {unit2}); the optimiser's $q_1$ is one of many equally good
values, and only $q_2, q_3$ are meaningful.""")

# %%
T.table(["configuration", "q1 [deg]", "q2 [deg]", "q3 [deg]", f"v_a [{unit2}]"],
        [["paper (Example 2)", *[f"{x:.2f}" for x in np.degrees(q_paper)], f"{best2.v_a_at_paper_configuration:.6f}"],
         [f"best: {best2.algorithm}, seed {best2.seed}", *[f"{x:.2f}" for x in np.degrees(q_best)],
          f"{best2.v_a:.6f}"],
         ["difference", "(no effect)", *[f"{round(x, 2) + 0.0:+.2f}" for x in np.degrees(best2.q_change)[1:]],
          f"{best2.gain:+.6f}"]],
        caption=f"Table R7. Dexterous manipulating velocity v_a of Example 2's finger at the paper's "
                f"configuration and at the best configuration within the joint limits "
                f"({best2.evaluations} evaluations). q1 (abduction) does not change v_a.",
        css="beyond-config")

# %%
vmap2 = F.va_map(d2, points=41, pairs=[(1, 2)])
F.show(F.va_map_figure(vmap2, unit2, optimum=best2,
                       work_label="paper's q", width=4.6,
                       optimum_label=f"optimum (at q1 = {np.degrees(q_best[0]):.1f}°)"),
       f"Not in the paper: v_a of Example 2's finger over the joint limits of q2 and q3 "
       f"(41 × 41 grid, q1 held at the paper's {np.degrees(q_paper[0]):.0f}°). Circle: the paper's configuration; "
       f"diamond: NLopt's optimum (found at q1 = {np.degrees(q_best[0]):.1f}°, shown in this plane, where it has "
       f"the same v_a since v_a does not depend on q1); star: the best grid point.", "Figure R9")

# %%
iso1 = PR.example1_isotropic_radii(seed, k1=d_k1, k2=d_k2, bounds=tuple(radius_bounds))
A_new, t_new, c_new, check = iso1.A, iso1.tension_vector, iso1.c, iso1.check
ell_new = tendon.velocity_ellipsoid(A_new, J1)
T.md(f"""### 6.2 An isotropic radius set for Example 1's routing (Ipopt)

Keep Example 1's routing — the sign pattern of $A_{{k1}}$ and $A_{{k2}}$, its zeros fixed — and let
Ipopt choose the five pulley radii in [{radius_bounds[0]:g}, {radius_bounds[1]:g}] {d_k1.length_unit} so that
$c^2A^TA = J^TJ$ at θ = (30°, 135°) with a strictly positive tension vector (margin
min t / mean t ≥ 0.05), as close as possible to the radii of $A_{{k2}}$ (which are not isotropic:
residual {iso1.A_k2_residual:.3f}). From {iso1.n_starts} starts (seed {iso1.seed}; Ipopt
{iso1.solver_status}) it returns **{'an isotropic set' if iso1.feasible else 'no isotropic set'}**:

$$A = {T.latex_matrix(A_new)},\\qquad c = {c_new:.6f}\\ \\text{{{unit1} per unit tendon-speed norm}},
\\qquad \\text{{relative residual}} = {T.latex_sci(iso1.residual)}.$$

**Independent check** (numpy, from the returned A and c):

$$c^2A^TA = {T.latex_matrix(check.lhs)},\\qquad J^TJ = {T.latex_matrix(check.JtJ)},\\qquad
\\frac{{\\|c^2A^TA - J^TJ\\|_F}}{{\\|J^TJ\\|_F}} = {T.latex_sci(check.residual)};$$

tension vector $t = {T.vec(t_new)}$ (all positive, margin {iso1.tension_margin:.3f}) with
$\\|A^Tt\\|_\\infty = {T.latex_sci(check.At_t)}$. Verdict: **{'passes' if check.passes else 'FAILS'}** the check
c²AᵀA = JᵀJ to 1e-8 with a positive tension vector. $A_{{k1}}$ (c = {iso_k1.c:.4f}) is another isotropic
set of the same routing: isotropic sets are not unique, and this one has radii closer to $A_{{k2}}$'s.""")

# %%
T.table(["pulley (tendon, joint)", f"A_k1 [{d_k1.length_unit}]", f"A_k2 (nominal) [{d_k1.length_unit}]",
         f"Ipopt set [{d_k1.length_unit}]"],
        [[e, f"{d_k1.A.flat[k]:.4f}", f"{d_k2.A.flat[k]:.4f}", f"{A_new.flat[k]:.4f}"] for e, k in PR.pulleys(d_k1.A)]
        + [["c", f"{iso_k1.c:.4f}", f"{iso_k2.c:.4f} (least squares)", f"{c_new:.4f}"],
           ["isotropy residual", f"{iso_k1.residual:.1e}", f"{iso_k2.residual:.1e}", f"{iso1.check_residual:.1e}"]],
        caption=f"Table R8. Signed pulley radii (entries of A) of the paper's two structures and of the "
                f"isotropic set found by Ipopt (radii in [{radius_bounds[0]:g}, {radius_bounds[1]:g}] "
                f"{d_k1.length_unit}, seed {iso1.seed}, {iso1.n_starts} starts).", css="beyond-radii")

# %%
F.show(F.ellipse_figure([("A_k1 (paper)", ell_k1), ("A_k2 (paper)", ell_k2), ("Ipopt set", ell_new)], unit1),
       "Not in the paper: velocity ellipses (eq. 8) of Example 1 at θ = (30°, 135°) for the paper's "
       f"structures and the Ipopt radius set: a circle of radius c = {c_new:.4f} {unit1}, so isotropic, "
       f"like A_k1's (radius {iso_k1.c:.4f}).", "Figure R10")

# %%
tight = PR.example1_tight_bounds(seed, k1=d_k1, bounds=tuple(tight_bounds))
T.md(f"""### 6.3 Radius bounds that admit no isotropic set

With every radius in [{tight_bounds[0]:g}, {tight_bounds[1]:g}] {d_k1.length_unit} the tool reports
**{'infeasible' if not tight.feasible else 'FEASIBLE (unexpected)'}** and returns no radius set:

<blockquote>{tight.message}</blockquote>

Since c absorbs the scale of the radii, only their ratios matter: these bounds allow ratios up to
{tight.max_ratio:.2f}, while $A_{{k1}}$'s are 2. Independent evidence: over a grid of
{tight.grid_points}⁵ radius sets in the bounds (tension ignored) the smallest residual,
with the best c for each set, is {tight.grid_smallest_residual:.3e} — no lower than Ipopt's
{tight.residual:.3e}.""")

# %%
from tendon.reporting import forces as FC

force2 = FC.force_side(d2, t_max=[10.0] * 4, t_min=[1.0] * 4, unit="N")
closed2 = FC.example2_closed_form(force2)
T.md(f"""### 6.4 Example 2's force polytope (tensions in [1, 10] N)

Not in the paper, which treats velocities only: with every tendon's tension between 1 and 10 N,
the forces the tip of Example 2's finger can exert at θ = (90°, 45°, 135°) form
$F = \\{{f : J^Tf = A^Tt,\\ 1 \\le t_i \\le 10\\}}$. The torques $A^Tt$ fill
$4.5\\sum_i[-1, 1]\\,a_i$ (the rows $a_i$ form a regular tetrahedron and sum to 0), a rhombic
dodecahedron; $J = -(10/\\sqrt2)I$ scales it to F. Computed: {len(force2.F.vertices)} vertices,
{len(force2.F.offsets)} facets, dexterous force f<sub>a</sub> = {force2.F.f_a:.6f} N (the force the
tip exerts in every direction), f<sub>max</sub> = {force2.F.f_max:.6f} N; the closed forms
(libtendon/docs/force.md) {'agree' if all(r.agrees for r in closed2) else 'DO NOT agree'}.""")

# %%
F.show(FC.force_figure(force2), "Not in the paper: Example 2's force polytope F for tensions in "
       f"[1, 10] N (left) with the ball of radius f_a = 27√2/20 = {force2.F.f_a:.4f} N, beside its "
       f"fingertip velocity polytope S_v (right, figure 6) with the ball of radius v_a.", "Figure R11")

# %%
FC.closed_form_table(closed2, "N", caption="Table R9. Example 2's force polytope (t in [1, 10] N): "
                     "computed against the closed form of the rhombic dodecahedron.")

# %%
T.md(f"<p class='note'>Generated by libtendon {tendon.__version__} from the designs "
     f"{', '.join(T.design_name(d.source) for d in (d_k1, d_k2, d2))}; printed values from "
     f"{printed_values}.</p>")
