// Design tools through the C API: isotropic radius sets found by Ipopt pass the
// independent check, too-tight bounds are reported infeasible, NLopt optima are
// no worse than a dense grid, bad inputs come back as statuses.
#include "helpers.hpp"
#include "paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

namespace {

const int pattern1[6] = {1, 0, -1, 1, -1, -1};  // sign pattern of A_k1
const int pattern2[12] = {1, 0, 0, -1, 1, 0, -1, -1, 1, -1, -1, -1};  // of Example 2's A_k

struct IsoRun {
    int rc;
    tendon_error err{};
    tendon_isotropic_result res{};
    std::vector<double> A, radii, t;
};

// A problem with a fixed J and its own radius per entry (share NULL).
tendon_isotropic_problem iso_problem(int m, int n, const int *pattern, const int *share, int n_radii,
                                     const double *J, const double *r_min, const double *r_max) {
    tendon_isotropic_problem p;
    tendon_isotropic_problem_default(&p);
    p.routing = {m, n, pattern, share, n_radii};
    p.J = J;
    p.r_min = r_min;
    p.r_max = r_max;
    return p;
}

IsoRun run_iso(int m, int n, const int *pattern, const double *J, double lo, double hi,
               const tendon_isotropic_options *opt = nullptr) {
    int nnz = 0;
    for (int e = 0; e < m * n; ++e) nnz += pattern[e] != 0;
    IsoRun r;
    r.A.resize(m * n);
    r.radii.resize(nnz);
    r.t.resize(m);
    std::vector<double> rmin(nnz, lo), rmax(nnz, hi);
    const tendon_isotropic_problem p = iso_problem(m, n, pattern, nullptr, nnz, J, rmin.data(), rmax.data());
    r.rc = tendon_isotropic_radii(&p, opt, r.A.data(), r.radii.data(), nullptr, r.t.data(), &r.res, &r.err);
    return r;
}

// The independent check: tendon_isotropy and tendon_structure_analyze on the returned A.
void expect_isotropic(const IsoRun &r, int m, int n, const int *pattern, const double *J,
                      double lo, double hi) {
    ASSERT_EQ(r.rc, TENDON_OK) << r.err.message;
    ASSERT_EQ(r.res.feasible, 1) << r.res.message;
    for (int e = 0; e < m * n; ++e) {
        if (pattern[e] == 0) {
            EXPECT_EQ(r.A[e], 0.0);
        } else {
            EXPECT_EQ(r.A[e] > 0, pattern[e] > 0) << "entry " << e;
            EXPECT_GE(std::abs(r.A[e]), lo);
            EXPECT_LE(std::abs(r.A[e]), hi);
        }
    }
    tendon_isotropy_result iso{};
    ASSERT_EQ(tendon_isotropy(m, n, r.A.data(), n, J, nullptr, &iso, nullptr), TENDON_OK);
    EXPECT_LE(iso.residual, 1e-8);
    EXPECT_NEAR(iso.c, r.res.c, 1e-12 * iso.c);
    tendon_structure_report rep{};
    std::vector<double> t(m);
    ASSERT_EQ(tendon_structure_analyze(m, n, r.A.data(), nullptr, t.data(), &rep, nullptr), TENDON_OK);
    EXPECT_EQ(rep.has_tension_vector, 1);
    EXPECT_GE(rep.tension_margin, 0.05 - 1e-12);
    for (int i = 0; i < m; ++i) EXPECT_NEAR(t[i], r.t[i], 1e-9);
}

// A struct with 0xDE in every byte: a field its _default function leaves
// alone keeps the pattern.
template <class T>
T sentinel_filled() {
    T t;
    std::memset(&t, 0xDE, sizeof t);
    return t;
}
#define EXPECT_FIELD_SET(obj, f)                                                   \
    do {                                                                           \
        const auto s_ = sentinel_filled<decltype(obj)>();                          \
        EXPECT_NE(std::memcmp(&(obj).f, &s_.f, sizeof(obj).f), 0) << #f " kept the sentinel"; \
    } while (0)
#define EXPECT_ROUTING_SET(obj)              \
    do {                                     \
        EXPECT_FIELD_SET(obj, routing.m);       \
        EXPECT_FIELD_SET(obj, routing.n);       \
        EXPECT_FIELD_SET(obj, routing.pattern); \
        EXPECT_FIELD_SET(obj, routing.share);   \
        EXPECT_FIELD_SET(obj, routing.n_radii); \
    } while (0)

std::vector<double> jacobian(const tendon_kinematics &kin, const std::vector<double> &q, int d) {
    std::vector<double> J(d * kin.n_joints);
    EXPECT_EQ(tendon_jacobian(&kin, q.data(), J.data(), nullptr), TENDON_OK);
    return J;
}

}  // namespace

TEST(IsotropicRadii, OptionsDefaultSetsEveryField) {
    tendon_isotropic_options o;
    std::memset(&o, 0xDE, sizeof o);
    tendon_isotropic_options_default(&o);
    tendon_isotropic_options s;
    std::memset(&s, 0xDE, sizeof s);
    EXPECT_NE(o.objective, s.objective);
    EXPECT_NE(o.n_starts, s.n_starts);
    EXPECT_NE(o.seed, s.seed);
    EXPECT_NE(o.max_iter, s.max_iter);
    EXPECT_EQ(o.tension_margin, 0.05);
    EXPECT_EQ(o.residual_tol, 1e-8);
}

TEST(IsotropicRadii, Example1RoutingAt30And135) {
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const auto J = jacobian(kin, paper::ex1_q, 2);
    // A_k1 itself is one isotropic set of this routing: it passes the same check.
    tendon_isotropy_result k1{};
    ASSERT_EQ(tendon_isotropy(3, 2, paper::A_k1.data(), 2, J.data(), nullptr, &k1, nullptr), TENDON_OK);
    EXPECT_LE(k1.residual, 1e-12);
    for (int objective : {TENDON_ISO_NOMINAL, TENDON_ISO_MIN_MAX_RADIUS}) {
        tendon_isotropic_options o;
        tendon_isotropic_options_default(&o);
        o.objective = objective;
        IsoRun r = run_iso(3, 2, pattern1, J.data(), 0.5, 5.0, &o);
        expect_isotropic(r, 3, 2, pattern1, J.data(), 0.5, 5.0);
        EXPECT_EQ(r.res.solver_status, 0);
        EXPECT_STREQ(r.res.solver_status_name, "Solve_Succeeded");
        EXPECT_EQ(r.res.seed, 0u);
        EXPECT_EQ(r.res.n_starts, 8);
    }
}

TEST(IsotropicRadii, Example2RoutingAtItsConfiguration) {
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const auto J = jacobian(kin, paper::ex2_q, 3);
    IsoRun r = run_iso(4, 3, pattern2, J.data(), 0.5, 5.0);
    expect_isotropic(r, 4, 3, pattern2, J.data(), 0.5, 5.0);
}

TEST(IsotropicRadii, TooTightBoundsAreInfeasibleNotBogus) {
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const auto J = jacobian(kin, paper::ex1_q, 2);
    IsoRun r = run_iso(3, 2, pattern1, J.data(), 1.0, 1.1);
    ASSERT_EQ(r.rc, TENDON_OK) << r.err.message;
    EXPECT_EQ(r.res.feasible, 0);
    EXPECT_GT(r.res.residual, 1e-3);
    EXPECT_NE(std::string(r.res.message).find("no isotropic radius set in these bounds"),
              std::string::npos)
        << r.res.message;
    // What comes back is the start of smallest residual, and its residual is true.
    tendon_isotropy_result iso{};
    ASSERT_EQ(tendon_isotropy(3, 2, r.A.data(), 2, J.data(), nullptr, &iso, nullptr), TENDON_OK);
    EXPECT_EQ(iso.residual, r.res.residual);
}

TEST(IsotropicRadii, SharedRadiiAndFreeLinkLengths) {
    // One pulley per joint: A = [[+r0, 0], [-r0, +r1], [-r0, -r1]].
    const int share[6] = {0, 0, 0, 1, 0, 1};
    const double rmin[2] = {0.5, 0.5}, rmax[2] = {5, 5};
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const auto J = jacobian(kin, paper::ex1_q, 2);
    std::vector<double> A(6), radii(2), t(3);
    tendon_isotropic_result res{};
    tendon_error err{};
    const tendon_isotropic_problem shared = iso_problem(3, 2, pattern1, share, 2, J.data(), rmin, rmax);
    ASSERT_EQ(tendon_isotropic_radii(&shared, nullptr, A.data(), radii.data(), nullptr, t.data(), &res, &err),
              TENDON_OK)
        << err.message;
    ASSERT_EQ(res.feasible, 1) << res.message;
    EXPECT_EQ(A[0], radii[0]);
    EXPECT_EQ(A[2], -radii[0]);
    EXPECT_EQ(A[3], radii[1]);
    // Free lengths at a configuration (30, 100 deg) where the paper's lengths are not isotropic.
    const std::vector<double> q = {paper::deg(30), paper::deg(100)};
    const double lmin[2] = {5, 5}, lmax[2] = {15, 15};
    std::vector<double> radii5(5), lengths(2);
    const double r5min[5] = {0.5, 0.5, 0.5, 0.5, 0.5}, r5max[5] = {5, 5, 5, 5, 5};
    tendon_isotropic_problem free = iso_problem(3, 2, pattern1, nullptr, 5, nullptr, r5min, r5max);
    free.kin = &kin;
    free.q = q.data();
    free.length_min = lmin;
    free.length_max = lmax;
    ASSERT_EQ(tendon_isotropic_radii(&free, nullptr, A.data(), radii5.data(), lengths.data(), t.data(), &res,
                                     &err),
              TENDON_OK)
        << err.message;
    ASSERT_EQ(res.feasible, 1) << res.message;
    tendon_kinematics kin2{TENDON_MODEL_PLANAR, 2, lengths.data()};
    const auto J2 = jacobian(kin2, q, 2);
    tendon_isotropy_result iso{};
    ASSERT_EQ(tendon_isotropy(3, 2, A.data(), 2, J2.data(), nullptr, &iso, nullptr), TENDON_OK);
    EXPECT_LE(iso.residual, 1e-8);
    for (int l = 0; l < 2; ++l) {
        EXPECT_GE(lengths[l], 5.0);
        EXPECT_LE(lengths[l], 15.0);
    }
}

TEST(IsotropicRadii, ConcurrentCallsMatchSerial) {
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const auto J = jacobian(kin, paper::ex2_q, 3);
    const IsoRun serial = run_iso(4, 3, pattern2, J.data(), 0.5, 5.0);
    std::vector<IsoRun> par(4);
    std::vector<std::thread> th;
    for (int i = 0; i < 4; ++i) th.emplace_back([&, i] { par[i] = run_iso(4, 3, pattern2, J.data(), 0.5, 5.0); });
    for (auto &t : th) t.join();
    for (const IsoRun &r : par) {
        EXPECT_EQ(r.rc, TENDON_OK);
        EXPECT_EQ(r.A, serial.A);
    }
}

TEST(IsotropicRadii, BadInputs) {
    const double J[4] = {1, 0, 0, 1}, lo[5] = {1, 1, 1, 1, 1}, hi[5] = {2, 2, 2, 2, 2};
    double A[6], r[5], t[3];
    tendon_isotropic_result res{};
    const int bad[6] = {1, 0, 2, 1, -1, -1};
    auto call = [&](const tendon_isotropic_problem &p, const tendon_isotropic_options *o, tendon_error *err) {
        return tendon_isotropic_radii(&p, o, A, r, nullptr, t, &res, err);
    };
    EXPECT_STATUS(call(iso_problem(3, 2, bad, nullptr, 5, J, lo, hi), nullptr, err), TENDON_E_INVALID_ARGUMENT,
                  "pattern[1][0] = 2");
    const double hi_bad[5] = {2, 0.5, 2, 2, 2};
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, nullptr, 5, J, lo, hi_bad), nullptr, err),
                  TENDON_E_INVALID_ARGUMENT, "r_max[1] = 0.5");
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, nullptr, 4, J, lo, hi), nullptr, err), TENDON_E_DIMENSION,
                  "n_radii = 4");
    const int share[6] = {0, 0, 0, 7, 0, 1};
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, share, 2, J, lo, hi), nullptr, err),
                  TENDON_E_INVALID_ARGUMENT, "share[1][1] = 7");
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, nullptr, 5, nullptr, lo, hi), nullptr, err),
                  TENDON_E_NULL_ARGUMENT, "J");
    tendon_isotropic_options o;
    tendon_isotropic_options_default(&o);
    o.tension_margin = 1.5;
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, nullptr, 5, J, lo, hi), &o, err), TENDON_E_INVALID_ARGUMENT,
                  "tension_margin");
    // One radius for 3 + 2 + 1 equality constraints: Ipopt's own status comes back.
    const int share1[6] = {0, 0, 0, 0, 0, 0};
    const double one[1] = {1}, two[1] = {2};
    EXPECT_STATUS(call(iso_problem(3, 2, pattern1, share1, 1, J, one, two), nullptr, err), TENDON_E_OPTIMIZER,
                  "Not_Enough_Degrees_Of_Freedom");
}

TEST(IsotropicRadii, NullProblemIsAnErrorNotACrash) {
    double A[6], r[5], t[3];
    tendon_isotropic_result res{};
    EXPECT_STATUS(tendon_isotropic_radii(nullptr, nullptr, A, r, nullptr, t, &res, err), TENDON_E_NULL_ARGUMENT,
                  "problem is NULL");
    // The defaults alone are not a problem: the routing must be set.
    tendon_isotropic_problem p;
    tendon_isotropic_problem_default(&p);
    EXPECT_STATUS(tendon_isotropic_radii(&p, nullptr, A, r, nullptr, t, &res, err), TENDON_E_DIMENSION,
                  "n = 0");
    tendon_isotropic_problem_default(nullptr);  // a no-op, like the options' default
}

TEST(IsotropicRadii, RadiusBoundsFollowTheSharedRule) {
    const double J[4] = {1, 0, 0, 1};
    double A[6], r[5], t[3];
    tendon_isotropic_result res{};
    std::vector<double> lo(5, 1.0), hi(5, 2.0);
    auto call = [&](tendon_error *err) {
        const tendon_isotropic_problem p = iso_problem(3, 2, pattern1, nullptr, 5, J, lo.data(), hi.data());
        return tendon_isotropic_radii(&p, nullptr, A, r, nullptr, t, &res, err);
    };
    lo[2] = 0;
    EXPECT_STATUS(call(err), TENDON_E_INVALID_ARGUMENT, "r_min[2] = 0 must be positive: it bounds a pulley radius");
    lo[2] = -1;
    EXPECT_STATUS(call(err), TENDON_E_INVALID_ARGUMENT, "r_min[2] = -1 must be positive");
    lo[2] = 1e-101;
    EXPECT_STATUS(call(err), TENDON_E_INVALID_ARGUMENT, "r_min[2] = 1e-101 must be >= 1e-100 (only ratios matter");
    lo[2] = 1;
    hi[4] = 1e101;
    EXPECT_STATUS(call(err), TENDON_E_INVALID_ARGUMENT, "r_max[4] = 1e+101 must be <= 1e100");
    hi[4] = std::nan("");
    EXPECT_STATUS(call(err), TENDON_E_NOT_FINITE, "r_max[4] = nan");
    hi[4] = 2;
    lo[3] = 3;
    EXPECT_STATUS(call(err), TENDON_E_INVALID_ARGUMENT, "r_min[3] = 3 must be <= r_max[3] = 2");
}

TEST(IsotropicRadii, ProblemDefaultSetsEveryField) {
    tendon_isotropic_problem p = sentinel_filled<tendon_isotropic_problem>();
    tendon_isotropic_problem_default(&p);
    EXPECT_ROUTING_SET(p);
    EXPECT_FIELD_SET(p, J);
    EXPECT_FIELD_SET(p, kin);
    EXPECT_FIELD_SET(p, q);
    EXPECT_FIELD_SET(p, length_min);
    EXPECT_FIELD_SET(p, length_max);
    EXPECT_FIELD_SET(p, r_min);
    EXPECT_FIELD_SET(p, r_max);
    EXPECT_FIELD_SET(p, r_nominal);
    EXPECT_FIELD_SET(p, J_rows);
    EXPECT_EQ(p.routing.pattern, nullptr);
    EXPECT_EQ(p.r_nominal, nullptr);
    EXPECT_EQ(p.J_rows, 0);
}

// d < n: the criterion is tendon_isotropy's, J (A^T A)^-1 J^T = c^2 I. Checked
// here in closed form, independently of the library's QR-based ellipsoid: W^-1
// by cofactors, then the 2x2 S's eigenvalue gap sqrt((a - c)^2 + 4 b^2).
TEST(IsotropicRadii, RedundantPlanarFingerMeetsTheEllipseCriterion) {
    const double L[3] = {40, 30, 20}, q[3] = {M_PI / 6, M_PI / 4, M_PI / 6};
    const tendon_kinematics kin{TENDON_MODEL_PLANAR, 3, L};
    double J[6];
    ASSERT_EQ(tendon_jacobian(&kin, q, J, nullptr), TENDON_OK);
    std::vector<double> rmin(9, 1.0), rmax(9, 8.0), A(12), radii(9), t(4);
    tendon_isotropic_problem p = iso_problem(4, 3, pattern2, nullptr, 9, J, rmin.data(), rmax.data());
    p.J_rows = 2;
    tendon_isotropic_result res{};
    tendon_error e{};
    ASSERT_EQ(tendon_isotropic_radii(&p, nullptr, A.data(), radii.data(), nullptr, t.data(), &res, &e),
              TENDON_OK) << e.message;
    ASSERT_EQ(res.feasible, 1) << res.message;
    for (int k = 0; k < 12; ++k) {
        EXPECT_EQ(A[k] > 0, pattern2[k] > 0);
        EXPECT_EQ(A[k] < 0, pattern2[k] < 0);
        EXPECT_LE(std::abs(A[k]), 8.0);
        if (pattern2[k] != 0) {
            EXPECT_GE(std::abs(A[k]), 1.0);
        }
    }
    double W[3][3] = {}, Wi[3][3], S[2][2] = {};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) W[j][k] += A[i * 3 + j] * A[i * 3 + k];
    const double det = W[0][0] * (W[1][1] * W[2][2] - W[1][2] * W[2][1]) -
                       W[0][1] * (W[1][0] * W[2][2] - W[1][2] * W[2][0]) +
                       W[0][2] * (W[1][0] * W[2][1] - W[1][1] * W[2][0]);
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
            const int a = (k + 1) % 3, b = (k + 2) % 3, c = (j + 1) % 3, d = (j + 2) % 3;
            Wi[j][k] = (W[a][c] * W[b][d] - W[a][d] * W[b][c]) / det;  // adjugate / det
        }
    for (int r = 0; r < 2; ++r)
        for (int s = 0; s < 2; ++s)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) S[r][s] += J[r * 3 + j] * Wi[j][k] * J[s * 3 + k];
    const double gap = std::sqrt((S[0][0] - S[1][1]) * (S[0][0] - S[1][1]) + 4 * S[0][1] * S[0][1]);
    const double mean = 0.5 * (S[0][0] + S[1][1]);
    EXPECT_LE(gap, 1e-8 * mean);
    EXPECT_NEAR(std::sqrt(mean), res.c, 1e-8 * res.c);
    // The same finger through kinematics and q.
    tendon_isotropic_problem pk = iso_problem(4, 3, pattern2, nullptr, 9, nullptr, rmin.data(), rmax.data());
    pk.kin = &kin;
    pk.q = q;
    tendon_isotropic_result rk{};
    ASSERT_EQ(tendon_isotropic_radii(&pk, nullptr, A.data(), radii.data(), nullptr, t.data(), &rk, &e),
              TENDON_OK) << e.message;
    EXPECT_EQ(rk.feasible, 1) << rk.message;
}

TEST(IsotropicRadii, JacobianRowsOutsideOneToNAreRefused) {
    const double J[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    std::vector<double> rmin(9, 1.0), rmax(9, 8.0), A(12);
    tendon_isotropic_problem p = iso_problem(4, 3, pattern2, nullptr, 9, J, rmin.data(), rmax.data());
    tendon_isotropic_result res{};
    for (int rows : {4, -1}) {
        p.J_rows = rows;
        EXPECT_STATUS(tendon_isotropic_radii(&p, nullptr, A.data(), nullptr, nullptr, nullptr, &res, err),
                      TENDON_E_DIMENSION, "J_rows = " + std::to_string(rows) + " must be 0");
    }
}

TEST(IsotropicRadii, ResultCarriesIpoptStatusName) {
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const auto J = jacobian(kin, paper::ex1_q, 2);
    // A start stopped by its iteration cap: status -1 by its name.
    tendon_isotropic_options o;
    tendon_isotropic_options_default(&o);
    o.max_iter = 1;
    o.n_starts = 1;
    IsoRun capped = run_iso(3, 2, pattern1, J.data(), 0.5, 5.0, &o);
    ASSERT_EQ(capped.rc, TENDON_OK) << capped.err.message;
    EXPECT_EQ(capped.res.solver_status, -1);
    EXPECT_STREQ(capped.res.solver_status_name, "Maximum_Iterations_Exceeded");
    // On an error nothing is claimed.
    const double one[1] = {1}, two[1] = {2};
    const int share1[6] = {0, 0, 0, 0, 0, 0};
    const tendon_isotropic_problem p = iso_problem(3, 2, pattern1, share1, 1, J.data(), one, two);
    tendon_isotropic_result res;
    std::memset(&res, 0xDE, sizeof res);
    EXPECT_EQ(tendon_isotropic_radii(&p, nullptr, nullptr, nullptr, nullptr, nullptr, &res, nullptr),
              TENDON_E_OPTIMIZER);
    EXPECT_STREQ(res.solver_status_name, "");
}

// ---------------------------------------------------------------- NLopt --

namespace {

// Best v_a over a dense grid of the box, through the batch map.
double grid_best(const tendon_kinematics &kin, int m, const double *A, const double *smax,
                 const std::vector<double> &lo, const std::vector<double> &hi, int per_axis) {
    const int n = kin.n_joints;
    long k = 1;
    for (int j = 0; j < n; ++j) k *= per_axis;
    std::vector<double> Q(k * n), va(k);
    for (long c = 0; c < k; ++c) {
        long rest = c;
        for (int j = 0; j < n; ++j) {
            const int i = int(rest % per_axis);
            rest /= per_axis;
            Q[c * n + j] = lo[j] + (hi[j] - lo[j]) * i / (per_axis - 1);
        }
    }
    EXPECT_EQ(tendon_dexterity_map(&kin, m, A, nullptr, smax, int(k), Q.data(), 2, nullptr, va.data(),
                                   nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
    return *std::max_element(va.begin(), va.end());
}

}  // namespace

TEST(BestConfiguration, Example2NoWorseThanDenseGrid) {
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const std::vector<double> lo = {-1.0, 0.0, 0.2}, hi = {1.0, 1.5, 2.6};
    double q[3];
    tendon_optimum r{};
    tendon_error err{};
    ASSERT_EQ(tendon_best_configuration(&kin, 4, paper::A_k.data(), nullptr, paper::ex2_smax.data(),
                                        lo.data(), hi.data(), nullptr, q, &r, &err),
              TENDON_OK)
        << err.message;
    const double grid = grid_best(kin, 4, paper::A_k.data(), paper::ex2_smax.data(), lo, hi, 61);
    // Tolerance: within 1e-6 relative of the 61^3 grid's best, or better.
    EXPECT_GE(r.v_a, grid * (1 - 1e-6)) << r.message;
    EXPECT_GE(r.v_a, paper::exact_va());  // the paper's configuration is inside the box
    for (int j = 0; j < 3; ++j) {
        EXPECT_GE(q[j], lo[j]);
        EXPECT_LE(q[j], hi[j]);
    }
    EXPECT_STREQ(r.global_algorithm, "GN_DIRECT_L");
    EXPECT_STREQ(r.local_algorithm, "LN_SBPLX");
    EXPECT_GT(r.evaluations, r.global_evaluations);
    // The reported v_a is v_a at the returned q.
    double J[9], v = 0;
    ASSERT_EQ(tendon_jacobian(&kin, q, J, nullptr), TENDON_OK);
    ASSERT_EQ(tendon_dexterous_velocity(4, 3, paper::A_k.data(), 3, J, nullptr, paper::ex2_smax.data(),
                                        nullptr, &v, nullptr, nullptr),
              TENDON_OK);
    EXPECT_EQ(v, r.v_a);
}

TEST(BestConfiguration, Example1EveryGlobalAlgorithmBeatsGrid) {
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const std::vector<double> lo = {-1.5, 0.1}, hi = {1.5, 2.8}, smax = {1, 1, 1};
    const double grid = grid_best(kin, 3, paper::A_k1.data(), smax.data(), lo, hi, 401);
    for (int g : {TENDON_GLOBAL_DIRECT_L, TENDON_GLOBAL_CRS2, TENDON_GLOBAL_ISRES}) {
        tendon_optimize_options o;
        tendon_optimize_options_default(&o);
        o.global_algorithm = g;
        o.seed = 42;
        double q[2];
        tendon_optimum r{};
        tendon_error err{};
        ASSERT_EQ(tendon_best_configuration(&kin, 3, paper::A_k1.data(), nullptr, smax.data(), lo.data(),
                                            hi.data(), &o, q, &r, &err),
                  TENDON_OK)
            << err.message;
        EXPECT_GE(r.v_a, grid * (1 - 1e-6)) << r.global_algorithm;
        EXPECT_EQ(r.seed, 42u);
    }
}

TEST(BestConfiguration, BadInputs) {
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const double lo[3] = {0, 0, 0}, hi[3] = {1, -1, 1};
    double q[3];
    tendon_optimum r{};
    EXPECT_STATUS(tendon_best_configuration(&kin, 4, paper::A_k.data(), nullptr, paper::ex2_smax.data(),
                                            lo, hi, nullptr, q, &r, err),
                  TENDON_E_INVALID_ARGUMENT, "q_min[1] = 0 must be < q_max[1] = -1");
    tendon_optimize_options o;
    tendon_optimize_options_default(&o);
    o.global_algorithm = 9;
    const double hi2[3] = {1, 1, 1};
    EXPECT_STATUS(tendon_best_configuration(&kin, 4, paper::A_k.data(), nullptr, paper::ex2_smax.data(),
                                            lo, hi2, &o, q, &r, err),
                  TENDON_E_INVALID_ARGUMENT, "global_algorithm = 9");
}

TEST(BestRadii, Example2BeatsThePaperRadiiAndKeepsConstraints) {
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, paper::ex2_lengths.data()};
    const double lo[9] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
    const double hi[9] = {3, 3, 3, 3, 3, 3, 3, 3, 3};
    double radii[9], A[12];
    tendon_optimum r{};
    tendon_error err{};
    // A_k's radii lie in the box, with tension margin 1 and isotropy at ex2_q.
    for (int iso : {-1, 0}) {
        tendon_best_radii_problem p;
        tendon_best_radii_problem_default(&p);
        p.kin = &kin;
        p.routing = {4, 3, pattern2, nullptr, 9};
        p.r_min = lo;
        p.r_max = hi;
        p.s_max = paper::ex2_smax.data();
        p.k = 1;
        p.Q = paper::ex2_q.data();
        p.tension_margin = 0.2;
        p.isotropic_at = iso;
        ASSERT_EQ(tendon_best_radii(&p, nullptr, radii, A, &r, &err), TENDON_OK)
            << err.message;
        EXPECT_EQ(r.feasible, 1) << r.message;
        EXPECT_GE(r.v_a, paper::exact_va()) << r.message;
        tendon_structure_report rep{};
        ASSERT_EQ(tendon_structure_analyze(4, 3, A, nullptr, nullptr, &rep, nullptr), TENDON_OK);
        EXPECT_GE(rep.tension_margin, 0.2 - 1e-12);
        if (iso == 0) {
            double J[9];
            tendon_isotropy_result ir{};
            ASSERT_EQ(tendon_jacobian(&kin, paper::ex2_q.data(), J, nullptr), TENDON_OK);
            ASSERT_EQ(tendon_isotropy(4, 3, A, 3, J, nullptr, &ir, nullptr), TENDON_OK);
            EXPECT_LE(ir.residual, 1e-8);
            EXPECT_STREQ(r.local_algorithm, "LN_COBYLA");
        }
    }
}

TEST(BestRadii, ProblemDefaultSetsEveryField) {
    tendon_best_radii_problem p = sentinel_filled<tendon_best_radii_problem>();
    tendon_best_radii_problem_default(&p);
    EXPECT_FIELD_SET(p, kin);
    EXPECT_ROUTING_SET(p);
    EXPECT_FIELD_SET(p, r_min);
    EXPECT_FIELD_SET(p, r_max);
    EXPECT_FIELD_SET(p, s_min);
    EXPECT_FIELD_SET(p, s_max);
    EXPECT_FIELD_SET(p, k);
    EXPECT_FIELD_SET(p, Q);
    EXPECT_FIELD_SET(p, aggregate);
    EXPECT_FIELD_SET(p, tension_margin);
    EXPECT_FIELD_SET(p, isotropic_at);
    EXPECT_EQ(p.aggregate, TENDON_AGGREGATE_MIN);
    EXPECT_EQ(p.tension_margin, 0.05);
    EXPECT_EQ(p.isotropic_at, -1);
    EXPECT_EQ(p.s_min, nullptr);
}

TEST(BestRadii, OptionsDefaultSetsEveryField) {
    tendon_optimize_options o = sentinel_filled<tendon_optimize_options>();
    tendon_optimize_options_default(&o);
    EXPECT_FIELD_SET(o, global_algorithm);
    EXPECT_FIELD_SET(o, local_algorithm);
    EXPECT_FIELD_SET(o, global_evaluations);
    EXPECT_FIELD_SET(o, local_evaluations);
    EXPECT_FIELD_SET(o, xtol_rel);
    EXPECT_FIELD_SET(o, seed);
    EXPECT_FIELD_SET(o, progress);
    EXPECT_FIELD_SET(o, progress_data);
    EXPECT_FIELD_SET(o, progress_every);
}

// A straight planar 3R (rank J = 1 < d = 2) has v_a = 0 for every radius set:
// it is counted and left out, the worst case is the other configuration's
// v_a (tendon_dexterous_velocity at the returned A), and progress is reported.
TEST(BestRadii, SingularConfigurationsAreExcludedAndCounted) {
    const double L[3] = {40, 30, 20};
    const tendon_kinematics kin{TENDON_MODEL_PLANAR, 3, L};
    const double Q[6] = {0, 0, 0, M_PI / 6, M_PI / 4, M_PI / 6}, smax[4] = {40, 40, 40, 40};
    std::vector<double> lo(9, 2.0), hi(9, 8.0), radii(9), A(12);
    tendon_best_radii_problem p;
    tendon_best_radii_problem_default(&p);
    p.kin = &kin;
    p.routing = {4, 3, pattern2, nullptr, 9};
    p.r_min = lo.data();
    p.r_max = hi.data();
    p.s_max = smax;
    p.k = 2;
    p.Q = Q;
    tendon_optimize_options o;
    tendon_optimize_options_default(&o);
    o.global_evaluations = 300;
    o.local_evaluations = 100;
    std::vector<int> seen;
    o.progress = [](int done, int budget, void *data) {
        EXPECT_EQ(budget, 400);
        static_cast<std::vector<int> *>(data)->push_back(done);
    };
    o.progress_data = &seen;
    o.progress_every = 50;
    tendon_optimum r{};
    tendon_error e{};
    ASSERT_EQ(tendon_best_radii(&p, &o, radii.data(), A.data(), &r, &e), TENDON_OK) << e.message;
    EXPECT_EQ(r.excluded_configurations, 1);
    EXPECT_EQ(r.failed_evaluations, 0);
    EXPECT_NE(std::string(r.message).find("1 of 2 configurations excluded"), std::string::npos) << r.message;
    double J[6], va = 0;
    int flat = 0;
    ASSERT_EQ(tendon_jacobian(&kin, Q + 3, J, nullptr), TENDON_OK);
    ASSERT_EQ(tendon_dexterous_velocity(4, 3, A.data(), 2, J, nullptr, smax, nullptr, &va, &flat, nullptr),
              TENDON_OK);
    EXPECT_GT(va, 0.0);
    EXPECT_EQ(r.v_a, va);
    ASSERT_FALSE(seen.empty());
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 50 * int(i + 1));
    // Every configuration singular: nothing to maximise.
    const double Q0[6] = {0, 0, 0, 0.3, 0, 0};
    p.Q = Q0;
    EXPECT_STATUS(tendon_best_radii(&p, &o, radii.data(), nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "all 2 configurations are singular (rank J < d = 2");
    o.progress_every = 0;
    p.Q = Q;
    EXPECT_STATUS(tendon_best_radii(&p, &o, radii.data(), nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "options.progress_every = 0 must be >= 1");
}

TEST(BestRadii, BadInputs) {
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 2, paper::ex1_lengths.data()};
    const double smax[3] = {1, 1, 1};
    std::vector<double> lo(5, 0.5), hi(5, 3.0);
    double radii[5];
    tendon_optimum r{};
    tendon_best_radii_problem p;
    tendon_best_radii_problem_default(&p);
    p.kin = &kin;
    p.routing = {3, 2, pattern1, nullptr, 5};
    p.r_min = lo.data();
    p.r_max = hi.data();
    p.s_max = smax;
    p.k = 1;
    p.Q = paper::ex1_q.data();
    EXPECT_STATUS(tendon_best_radii(nullptr, nullptr, radii, nullptr, &r, err), TENDON_E_NULL_ARGUMENT,
                  "problem is NULL");
    // The shared radius-bound rule, then NLopt's box of positive width.
    lo[2] = 0;
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "r_min[2] = 0 must be positive");
    lo[2] = 4;
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "r_min[2] = 4 must be <= r_max[2] = 3");
    lo[2] = 3;
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "r_min[2] = 3 must be < r_max[2] = 3");
    lo[2] = 0.5;
    const int pattern3[9] = {1, 0, 0, -1, 1, 0, -1, -1, 1};  // 3 x 3, for a 2-joint finger
    p.routing = {3, 3, pattern3, nullptr, 6};
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_DIMENSION,
                  "routing.n = 3 columns but the kinematics has 2 joints");
    p.routing = {3, 2, pattern1, nullptr, 5};
    p.isotropic_at = 1;
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_INVALID_ARGUMENT,
                  "isotropic_at = 1");
    p.isotropic_at = -1;
    p.k = 0;
    EXPECT_STATUS(tendon_best_radii(&p, nullptr, radii, nullptr, &r, err), TENDON_E_DIMENSION, "k = 0");
}
