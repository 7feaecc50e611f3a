// tendon_force_map: f_a over configurations equals tendon_dexterous_force at
// each one bit for bit (Example 2, a 4-joint DH finger with d < n, a planar
// 3R finger), on 1 and 2 threads; Example 2's value is the closed form of
// docs/force.md; bad inputs come back as statuses.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <random>

namespace {

struct ForceCase {
    tendon_kinematics kin;
    int m, d;
    std::vector<double> A, tmin, tmax;
};

void expect_force_map_equals_calls(const ForceCase &c, int threads) {
    const int n = c.kin.n_joints, k = 301;
    const std::vector<double> Q = straight_then_uniform(n, k, 11);
    std::vector<double> fa(k, -1.0);
    tendon_error err{};
    ASSERT_EQ(tendon_force_map(&c.kin, c.m, c.A.data(), c.tmin.data(), c.tmax.data(), k, Q.data(),
                               threads, nullptr, fa.data(), &err),
              TENDON_OK)
        << err.message;
    std::vector<double> J(c.d * n);
    int positive = 0;
    for (int i = 0; i < k; ++i) {
        ASSERT_EQ(tendon_jacobian(&c.kin, &Q[i * n], J.data(), nullptr), TENDON_OK);
        double f = -1;
        ASSERT_EQ(tendon_dexterous_force(c.m, n, c.A.data(), c.d, J.data(), c.tmin.data(),
                                         c.tmax.data(), nullptr, &f, nullptr, nullptr),
                  TENDON_OK);
        // Exact equality, not a tolerance: the same routine computes both.
        EXPECT_EQ(fa[i], f) << "configuration " << i;
        positive += f > 0.0;
    }
    EXPECT_GT(positive, k / 2);  // the comparison is not all zeros
}

// A 4-joint DH finger (d = 3 < n = 4), 5 tendons in pseudo-triangular routing.
const std::vector<double> dh4 = {2, M_PI / 2, 0, 0, 40, 0, 0, 0, 25, 0, 0, 0, 18, 0, 0, 0};
const std::vector<double> A5 = {6, 0, 0, 0, -4, 7, 0, 0, -4, -5, 5, 0, -4, -5, -4, 4, -4, -5, -4, -4};
const std::vector<double> planar3 = {40, 30, 20};
const std::vector<double> A4p = {6, 0, 0, -5, 4, 0, -5, -4, 3, -5, -4, -3};

ForceCase example2() {
    return {{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()}, 4, 3, paper::A_k,
            std::vector<double>(4, 1.0), std::vector<double>(4, 10.0)};
}

}  // namespace

TEST(ForceMap, EqualsDexterousForceExample2) {
    expect_force_map_equals_calls(example2(), 1);
    expect_force_map_equals_calls(example2(), 2);
}

TEST(ForceMap, EqualsDexterousForceRedundantFingers) {
    expect_force_map_equals_calls(
        {{TENDON_MODEL_DH, 4, dh4.data()}, 5, 3, A5, std::vector<double>(5, 1.0), {40, 40, 30, 25, 25}}, 1);
    expect_force_map_equals_calls(
        {{TENDON_MODEL_DH, 4, dh4.data()}, 5, 3, A5, std::vector<double>(5, 0.0), std::vector<double>(5, 9.0)}, 2);
    expect_force_map_equals_calls(
        {{TENDON_MODEL_PLANAR, 3, planar3.data()}, 4, 2, A4p, std::vector<double>(4, 0.5), {12, 12, 10, 8}}, 2);
}

TEST(ForceMap, Example2ClosedFormAndDefaultFloor) {
    ForceCase c = example2();
    double fa = 0;
    ASSERT_EQ(tendon_force_map(&c.kin, 4, c.A.data(), c.tmin.data(), c.tmax.data(), 1,
                               paper::ex2_q.data(), 1, nullptr, &fa, nullptr),
              TENDON_OK);
    EXPECT_NEAR(fa, 27 * std::sqrt(2.0) / 20, 1e-12);
    // t_min NULL = 0: Z = A^T [0, 10] = 5 sum a_i [-1, 1] (sum a_i = 0), facets at
    // 5 |a| 2 (2/sqrt 6) = 15 N mm, so f_a = 15 sqrt(2) / 10 N.
    ASSERT_EQ(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, c.tmax.data(), 1, paper::ex2_q.data(),
                               1, nullptr, &fa, nullptr),
              TENDON_OK);
    EXPECT_NEAR(fa, 1.5 * std::sqrt(2.0), 1e-12);
}

TEST(ForceMap, ZeroConfigurationsAndBadInputs) {
    ForceCase c = example2();
    EXPECT_EQ(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, c.tmax.data(), 0, nullptr, 1, nullptr,
                               nullptr, nullptr),
              TENDON_OK);
    std::vector<double> Q = {0.1, 0.2, 0.3, NAN, 0.2, 0.3};
    double out[2];
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, c.tmax.data(), 2, Q.data(), 1,
                                   nullptr, out, err),
                  TENDON_E_NOT_FINITE, "Q[1][0]");
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, c.tmax.data(), 1, Q.data(), 1,
                                   nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "f_a");
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, nullptr, 1, Q.data(), 1, nullptr,
                                   out, err),
                  TENDON_E_NULL_ARGUMENT, "t_max");
    const std::vector<double> lo = {0, 0, 11, 0};
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, c.A.data(), lo.data(), c.tmax.data(), 1, Q.data(), 1,
                                   nullptr, out, err),
                  TENDON_E_LIMITS, "t_min[2] = 11 must be < t_max[2] = 10");
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, c.A.data(), nullptr, c.tmax.data(), 1, Q.data(), 300,
                                   nullptr, out, err),
                  TENDON_E_INVALID_ARGUMENT, "threads");
    const std::vector<double> flatA = {1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0};
    EXPECT_STATUS(tendon_force_map(&c.kin, 4, flatA.data(), nullptr, c.tmax.data(), 1, Q.data(), 1,
                                   nullptr, out, err),
                  TENDON_E_RANK_DEFICIENT, "rank");
}

// Links of 1e-305 give |J| ~ 1e-305 and forces beyond 2^1000 N: refused, as
// tendon_dexterous_force refuses them, with the configuration named.
TEST(ForceMap, AForceScaleOutsideTheDoubleRangeNamesTheConfiguration) {
    const std::vector<double> tiny = {1e-305, 1e-305, 1e-305};
    const tendon_kinematics kin{TENDON_MODEL_PLANAR, 3, tiny.data()};
    const std::vector<double> tmax(4, 12.0), Q = {0.5, 0.7, 0.4, 0.1, 0.2, 0.3};
    double out[2], J[6];
    ASSERT_EQ(tendon_jacobian(&kin, Q.data(), J, nullptr), TENDON_OK);
    double f = 0;
    EXPECT_STATUS(tendon_dexterous_force(4, 3, A4p.data(), 2, J, nullptr, tmax.data(), nullptr, &f,
                                         nullptr, err),
                  TENDON_E_NUMERICAL, "outside the double range");
    EXPECT_STATUS(tendon_force_map(&kin, 4, A4p.data(), nullptr, tmax.data(), 2, Q.data(), 1, nullptr,
                                   out, err),
                  TENDON_E_NUMERICAL, "configuration 0: force polytope: the force scale");
}
