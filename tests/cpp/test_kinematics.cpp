// Jacobians against the paper's values, finite differences of the tip
// position, agreement between the three models where they coincide, and the
// joint positions against hand-computed ones.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <cstring>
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

// Joints and tip of a model at q, (n + 1) x d, checked against hand-computed
// points; the tip row must be tendon_tip_position's bits.
void expect_joint_positions(const tendon_kinematics &k, const std::vector<double> &q, int d,
                            const std::vector<double> &expected) {
    const int n = k.n_joints;
    std::vector<double> pts(size_t(n + 1) * d, -7.0), tip(d, -7.0);
    tendon_error e{};
    ASSERT_EQ(tendon_joint_positions(&k, q.data(), pts.data(), &e), TENDON_OK) << e.message;
    ASSERT_EQ(tendon_tip_position(&k, q.data(), tip.data(), &e), TENDON_OK) << e.message;
    ASSERT_EQ(expected.size(), pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        EXPECT_NEAR(pts[i], expected[i], 1e-12) << "point " << i / d << ", coordinate " << i % d;
    EXPECT_EQ(std::memcmp(pts.data() + size_t(n) * d, tip.data(), sizeof(double) * d), 0);
}

TEST(Kinematics, JointPositionsOfAPlanarChain) {
    // Links 3, 2, 1 at absolute angles 90, 0 and 90 degrees.
    const std::vector<double> l = {3, 2, 1};
    const double h = paper::kPi / 2;
    expect_joint_positions({TENDON_MODEL_PLANAR, 3, l.data()}, {h, -h, h}, 2, {0, 0, 0, 3, 2, 3, 2, 4});
}

TEST(Kinematics, JointPositionsOfFinger3) {
    // Abducted by 90 degrees (the finger lies along y), link 2 straight up,
    // link 3 level: the flexion joints at y = 2 and (y, z) = (2, 3), the tip 4 beyond.
    const std::vector<double> l = {2, 3, 4};
    expect_joint_positions({TENDON_MODEL_FINGER3, 3, l.data()},
                           {paper::kPi / 2, paper::kPi / 2, -paper::kPi / 2}, 3,
                           {0, 0, 0, 0, 2, 0, 0, 2, 3, 0, 6, 3});
}

TEST(Kinematics, JointPositionsOfADHChain) {
    // Row 1 lifts frame 1 by d = 1 and tilts its z axis to x (q1 = 90 deg,
    // alpha = 90 deg); link 2 runs 2 along x1 = y; joint 3 (q3 = 90 deg) turns
    // link 3 to y1 = z: joints at 0, (0, 0, 1), (0, 2, 1), the tip at (0, 2, 4).
    const std::vector<double> dh = {0, paper::kPi / 2, 1, 0, 2, 0, 0, 0, 3, 0, 0, 0};
    expect_joint_positions({TENDON_MODEL_DH, 3, dh.data()}, {paper::kPi / 2, 0, paper::kPi / 2}, 3,
                           {0, 0, 0, 0, 0, 1, 0, 2, 1, 0, 2, 4});
}

TEST(Kinematics, JointPositionsTipIsTheTipPositionEverywhere) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-3, 3);
    const std::vector<double> l5 = {3, 2.5, 2, 1.5, 1};
    const std::vector<double> dh4 = {0, paper::kPi / 2, 0, 0, 4, 0, 0, 0, 3, 0, 0, 0.2, 2, 0, 0.5, 0};
    const tendon_kinematics models[] = {{TENDON_MODEL_PLANAR, 5, l5.data()},
                                        {TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()},
                                        {TENDON_MODEL_DH, 4, dh4.data()}};
    for (const tendon_kinematics &k : models)
        for (int rep = 0; rep < 50; ++rep) {
            const int d = k.model == TENDON_MODEL_PLANAR ? 2 : 3;
            std::vector<double> q(k.n_joints), pts(size_t(k.n_joints + 1) * d), tip(d);
            for (double &x : q) x = U(rng);
            ASSERT_EQ(tendon_joint_positions(&k, q.data(), pts.data(), nullptr), TENDON_OK);
            ASSERT_EQ(tendon_tip_position(&k, q.data(), tip.data(), nullptr), TENDON_OK);
            EXPECT_EQ(std::memcmp(pts.data() + size_t(k.n_joints) * d, tip.data(), sizeof(double) * d), 0);
        }
}

TEST(Kinematics, JointPositionsRejectWhatTheTipPositionRejects) {
    const std::vector<double> l = {1, 1}, nan_l = {1, NAN};
    const std::vector<double> q = {0.1, 0.2}, nan_q = {0.1, INFINITY};
    double out[6];
    const tendon_kinematics good{TENDON_MODEL_PLANAR, 2, l.data()};
    const tendon_kinematics cases[] = {{TENDON_MODEL_PLANAR, 2, nan_l.data()},
                                       {TENDON_MODEL_PLANAR, 65, l.data()},
                                       {TENDON_MODEL_FINGER3, 2, l.data()},
                                       {7, 2, l.data()},
                                       {TENDON_MODEL_DH, 2, nullptr}};
    auto same = [&](const tendon_kinematics *k, const double *qq, double *p) {
        tendon_error a{}, b{};
        const int ra = tendon_joint_positions(k, qq, p, &a), rb = tendon_tip_position(k, qq, p, &b);
        EXPECT_NE(ra, TENDON_OK);
        EXPECT_EQ(ra, rb);
        EXPECT_STREQ(a.message, b.message);
    };
    for (const tendon_kinematics &k : cases) same(&k, q.data(), out);
    same(nullptr, q.data(), out);
    same(&good, nullptr, out);
    same(&good, nan_q.data(), out);
    EXPECT_STATUS(tendon_joint_positions(&good, q.data(), nullptr, err), TENDON_E_NULL_ARGUMENT,
                  "points is NULL");
    EXPECT_STATUS(tendon_joint_positions(&good, nan_q.data(), out, err), TENDON_E_NOT_FINITE, "q[1] = inf");
}

}  // namespace
