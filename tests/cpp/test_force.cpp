// C API of the force polytope, dexterous force and force ellipsoid: Example 2's
// closed form (t in [1, 10] N: a rhombic dodecahedron, f_a = 27 sqrt2 / 20,
// f_max = 2.7), hand-derived small cases, error paths with codes and message
// substrings, and the buffer-too-small retry.
#include <gtest/gtest.h>
#include <tendon/tendon.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../common/force_buffers.hpp"
#include "helpers.hpp"
#include "paper.hpp"

namespace {

using ForceBuf = tendon_test::ForceBuffers;

std::vector<double> ex2_J() {  // -(10/sqrt2) I at the paper's configuration
    tendon_kinematics k{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    std::vector<double> J(9);
    EXPECT_EQ(tendon_jacobian(&k, paper::ex2_q.data(), J.data(), nullptr), TENDON_OK);
    return J;
}

const std::vector<double> lo1(4, 1.0), hi10(4, 10.0);

TEST(ForcePolytope, Example2ClosedForm) {
    auto J = ex2_J();
    ForceBuf b(64, 64, 512, 3, 4);
    tendon_error e{};
    ASSERT_EQ(tendon_force_polytope(4, 3, paper::A_k.data(), 3, J.data(), lo1.data(), hi10.data(),
                                    nullptr, &b.p, &e),
              TENDON_OK)
        << e.message;
    EXPECT_EQ(b.p.n_vertices, 14);
    EXPECT_EQ(b.p.n_facets, 12);
    EXPECT_EQ(b.p.n_incidences, 48);
    EXPECT_TRUE(b.p.bounded && !b.p.empty && !b.p.flat);
    EXPECT_EQ(b.p.origin, TENDON_ORIGIN_INTERIOR);
    EXPECT_NEAR(b.p.inscribed_radius, 27 * paper::s2 / 20, 1e-12);
    EXPECT_NEAR(b.p.capacity_margin, 27 * paper::s2 / 20, 1e-12);
    EXPECT_NEAR(b.p.max_force, 2.7, 1e-12);
    for (int v = 0; v < 14; ++v) {
        for (int c = 0; c < 3; ++c) {  // A^T t = J^T f, J = J^T here
            double tau = 0.0;
            for (int i = 0; i < 4; ++i) tau += paper::A_k[i * 3 + c] * b.tensions[v * 4 + i];
            EXPECT_NEAR(tau, J[c * 3 + c] * b.vertices[v * 3 + c], 1e-12);
        }
        for (int i = 0; i < 4; ++i)
            EXPECT_TRUE(b.tensions[v * 4 + i] == 1.0 || b.tensions[v * 4 + i] == 10.0);
    }
    double fa = 0.0;
    int origin = 99;
    EXPECT_EQ(tendon_dexterous_force(4, 3, paper::A_k.data(), 3, J.data(), lo1.data(), hi10.data(),
                                     nullptr, &fa, &origin, nullptr),
              TENDON_OK);
    EXPECT_NEAR(fa, 27 * paper::s2 / 20, 1e-12);
    EXPECT_EQ(origin, TENDON_ORIGIN_INTERIOR);
}

// F scales with A. At 1e-170 every row norm squares below the smallest
// double, yet A has rank 3: generators must still be found (a zero-norm test
// once left too few of them and indexed past A's rows).
TEST(ForcePolytope, TinyStructureMatrixScales) {
    auto J = ex2_J();
    std::vector<double> A(paper::A_k.begin(), paper::A_k.end());
    for (double &a : A) a *= 1e-170;
    ForceBuf b(64, 64, 512, 3, 4);
    tendon_error e{};
    ASSERT_EQ(tendon_force_polytope(4, 3, A.data(), 3, J.data(), lo1.data(), hi10.data(), nullptr,
                                    &b.p, &e),
              TENDON_OK)
        << e.message;
    EXPECT_EQ(b.p.n_vertices, 14);
    EXPECT_EQ(b.p.n_facets, 12);
    EXPECT_NEAR(b.p.inscribed_radius / 1e-170, 27 * paper::s2 / 20, 1e-12);
    double fa = 0.0;
    ASSERT_EQ(tendon_dexterous_force(4, 3, A.data(), 3, J.data(), lo1.data(), hi10.data(), nullptr,
                                     &fa, nullptr, &e),
              TENDON_OK)
        << e.message;
    EXPECT_NEAR(fa / 1e-170, 27 * paper::s2 / 20, 1e-12);
}

// f = 16 x 1e-300 / 2.8e180 N is below the smallest double: refused, not 0.
TEST(ForcePolytope, ForcesOutsideTheDoubleRangeAreRefused) {
    const double A[] = {-16}, J[] = {2.774480017616305e+180}, hi[] = {1e-300};
    ForceBuf b(8, 8, 16, 1, 1);
    EXPECT_STATUS(tendon_force_polytope(1, 1, A, 1, J, nullptr, hi, nullptr, &b.p, err), TENDON_E_NUMERICAL,
                  "force scale max|A| max(t_max) / max|J| = 2^-1592 is outside the double range");
    double fa = 0.0;
    EXPECT_STATUS(tendon_dexterous_force(1, 1, A, 1, J, nullptr, hi, nullptr, &fa, nullptr, err),
                  TENDON_E_NUMERICAL, "2^-1592");
}

TEST(ForcePolytope, BufferTooSmallThenRetry) {
    auto J = ex2_J();
    ForceBuf small(4, 4, 4, 3, 4);
    tendon_error e{};
    EXPECT_EQ(tendon_force_polytope(4, 3, paper::A_k.data(), 3, J.data(), lo1.data(), hi10.data(),
                                    nullptr, &small.p, &e),
              TENDON_E_BUFFER_TOO_SMALL);
    EXPECT_NE(std::string(e.message).find("14 vertices, 12 facets, 48 incidences"), std::string::npos)
        << e.message;
    ForceBuf exact(small.p.n_vertices, small.p.n_facets, small.p.n_incidences, 3, 4);
    EXPECT_EQ(tendon_force_polytope(4, 3, paper::A_k.data(), 3, J.data(), lo1.data(), hi10.data(),
                                    nullptr, &exact.p, &e),
              TENDON_OK);
    EXPECT_EQ(exact.p.n_vertices, 14);
}

// tau = (t1 - t3, t2 - t3), J = [1 0]: tau_2 = 0 needs t2 = t3.
const std::vector<double> A3 = {1, 0, 0, 1, -1, -1};
const std::vector<double> J1 = {1, 0};

TEST(ForcePolytope, EmptySliceIsAResult) {
    const double lo[] = {0, 2, 0}, hi[] = {1, 3, 1};
    ForceBuf b(8, 8, 16, 1, 3);
    ASSERT_EQ(tendon_force_polytope(3, 2, A3.data(), 1, J1.data(), lo, hi, nullptr, &b.p, nullptr),
              TENDON_OK);
    EXPECT_TRUE(b.p.empty);
    EXPECT_EQ(b.p.n_vertices, 0);
    EXPECT_EQ(b.p.origin, TENDON_ORIGIN_EXTERIOR);
    EXPECT_EQ(b.p.capacity_margin, -std::numeric_limits<double>::infinity());
}

TEST(ForcePolytope, SliceInterval) {
    const double lo[] = {0, 2, 0}, hi[] = {1, 3, 2.5};  // f = t1 - t3 in [-2.5, -1]
    ForceBuf b(8, 8, 16, 1, 3);
    ASSERT_EQ(tendon_force_polytope(3, 2, A3.data(), 1, J1.data(), lo, hi, nullptr, &b.p, nullptr),
              TENDON_OK);
    ASSERT_EQ(b.p.n_vertices, 2);
    EXPECT_NEAR(std::min(b.vertices[0], b.vertices[1]), -2.5, 1e-12);
    EXPECT_NEAR(std::max(b.vertices[0], b.vertices[1]), -1.0, 1e-12);
    EXPECT_NEAR(b.p.capacity_margin, -1.0, 1e-12);
    EXPECT_EQ(b.p.origin, TENDON_ORIGIN_EXTERIOR);
}

TEST(ForcePolytope, SingularJacobianIsUnbounded) {
    const double J[] = {1, 0, 1, 0}, lo[] = {0.5, 0.5, 0.5}, hi[] = {2, 2, 2};
    ForceBuf b(8, 8, 16, 2, 3);
    ASSERT_EQ(tendon_force_polytope(3, 2, A3.data(), 2, J, lo, hi, nullptr, &b.p, nullptr), TENDON_OK);
    EXPECT_FALSE(b.p.bounded);
    EXPECT_FALSE(b.p.empty);
    EXPECT_EQ(b.p.max_force, std::numeric_limits<double>::infinity());
    EXPECT_EQ(b.p.n_vertices, 0);
    EXPECT_FALSE(std::isnan(b.p.capacity_margin));
}

TEST(ForcePolytope, BadInput) {
    auto J = ex2_J();
    const double *A = paper::A_k.data();
    ForceBuf b(64, 64, 512, 3, 4);
    const double neg[] = {1, -0.5, 1, 1}, high[] = {1, 1, 10, 1}, nan[] = {1, 1, 1, NAN};
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 3, J.data(), neg, hi10.data(), nullptr, &b.p, err),
                  TENDON_E_LIMITS, "t_min[1] = -0.5 must be >= 0");
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 3, J.data(), high, hi10.data(), nullptr, &b.p, err),
                  TENDON_E_LIMITS, "t_min[2] = 10 must be < t_max[2] = 10");
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 3, J.data(), nan, hi10.data(), nullptr, &b.p, err),
                  TENDON_E_NOT_FINITE, "t_min[3]");
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 4, J.data(), nullptr, hi10.data(), nullptr, &b.p, err),
                  TENDON_E_DIMENSION, "Jacobian has 4 rows");
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 3, J.data(), nullptr, nullptr, nullptr, &b.p, err),
                  TENDON_E_NULL_ARGUMENT, "t_max");
    EXPECT_STATUS(tendon_force_polytope(4, 3, A, 3, J.data(), nullptr, hi10.data(), nullptr, nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "out");
    EXPECT_STATUS(tendon_dexterous_force(4, 3, A, 3, J.data(), nullptr, hi10.data(), nullptr, nullptr,
                                         nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "f_a");
    const double w[] = {1, 0, 1, 1};
    EXPECT_STATUS(tendon_force_ellipsoid(4, 3, A, 3, J.data(), w, nullptr, nullptr, nullptr, nullptr,
                                         nullptr, err),
                  TENDON_E_INVALID_ARGUMENT, "weights[1] = 0 must be > 0");
    const double huge[] = {1, 1e300, 1, 1};
    std::vector<double> Abig(A, A + 12);
    Abig[3] = 1e10;  // row 1 times 1e300 overflows
    EXPECT_STATUS(tendon_force_ellipsoid(4, 3, Abig.data(), 3, J.data(), huge, nullptr, nullptr, nullptr,
                                         nullptr, nullptr, err),
                  TENDON_E_NUMERICAL, "weights x A exceeds the double range");
}

TEST(ForceEllipsoid, Example2IsASphere) {
    auto J = ex2_J();
    double radii[3], shape[9];
    tendon_ellipsoid_summary s{};
    ASSERT_EQ(tendon_force_ellipsoid(4, 3, paper::A_k.data(), 3, J.data(), nullptr, nullptr, radii,
                                     nullptr, shape, &s, nullptr),
              TENDON_OK);
    // A^T A = (9/2) I, S = 50 (2/9) I, radii 1/sqrt(100/9) = 0.3
    for (double r : radii) EXPECT_NEAR(r, 0.3, 1e-12);
    EXPECT_NEAR(shape[0], 100.0 / 9.0, 1e-10);
    EXPECT_NEAR(s.condition, 1.0, 1e-12);
}

}  // namespace
