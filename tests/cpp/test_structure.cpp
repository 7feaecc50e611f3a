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
// with t = (1, ..., 1), whose A^T t is -inf. Column 1 dominates every other
// entry by 1e306: rank 1, and no strictly positive t can cancel it (t3 + t7 +
// t8 would have to be 0).
TEST(Structure, NoTensionVectorWhenOneColumnDominatesNearTheDoubleRange) {
    const double big = -1.3676467248311552e+308;
    const std::vector<double> A = {-16, -16, -16, -16, -16,     10.625, -16, -15.875, -16, -16,
                                   15, big, -32, -16, -8.125,   -0.6123724356957998, 10.5, -1.75, -16, 5.25,
                                   -32, -16, -8.125, -15, 0,    10.625, -16, -15.875, -16, -16,
                                   15, big, -32, -16, -8.125,   25.625, big, -47.875, -32, -24.125};
    std::vector<double> t;
    auto r = analyze(A, 8, 5, &t);
    EXPECT_EQ(r.rank, 1);
    EXPECT_FALSE(r.has_tension_vector);
    EXPECT_FALSE(r.controllable);
    for (double ti : t) EXPECT_EQ(ti, 0.0);
}
