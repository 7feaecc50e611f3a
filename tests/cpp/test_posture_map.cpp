// tendon_posture_map: per configuration (A_i, J_i), equal bit for bit to the
// per-configuration calls, the same on 1 and 2 threads; bad input at some
// configuration comes back as a status whose message names it.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <cstring>
#include <random>

namespace {

// k structure matrices near base (each entry scaled by a factor in [0.5, 1.5],
// its sign kept: posture-dependent moment arms of one routing) and k Jacobians
// with entries uniform in [-10, 10], seeded.
struct Stacks {
    int m, n, d, k;
    std::vector<double> A, J, smax, tmax;
};

Stacks stacks(const std::vector<double> &base, int m, int n, int d, int k, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> f(0.5, 1.5), u(-10.0, 10.0);
    Stacks s{m, n, d, k, {}, {}, {}, {}};
    for (int i = 0; i < k; ++i) {
        for (int e = 0; e < m * n; ++e) s.A.push_back(base[e] * f(rng));
        for (int e = 0; e < d * n; ++e) s.J.push_back(u(rng));
    }
    for (int i = 0; i < m; ++i) {
        s.smax.push_back(1.0 + i);
        s.tmax.push_back(10.0 + 3 * i);
    }
    return s;
}

// Example 2's routing (4 x 3), and a 7-tendon, 4-joint routing of an index finger.
Stacks example2_stacks(int d, int k) { return stacks(paper::A_k, 4, 3, d, k, 11); }
Stacks finger7x4_stacks(int d, int k) {
    const std::vector<double> base = {2, 0, 0, 0,  -1, 2, 0, 0, -1, -1, 2, 0, -1, -1, -1, 2,
                                      1, -1, 1, -1, -1, 1, -1, 1, 0, -1, 1, -1};
    return stacks(base, 7, 4, d, k, 12);
}

struct Outputs {
    std::vector<double> va, vol, cond, res, fa;
    explicit Outputs(int k) : va(k, -7), vol(k, -7), cond(k, -7), res(k, -7), fa(k, -7) {}
};

int run(const Stacks &s, int threads, Outputs &o, tendon_error *err) {
    return tendon_posture_map(s.m, s.n, s.d, s.k, s.A.data(), s.J.data(), nullptr, s.smax.data(),
                              nullptr, s.tmax.data(), threads, nullptr, o.va.data(), o.vol.data(),
                              o.cond.data(), o.res.data(), o.fa.data(), err);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_equals_calls(const Stacks &s) {
    Outputs o(s.k);
    tendon_error err{};
    ASSERT_EQ(run(s, 1, o, &err), TENDON_OK) << err.message;
    for (int i = 0; i < s.k; ++i) {
        const double *A = &s.A[size_t(i) * s.m * s.n], *J = &s.J[size_t(i) * s.d * s.n];
        double v = -1, f = -1;
        ASSERT_EQ(tendon_dexterous_velocity(s.m, s.n, A, s.d, J, nullptr, s.smax.data(), nullptr, &v,
                                            nullptr, nullptr),
                  TENDON_OK);
        tendon_ellipsoid_summary e{};
        ASSERT_EQ(tendon_velocity_ellipsoid(s.m, s.n, A, s.d, J, nullptr, nullptr, nullptr, nullptr, &e,
                                            nullptr),
                  TENDON_OK);
        tendon_isotropy_result iso{};
        ASSERT_EQ(tendon_isotropy(s.m, s.n, A, s.d, J, nullptr, &iso, nullptr), TENDON_OK);
        ASSERT_EQ(tendon_dexterous_force(s.m, s.n, A, s.d, J, nullptr, s.tmax.data(), nullptr, &f,
                                         nullptr, nullptr),
                  TENDON_OK);
        EXPECT_TRUE(same_bits(o.va[i], v)) << "configuration " << i << ": " << o.va[i] << " vs " << v;
        EXPECT_TRUE(same_bits(o.vol[i], e.volume)) << "configuration " << i;
        EXPECT_TRUE(same_bits(o.cond[i], e.condition)) << "configuration " << i;
        EXPECT_TRUE(same_bits(o.res[i], iso.residual)) << "configuration " << i;
        EXPECT_TRUE(same_bits(o.fa[i], f)) << "configuration " << i << ": " << o.fa[i] << " vs " << f;
        EXPECT_GT(v, 0.0);
    }
}

void expect_threads_agree(const Stacks &s) {
    Outputs one(s.k), two(s.k);
    ASSERT_EQ(run(s, 1, one, nullptr), TENDON_OK);
    ASSERT_EQ(run(s, 2, two, nullptr), TENDON_OK);
    for (auto p : {&Outputs::va, &Outputs::vol, &Outputs::cond, &Outputs::res, &Outputs::fa})
        EXPECT_EQ(std::memcmp((one.*p).data(), (two.*p).data(), s.k * sizeof(double)), 0);
}

}  // namespace

TEST(PostureMap, EqualsPerConfigurationCallsSquare) { expect_equals_calls(example2_stacks(3, 64)); }
TEST(PostureMap, EqualsPerConfigurationCallsRedundant) { expect_equals_calls(example2_stacks(2, 64)); }
TEST(PostureMap, EqualsPerConfigurationCalls7x4) {
    expect_equals_calls(finger7x4_stacks(3, 48));
    expect_equals_calls(finger7x4_stacks(4, 48));
}
TEST(PostureMap, ThreadsAgree) {
    expect_threads_agree(example2_stacks(3, 101));
    expect_threads_agree(finger7x4_stacks(3, 37));
}

// A constant stack is the constant-A map of the same Jacobians.
TEST(PostureMap, ConstantStackIsTheConstantMap) {
    const tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const std::vector<double> Q = straight_then_uniform(3, 33, 5);
    const int k = 33;
    std::vector<double> A, J(9);
    std::vector<double> Js;
    for (int i = 0; i < k; ++i) {
        ASSERT_EQ(tendon_jacobian(&kin, &Q[3 * i], J.data(), nullptr), TENDON_OK);
        Js.insert(Js.end(), J.begin(), J.end());
        A.insert(A.end(), paper::A_k.begin(), paper::A_k.end());
    }
    std::vector<double> va(k), vb(k);
    ASSERT_EQ(tendon_dexterity_map(&kin, 4, paper::A_k.data(), nullptr, paper::ex2_smax.data(), k,
                                   Q.data(), 1, nullptr, va.data(), nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
    ASSERT_EQ(tendon_posture_map(4, 3, 3, k, A.data(), Js.data(), nullptr, paper::ex2_smax.data(),
                                 nullptr, nullptr, 1, nullptr, vb.data(), nullptr, nullptr, nullptr,
                                 nullptr, nullptr),
              TENDON_OK);
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), k * sizeof(double)), 0);
    EXPECT_EQ(vb[0], 0.0);  // straight finger: singular
}

TEST(PostureMap, BadConfigurationNamed) {
    for (int threads : {1, 2}) {
        Stacks s = example2_stacks(3, 10);
        Outputs o(s.k);
        s.A[5 * 12 + 7] = std::nan("");
        EXPECT_STATUS(run(s, threads, o, err), TENDON_E_NOT_FINITE, "configuration 5: A[2][1] = nan");
        s = example2_stacks(3, 10);
        s.J[8 * 9 + 2] = INFINITY;
        EXPECT_STATUS(run(s, threads, o, err), TENDON_E_NOT_FINITE, "configuration 8: J[0][2] = inf");
        s = example2_stacks(3, 10);
        for (int e = 0; e < 4; ++e) s.A[6 * 12 + 3 * e + 2] = 0.0;  // column 3 zero: rank 2
        for (int e = 0; e < 4; ++e) s.A[9 * 12 + 3 * e + 2] = 0.0;
        EXPECT_STATUS(run(s, threads, o, err), TENDON_E_RANK_DEFICIENT, "configuration 6: ");
    }
}

TEST(PostureMap, BadShapesAndArguments) {
    Stacks s = example2_stacks(3, 4);
    Outputs o(4);
    const double *A = s.A.data(), *J = s.J.data(), *smax = s.smax.data();
    EXPECT_STATUS(tendon_posture_map(4, 3, 4, 4, A, J, nullptr, smax, nullptr, nullptr, 1, nullptr,
                                     o.va.data(), nullptr, nullptr, nullptr, nullptr, err),
                  TENDON_E_DIMENSION, "1..n = 3 rows");
    EXPECT_STATUS(tendon_posture_map(4, 3, 3, -1, A, J, nullptr, smax, nullptr, nullptr, 1, nullptr,
                                     o.va.data(), nullptr, nullptr, nullptr, nullptr, err),
                  TENDON_E_DIMENSION, "k = -1");
    EXPECT_STATUS(tendon_posture_map(4, 3, 3, 4, nullptr, J, nullptr, smax, nullptr, nullptr, 1, nullptr,
                                     o.va.data(), nullptr, nullptr, nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "A is NULL");
    EXPECT_STATUS(tendon_posture_map(4, 3, 3, 4, A, J, nullptr, smax, nullptr, nullptr, 300, nullptr,
                                     o.va.data(), nullptr, nullptr, nullptr, nullptr, err),
                  TENDON_E_INVALID_ARGUMENT, "threads = 300");
    EXPECT_STATUS(tendon_posture_map(4, 3, 3, 4, A, J, nullptr, nullptr, nullptr, nullptr, 1, nullptr,
                                     o.va.data(), nullptr, nullptr, nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "s_max is NULL");
    EXPECT_STATUS(tendon_posture_map(4, 3, 3, 4, A, J, nullptr, nullptr, nullptr, nullptr, 1, nullptr,
                                     nullptr, nullptr, nullptr, nullptr, o.fa.data(), err),
                  TENDON_E_NULL_ARGUMENT, "t_max");
    // No v_a requested: the speed limits are not read; k = 0 reads no stack.
    EXPECT_EQ(tendon_posture_map(4, 3, 3, 4, A, J, nullptr, nullptr, nullptr, nullptr, 1, nullptr,
                                 nullptr, o.vol.data(), nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
    EXPECT_EQ(tendon_posture_map(4, 3, 3, 0, nullptr, nullptr, nullptr, smax, nullptr, nullptr, 1,
                                 nullptr, o.va.data(), nullptr, nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
}
