# Example 2 of the paper (paper_example2.yaml) as a MuJoCo model: the same
# finger with spatial tendons wrapping pulleys of the paper's radii
# (mujoco/paper_example2_spatial.xml, its geometry in libtendon/docs/mujoco.md).
# A(q) = -dL/dq and J(q) are MuJoCo's at each configuration; in the joint
# ranges A is the paper's structure matrix. Limits as paper_example2.yaml;
# the joint limits are the model's ranges (the same 45..135, 10..80, 30..150 deg).
name: "Paper example 2, MuJoCo spatial tendons"
units: {length: mm, time: s}
kinematics: {model: mujoco, file: mujoco/paper_example2_spatial.xml, site: tip, joints: [j1, j2, j3]}
structure_matrix: {from: mujoco, tendons: [s1, s2, s3, s4]}
configuration: {unit: deg, q: [90, 45, 135]}
limits:
  s_max: [2, 2, 2, 4]
independent: [0, 1, 2]
tension_limits: {unit: N, t_min: 1, t_max: 10}
