# A design that cannot be fully controlled: every tendon pulls joint 1 the same
# way, so no internal tension keeps all three taut.
name: "Uncontrollable 2-DOF finger (all tendons flex joint 1)"
units: {length: mm, time: s}
kinematics:
  model: planar
  lengths: [10, 7]
configuration: {unit: deg, q: [30, 60]}
structure_matrix:
  - [2, 0]
  - [2, 2]
  - [2, -2]
limits:
  s_max: [1, 1, 1]
