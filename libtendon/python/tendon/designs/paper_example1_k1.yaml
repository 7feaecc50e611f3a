# Example 1 of the paper (figure 2): planar 2-DOF finger driven by 3 tendons,
# structure A_k1, isotropic at theta = (30, 135) deg with c = 2.5.
name: "Paper example 1, structure A_k1 (isotropic)"
units: {length: mm, time: s}
kinematics:
  model: planar
  lengths: [10, 10/sqrt(2)]
configuration: {unit: deg, q: [30, 135]}
structure_matrix:
  - [4/sqrt(3), 0]
  - [-2/sqrt(3), 2]
  - [-2/sqrt(3), -2]
limits:
  s_max: [1, 1, 1]
joint_limits: {unit: deg, lower: [-30, 10], upper: [90, 170]}
