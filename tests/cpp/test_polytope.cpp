// Velocity polytopes: Example 2's figure 4 and figure 6, a singular
// configuration, a one-way tendon, and a redundant 4-joint finger.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <cstring>

namespace {

std::vector<double> ex2_J() {
    tendon_kinematics k{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    std::vector<double> J(9);
    EXPECT_EQ(tendon_jacobian(&k, paper::ex2_q.data(), J.data(), nullptr), TENDON_OK);
    return J;
}

TEST(VelocityPolytope, Example2MatchesFigure6) {
    auto J = ex2_J();
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), nullptr,
                                       paper::ex2_smax.data(), nullptr, &b.p, &e),
              TENDON_OK)
        << e.message;
    EXPECT_EQ(b.p.n_vertices, 12);
    EXPECT_EQ(b.p.n_facets, 8);
    EXPECT_FALSE(b.p.flat);
    EXPECT_NEAR(b.p.inscribed_radius, paper::exact_va(), 1e-9);
    EXPECT_NEAR(b.p.max_speed, paper::exact_vmax(), 1e-9);
    EXPECT_NEAR(b.p.inscribed_radius, paper::printed_va, 1e-3 * paper::printed_va);
    EXPECT_NEAR(b.p.max_speed, paper::printed_vmax, 1e-3 * paper::printed_vmax);
    // Every printed vertex has exactly one computed vertex within 1e-3 relative.
    for (const auto &pv : paper::printed) {
        int hits = 0;
        for (int i = 0; i < b.p.n_vertices; ++i) {
            double dist = 0;
            for (int k = 0; k < 3; ++k) dist = std::max(dist, std::abs(b.v(i, k) - pv[k]));
            if (dist <= 1e-3 * paper::printed_vmax) ++hits;
        }
        EXPECT_EQ(hits, 1) << pv[0] << "," << pv[1] << "," << pv[2];
    }
    // Each facet of a simple 3-polytope with 12 vertices here is a polygon of >= 3 vertices.
    for (int f = 0; f < b.p.n_facets; ++f) EXPECT_GE(b.p.facet_start[f + 1] - b.p.facet_start[f], 3);
}

TEST(TendonPolytope, Example2BoxCutByTwoPlanes) {
    PolyBuf b;
    int used[3];
    ASSERT_EQ(tendon_tendon_polytope(4, 3, paper::A_k.data(), nullptr, paper::ex2_smax.data(), nullptr,
                                     nullptr, used, &b.p, nullptr),
              TENDON_OK);
    EXPECT_EQ(used[0], 0);
    EXPECT_EQ(used[2], 2);
    EXPECT_EQ(b.p.n_vertices, 12);
    EXPECT_EQ(b.p.n_facets, 8);
    // Vertices: 6 box corners with |s1+s2+s3| = 2, and 6 points on the planes |sum| = 4.
    int corners = 0, on_plane = 0;
    for (int i = 0; i < 12; ++i) {
        const double s = b.v(i, 0) + b.v(i, 1) + b.v(i, 2);
        bool corner = true;
        for (int k = 0; k < 3; ++k) corner = corner && std::abs(std::abs(b.v(i, k)) - 2) < 1e-12;
        if (corner && std::abs(std::abs(s) - 2) < 1e-12) ++corners;
        if (std::abs(std::abs(s) - 4) < 1e-12) ++on_plane;
    }
    EXPECT_EQ(corners, 6);
    EXPECT_EQ(on_plane, 6);
    EXPECT_NEAR(b.p.inscribed_radius, 2.0, 1e-12);  // the box faces at distance 2
}

TEST(VelocityPolytope, SingularConfigurationIsFlat) {
    tendon_kinematics k{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const double q[2] = {0.4, 0.0};
    double J[4];
    ASSERT_EQ(tendon_jacobian(&k, q, J, nullptr), TENDON_OK);
    const double smax[3] = {1, 1, 1};
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(3, 2, paper::A_k1.data(), 2, J, nullptr, smax, nullptr, &b.p,
                                       nullptr),
              TENDON_OK);
    EXPECT_TRUE(b.p.flat);
    EXPECT_EQ(b.p.affine_dim, 1);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
    EXPECT_EQ(b.p.n_vertices, 2);  // a segment along the tangent of the arm
    EXPECT_EQ(b.p.n_facets, 0);
    EXPECT_GT(b.p.max_speed, 0.0);
    double va = -1;
    int flat = 0;
    ASSERT_EQ(tendon_dexterous_velocity(3, 2, paper::A_k1.data(), 2, J, nullptr, smax, nullptr, &va,
                                        &flat, nullptr),
              TENDON_OK);
    EXPECT_EQ(va, 0.0);
    EXPECT_EQ(flat, 1);
}

// S_v of a nearly singular square J (cond 1.6e12) is a slab: row 2 of A J^-1
// confines it to |v . u| <= 7.1266065287751690e-10 (the true v_a: A J^-1 in
// rational arithmetic, then min over rows of min(hi, -lo) / |row|) while it
// extends over about 10 in the other directions. Thinner than vertex_tol
// times its size, it is flat; it must never report a v_a above the true one.
TEST(VelocityPolytope, SlabThinnerThanItsResolutionIsFlat) {
    const double A[24] = {17.75, 17.75, -15.75, 0, 17.5, 17.75, 17.75, 19.75,
                          31.75, 31.750000000403226, 31.749999999593602, -16,
                          31.750000000374648, 31.750000000200028, -19.500000000122853, 31.750000000403226,
                          63.500000000749296, 63.500000000400057, -39.000000000245706, 63.500000000806452,
                          31.750000000403226, 31.750000000403226, 31.75, 31.750000000403226};
    const double J[16] = {31.750000000403226, 31.750000000403226, -14.250000000101176, 17.75,
                          31.750000000403226, 31.7500000000508, -15.5, -15.5,
                          -15.5, -15.5, -15.5, -15.5,
                          31.750000000403226, 31.750000000403226, 31.750000000403226, 15.749999999799975};
    const double smin[6] = {-0.5, -2.5, -0.5, -1.5, -1, -0.5}, smax[6] = {0.5, 2.5, 2.5, 2.5, 0.5, 1};
    const double true_va = 7.1266065287751690e-10;
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(6, 4, A, 4, J, smin, smax, nullptr, &b.p, nullptr), TENDON_OK);
    EXPECT_TRUE(b.p.flat);
    EXPECT_LE(b.p.inscribed_radius, true_va * (1 + 1e-6));
    double va = -1;
    ASSERT_EQ(tendon_dexterous_velocity(6, 4, A, 4, J, smin, smax, nullptr, &va, nullptr, nullptr),
              TENDON_OK);
    EXPECT_NEAR(va, true_va, 1e-6 * true_va);
}

// One-way limits of 7.3e-304 and 0.5 beside a row of 8.3e-309: on one scale
// the small limit would keep a few bits only (a vertex 9 % beyond a facet),
// so the polytope is refused, naming the constraint.
TEST(VelocityPolytope, LimitThatOneScaleWouldRoundIsRefused) {
    const double A[6] = {-15.875, 8.6582075204501796e-304, -16, -16, 0, 8.3494911425617911e-309};
    const double J[4] = {0, -6.125, -16, -15.625};
    const double smin[3] = {0, 0, 0}, smax[3] = {7.291122012766011e-304, 0.5, 0.5};
    PolyBuf b;
    tendon_error err{};
    EXPECT_EQ(tendon_velocity_polytope(3, 2, A, 2, J, smin, smax, nullptr, &b.p, &err), TENDON_E_NUMERICAL);
    EXPECT_NE(std::strstr(err.message, "constraint 0: its speed limits"), nullptr) << err.message;
    EXPECT_NE(std::strstr(err.message, "more than the double range"), nullptr) << err.message;
}

TEST(VelocityPolytope, OneWayTendonPutsOriginOnAFacet) {
    auto J = ex2_J();
    const double smin[4] = {0, -2, -2, -4}, smax[4] = {2, 2, 2, 4};
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), smin, smax, nullptr, &b.p,
                                       nullptr),
              TENDON_OK);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
    EXPECT_FALSE(b.p.flat);
}

TEST(VelocityPolytope, FastVaEqualsPolytopeVa) {
    auto J = ex2_J();
    const double smin[4] = {-1, -2, -0.5, -4}, smax[4] = {2, 1.5, 2, 3};
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), smin, smax, nullptr, &b.p,
                                       nullptr),
              TENDON_OK);
    double va;
    ASSERT_EQ(tendon_dexterous_velocity(4, 3, paper::A_k.data(), 3, J.data(), smin, smax, nullptr, &va,
                                        nullptr, nullptr),
              TENDON_OK);
    EXPECT_NEAR(va, b.p.inscribed_radius, 1e-12);
}

TEST(VelocityPolytope, FourJointFingerInThreeD) {
    // Abduction + three flexions, 5 tendons, pseudo-triangular routing.
    const double pi = paper::kPi;
    const std::vector<double> dh = {1, pi / 2, 0, 0, 4, 0, 0, 0, 3, 0, 0, 0, 2, 0, 0, 0};
    tendon_kinematics k{TENDON_MODEL_DH, 4, dh.data()};
    const double q[4] = {0.1, 0.5, 0.6, 0.4};
    double J[12];
    ASSERT_EQ(tendon_jacobian(&k, q, J, nullptr), TENDON_OK);
    const std::vector<double> A = {1, 0, 0, 0, -1, 1, 0, 0, -1, -1, 1, 0, -1, -1, -1, 1, 1, 1, 1, -1};
    const double smax[5] = {1, 1, 1, 1, 1.5};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(5, 4, A.data(), 3, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK)
        << e.message;
    EXPECT_EQ(b.p.dim, 3);
    EXPECT_FALSE(b.p.flat);
    EXPECT_GT(b.p.inscribed_radius, 0.0);
    EXPECT_GT(b.p.n_vertices, 4);
    // Every vertex lies on at least 3 facets and inside every facet halfspace.
    for (int i = 0; i < b.p.n_vertices; ++i) {
        int on = 0;
        for (int f = 0; f < b.p.n_facets; ++f) {
            double s = -b.p.offsets[f];
            for (int c = 0; c < 3; ++c) s += b.p.normals[f * 3 + c] * b.v(i, c);
            EXPECT_LE(s, 1e-9);
            if (std::abs(s) < 1e-9) ++on;
        }
        EXPECT_GE(on, 3);
    }
}

TEST(Polytope, BufferTooSmallReportsSizes) {
    auto J = ex2_J();
    PolyBuf b(4, 4, 4, 3);
    tendon_error e{};
    EXPECT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), nullptr,
                                       paper::ex2_smax.data(), nullptr, &b.p, &e),
              TENDON_E_BUFFER_TOO_SMALL);
    EXPECT_EQ(b.p.n_vertices, 12);
    EXPECT_EQ(b.p.n_facets, 8);
    EXPECT_NE(std::string(e.message).find("12 vertices"), std::string::npos);
}

// The buffer-too-small protocol end to end (the helper the fuzz targets use):
// Example 2's S_v with capacities of 1 is too small; repeated with exactly
// the counts reported it succeeds, and equals a call with ample buffers bit
// for bit.
TEST(Polytope, RetryWithReportedSizesGivesTheSamePolytope) {
    auto J = ex2_J();
    auto call = [&](tendon_polytope *p, tendon_error *err) {
        return tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), nullptr,
                                        paper::ex2_smax.data(), nullptr, p, err);
    };
    tendon_test::PolytopeBuffers b;
    tendon_error e{};
    std::vector<int> statuses;
    const tendon_test::PolytopeCalls c =
        tendon_test::call_polytope(call, 3, b, e, 1, [&](int rc, const tendon_error &) { statuses.push_back(rc); });
    EXPECT_EQ(statuses, (std::vector<int>{TENDON_E_BUFFER_TOO_SMALL, TENDON_OK}));
    ASSERT_EQ(c.rc, TENDON_OK) << e.message;
    EXPECT_TRUE(c.retried);
    EXPECT_TRUE(c.plausible);
    EXPECT_TRUE(c.counts_kept);
    EXPECT_EQ(b.p.n_vertices, 12);
    EXPECT_EQ(b.p.n_facets, 8);
    EXPECT_EQ(b.facet_vertices.size(), size_t(b.p.n_incidences));
    PolyBuf ref;
    ASSERT_EQ(call(&ref.p, &e), TENDON_OK) << e.message;
    ASSERT_EQ(ref.p.n_incidences, b.p.n_incidences);
    EXPECT_EQ(std::memcmp(ref.p.vertices, b.p.vertices, sizeof(double) * 12 * 3), 0);
    EXPECT_EQ(std::memcmp(ref.p.normals, b.p.normals, sizeof(double) * 8 * 3), 0);
    EXPECT_EQ(std::memcmp(ref.p.offsets, b.p.offsets, sizeof(double) * 8), 0);
    EXPECT_EQ(std::memcmp(ref.p.facet_start, b.p.facet_start, sizeof(int) * 9), 0);
    EXPECT_EQ(std::memcmp(ref.p.facet_vertices, b.p.facet_vertices, sizeof(int) * ref.p.n_incidences), 0);
}

}  // namespace
