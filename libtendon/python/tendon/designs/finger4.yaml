# A 4-joint finger (abduction + three flexions, like a human index finger)
# moving its tip in 3-D, driven by 5 tendons in pseudo-triangular routing.
# Kinematics by standard DH rows [a, alpha, d, theta0]; one-way limits on the
# last tendon are asymmetric. Tensions: at least 1 N on every tendon (kept
# taut), at most 40 N on the proximal tendons and 25 N on the distal ones.
name: "4-joint finger, 5 tendons"
units: {length: mm, time: s}
kinematics:
  model: dh
  angle_unit: deg
  table:
    - [2, 90, 0, 0]
    - [40, 0, 0, 0]
    - [25, 0, 0, 0]
    - [18, 0, 0, 0]
configuration: {unit: deg, q: [5, 30, 40, 25]}
structure_matrix:
  - [6, 0, 0, 0]
  - [-4, 7, 0, 0]
  - [-4, -5, 5, 0]
  - [-4, -5, -4, 4]
  - [-4, -5, -4, -4]
limits:
  s_min: [-40, -40, -40, -40, -30]
  s_max: [40, 40, 40, 40, 60]
joint_limits: {unit: deg, lower: [-20, 0, 0, 0], upper: [20, 90, 100, 80]}
tension_limits: {unit: N, t_min: 1, t_max: [40, 40, 30, 25, 25]}
