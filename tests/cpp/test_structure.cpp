// Structure analysis and coordination against the paper's examples and
// hand-derived cases.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>

namespace {

tendon_structure_report analyze(const std::vector<double> &A, int m, int n, std::vector<double> *t) {
    tendon_structure_report r{};
    t->assign(m, -1.0);
    tendon_error e{};
    EXPECT_EQ(tendon_structure_analyze(m, n, A.data(), nullptr, t->data(), &r, &e), TENDON_OK) << e.message;
    return r;
}

// Rank over the rationals of a matrix of doubles (each one exactly f 2^e),
// computed modulo the prime 2^61 - 1: free of floating-point scaling. A lower
// rank modulo p than over Q needs p to divide every maximal minor.
int exact_rank(const std::vector<double> &A, int m, int n) {
    using u64 = unsigned long long;
    const u64 p = (1ull << 61) - 1;
    __extension__ typedef unsigned __int128 u128;  // exact 61 x 61-bit products
    auto mul = [&](u64 a, u64 b) { return u64(u128(a) * b % p); };
    auto pow = [&](u64 a, u64 k) {
        u64 r = 1;
        for (; k; k >>= 1, a = mul(a, a))
            if (k & 1) r = mul(r, a);
        return r;
    };
    std::vector<u64> M(A.size());
    for (size_t i = 0; i < A.size(); ++i) {
        int e = 0;
        const double f = std::frexp(std::fabs(A[i]), &e);  // |A| = f 2^e, f 2^53 an integer
        const u64 two_e = e >= 53 ? pow(2, u64(e - 53)) : pow(pow(2, u64(53 - e)), p - 2);
        const u64 v = mul(u64(std::ldexp(f, 53)) % p, two_e);
        M[i] = A[i] < 0 && v ? p - v : v;
    }
    int rank = 0;
    for (int j = 0; j < n && rank < m; ++j) {
        int piv = rank;
        while (piv < m && M[piv * n + j] == 0) ++piv;
        if (piv == m) continue;
        for (int c = 0; c < n; ++c) std::swap(M[piv * n + c], M[rank * n + c]);
        const u64 inv = pow(M[rank * n + j], p - 2);
        for (int i = rank + 1; i < m; ++i) {
            const u64 g = mul(M[i * n + j], inv);
            for (int c = 0; c < n; ++c) M[i * n + c] = (M[i * n + c] + p - mul(g, M[rank * n + c])) % p;
        }
        ++rank;
    }
    return rank;
}

TEST(Structure, Example2TensionIsAllOnes) {
    std::vector<double> t;
    auto r = analyze(paper::A_k, 4, 3, &t);
    EXPECT_EQ(r.rank, 3);
    EXPECT_TRUE(r.controllable);
    EXPECT_TRUE(r.pseudo_triangular);
    EXPECT_TRUE(r.contiguous);
    EXPECT_EQ(r.reasons, 0u);
    for (double ti : t) EXPECT_NEAR(ti, 1.0, 1e-12);
    EXPECT_NEAR(r.tension_margin, 1.0, 1e-12);  // uniform tensions: min/mean = 1
}

TEST(Structure, Example1K2TensionMatchesNullVector) {
    std::vector<double> t;
    auto r = analyze(paper::A_k2, 3, 2, &t);
    EXPECT_TRUE(r.controllable);
    // Independent check: A^T t = 0 and smallest entry 1.
    for (int j = 0; j < 2; ++j) {
        double s = 0;
        for (int i = 0; i < 3; ++i) s += paper::A_k2[i * 2 + j] * t[i];
        EXPECT_NEAR(s, 0.0, 1e-12);
    }
    EXPECT_NEAR(*std::min_element(t.begin(), t.end()), 1.0, 1e-15);
    EXPECT_NEAR(t[0], 1.927083333, 1e-8);  // 2.5*2.5/... from the reference data
    EXPECT_NEAR(t[1], 1.25, 1e-12);
}

TEST(Structure, PositiveVectorFoundWhenNoBasisVectorIsPositive) {
    // m = 4, n = 2: null space of A^T is 2-D. t = (1,1,1,1) is in it, but the
    // SVD basis vectors of the left null space need not be positive.
    const std::vector<double> A = {1, 0, -1, 1, 1, -1, -1, 0};
    std::vector<double> t;
    auto r = analyze(A, 4, 2, &t);
    EXPECT_TRUE(r.has_tension_vector);
    for (int j = 0; j < 2; ++j) {
        double s = 0;
        for (int i = 0; i < 4; ++i) s += A[i * 2 + j] * t[i];
        EXPECT_NEAR(s, 0.0, 1e-12);
    }
    for (double ti : t) EXPECT_GE(ti, 1.0 - 1e-12);
}

TEST(Structure, NoPositiveTensionIsReported) {
    // Every tendon pulls joint 0 the same way: A^T t = 0 forces t_0 + t_1 + t_2 = 0.
    const std::vector<double> A = {1, 0, 1, 1, 1, -1};
    std::vector<double> t;
    auto r = analyze(A, 3, 2, &t);
    EXPECT_FALSE(r.has_tension_vector);
    EXPECT_FALSE(r.controllable);
    EXPECT_TRUE(r.reasons & TENDON_REASON_NO_POSITIVE_TENSION);
    EXPECT_NE(std::string(r.reason_text).find("positive tension"), std::string::npos);
    EXPECT_NE(std::string(r.reason_text)
                  .find("every tendon crossing joint q1 (column A[:, 0]: s1, s2, s3) turns it the same "
                        "way (all positive)"),
              std::string::npos)
        << r.reason_text;
    for (double ti : t) EXPECT_EQ(ti, 0.0);
}

TEST(Structure, OneWayJointNamesSixTendonsAndCountsTheRest) {
    // 10 tendons, all turning joint q1 the same way; the second column varies.
    std::vector<double> A;
    for (int i = 0; i < 10; ++i) A.insert(A.end(), {1.0 + i, i % 2 ? 1.0 : -1.0});
    std::vector<double> t;
    auto r = analyze(A, 10, 2, &t);
    EXPECT_NE(std::string(r.reason_text).find("(column A[:, 0]: s1, s2, s3, s4, s5, s6 and 4 more)"),
              std::string::npos)
        << r.reason_text;
}

TEST(Structure, NoPositiveTensionWithoutAOneWayJointNamesNoJoint) {
    // Columns (1, -1, 1) and (-1, 1, 1) both change sign, yet adding the two
    // rows of A^T t = 0 gives 2 t_3 = 0: no t > 0, and no single joint to blame.
    const std::vector<double> A = {1, -1, -1, 1, 1, 1};
    std::vector<double> t;
    auto r = analyze(A, 3, 2, &t);
    EXPECT_TRUE(r.reasons & TENDON_REASON_NO_POSITIVE_TENSION);
    EXPECT_EQ(std::string(r.reason_text).find("turns it the same way"), std::string::npos) << r.reason_text;
}

TEST(Structure, NonContiguousAndTooFew) {
    const std::vector<double> A = {1, 0, 1, -1, 1, 1};  // 2x3: row 0 skips joint 1
    std::vector<double> t;
    auto r = analyze(A, 2, 3, &t);
    EXPECT_TRUE(r.reasons & TENDON_REASON_TOO_FEW_TENDONS);
    EXPECT_TRUE(r.reasons & TENDON_REASON_NONCONTIGUOUS);
    EXPECT_TRUE(r.reasons & TENDON_REASON_RANK_DEFICIENT);
    EXPECT_NE(std::string(r.reason_text).find("tendon s1 (row A[0])"), std::string::npos);
}

TEST(Coordination, Example2IsMinusSum) {
    int ind[3], dep[1];
    double B[3];
    tendon_error e{};
    ASSERT_EQ(tendon_coordination(4, 3, paper::A_k.data(), nullptr, nullptr, ind, dep, B, &e), TENDON_OK);
    EXPECT_EQ(ind[0], 0);
    EXPECT_EQ(ind[1], 1);
    EXPECT_EQ(ind[2], 2);
    EXPECT_EQ(dep[0], 3);
    for (double b : B) EXPECT_NEAR(b, -1.0, 1e-12);
}

TEST(Coordination, SingularChoiceIsAnError) {
    const std::vector<double> A = {1, 0, 2, 0, -1, 1};  // rows 0 and 1 parallel
    const int ind[2] = {0, 1};
    int io[2], dep[1];
    double B[2];
    EXPECT_STATUS(tendon_coordination(3, 2, A.data(), ind, nullptr, io, dep, B, err),
                  TENDON_E_SINGULAR_SUBSET, "{0, 1}");
}

}  // namespace

// Rank and tension vector do not depend on the scale of A: Example 2's A
// times 2^1000 and 2^-1060 (entries near the ends of the double range) keeps
// rank 3 and the null vector (1, 1, 1, 1), as the unscaled A does.
TEST(Structure, VerdictIsScaleFreeToTheEndsOfTheDoubleRange) {
    for (int e : {1000, -1060}) {
        std::vector<double> A = paper::A_k, t;
        for (double &a : A) a = std::ldexp(a, e);
        auto r = analyze(A, 4, 3, &t);
        EXPECT_EQ(r.rank, 3) << "scale 2^" << e;
        EXPECT_TRUE(r.controllable) << "scale 2^" << e;
        for (double ti : t) EXPECT_NEAR(ti, 1.0, 1e-12) << "scale 2^" << e;
    }
}

// Three rows with -1.37e308 in column 1 (corpus/structure/regress_tension_of_A_near_double_range):
// the singular values of the unscaled A overflow to inf, every one then fell
// below rank_tol times inf, and the whole space passed as A's left null space
// with t = (1, ..., 1), whose A^T t is -inf. Its rank over the rationals is 5
// (big is an integer); no strictly positive t can cancel column 1 (t3 + t7 +
// t8 would have to be 0).
TEST(Structure, NoTensionVectorWhenOneColumnDominatesNearTheDoubleRange) {
    const double big = -1.3676467248311552e+308;
    const std::vector<double> A = {-16, -16, -16, -16, -16,     10.625, -16, -15.875, -16, -16,
                                   15, big, -32, -16, -8.125,   -0.6123724356957998, 10.5, -1.75, -16, 5.25,
                                   -32, -16, -8.125, -15, 0,    10.625, -16, -15.875, -16, -16,
                                   15, big, -32, -16, -8.125,   25.625, big, -47.875, -32, -24.125};
    std::vector<double> t;
    auto r = analyze(A, 8, 5, &t);
    EXPECT_EQ(r.rank, exact_rank(A, 8, 5));
    EXPECT_FALSE(r.has_tension_vector);
    EXPECT_FALSE(r.controllable);
    for (double ti : t) EXPECT_EQ(ti, 0.0);
}

// Rank and the tension vector do not change when a column (one joint's
// pulley radii) or a row (one tendon's) is multiplied by a power of two, even
// one that puts the entries 300 orders of magnitude apart: relative to
// sigma_max = 1e308 the other singular values are 1e-308, far below rank_tol,
// and A read as rank 1.
TEST(Structure, RankAndTensionSurviveAColumnOrRowOf1e308) {
    const int m = 4, n = 3;
    for (int scaled_col : {0, 2}) {
        std::vector<double> A = paper::A_k, t;
        for (int i = 0; i < m; ++i) A[i * n + scaled_col] = std::ldexp(A[i * n + scaled_col], 1020);
        auto r = analyze(A, m, n, &t);
        EXPECT_EQ(r.rank, 3) << "column " << scaled_col;
        EXPECT_TRUE(r.controllable) << "column " << scaled_col << ": " << r.reason_text;
        for (double ti : t) EXPECT_NEAR(ti, 1.0, 1e-12);  // column scaling keeps A^T t = 0
    }
    std::vector<double> A = paper::A_k, t;
    for (int j = 0; j < n; ++j) A[j] = std::ldexp(A[j], 1000);
    EXPECT_EQ(analyze(A, m, n, &t).rank, 3);
    // The matrix: columns 2 and 3 give t2 = t1 - t4, t3 = t1 - 2 t4,
    // then column 1 reads 2e308 t4 + t4 = 0, so t4 = 0: rank 3, no t > 0.
    const std::vector<double> B = {1e308, -1, 0, 0, 1, -1, -1e308, 0, 1, 1, 1, 1};
    auto r = analyze(B, m, n, &t);
    EXPECT_EQ(exact_rank(B, m, n), 3);
    EXPECT_EQ(r.rank, 3);
    EXPECT_FALSE(r.has_tension_vector);
    EXPECT_TRUE(r.reasons & TENDON_REASON_NO_POSITIVE_TENSION);
    EXPECT_FALSE(r.reasons & TENDON_REASON_RANK_DEFICIENT) << r.reason_text;
}

// The velocity and force entry points compute on A over one power of two:
// there the 1e308 column leaves the others below rank_tol, so they refuse it
// and name the two entries too far apart, where the structure analysis (on
// the rescaled A) says rank 3. A truly rank-deficient A keeps its message.
TEST(Structure, EntryPointsNameEntriesTooFarApartForOneScale) {
    const std::vector<double> B = {1e308, -1, 0, 0, 1, -1, -1e308, 0, 1, 1, 1, 1};
    const std::vector<double> J = {1, 0, 0, 0, 1, 0, 0, 0, 1}, s_max = {1, 1, 1, 1};
    double v_a = -1;
    int flat = -1;
    tendon_error e{};
    EXPECT_EQ(tendon_dexterous_velocity(4, 3, B.data(), 3, J.data(), nullptr, s_max.data(), nullptr,
                                        &v_a, &flat, &e),
              TENDON_E_RANK_DEFICIENT);
    EXPECT_STREQ(e.message,
                 "structure matrix A (4x3) has rank 3 only with its rows and columns rescaled: "
                 "A[0][0] = 1e+308 and A[0][1] = -1 are too far apart for rank_tol = 1e-13 on one "
                 "scale; give A in units that keep its radii comparable");
    const std::vector<double> R = {1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0};  // rank 1
    EXPECT_EQ(tendon_dexterous_velocity(4, 3, R.data(), 3, J.data(), nullptr, s_max.data(), nullptr,
                                        &v_a, &flat, &e),
              TENDON_E_RANK_DEFICIENT);
    EXPECT_STREQ(e.message, "structure matrix A (4x3) has rank 1 < n = 3: some joint motions leave "
                            "every tendon still");
}

// Past settings.max_combinations the largest-margin tension vector comes
// from the simplex instead of enumerating vertices: on the paper's A (and on
// a 3-tendon Example 1) it equals the enumerated one, and a 40-tendon,
// 8-joint A with a known positive null vector (C(40,32) = 7.7e7 subsets) gets
// a verdict instead of TENDON_E_TOO_LARGE.
TEST(Structure, TensionVectorBySimplexWhenTooManyToEnumerate) {
    tendon_settings few{};
    tendon_settings_default(&few);
    few.max_combinations = 1;
    for (const auto &[A, m, n] : {std::tuple{paper::A_k, 4, 3}, std::tuple{paper::A_k2, 3, 2}}) {
        std::vector<double> t_enum(m), t_lp(m);
        tendon_structure_report r_enum{}, r_lp{};
        tendon_error e{};
        ASSERT_EQ(tendon_structure_analyze(m, n, A.data(), nullptr, t_enum.data(), &r_enum, &e), TENDON_OK);
        ASSERT_EQ(tendon_structure_analyze(m, n, A.data(), &few, t_lp.data(), &r_lp, &e), TENDON_OK)
            << e.message;
        EXPECT_TRUE(r_lp.has_tension_vector);
        EXPECT_NEAR(r_lp.tension_margin, r_enum.tension_margin, 1e-12);
        for (int i = 0; i < m; ++i) EXPECT_NEAR(t_lp[i], t_enum[i], 1e-9);
    }
    const int m = 40, n = 8;
    std::vector<double> A(m * n), t0(m), t(m);
    unsigned long long seed = 12345;
    auto uniform = [&] { return double((seed = seed * 6364136223846793005ull + 1442695040888963407ull) >> 11) * 0x1p-53; };
    for (double &ti : t0) ti = 0.5 + 1.5 * uniform();
    for (double &a : A) a = 2.0 * uniform() - 1.0;
    double tt = 0.0;
    for (double ti : t0) tt += ti * ti;
    for (int j = 0; j < n; ++j) {  // A <- A - t0 (t0^T A) / (t0^T t0): A^T t0 = 0
        double s = 0.0;
        for (int i = 0; i < m; ++i) s += t0[i] * A[i * n + j];
        for (int i = 0; i < m; ++i) A[i * n + j] -= t0[i] * s / tt;
    }
    tendon_structure_report r{};
    tendon_error e{};
    ASSERT_EQ(tendon_structure_analyze(m, n, A.data(), nullptr, t.data(), &r, &e), TENDON_OK) << e.message;
    EXPECT_EQ(r.rank, n);
    EXPECT_TRUE(r.has_tension_vector);
    for (int j = 0; j < n; ++j) {
        double s = 0.0, size = 0.0;
        for (int i = 0; i < m; ++i) s += A[i * n + j] * t[i], size += std::abs(A[i * n + j] * t[i]);
        EXPECT_LE(std::abs(s), 1e-12 * size) << "column " << j;
    }
    EXPECT_NEAR(*std::min_element(t.begin(), t.end()), 1.0, 1e-12);
    // t0 has margin min/mean >= 0.5/2: the largest margin is at least t0's.
    double mean0 = 0.0;
    for (double ti : t0) mean0 += ti / m;
    EXPECT_GE(r.tension_margin, *std::min_element(t0.begin(), t0.end()) / mean0 - 1e-9);
    for (int i = 0; i < m; ++i) A[i * n + 3] = std::abs(A[i * n + 3]) + 0.1;  // joint q4 one-way
    ASSERT_EQ(tendon_structure_analyze(m, n, A.data(), nullptr, t.data(), &r, &e), TENDON_OK) << e.message;
    EXPECT_FALSE(r.has_tension_vector);
    EXPECT_NE(std::string(r.reason_text).find("joint q4"), std::string::npos) << r.reason_text;
}
