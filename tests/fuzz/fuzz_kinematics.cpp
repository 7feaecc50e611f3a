// Fuzz target: kinematics (task dimension, Jacobian, tip position, joint
// positions) of the planar, finger3 and DH models, plus invalid models.
#include "fuzz_common.hpp"

#include <cstring>

using namespace fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    tendon_kinematics kin;
    kin.model = in.range(0, 4);  // 0 and 4 are not models
    kin.n_joints = kin.model == TENDON_MODEL_FINGER3 && in.flag() ? 3 : in.range(-1, 8);
    if (in.byte() == 0xff) kin.n_joints = 65;
    const int n = kin.n_joints > 0 ? kin.n_joints : 1;
    std::vector<double> params(static_cast<size_t>(4) * (n > 64 ? 65 : n));
    for (double &x : params) x = in.value();
    kin.params = in.byte() == 0xff ? nullptr : params.data();
    std::vector<double> q(static_cast<size_t>(n > 64 ? 65 : n));
    for (double &x : q) x = in.value();

    tendon_error err{};
    int d = -1;
    int rc = tendon_task_dim(&kin, &d, &err);
    check_status(rc, err, "tendon_task_dim");
    if (rc != TENDON_OK) return 0;
    FUZZ_CHECK(d == (kin.model == TENDON_MODEL_PLANAR ? 2 : 3), "task dim %d", d);

    std::vector<double> J(static_cast<size_t>(d) * n + 1, -7.0), p(static_cast<size_t>(d) + 1, -7.0);
    rc = tendon_jacobian(&kin, q.data(), J.data(), &err);
    check_status(rc, err, "tendon_jacobian");
    const int rc2 = tendon_tip_position(&kin, q.data(), p.data(), &err);
    check_status(rc2, err, "tendon_tip_position");
    FUZZ_CHECK(rc == rc2, "jacobian %d vs tip %d", rc, rc2);
    // The joint positions: the same checks as the tip, a NULL output refused,
    // and their last row the tip's bits.
    std::vector<double> pts(static_cast<size_t>(d) * (n + 1) + 1, -7.0);
    const int rc3 = tendon_joint_positions(&kin, q.data(), pts.data(), &err);
    check_status(rc3, err, "tendon_joint_positions");
    FUZZ_CHECK(rc3 == rc2, "joint positions %d vs tip %d", rc3, rc2);
    const int rc4 = tendon_joint_positions(&kin, q.data(), nullptr, &err);
    check_status(rc4, err, "tendon_joint_positions");
    FUZZ_CHECK(rc4 == TENDON_E_NULL_ARGUMENT, "NULL points (valid model): %d", rc4);
    if (rc != TENDON_OK) return 0;
    FUZZ_CHECK(std::memcmp(pts.data() + static_cast<size_t>(d) * n, p.data(), sizeof(double) * d) == 0,
               "model %d: the last joint-position row is not the tip", kin.model);
    FUZZ_CHECK(pts[static_cast<size_t>(d) * (n + 1)] == -7.0, "joint positions wrote past (n+1) x d");
    for (int k = 0; k < d; ++k)
        FUZZ_CHECK(pts[k] == 0.0, "model %d: joint 1 is not at the origin", kin.model);
    const int np = kin.model == TENDON_MODEL_PLANAR ? n : kin.model == TENDON_MODEL_FINGER3 ? 3 : 4 * n;
    // Finite lengths and angles give finite outputs (each term is a length
    // times sines and cosines; at most 64 of them add up).
    if (all_finite(params.data(), static_cast<size_t>(np)) && all_finite(q.data(), static_cast<size_t>(n))) {
        check_finite(J.data(), static_cast<size_t>(d) * n, "J");
        check_finite(p.data(), static_cast<size_t>(d), "p");
        check_finite(pts.data(), static_cast<size_t>(d) * (n + 1), "joint positions");
    }
    check_no_nan(J.data(), static_cast<size_t>(d) * n, "J");
    check_no_nan(p.data(), static_cast<size_t>(d), "p");
    check_no_nan(pts.data(), static_cast<size_t>(d) * (n + 1), "joint positions");

    // The Jacobian is the derivative of the tip position: central differences,
    // for moderate inputs only (|values| <= 64, where they are accurate).
    bool moderate = true;
    for (int k = 0; k < np; ++k) moderate = moderate && std::abs(params[k]) <= 64;
    for (int k = 0; k < n; ++k) moderate = moderate && std::abs(q[k]) <= 64;
    if (!moderate) return 0;
    double scale = 1.0;
    for (int k = 0; k < np; ++k) scale += std::abs(params[k]);
    const double h = 1e-6;
    std::vector<double> qp(q), pp(static_cast<size_t>(d)), pm(static_cast<size_t>(d));
    for (int j = 0; j < n; ++j) {
        qp = q;
        qp[j] = q[j] + h;
        tendon_tip_position(&kin, qp.data(), pp.data(), &err);
        qp[j] = q[j] - h;
        tendon_tip_position(&kin, qp.data(), pm.data(), &err);
        for (int k = 0; k < d; ++k) {
            const double fd = (pp[k] - pm[k]) / (2 * h);
            FUZZ_CHECK(std::abs(fd - J[static_cast<size_t>(k) * n + j]) <= 1e-5 * scale,
                       "model %d: dp[%d]/dq[%d] = %.12g but J = %.12g", kin.model, k, j, fd,
                       J[static_cast<size_t>(k) * n + j]);
        }
    }
    return 0;
}
