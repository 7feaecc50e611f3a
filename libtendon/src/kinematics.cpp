// Fingertip kinematics: tip position, joint positions and velocity Jacobian
// of the three finger models (planar chain of Example 1, the 3-DOF finger of Example 2,
// and a Denavit-Hartenberg revolute chain for anything else).
#include "kinematics.hpp"

namespace tendon {

void check_kinematics(const tendon_kinematics *kin) {
    require_ptr(kin, "kinematics");
    const int n = kin->n_joints;
    switch (kin->model) {
        case TENDON_MODEL_PLANAR:
            if (n < 1 || n > 64)
                fail(TENDON_E_DIMENSION, format("planar chain has n_joints = %d; expected 1..64", n));
            require_ptr(kin->params, "kinematics.params (link lengths)");
            require_finite(kin->params, n, "link length");
            break;
        case TENDON_MODEL_FINGER3:
            if (n != 3)
                fail(TENDON_E_DIMENSION,
                     format("the 3-DOF finger model has 3 joints, got n_joints = %d", n));
            require_ptr(kin->params, "kinematics.params (link lengths)");
            require_finite(kin->params, 3, "link length");
            break;
        case TENDON_MODEL_DH:
            if (n < 1 || n > 64)
                fail(TENDON_E_DIMENSION, format("DH chain has n_joints = %d; expected 1..64", n));
            require_ptr(kin->params, "kinematics.params (DH table)");
            require_finite(kin->params, 4 * n, "DH", 4);
            break;
        default:
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("kinematics.model = %d is not a tendon_model (1 planar, 2 finger3, 3 dh)",
                        kin->model));
    }
}

int task_dim(const tendon_kinematics &kin) { return kin.model == TENDON_MODEL_PLANAR ? 2 : 3; }

namespace {

// Each model writes what is asked of it: the tip p (d), the Jacobian J
// (d x n, row-major) and the joint axes' origins `joints` (n x d, row-major);
// any of them may be NULL. The tip comes from the same arithmetic whatever
// else is asked, so tendon_joint_positions' last row is tendon_tip_position.
void planar(const tendon_kinematics &kin, const double *q, double *p, double *J, double *joints) {
    const int n = kin.n_joints;
    const double *l = kin.params;
    // Absolute link angles phi_k = q_0 + ... + q_k; the tip is the sum of links.
    double phi = 0.0, px = 0.0, py = 0.0;
    double cs[64][2];
    for (int k = 0; k < n; ++k) {
        if (joints) {  // joint k sits where links 0..k-1 end
            joints[2 * k] = px;
            joints[2 * k + 1] = py;
        }
        phi += q[k];
        cs[k][0] = l[k] * std::cos(phi);
        cs[k][1] = l[k] * std::sin(phi);
        px += cs[k][0];
        py += cs[k][1];
    }
    if (p) {
        p[0] = px;
        p[1] = py;
    }
    if (J) {
        // Column j: the links from j outward, rotated by 90 degrees.
        double sx = 0.0, sy = 0.0;
        for (int j = n - 1; j >= 0; --j) {
            sx += cs[j][0];
            sy += cs[j][1];
            J[0 * n + j] = -sy;
            J[1 * n + j] = sx;
        }
    }
}

// Eq. (21) of the paper with the digest's fix of row 2, column 1.
void finger3(const tendon_kinematics &kin, const double *q, double *p, double *J, double *joints) {
    const double l1 = kin.params[0], l2 = kin.params[1], l3 = kin.params[2];
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
    const double r = l1 + l2 * c2 + l3 * c23;  // distance of the tip from the abduction axis
    const double h = l2 * s2 + l3 * s23;       // height of the tip along it
    if (p) {
        p[0] = r * c1;
        p[1] = r * s1;
        p[2] = h;
    }
    if (joints) {
        // Abduction at the base, the first flexion l1 out along the abducted
        // link, the second where link 2 ends.
        const double r3 = l1 + l2 * c2;
        const double rows[3][3] = {{0.0, 0.0, 0.0}, {l1 * c1, l1 * s1, 0.0}, {r3 * c1, r3 * s1, l2 * s2}};
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) joints[3 * i + k] = rows[i][k];
    }
    if (J) {
        // Entry by entry: a copy from a local array reads 16 bytes over two
        // 8-byte stores, which the CPU cannot forward (a stall per copy).
        J[0] = -r * s1;
        J[1] = -h * c1;
        J[2] = -l3 * s23 * c1;
        J[3] = r * c1;
        J[4] = -h * s1;
        J[5] = -l3 * s1 * s23;
        J[6] = 0.0;
        J[7] = l2 * c2 + l3 * c23;
        J[8] = l3 * c23;
    }
}

// Standard (distal) DH: T_i = Rz(q_i + theta0_i) Tz(d_i) Tx(a_i) Rx(alpha_i);
// joint i turns about z_{i-1}; the fingertip is the origin of frame n.
void dh(const tendon_kinematics &kin, const double *q, double *p, double *J, double *joints) {
    const int n = kin.n_joints;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d o = Eigen::Vector3d::Zero();
    Eigen::Vector3d z[64], org[64];  // n <= 64 (check_kinematics); no heap use in maps
    for (int i = 0; i < n; ++i) {
        z[i] = R.col(2);
        org[i] = o;
        const double a = kin.params[4 * i + 0], alpha = kin.params[4 * i + 1];
        const double d = kin.params[4 * i + 2], th = q[i] + kin.params[4 * i + 3];
        const double ct = std::cos(th), st = std::sin(th), ca = std::cos(alpha), sa = std::sin(alpha);
        Eigen::Matrix3d Ri;
        Ri << ct, -st * ca, st * sa,  //
            st, ct * ca, -ct * sa,    //
            0.0, sa, ca;
        o += R * Eigen::Vector3d(a * ct, a * st, d);
        R = R * Ri;
    }
    if (p)
        for (int k = 0; k < 3; ++k) p[k] = o[k];
    if (joints)  // joint i turns about z_{i-1} through frame i-1's origin
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) joints[3 * i + k] = org[i][k];
    if (J)
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d col = z[i].cross(o - org[i]);
            for (int k = 0; k < 3; ++k) J[k * n + i] = col[k];
        }
}

}  // namespace

void evaluate_kinematics(const tendon_kinematics &kin, const double *q, double *p, double *J,
                         double *joints) {
    switch (kin.model) {
        case TENDON_MODEL_PLANAR: planar(kin, q, p, J, joints); break;
        case TENDON_MODEL_FINGER3: finger3(kin, q, p, J, joints); break;
        default: dh(kin, q, p, J, joints); break;
    }
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_task_dim(const tendon_kinematics *kin, int *d, tendon_error *err) {
    return guard(err, [&] {
        check_kinematics(kin);
        require_ptr(d, "d");
        *d = task_dim(*kin);
    });
}

TENDON_API int tendon_jacobian(const tendon_kinematics *kin, const double *q, double *J,
                               tendon_error *err) {
    return guard(err, [&] {
        check_kinematics(kin);
        require_ptr(q, "q");
        require_ptr(J, "J");
        require_finite(q, kin->n_joints, "q");
        evaluate_kinematics(*kin, q, nullptr, J);
    });
}

TENDON_API int tendon_tip_position(const tendon_kinematics *kin, const double *q, double *p,
                                   tendon_error *err) {
    return guard(err, [&] {
        check_kinematics(kin);
        require_ptr(q, "q");
        require_ptr(p, "p");
        require_finite(q, kin->n_joints, "q");
        evaluate_kinematics(*kin, q, p, nullptr);
    });
}

TENDON_API int tendon_joint_positions(const tendon_kinematics *kin, const double *q,
                                      double *points, tendon_error *err) {
    return guard(err, [&] {
        check_kinematics(kin);
        require_ptr(q, "q");
        require_ptr(points, "points");
        require_finite(q, kin->n_joints, "q");
        const int n = kin->n_joints;
        evaluate_kinematics(*kin, q, points + n * task_dim(*kin), nullptr, points);
    });
}

}  // extern "C"
