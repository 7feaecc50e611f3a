// Regression tests for inputs from the fuzz targets (tests/fuzz). Each test
// names the property it pins; the inputs themselves are also in
// tests/fuzz/corpus/<target>/regress_*.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>

namespace {

// A nearly singular J (row 2 = 2 row 1 + 1.5e-8) gives a long, thin but
// full-dimensional S_v: facet distances ~3e-9, vertices ~1e8 away. It must
// keep its facets (at least 3, not flat) and its v_a must match the closed
// form's (2.9e-9).
TEST(Hardening, ThinPolytopeKeepsItsFacets) {
    const double J[4] = {1, 2, 2.0000000149011612, 4};
    const double smax[3] = {1, 1, 1};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(3, 2, paper::A_k1.data(), 2, J, nullptr, smax, nullptr, &b.p, &e),
              TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 0);
    EXPECT_GE(b.p.n_facets, 3);
    double va = -1;
    ASSERT_EQ(tendon_dexterous_velocity(3, 2, paper::A_k1.data(), 2, J, nullptr, smax, nullptr, &va,
                                        nullptr, &e), TENDON_OK);
    EXPECT_GT(va, 0.0);
    EXPECT_NEAR(b.p.inscribed_radius, va, 1e-6 * va);
}

// A and J with entries of 1e300, 1e160 or 1e-160 (J^T J and A^T A over- or
// underflow): isotropy and the ellipsoid must be scale-covariant,
// c(a A, j J) = (j / a) c(A, J), with no NaN.
TEST(Hardening, IsotropyAndEllipsoidSurviveExtremeScales) {
    std::vector<double> J(4);
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    ASSERT_EQ(tendon_jacobian(&kin, paper::ex1_q.data(), J.data(), nullptr), TENDON_OK);
    for (double s : {1e160, 1e-160, 1e300}) {
        std::vector<double> A = paper::A_k1, Js = J;
        for (double &x : A) x *= s;
        for (double &x : Js) x *= s;
        tendon_isotropy_result iso{};
        tendon_error e{};
        ASSERT_EQ(tendon_isotropy(3, 2, A.data(), 2, Js.data(), nullptr, &iso, &e), TENDON_OK) << e.message;
        EXPECT_EQ(iso.isotropic, 1) << "scale " << s;
        EXPECT_NEAR(iso.c, 2.5, 1e-12) << "scale " << s;
        EXPECT_LE(iso.residual, 1e-12);
        double radii[2];
        tendon_ellipsoid_summary sum{};
        ASSERT_EQ(tendon_velocity_ellipsoid(3, 2, A.data(), 2, Js.data(), nullptr, radii, nullptr, nullptr,
                                            &sum, &e), TENDON_OK);
        EXPECT_NEAR(radii[0], 2.5, 1e-12);
        EXPECT_NEAR(radii[1], 2.5, 1e-12);
        EXPECT_EQ(sum.rank, 2);
    }
    // A tiny A and a huge J: c = 2.5e300 is representable and must come out.
    std::vector<double> A = paper::A_k1, Js = J;
    for (double &x : A) x *= 1e-150;
    for (double &x : Js) x *= 1e150;
    tendon_isotropy_result iso{};
    ASSERT_EQ(tendon_isotropy(3, 2, A.data(), 2, Js.data(), nullptr, &iso, nullptr), TENDON_OK);
    EXPECT_NEAR(iso.c / 2.5e300, 1.0, 1e-12);
}

// Rows whose plain norm() under- or overflows (denormal entries, entries
// above ~1e154) are constraints like any other: the extra tendon
// |1e-310 * thetadot_1| <= 1e-310 (i.e. |thetadot_1| <= 1) must cut S_v, and
// A and the limits scaled together by 1e-300 or 1e200 must give the same S_v.
TEST(Hardening, ExtremeRowsAreConstraintsLikeAnyOther) {
    const double J[4] = {1, 0, 0, 1};
    for (double s : {1e-310}) {
        std::vector<double> A = paper::A_k1;
        A.push_back(s);
        A.push_back(0.0);
        const double smax[4] = {10, 10, 10, s};
        PolyBuf b;
        tendon_error e{};
        ASSERT_EQ(tendon_velocity_polytope(4, 2, A.data(), 2, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK)
            << e.message;
        double xmax = 0;
        for (int v = 0; v < b.p.n_vertices; ++v) xmax = std::max(xmax, std::abs(b.v(v, 0)));
        EXPECT_NEAR(xmax, 1.0, 1e-9) << "scale " << s;
        EXPECT_NEAR(b.p.inscribed_radius, 1.0, 1e-9) << "scale " << s;
    }
    const double smax1[3] = {1, 1, 1};
    PolyBuf ref;
    ASSERT_EQ(tendon_velocity_polytope(3, 2, paper::A_k1.data(), 2, J, nullptr, smax1, nullptr, &ref.p, nullptr),
              TENDON_OK);
    for (double s : {1e-300, 1e200}) {
        std::vector<double> A = paper::A_k1;
        for (double &x : A) x *= s;
        const double smax[3] = {s, s, s};
        PolyBuf b;
        tendon_error e{};
        ASSERT_EQ(tendon_velocity_polytope(3, 2, A.data(), 2, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK)
            << "scale " << s << ": " << e.message;
        ASSERT_EQ(b.p.n_vertices, ref.p.n_vertices);
        ASSERT_EQ(b.p.n_facets, ref.p.n_facets);
        for (int v = 0; v < b.p.n_vertices * 2; ++v) EXPECT_NEAR(b.p.vertices[v], ref.p.vertices[v], 1e-12);
        EXPECT_NEAR(b.p.inscribed_radius, ref.p.inscribed_radius, 1e-12);
    }
}

}  // namespace

namespace {

// rank_tol and vertex_tol of 1e300, 1, a denormal or below eps: at 1 or more
// every A has rank 0 (any vector would pass as a tension vector), below eps a
// rank-1 A gets through and isotropy is NaN. Each must be rejected as an
// invalid argument.
TEST(Hardening, RelativeTolerancesMustBeInEpsToOne) {
    const double A[3] = {1, -1, 0.5};
    tendon_structure_report rep;
    for (double bad : {1e300, 1.0, 1.27465e-313, 1e-17}) {
        tendon_settings st;
        tendon_settings_default(&st);
        st.rank_tol = bad;
        EXPECT_STATUS(tendon_structure_analyze(3, 1, A, &st, nullptr, &rep, err), TENDON_E_INVALID_ARGUMENT,
                      "settings.rank_tol");
        tendon_settings_default(&st);
        st.vertex_tol = bad;
        EXPECT_STATUS(tendon_structure_analyze(3, 1, A, &st, nullptr, &rep, err), TENDON_E_INVALID_ARGUMENT,
                      "settings.vertex_tol");
    }
}

// A limit interval of width 7e-304 beside widths of 2: within vertex_tol S_s
// is flat, and must be reported flat (affine_dim 1, v_a = 0, no facets)
// rather than full-dimensional with 1 facet.
TEST(Hardening, SlabThinnerThanToleranceIsFlat) {
    const double smax[3] = {1, 1, 3.6455610097781987e-304};
    const int ind[2] = {0, 1};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_tendon_polytope(3, 2, paper::A_k1.data(), nullptr, smax, ind, nullptr, nullptr, &b.p, &e),
              TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 1);
    EXPECT_EQ(b.p.affine_dim, 1);
    EXPECT_EQ(b.p.n_facets, 0);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
}

}  // namespace

namespace {

// A nearly singular A_I (rows 0 and 1 parallel up to 1e-11): B A_I - A_D
// must be rounding in |B| |A_I| (backward stable), not cond(A_I) * eps *
// |A_D| as from the explicit inverse (1e-4 relative).
TEST(Hardening, CoordinationResidualIsBackwardStable) {
    const double d = 1e-11;
    const double A[6] = {1, 1, 1, 1 + d, 2, 3};  // rows 0,1 nearly parallel
    const int ind[2] = {0, 1};
    int io[2], dep[1];
    double B[2];
    tendon_error e{};
    ASSERT_EQ(tendon_coordination(3, 2, A, ind, nullptr, io, dep, B, &e), TENDON_OK) << e.message;
    const double scale = (std::abs(B[0]) + std::abs(B[1])) * (1 + d) + 3;
    EXPECT_NEAR(B[0] * A[0] + B[1] * A[2], 2.0, 1e-14 * scale);
    EXPECT_NEAR(B[0] * A[1] + B[1] * A[3], 3.0, 1e-14 * scale);
}

// A huge J (1e200): the vertices are finite, and v_max must be too (their
// plain norm overflows).
TEST(Hardening, HugeVerticesHaveFiniteMaxSpeed) {
    const double J[4] = {1e200, 0, 0, 1e200};
    const double smax[3] = {1, 1, 1};
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(3, 2, paper::A_k1.data(), 2, J, nullptr, smax, nullptr, &b.p, nullptr),
              TENDON_OK);
    EXPECT_TRUE(std::isfinite(b.p.max_speed));
    EXPECT_GT(b.p.max_speed, 1e199);
}

// isotropy_tol = 1e300 would call every finger isotropic (the residual is at
// most 1, and the zero-Jacobian branch would contradict the header's
// "isotropic = residual <= isotropy_tol"): it must be rejected.
TEST(Hardening, IsotropyTolMustBeBelowOne) {
    const double J[4] = {1, 0, 0, 1};
    tendon_settings st;
    tendon_settings_default(&st);
    st.isotropy_tol = 1e300;
    tendon_isotropy_result r;
    EXPECT_STATUS(tendon_isotropy(3, 2, paper::A_k1.data(), 2, J, &st, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "settings.isotropy_tol = 1e+300 must be in (0, 1)");
}

}  // namespace

namespace {

// An A with two equal rows: a basis holding both is exactly singular (its
// solve is NaN) although PartialPivLU::rcond() estimates 0.0176. It must be
// skipped: S_v is full-dimensional for J = I, and flat for a J with three
// equal rows.
TEST(Hardening, ExactlySingularBasisIsSkipped) {
    const double A[24] = {17.75, 17.75, 21.75, 31.750000000403226, 31.750000000403226, 17.75, 15.875, -1e-300,
                          21.75, 31.75, 31.750000000403226, 31.749999999606302, -15.5, -15.5, -15.5, -15.5,
                          -15.5, -16, -16, -16, -15.5, -15.5, -15.5, -15.5};
    const double I[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const double J[16] = {-16, -16, -15, -15.5, -15.5, -15.5, -15.5, -15.5,
                          -15.5, -15.5, -15.5, -15.5, -15.5, -15.5, -15.5, -15.5};
    const double smax[6] = {2.5, 2.5, 2.5, 2.5, 31.750000000403226, 0.5};
    PolyBuf b(1000, 1000, 20000);
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(6, 4, A, 4, I, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 0);
    ASSERT_EQ(tendon_velocity_polytope(6, 4, A, 4, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 1);  // J has three equal rows
}

// A far-away constraint |1e-300 s| <= 2.5 (extent 2.5e300) beside rows of
// extent ~0.2: the vertices of S_s must keep every other limit (-16/13.5 s
// within 2.5), the tolerance must not grow with the far row's extent.
TEST(Hardening, FarAwayConstraintDoesNotLoosenTheOthers) {
    const double A[6] = {13.5, -1e-300, -16, -15.5, -15.5, -15.5};
    const double smax[6] = {2.5, 2.5, 2.5, 2.5, 2.5, 2.5};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_tendon_polytope(6, 1, A, nullptr, smax, nullptr, nullptr, nullptr, &b.p, &e), TENDON_OK)
        << e.message;
    for (int v = 0; v < b.p.n_vertices; ++v) EXPECT_LE(std::abs(b.v(v, 0) * 16 / 13.5), 2.5 * (1 + 1e-12));
}

// With lower limits 0 the origin is a vertex, so v_a must be 0 exactly (not
// a rounding residue such as 1.1e-16 > |vertex| = 0).
TEST(Hardening, OriginVertexGivesZeroVa) {
    const double A[6] = {1, 0, -1, 1, -1, -1};
    const double smin[3] = {0, 0, -1}, smax[3] = {1, 1, 1};
    const double J[4] = {3, 1, 1, 2};
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(3, 2, A, 2, J, smin, smax, nullptr, &b.p, nullptr), TENDON_OK);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
}

// A projection whose image has fewer than dim+1 distinct points (a hull
// with no interior; corpus/polytope/regress_heap_overflow): it must return
// OK or TENDON_E_NUMERICAL and stay inside its arrays (ASan).
TEST(Hardening, DegenerateProjectionDoesNotOverflow) {
    const double A[12] = {1.8371173070873834, 4.7783097445370715e-299, -16, -15.25, -16, -15,
                          -15.875, -16, 4.1665811754761315e-309, 0, -0.00014950475635289992, 1.7320508075688772};
    const double J[6] = {-16, -16, -16, -10.25, -27, 3};
    const double smin[4] = {-2.8114201124953214e+284, -0.5, -4, -0.5}, smax[4] = {0.5, 2.5, 0.5, 0.5};
    PolyBuf b;
    tendon_error e{};
    const int rc = tendon_velocity_polytope(4, 3, A, 2, J, smin, smax, nullptr, &b.p, &e);
    EXPECT_TRUE(rc == TENDON_OK || rc == TENDON_E_NUMERICAL) << rc << " " << e.message;
}

}  // namespace

namespace {

// x = M^-1 y for a small row-major n x n M (Gaussian elimination with
// partial pivoting, written out here so the check is independent of the
// library's own solves).
std::vector<double> solve(const double *M, const double *y, int n) {
    std::vector<double> a(M, M + n * n), x(y, y + n);
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (std::abs(a[i * n + k]) > std::abs(a[p * n + k])) p = i;
        for (int j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
        std::swap(x[k], x[p]);
        for (int i = k + 1; i < n; ++i) {
            const double l = a[i * n + k] / a[k * n + k];
            for (int j = k; j < n; ++j) a[i * n + j] -= l * a[k * n + j];
            x[i] -= l * x[k];
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        for (int j = i + 1; j < n; ++j) x[i] -= a[i * n + j] * x[j];
        x[i] /= a[i * n + i];
    }
    return x;
}

// A with three nearly parallel rows (cond 4.9e11) makes P a sliver 2e10 long
// and S_v flat. Every vertex of S_v must keep every tendon limit to rounding
// (projected onto the points' leading singular subspace they move by the
// sliver's thickness: tendon 0 at 31.95 for a limit of 31.75, others at
// -3.06 for -2.5).
TEST(Hardening, FlatSliverVerticesKeepTheLimits) {
    const double t = 31.750000000403226;
    const double A[24] = {17.75, 17.75, -15.75, 0, 17.75, 17.75, 17.75, 19.75,
                          31.75, t, 31.75, 31.750000000292101, 11.5, 11.5, 11.5, 11.5,
                          11.5, 11.5, 11.5, 15.875, t, t, 31.750000000200028, 31.750000000200028};
    const double J[16] = {t, t, -14.250000000101176, 17.75, t, 31.7500000000508, -15.5, -15.5,
                          -15.5, -15.5, -15.5, -15.5, 15.875, 17.75, 17.75, 17.75};
    const double smin[6] = {0, -2.5, -2.5, -2.5, -2.5, -2.5}, smax[6] = {t, 2.5, 2.5, 2.5, 2.5, 2.5};
    PolyBuf sv;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(6, 4, A, 4, J, smin, smax, nullptr, &sv.p, &e), TENDON_OK) << e.message;
    EXPECT_EQ(sv.p.flat, 1);
    EXPECT_EQ(sv.p.inscribed_radius, 0.0);
    ASSERT_GE(sv.p.n_vertices, 2);
    for (int v = 0; v < sv.p.n_vertices; ++v) {
        // Tendon speeds A J^-1 v. cond(J) = 83 and |v| ~ 2e10, so the solve
        // itself is good to ~0.03 in these speeds; projected vertices break
        // the limits by 0.2-0.56.
        const std::vector<double> q = solve(J, sv.p.vertices + 4 * v, 4);
        for (int i = 0; i < 6; ++i) {
            double s = 0;
            for (int c = 0; c < 4; ++c) s += A[i * 4 + c] * q[c];
            EXPECT_LE(s, smax[i] + 0.05) << "vertex " << v << " tendon " << i;
            EXPECT_GE(s, smin[i] - 0.05) << "vertex " << v << " tendon " << i;
        }
    }
}

// Limits of 2.2e-310 (subnormal) beside 2.5: the whole polytope is smaller
// than an absolute tolerance of 1e-300. S_v must be full-dimensional with at
// least 3 facets and the closed form's positive v_a.
TEST(Hardening, SubnormalLimitsKeepAFullPolytope) {
    const double A[6] = {-32, -16, 4.25, 4.25, 160.00000000016001, 80};
    const double J[4] = {0, 17.250000000084526, 0.2499999999968, -14.5};
    const double smax[3] = {2.5, 2.1999999999999834e-310, 2.1999999999999834e-310};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(3, 2, A, 2, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    double va = -1;
    int flat = -1;
    ASSERT_EQ(tendon_dexterous_velocity(3, 2, A, 2, J, nullptr, smax, nullptr, &va, &flat, &e), TENDON_OK);
    EXPECT_EQ(flat, 0);
    EXPECT_GT(va, 0.0);
    EXPECT_EQ(b.p.flat, 0);
    EXPECT_GE(b.p.n_facets, 3);
    EXPECT_NEAR(b.p.inscribed_radius, va, 1e-6 * va);
}

// J with two equal rows and a third parallel to them up to 3e-12: its
// adjugate "inverse" is rounding noise that can pass a condition test. The
// closed form and the polytope must both say flat, v_a = 0.
TEST(Hardening, FastVaSeesASingularJWithEqualRows) {
    const double A[12] = {-15.875, 7.875, -12.125, 2.1999999999999834e-310, -8, -16,
                          -3.5, -13.25, -5.875, -3.5, 15.75, 15.75};
    const double J[9] = {0.75, 5, 6.75, 0.75, 5, 6.75, -3.2812500000032814, -21.875, -29.53125};
    const double smax[4] = {1.5, 1.5, 1.5, 1.5};
    double va = -1;
    int flat = -1;
    tendon_error e{};
    ASSERT_EQ(tendon_dexterous_velocity(4, 3, A, 3, J, nullptr, smax, nullptr, &va, &flat, &e), TENDON_OK)
        << e.message;
    EXPECT_EQ(flat, 1);
    EXPECT_EQ(va, 0.0);
    PolyBuf b;
    ASSERT_EQ(tendon_velocity_polytope(4, 3, A, 3, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 1);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
}

// J nearly singular (det 8e-10 against entries of 60;
// corpus/polytope/regress_long_62552423): it passes the singularity test,
// but no basis of A J^-1 is well enough conditioned for a vertex. S_v must
// then come from J P (A itself is fine), not an error.
TEST(Hardening, IllConditionedTaskMatrixFallsBackToJP) {
    const double A[6] = {6.6085891531262766e-310, -16, 11.75, 11.75, -27, -14.75};
    const double J[4] = {-16, 13, -63.000000000063004, 51.1875};
    const double smin[3] = {0, -15.625, 0}, smax[3] = {0.5, 0, 2.5};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(3, 2, A, 2, J, smin, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    EXPECT_GE(b.p.n_vertices, 2);
}

// Denormal limits (in raw units 4.9e-324 leaves one bit of precision and
// zero tolerances). The polytope scales with its limits, so Example 2 with
// limits times 2^-1060 (about 1e-319, 14 bits left in the vertices) must be
// Example 2 times 2^-1060: 12 vertices, 8 facets.
TEST(Hardening, DenormalLimitsScaleTheWholePolytope) {
    std::vector<double> J(9);
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    ASSERT_EQ(tendon_jacobian(&kin, paper::ex2_q.data(), J.data(), nullptr), TENDON_OK);
    std::vector<double> tiny(4);
    for (int i = 0; i < 4; ++i) tiny[i] = std::ldexp(paper::ex2_smax[i], -1060);
    PolyBuf ref, b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), nullptr, paper::ex2_smax.data(),
                                       nullptr, &ref.p, &e), TENDON_OK) << e.message;
    ASSERT_EQ(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J.data(), nullptr, tiny.data(), nullptr,
                                       &b.p, &e), TENDON_OK) << e.message;
    EXPECT_EQ(b.p.flat, 0);
    ASSERT_EQ(b.p.n_vertices, 12);
    EXPECT_EQ(b.p.n_facets, 8);
    for (int v = 0; v < 12; ++v) {
        double best = 1e300;  // distance to the nearest scaled reference vertex
        for (int w = 0; w < 12; ++w) {
            double d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(std::ldexp(b.v(v, k), 1060) - ref.v(w, k)));
            best = std::min(best, d);
        }
        EXPECT_LT(best, 1e-3 * ref.p.max_speed) << "vertex " << v;
    }
    EXPECT_NEAR(std::ldexp(b.p.inscribed_radius, 1060), paper::exact_va(), 1e-3 * paper::exact_va());
}

// A binding limit of 2.2e-310 beside a far-away constraint (4 / 1e-300):
// scaled by its largest limit the binding one underflows to 0. S_v, an
// interval of half-width 4.4e-310, must be full-dimensional and agree with
// the closed form.
TEST(Hardening, BindingTinyLimitBesideAHugeOne) {
    const double A[5] = {2, 4, -1e-300, -1.5, 15.875};
    const double J[1] = {31.7499999999111};
    const double smax[5] = {2.5, 1, 4, 2, 2.1999999999999834e-310};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(5, 1, A, 1, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    double va = -1;
    int flat = -1;
    ASSERT_EQ(tendon_dexterous_velocity(5, 1, A, 1, J, nullptr, smax, nullptr, &va, &flat, &e), TENDON_OK);
    EXPECT_EQ(flat, 0);
    EXPECT_EQ(b.p.flat, 0);
    EXPECT_EQ(b.p.n_vertices, 2);
    const double want = 2.1999999999999834e-310 / 15.875 * 31.7499999999111;  // exact: the interval's half-width
    // The two constraint distances (4.4e-310 and 1.3e302) are 2^2030 apart:
    // no common double scale holds both (the binding one keeps a few bits,
    // 1.2 % error). The far row is redundant, so the polytope of the others
    // is the answer, at full precision.
    EXPECT_NEAR(b.p.inscribed_radius, want, 1e-9 * want);
    EXPECT_NEAR(va, want, 1e-9 * want);
}

// A row of A of 9.9e-324 carrying a one-way tendon (s_min = 0) beside rows
// of 10 (scaled by A's largest entry that row becomes 0). The constraint
// q <= 0 must be kept: S_v = [0, 3.2375], the origin on a facet, v_a = 0.
TEST(Hardening, DenormalRowOfAOneWayTendonIsKept) {
    const double A[3] = {-9.8813129168249309e-324, -5.75, -10};
    const double J[1] = {-9.25};
    const double smin[3] = {0, -3.5, -3.5}, smax[3] = {0.5, 3.5, 3.5};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(3, 1, A, 1, J, smin, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    ASSERT_EQ(b.p.n_vertices, 2);
    const double lo = std::min(b.v(0, 0), b.v(1, 0)), hi = std::max(b.v(0, 0), b.v(1, 0));
    EXPECT_EQ(lo, 0.0);                       // q <= 0 and J < 0: v >= 0
    EXPECT_NEAR(hi, 3.5 / 10 * 9.25, 1e-12);  // |10 q| <= 3.5
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
}

// J with sigma ratio ~1e-12 (its last row is -3.9375 times its second up
// to 1e-9): singular by its 1-norm condition number at rank_tol, though not
// by its singular values, and A's near-null direction lines up with J's
// (the exact J P has some thickness). The polytope and the closed form must
// agree: flat, v_a 0.
TEST(Hardening, PolytopeAndClosedFormAgreeOnASingularJ) {
    const double A[24] = {17.75, 17.75, -15.75, 0, 17.75, 17.75, 17.75, 19.75,
                          31.75, 31.750000000403226, 31.75, 31.750000000292101, 11.5, 11.5, 11.5, 11.5,
                          11.5, 11.5, 11.5, 15.875, 31.750000000403226, 31.750000000403226,
                          31.750000000200028, 31.750000000200028};
    const double J[16] = {31.749999999882522, 31.750000000403226, -14.250000000101176, 17.75,
                          31.750000000403226, 31.7500000000508, -15.5, -15.5,
                          -15.5, -15.5, -15.5, -15.5,
                          -125.01562500171273, -125.01562500020003, 61.03125, 61.03125};
    const double smax[6] = {1.5, 1.5, 1.5, 1.5, 1.5, 1.5};
    PolyBuf b;
    tendon_error e{};
    ASSERT_EQ(tendon_velocity_polytope(6, 4, A, 4, J, nullptr, smax, nullptr, &b.p, &e), TENDON_OK) << e.message;
    double va = -1;
    int flat = -1;
    ASSERT_EQ(tendon_dexterous_velocity(6, 4, A, 4, J, nullptr, smax, nullptr, &va, &flat, &e), TENDON_OK);
    EXPECT_EQ(flat, 1);
    EXPECT_EQ(va, 0.0);
    EXPECT_EQ(b.p.flat, 1);
    EXPECT_EQ(b.p.inscribed_radius, 0.0);
}

}  // namespace
