# Example 1 of the paper (figure 2): the same finger and routing with radius
# set A_k2, which is not isotropic at theta = (30, 135) deg.
name: "Paper example 1, structure A_k2 (not isotropic)"
units: {length: mm, time: s}
kinematics:
  model: planar
  lengths: [10, 10/sqrt(2)]
configuration: {unit: deg, q: [30, 135]}
structure_matrix:
  - [2.4, 0]
  - [-2.5, 2]
  - [-1.5, -2.5]
limits:
  s_max: [1, 1, 1]
joint_limits: {unit: deg, lower: [-30, 10], upper: [90, 170]}
