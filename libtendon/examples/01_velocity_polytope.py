"""Example 2 of the paper, in Python: the fingertip velocity polytope of the
spatial 3-DOF finger and its dexterous manipulating velocity v_a.
Line for line the same as 01_velocity_polytope.c."""
import numpy as np

import tendon

s3, s6, l = np.sqrt(3), np.sqrt(6), 10 / np.sqrt(2)
A = [[3 * s6 / 4, 0, 0], [-s6 / 4, s3, 0], [-s6 / 4, -s3 / 2, 1.5], [-s6 / 4, -s3 / 2, -1.5]]
lengths, q = [l, 10.0, l], [np.pi / 2, np.pi / 4, 3 * np.pi / 4]
s_max = [2, 2, 2, 4]
J = tendon.finger3_jacobian(lengths, q)
P = tendon.velocity_polytope(A, J, s_max)
print(f"{len(P.vertices)} vertices, {len(P.offsets)} facets, v_a = {P.v_a:.6f}, v_max = {P.v_max:.6f}")
