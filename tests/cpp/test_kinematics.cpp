// Jacobians against the paper's values, finite differences of the tip
// position, and agreement between the three models where they coincide.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <random>

namespace {

std::vector<double> jac(const tendon_kinematics &k, const std::vector<double> &q, int d) {
    std::vector<double> J(d * k.n_joints);
    tendon_error e{};
    EXPECT_EQ(tendon_jacobian(&k, q.data(), J.data(), &e), TENDON_OK) << e.message;
    return J;
}

TEST(Kinematics, Example1JtJIs50I) {
    tendon_kinematics k{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    auto J = jac(k, paper::ex1_q, 2);
    const double g00 = J[0] * J[0] + J[2] * J[2], g11 = J[1] * J[1] + J[3] * J[3];
    const double g01 = J[0] * J[1] + J[2] * J[3];
    EXPECT_NEAR(g00, 50.0, 1e-12);
    EXPECT_NEAR(g11, 50.0, 1e-12);
    EXPECT_NEAR(g01, 0.0, 1e-12);
}

TEST(Kinematics, Example2JacobianIsMinusScaledIdentity) {
    tendon_kinematics k{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    auto J = jac(k, paper::ex2_q, 3);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(J[i * 3 + j], i == j ? -10 / paper::s2 : 0.0, 1e-12);
}

void expect_fd(const tendon_kinematics &k, int d, std::mt19937 &rng) {
    std::uniform_real_distribution<double> U(-3, 3);
    const int n = k.n_joints;
    std::vector<double> q(n);
    for (double &x : q) x = U(rng);
    auto J = jac(k, q, d);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        std::vector<double> qp = q, qm = q, pp(d), pm(d);
        qp[j] += h;
        qm[j] -= h;
        tendon_tip_position(&k, qp.data(), pp.data(), nullptr);
        tendon_tip_position(&k, qm.data(), pm.data(), nullptr);
        for (int i = 0; i < d; ++i) EXPECT_NEAR(J[i * n + j], (pp[i] - pm[i]) / (2 * h), 1e-6);
    }
}

TEST(Kinematics, FiniteDifferencesAllModels) {
    std::mt19937 rng(7);
    const std::vector<double> l5 = {3, 2.5, 2, 1.5, 1};
    const std::vector<double> dh4 = {0, paper::kPi / 2, 0, 0, 4, 0, 0, 0, 3, 0, 0, 0.2, 2, 0, 0.5, 0};
    for (int rep = 0; rep < 5; ++rep) {
        expect_fd({TENDON_MODEL_PLANAR, 5, l5.data()}, 2, rng);
        expect_fd({TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()}, 3, rng);
        expect_fd({TENDON_MODEL_DH, 4, dh4.data()}, 3, rng);
    }
}

TEST(Kinematics, Finger3EqualsItsDHTable) {
    const double l1 = 10 / paper::s2, l2 = 10, l3 = 10 / paper::s2;
    const std::vector<double> dh = {l1, paper::kPi / 2, 0, 0, l2, 0, 0, 0, l3, 0, 0, 0};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-3, 3);
    for (int rep = 0; rep < 10; ++rep) {
        std::vector<double> q = {U(rng), U(rng), U(rng)};
        auto a = jac({TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()}, q, 3);
        auto b = jac({TENDON_MODEL_DH, 3, dh.data()}, q, 3);
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
    }
}

TEST(Kinematics, PlanarEqualsFlatDH) {
    const std::vector<double> l = {10, 10 / paper::s2};
    const std::vector<double> dh = {l[0], 0, 0, 0, l[1], 0, 0, 0};
    auto a = jac({TENDON_MODEL_PLANAR, 2, l.data()}, paper::ex1_q, 2);
    auto b = jac({TENDON_MODEL_DH, 2, dh.data()}, paper::ex1_q, 3);
    for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(a[j], b[j], 1e-12);
        EXPECT_NEAR(a[2 + j], b[2 + j], 1e-12);
        EXPECT_NEAR(b[4 + j], 0.0, 1e-12);  // no motion out of the plane
    }
}

}  // namespace
