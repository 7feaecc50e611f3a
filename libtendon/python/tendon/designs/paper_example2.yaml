# Example 2 of the paper (figure 5): spatial 3-DOF finger (joint 1 abduction,
# joints 2-3 flexion) driven by 4 tendons, at theta = (90, 45, 135) deg.
# The structure matrix is the digest's reconstruction, which reproduces the
# twelve vertices of figure 6; tendon limits s_i0 = 2 (i = 1..3), s_40 = 4.
# Tensions 1..10 N on every tendon (not in the paper; libtendon/docs/force.md
# derives the force polytope in closed form).
name: "Paper example 2, spatial 3-DOF finger"
units: {length: mm, time: s}
kinematics:
  model: finger3
  lengths: [10/sqrt(2), 10, 10/sqrt(2)]
configuration: {unit: deg, q: [90, 45, 135]}
structure_matrix:
  - [3*sqrt(6)/4, 0, 0]
  - [-sqrt(6)/4, sqrt(3), 0]
  - [-sqrt(6)/4, -sqrt(3)/2, 3/2]
  - [-sqrt(6)/4, -sqrt(3)/2, -3/2]
limits:
  s_max: [2, 2, 2, 4]
independent: [0, 1, 2]
joint_limits: {unit: deg, lower: [45, 10, 30], upper: [135, 80, 150]}
tension_limits: {unit: N, t_min: 1, t_max: 10}
