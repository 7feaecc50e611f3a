/* Example 2 of the paper, in C: the fingertip velocity polytope of the
 * spatial 3-DOF finger and its dexterous manipulating velocity v_a.
 * Line for line the same as 01_velocity_polytope.py. */
#include <math.h>
#include <stdio.h>
#include <tendon/tendon.h>

int main(void) {
    const double s3 = sqrt(3.0), s6 = sqrt(6.0), l = 10.0 / sqrt(2.0), pi = 3.14159265358979323846;
    const double A[12] = {3 * s6 / 4, 0, 0, -s6 / 4, s3, 0, -s6 / 4, -s3 / 2, 1.5, -s6 / 4, -s3 / 2, -1.5};
    const double lengths[3] = {l, 10.0, l}, q[3] = {pi / 2, pi / 4, 3 * pi / 4};
    const double s_max[4] = {2, 2, 2, 4};
    tendon_error err;
    tendon_kinematics kin = {TENDON_MODEL_FINGER3, 3, lengths};
    double J[9];
    if (tendon_jacobian(&kin, q, J, &err) != TENDON_OK) return fprintf(stderr, "%s\n", err.message), 1;

    double V[32 * 3], N[8 * 3], b[8];
    int start[9], incid[8 * 32];
    tendon_polytope P = {32, 8, 8 * 32, V, N, b, start, incid};
    if (tendon_velocity_polytope(4, 3, A, 3, J, NULL, s_max, NULL, &P, &err) != TENDON_OK)
        return fprintf(stderr, "%s\n", err.message), 1;
    printf("%d vertices, %d facets, v_a = %.6f, v_max = %.6f\n", P.n_vertices, P.n_facets,
           P.inscribed_radius, P.max_speed);
    return 0;
}
