// Ellipsoid and isotropy: Example 1 (A_k1 isotropic with c = 2.5, A_k2 not)
// and Example 2 (A^T A = 4.5 I, so isotropic there too).
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>

namespace {

std::vector<double> jac(int model, const std::vector<double> &l, const std::vector<double> &q, int d) {
    tendon_kinematics k{model, int(q.size()), l.data()};
    std::vector<double> J(d * q.size());
    EXPECT_EQ(tendon_jacobian(&k, q.data(), J.data(), nullptr), TENDON_OK);
    return J;
}

TEST(Isotropy, Example1) {
    auto J = jac(TENDON_MODEL_PLANAR, paper::ex1_lengths, paper::ex1_q, 2);
    tendon_isotropy_result r{};
    ASSERT_EQ(tendon_isotropy(3, 2, paper::A_k1.data(), 2, J.data(), nullptr, &r, nullptr), TENDON_OK);
    EXPECT_TRUE(r.isotropic);
    EXPECT_NEAR(r.c, 2.5, 1e-12);
    EXPECT_LT(r.residual, 1e-14);
    ASSERT_EQ(tendon_isotropy(3, 2, paper::A_k2.data(), 2, J.data(), nullptr, &r, nullptr), TENDON_OK);
    EXPECT_FALSE(r.isotropic);
    EXPECT_GT(r.residual, 0.1);
}

TEST(Ellipsoid, Example1K1IsACircleOfRadiusC) {
    auto J = jac(TENDON_MODEL_PLANAR, paper::ex1_lengths, paper::ex1_q, 2);
    double radii[2], axes[4], shape[4];
    tendon_ellipsoid_summary s{};
    ASSERT_EQ(tendon_velocity_ellipsoid(3, 2, paper::A_k1.data(), 2, J.data(), nullptr, radii, axes,
                                        shape, &s, nullptr),
              TENDON_OK);
    EXPECT_NEAR(radii[0], 2.5, 1e-12);
    EXPECT_NEAR(radii[1], 2.5, 1e-12);
    EXPECT_NEAR(s.volume, paper::kPi * 6.25, 1e-10);
    EXPECT_NEAR(s.condition, 1.0, 1e-12);
    EXPECT_NEAR(shape[0], 6.25, 1e-12);
    EXPECT_NEAR(shape[1], 0.0, 1e-12);
}

TEST(Ellipsoid, Example1K2RadiiAreSqrtEigenvaluesOfShape) {
    // Independent: S = J (A^T A)^-1 J^T by hand for the 2x2 case.
    auto J = jac(TENDON_MODEL_PLANAR, paper::ex1_lengths, paper::ex1_q, 2);
    const double w00 = 14.26, w01 = -1.25, w11 = 10.25, det = w00 * w11 - w01 * w01;
    const double i00 = w11 / det, i01 = -w01 / det, i11 = w00 / det;
    double S[4];
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            S[a * 2 + b] = J[a * 2 + 0] * (i00 * J[b * 2 + 0] + i01 * J[b * 2 + 1]) +
                           J[a * 2 + 1] * (i01 * J[b * 2 + 0] + i11 * J[b * 2 + 1]);
    const double tr = S[0] + S[3], dt = S[0] * S[3] - S[1] * S[2];
    const double l1 = tr / 2 + std::sqrt(tr * tr / 4 - dt), l2 = tr / 2 - std::sqrt(tr * tr / 4 - dt);
    double radii[2];
    tendon_ellipsoid_summary s{};
    ASSERT_EQ(tendon_velocity_ellipsoid(3, 2, paper::A_k2.data(), 2, J.data(), nullptr, radii, nullptr,
                                        nullptr, &s, nullptr),
              TENDON_OK);
    EXPECT_NEAR(radii[0], std::sqrt(l1), 1e-12);
    EXPECT_NEAR(radii[1], std::sqrt(l2), 1e-12);
    EXPECT_GT(s.condition, 1.1);
}

TEST(Isotropy, Example2IsIsotropicToo) {
    auto J = jac(TENDON_MODEL_FINGER3, paper::ex2_lengths, paper::ex2_q, 3);
    tendon_isotropy_result r{};
    ASSERT_EQ(tendon_isotropy(4, 3, paper::A_k.data(), 3, J.data(), nullptr, &r, nullptr), TENDON_OK);
    EXPECT_TRUE(r.isotropic);
    // c^2 * 4.5 = 50  =>  c = sqrt(50/4.5)
    EXPECT_NEAR(r.c, std::sqrt(50.0 / 4.5), 1e-12);
}

TEST(Ellipsoid, SingularJacobianIsFlat) {
    // Planar 2R fully stretched: theta2 = 0 is singular.
    const std::vector<double> q = {0.3, 0.0};
    auto J = jac(TENDON_MODEL_PLANAR, paper::ex1_lengths, q, 2);
    double radii[2];
    tendon_ellipsoid_summary s{};
    ASSERT_EQ(tendon_velocity_ellipsoid(3, 2, paper::A_k1.data(), 2, J.data(), nullptr, radii, nullptr,
                                        nullptr, &s, nullptr),
              TENDON_OK);
    EXPECT_EQ(s.rank, 1);
    EXPECT_EQ(s.volume, 0.0);
    EXPECT_TRUE(std::isinf(s.condition));
}

}  // namespace
