// Regressions for the findings of the map and design fuzz targets
// (tests/fuzz/fuzz_map.cpp, fuzz_design.cpp); each reproducer is also in
// tests/fuzz/corpus/<target>/regress_*.
#include "helpers.hpp"

#include <chrono>
#include <cmath>
#include <vector>

namespace {

tendon_best_radii_problem radii_problem(const tendon_kinematics &kin, int m, const int *pattern, const int *share,
                                        int n_radii, const double *r_min, const double *r_max,
                                        const double *s_max, int k, const double *Q, double margin,
                                        int isotropic_at) {
    tendon_best_radii_problem p;
    tendon_best_radii_problem_default(&p);
    p.kin = &kin;
    p.routing = {m, kin.n_joints, pattern, share, n_radii};
    p.r_min = r_min;
    p.r_max = r_max;
    p.s_max = s_max;
    p.k = k;
    p.Q = Q;
    p.aggregate = TENDON_AGGREGATE_MIN;
    p.tension_margin = margin;
    p.isotropic_at = isotropic_at;
    return p;
}

}  // namespace

// A planar chain of one joint has d = 2 > n = 1: every per-configuration call
// rejects it, but the map ran and read past the ellipsoid's n singular
// values (heap-buffer-overflow under ASan; corpus/map/regress_task_dim_above_n).
TEST(FuzzRegress, MapRejectsTaskDimensionAboveJoints) {
    const double len[1] = {1.0};
    const tendon_kinematics planar1{TENDON_MODEL_PLANAR, 1, len};
    const double A[2] = {1.0, -1.0}, s_max[2] = {1.0, 1.0}, q[1] = {0.5};
    double va[1], vol[1], cond[1], res[1];
    EXPECT_STATUS(tendon_dexterity_map(&planar1, 2, A, nullptr, s_max, 1, q, 1, nullptr, va, vol, cond, res, err),
                  TENDON_E_DIMENSION, "rows but must have 1..n = 1");
    const double dh[8] = {1, 0, 0, 0, 1, 0, 0, 0};
    const tendon_kinematics dh2{TENDON_MODEL_DH, 2, dh};
    const double A2[6] = {1, 1, -1, 1, 0, -1}, s2[3] = {1, 1, 1}, q2[2] = {0.1, 0.2};
    EXPECT_STATUS(tendon_dexterity_map(&dh2, 3, A2, nullptr, s2, 1, q2, 2, nullptr, nullptr, vol, nullptr,
                                       nullptr, err),
                  TENDON_E_DIMENSION, "rows but must have 1..n = 2");
}

// The same class in the NLopt design tools (corpus/design/regress_best_radii_task_dim_above_n).
TEST(FuzzRegress, OptimisersRejectTaskDimensionAboveJoints) {
    const double len[1] = {-16.0};
    const tendon_kinematics planar1{TENDON_MODEL_PLANAR, 1, len};
    const int pattern[1] = {-1};
    const double r_min[1] = {4.0}, r_max[1] = {7.0}, s_max[1] = {1.0}, Q[1] = {-16.0};
    double radii[1], q[1];
    tendon_optimum res{};
    const tendon_best_radii_problem p = radii_problem(planar1, 1, pattern, nullptr, 1, r_min, r_max, s_max, 1, Q,
                                                      0.05, -1);
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &res, err), TENDON_E_DIMENSION,
                  "rows but must have 1..n = 1");
    const double A[2] = {1.0, -1.0}, s2[2] = {1.0, 1.0}, qmin[1] = {0.0}, qmax[1] = {1.0};
    EXPECT_STATUS(tendon_best_configuration(&planar1, 2, A, nullptr, s2, qmin, qmax, nullptr, q, &res, err),
                  TENDON_E_DIMENSION, "rows but must have 1..n = 1");
}

// Scaling the candidate down to its lower bound, r / (r / r_min), rounded to
// 3.8749999999999996 for r_min = 3.875: a radius one ulp outside the box
// (corpus/design/regress_best_radii_rescale_below_r_min). That input's first
// link has length 0, so J is singular at both configurations and the search
// now refuses it (nothing to maximise); with a first link of 0.5 the same
// two DIRECT samples and the same rescale run.
TEST(FuzzRegress, BestRadiiStayInsideTheirBounds) {
    const double len0[2] = {0.0, 0.25}, len[2] = {0.5, 0.25};
    const tendon_kinematics planar0{TENDON_MODEL_PLANAR, 2, len0}, planar{TENDON_MODEL_PLANAR, 2, len};
    const int pattern[2] = {0, -1}, share[2] = {0, 0};
    const double r_min[1] = {3.875}, r_max[1] = {6.875}, s_max[1] = {1.5}, Q[4] = {20, 0.25, -16, -16};
    tendon_optimize_options o;
    tendon_optimize_options_default(&o);
    o.global_evaluations = 2;
    o.local_evaluations = 0;
    double radii[1] = {-7}, A[2];
    tendon_optimum res{};
    tendon_error err{};
    const tendon_best_radii_problem p0 = radii_problem(planar0, 1, pattern, share, 1, r_min, r_max, s_max, 2, Q,
                                                       0.05, -1);
    EXPECT_STATUS(tendon_best_radii(&p0, &o, radii, A, &res, err), TENDON_E_INVALID_ARGUMENT,
                  "all 2 configurations are singular");
    const tendon_best_radii_problem p = radii_problem(planar, 1, pattern, share, 1, r_min, r_max, s_max, 2, Q,
                                                      0.05, -1);
    ASSERT_EQ(tendon_best_radii(&p, &o, radii, A, &res, &err), TENDON_OK)
        << err.message;
    EXPECT_GE(radii[0], r_min[0]);
    EXPECT_LE(radii[0], r_max[0]);
    EXPECT_EQ(A[1], -radii[0]);
    // A wider search as well: every returned radius within its bounds.
    const double l2[2] = {10, 7};
    const tendon_kinematics ex1{TENDON_MODEL_PLANAR, 2, l2};
    const int p1[6] = {1, 0, -1, 1, -1, -1};
    const double lo[5] = {0.5, 0.5, 0.5, 0.5, 0.5}, hi[5] = {3.875, 3.875, 3.875, 3.875, 3.875}, s1[3] = {1, 1, 1};
    const double Q1[2] = {0.5, 2.3};
    double r5[5];
    for (int evals : {3, 7, 20, 60}) {
        o.global_evaluations = evals;
        o.local_evaluations = evals;
        const tendon_best_radii_problem p5 = radii_problem(ex1, 3, p1, nullptr, 5, lo, hi, s1, 1, Q1, 0.05, -1);
        ASSERT_EQ(tendon_best_radii(&p5, &o, r5, nullptr, &res, &err), TENDON_OK)
            << err.message;
        for (int p = 0; p < 5; ++p) {
            EXPECT_GE(r5[p], lo[p]) << evals;
            EXPECT_LE(r5[p], hi[p]) << evals;
        }
    }
}

// r_max = 1e300: NLopt's LN_COBYLA (the isotropy polish) never returns, its
// steps of the box size overflow when squared (NLopt issues 118, 370).
// Bounds above 1e100 must be rejected; 1e100 itself must return at once
// (corpus/design/regress_best_radii_cobyla_huge_r_max; its middle link of
// length 0 made J singular, which the search now refuses, so it is 4 here).
TEST(FuzzRegress, BestRadiiRejectsBoundsThatHangCobyla) {
    const double len[3] = {11.375, 4, -15.5};
    const tendon_kinematics finger3{TENDON_MODEL_FINGER3, 3, len};
    const int pattern[3] = {0, -1, 1}, share[3] = {1, 1, 0};
    double r_min[2] = {24.75, 2.375}, r_max[2] = {1e300, 4};
    const double s_max[1] = {1.5}, Q[3] = {10.25, 10.25, 10.25};
    tendon_optimize_options o;
    tendon_optimize_options_default(&o);
    o.global_evaluations = 14;
    o.local_evaluations = 3;
    o.xtol_rel = 1e-3;
    o.seed = 1;
    double radii[2], A[3];
    tendon_optimum res{};
    const tendon_best_radii_problem p = radii_problem(finger3, 1, pattern, share, 2, r_min, r_max, s_max, 1, Q,
                                                      0.5, 0);
    EXPECT_STATUS(tendon_best_radii(&p, &o, radii, A, &res, err), TENDON_E_INVALID_ARGUMENT,
                  "r_max[0] = 1e+300 must be <= 1e100");
    r_max[0] = 1e100;
    const auto t0 = std::chrono::steady_clock::now();
    tendon_error err{};
    EXPECT_EQ(tendon_best_radii(&p, &o, radii, A, &res, &err), TENDON_OK)
        << err.message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
    EXPECT_GE(radii[0], r_min[0]);
    EXPECT_LE(radii[0], r_max[0]);
}

// Isotropic radii with r_max = 1e300 (or r_min = 1e-300) start Ipopt from
// radii near the bound; A^T A overflows and the NaN Hessian crashes MUMPS
// (SEGV in dmumps_mtransw_). Bounds outside [1e-100, 1e100] must be rejected,
// by the rule tendon_best_radii shares, with a message naming the bound.
TEST(FuzzRegress, IsotropicRadiiRejectsBoundsThatOverflow) {
    const int pattern[6] = {1, 0, -1, 1, -1, -1};
    const double J[4] = {-8.125, -15.875, -16, -15.875};
    for (double lo_hi : {1e300, 1e-300}) {
        std::vector<double> rmin(5, 0.5), rmax(5, 5.0), A(6), radii(5), t(3);
        if (lo_hi > 1) rmax[2] = lo_hi;
        else rmin[2] = lo_hi;
        tendon_isotropic_result res{};
        tendon_error err{};
        tendon_isotropic_problem p;
        tendon_isotropic_problem_default(&p);
        p.routing = {3, 2, pattern, nullptr, 5};
        p.J = J;
        p.r_min = rmin.data();
        p.r_max = rmax.data();
        const int rc = tendon_isotropic_radii(&p, nullptr, A.data(), radii.data(), nullptr, t.data(), &res, &err);
        EXPECT_EQ(rc, TENDON_E_INVALID_ARGUMENT);
        const char *want = lo_hi > 1 ? "r_max[2] = 1e+300 must be <= 1e100" : "r_min[2] = 1e-300 must be >= 1e-100";
        EXPECT_NE(std::string(err.message).find(want), std::string::npos) << err.message;
    }
}
