// tendon_dexterity_map: equals the per-configuration calls bit for bit, on
// every model and on 1 or 2 threads; bad inputs come back as statuses.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <cstring>
#include <random>

namespace {

struct Case {
    tendon_kinematics kin;
    int m, d;
    std::vector<double> A, smax;
};

// The map over Q (k x n) against the per-configuration calls, bit for bit;
// s_min null for symmetric limits.
void expect_map_equals_calls_at(const Case &c, int threads, const std::vector<double> &Q,
                                const double *smin = nullptr) {
    const int n = c.kin.n_joints, k = int(Q.size()) / n;
    std::vector<double> va(k), vol(k), cond(k), res(k);
    tendon_error err{};
    ASSERT_EQ(tendon_dexterity_map(&c.kin, c.m, c.A.data(), smin, c.smax.data(), k, Q.data(), threads,
                                   nullptr, va.data(), vol.data(), cond.data(), res.data(), &err),
              TENDON_OK)
        << err.message;
    std::vector<double> J(c.d * n);
    for (int i = 0; i < k; ++i) {
        ASSERT_EQ(tendon_jacobian(&c.kin, &Q[i * n], J.data(), nullptr), TENDON_OK);
        double v = -1;
        ASSERT_EQ(tendon_dexterous_velocity(c.m, n, c.A.data(), c.d, J.data(), smin, c.smax.data(),
                                            nullptr, &v, nullptr, nullptr),
                  TENDON_OK);
        tendon_ellipsoid_summary s{};
        ASSERT_EQ(tendon_velocity_ellipsoid(c.m, n, c.A.data(), c.d, J.data(), nullptr, nullptr,
                                            nullptr, nullptr, &s, nullptr),
                  TENDON_OK);
        tendon_isotropy_result iso{};
        ASSERT_EQ(tendon_isotropy(c.m, n, c.A.data(), c.d, J.data(), nullptr, &iso, nullptr), TENDON_OK);
        // Exact equality, not a tolerance: the same routines compute both.
        // memcmp also tells 0 from -0.
        EXPECT_EQ(std::memcmp(&va[i], &v, sizeof v), 0) << "configuration " << i << ": " << va[i] << " vs " << v;
        EXPECT_EQ(vol[i], s.volume) << "configuration " << i;
        EXPECT_EQ(cond[i], s.condition) << "configuration " << i;
        EXPECT_EQ(res[i], iso.residual) << "configuration " << i;
    }
}

void expect_map_equals_calls(const Case &c, int threads) {
    expect_map_equals_calls_at(c, threads, straight_then_uniform(c.kin.n_joints, 257, 7));
}

Case example1() {
    return {{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()}, 3, 2, paper::A_k1, {1, 1, 1}};
}
Case example2() {
    return {{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()}, 4, 3, paper::A_k, paper::ex2_smax};
}
// A 4-joint DH chain (d = 3 < n = 4) and a 4-joint planar chain (d = 2 < n).
const std::vector<double> dh4 = {0, M_PI / 2, 0, 0, 5, 0, 0, 0, 4, 0, 0, 0, 3, 0, 0, 0};
const std::vector<double> planar4 = {4, 3, 2, 1};
const std::vector<double> A5 = {1, 0, 0, 0, -1, 1, 0, 0, -1, -1, 1, 0, -1, -1, -1, 1, 1, -1, -1, -1};

// The shipped 4-joint finger (DH, d = 3 < n = 4, m = 5) and a planar 3R
// finger with 4 tendons (d = 2 < n = 3).
const std::vector<double> dh_finger4 = {2, M_PI / 2, 0, 0, 40, 0, 0, 0, 25, 0, 0, 0, 18, 0, 0, 0};
const std::vector<double> A_finger4 = {6, 0, 0, 0, -4, 7, 0, 0, -4, -5, 5, 0, -4, -5, -4, 4, -4, -5, -4, -4};
const std::vector<double> planar3 = {40, 30, 20};
const std::vector<double> A_planar3 = {6, 0, 0, -5, 4, 0, -5, -4, 3, -5, -4, -3};

}  // namespace

TEST(DexterityMap, EqualsPerConfigurationCallsFinger4AndPlanar3R) {
    expect_map_equals_calls({{TENDON_MODEL_DH, 4, dh_finger4.data()}, 5, 3, A_finger4, {40, 40, 40, 40, 60}}, 1);
    expect_map_equals_calls({{TENDON_MODEL_PLANAR, 3, planar3.data()}, 4, 2, A_planar3, {1, 1, 1, 1}}, 2);
}

TEST(DexterityMap, EqualsPerConfigurationCallsPlanar) {
    expect_map_equals_calls(example1(), 1);
    expect_map_equals_calls(example1(), 2);
}

TEST(DexterityMap, EqualsPerConfigurationCallsFinger3) {
    expect_map_equals_calls(example2(), 1);
    expect_map_equals_calls(example2(), 2);
    expect_map_equals_calls(example2(), 0);
}

// A 3-joint square finger runs two configurations per pair of lanes. Where
// one of the two leaves the common case (exactly or nearly singular, a zero
// row of A, a zero floor) and the other does not, both must still equal the
// single calls, at either position of the pair and with an odd count.
TEST(DexterityMap, PairedConfigurationsEqualCallsWhereOneLeavesTheCommonCase) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    std::vector<double> Q;
    for (int i = 0; i < 301; ++i) {
        const double q0 = u(rng), q1 = u(rng), q2 = u(rng);
        const int kind = (i * 7) % 11;  // both positions of a pair see every kind
        if (kind == 1) Q.insert(Q.end(), {q0, 0.0, 0.0});        // straight: singular
        else if (kind == 4) Q.insert(Q.end(), {q0, 0.0, 1e-9});  // 1e-9 from it
        else if (kind == 7) Q.insert(Q.end(), {q0, q1, -q1});    // q1 + q2 = 0: exact (signed) zeros in J
        else Q.insert(Q.end(), {q0, q1, q2});
    }
    const Case c = example2();
    expect_map_equals_calls_at(c, 1, Q);
    expect_map_equals_calls_at(c, 2, Q);
    // A zero floor (-0 and +0) on one tendon, and an extra zero row of A.
    const double zero_floors[2][4] = {{-2, -0.0, -2, -4}, {-2, 0.0, -2, -4}};
    for (const auto &smin : zero_floors) expect_map_equals_calls_at(c, 1, Q, smin);
    Case z = c;
    z.m = 5;
    z.A.insert(z.A.end(), {0.0, 0.0, 0.0});
    z.smax.push_back(1.0);
    expect_map_equals_calls_at(z, 1, Q);
}

TEST(DexterityMap, EqualsPerConfigurationCallsRedundantChains) {
    expect_map_equals_calls({{TENDON_MODEL_DH, 4, dh4.data()}, 5, 3, A5, {1, 2, 1, 2, 1}}, 2);
    expect_map_equals_calls({{TENDON_MODEL_PLANAR, 4, planar4.data()}, 5, 2, A5, {1, 2, 1, 2, 1}}, 1);
}

TEST(DexterityMap, PaperConfigurationValue) {
    Case c = example2();
    double va = 0, cond = 0;
    ASSERT_EQ(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, c.smax.data(), 1,
                                   paper::ex2_q.data(), 1, nullptr, &va, nullptr, &cond, nullptr,
                                   nullptr),
              TENDON_OK);
    EXPECT_NEAR(va, paper::exact_va(), 1e-9 * paper::exact_va());
}

TEST(DexterityMap, SingularConfigurationIsFlat) {
    Case c = example1();
    const double q[2] = {0.3, 0.0};  // straight arm
    double va = -1, vol = -1, cond = -1;
    ASSERT_EQ(tendon_dexterity_map(&c.kin, 3, c.A.data(), nullptr, c.smax.data(), 1, q, 1, nullptr,
                                   &va, &vol, &cond, nullptr, nullptr),
              TENDON_OK);
    EXPECT_EQ(va, 0.0);
    EXPECT_EQ(vol, 0.0);
    EXPECT_TRUE(std::isinf(cond));
}

TEST(DexterityMap, ZeroConfigurationsIsFine) {
    Case c = example2();
    EXPECT_EQ(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, c.smax.data(), 0, nullptr, 1,
                                   nullptr, nullptr, nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
}

TEST(DexterityMap, BadInputs) {
    Case c = example2();
    std::vector<double> Q = {0.1, 0.2, 0.3, NAN, 0.2, 0.3};
    double out[2];
    EXPECT_STATUS(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, c.smax.data(), 2, Q.data(), 1,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_NOT_FINITE, "Q[1][0]");
    EXPECT_STATUS(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, c.smax.data(), 1, nullptr, 1,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "Q");
    EXPECT_STATUS(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, c.smax.data(), 1, Q.data(), -2,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_INVALID_ARGUMENT, "threads");
    EXPECT_STATUS(tendon_dexterity_map(&c.kin, 4, c.A.data(), nullptr, nullptr, 1, Q.data(), 1,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "s_max");
    EXPECT_STATUS(tendon_dexterity_map(nullptr, 4, c.A.data(), nullptr, c.smax.data(), 1, Q.data(), 1,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "kinematics");
    const std::vector<double> flatA = {1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0};
    EXPECT_STATUS(tendon_dexterity_map(&c.kin, 4, flatA.data(), nullptr, c.smax.data(), 1, Q.data(), 1,
                                       nullptr, out, nullptr, nullptr, nullptr, err),
                  TENDON_E_RANK_DEFICIENT, "rank");
}

// The shared v_a kernel rescales J and rows of A by powers of two when their
// magnitude is extreme: v_a(a A, j J, s) = (j s / a) v_a(A, J, 1) from 1e-200 to 1e200.
TEST(DexterityMap, ExtremeScalesOfJAndA) {
    const double base = paper::exact_va();
    const double s2 = std::sqrt(2.0);
    for (double a : {1e-200, 1e-150, 1.0, 1e150, 1e200})
        for (double j : {1e-200, 1e-100, 1.0, 1e100, 1e200}) {
            std::vector<double> A = paper::A_k, J(9, 0.0);
            for (double &x : A) x *= a;
            for (int i = 0; i < 3; ++i) J[i * 4] = -(10 / s2) * j;
            double va = 0;
            ASSERT_EQ(tendon_dexterous_velocity(4, 3, A.data(), 3, J.data(), nullptr,
                                                paper::ex2_smax.data(), nullptr, &va, nullptr, nullptr),
                      TENDON_OK);
            const double expect = base * (j / a);
            if (std::isfinite(expect) && expect > 1e-300) {
                EXPECT_NEAR(va / expect, 1.0, 1e-12) << "a = " << a << ", j = " << j;
            }
        }
}
