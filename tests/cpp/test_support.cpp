// S_v from support queries (support.cpp) against the enumerating path on
// small designs where both run: the same C API call, once with the default
// settings (P's vertices enumerated) and once with max_combinations just
// below the enumeration's C(m, n) 2^n bases, which switches the call to
// support queries. Vertex sets, facets, flatness and v_a agree at 1e-12
// relative, on seeded random designs (n 3-4, m n+1..n+3, d 2-3, asymmetric
// two-way and one-way limits, rank-deficient J).
#include "helpers.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace {

struct Case {
    int m, n, d;
    std::vector<double> A, J, lo, hi;
};

Case random_case(int m, int n, int d, bool one_way, bool singular, std::mt19937 &g) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Case c{m, n, d, std::vector<double>(m * n), std::vector<double>(d * n), std::vector<double>(m),
           std::vector<double>(m)};
    std::vector<double> q0(n);
    for (double &x : q0) x = U(g);
    for (int i = 0; i < m; ++i) {
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += (c.A[i * n + j] = U(g)) * q0[j];
        // One-way rows signed so that A q0 > 0: P is then full-dimensional.
        if (one_way && s < 0.0)
            for (int j = 0; j < n; ++j) c.A[i * n + j] = -c.A[i * n + j];
        c.hi[i] = 1.25 + 0.75 * U(g);
        c.lo[i] = one_way ? 0.0 : -1.4 - 1.1 * U(g);
    }
    for (double &x : c.J) x = U(g);
    if (singular)  // the last row of J a multiple of the first: rank d - 1
        for (int j = 0; j < n; ++j) c.J[(d - 1) * n + j] = 2.0 * c.J[j];
    return c;
}

struct Result {
    int rc = 0, flat = 0;
    double va = 0.0, vmax = 0.0, va_direct = 0.0;
    std::vector<std::vector<double>> V, F;  // vertices; facets as (normal, offset)
};

Result solve(const Case &c, const tendon_settings *st) {
    Result r;
    PolyBuf buf(4096, 4096, 40000, c.d);
    tendon_error err{};
    r.rc = tendon_velocity_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), c.lo.data(), c.hi.data(), st,
                                    &buf.p, &err);
    EXPECT_EQ(r.rc, TENDON_OK) << err.message;
    if (r.rc != TENDON_OK) return r;
    r.flat = buf.p.flat;
    r.va = buf.p.inscribed_radius;
    r.vmax = buf.p.max_speed;
    for (int v = 0; v < buf.p.n_vertices; ++v) r.V.emplace_back(buf.p.vertices + v * c.d, buf.p.vertices + (v + 1) * c.d);
    for (int f = 0; f < buf.p.n_facets; ++f) {
        std::vector<double> row(buf.p.normals + f * c.d, buf.p.normals + (f + 1) * c.d);
        row.push_back(buf.p.offsets[f]);
        r.F.push_back(row);
    }
    int flat = 0;
    EXPECT_EQ(tendon_dexterous_velocity(c.m, c.n, c.A.data(), c.d, c.J.data(), c.lo.data(), c.hi.data(), st,
                                        &r.va_direct, &flat, &err),
              TENDON_OK)
        << err.message;
    EXPECT_EQ(flat, r.flat);
    return r;
}

// Every row of a within tol (max norm) of some row of b, and as many rows.
bool same_rows(const std::vector<std::vector<double>> &a, const std::vector<std::vector<double>> &b,
               double tol) {
    if (a.size() != b.size()) return false;
    for (const auto &x : a) {
        bool hit = false;
        for (const auto &y : b) {
            double diff = 0.0;
            for (size_t k = 0; k < x.size(); ++k) diff = std::max(diff, std::abs(x[k] - y[k]));
            hit = hit || diff <= tol;
        }
        if (!hit) return false;
    }
    return true;
}

double bases(int m, int n) {
    double b = 1.0;
    for (int k = 0; k < n; ++k) b = b * (m - k) / (k + 1);
    return b * std::ldexp(1.0, n);
}

}  // namespace

TEST(SupportPath, EqualsTheEnumerationOnSmallDesigns) {
    std::mt19937 g(20261215);
    int compared = 0, flats = 0;
    for (int n = 3; n <= 4; ++n)
        for (int m = n + 1; m <= n + 3; ++m)
            for (int d = 2; d <= 3; ++d)
                for (int variant = 0; variant < 6; ++variant) {
                    const bool one_way = variant % 2 == 1, singular = variant >= 4;
                    const Case c = random_case(m, n, d, one_way, singular, g);
                    tendon_settings forced;
                    tendon_settings_default(&forced);
                    forced.max_combinations = bases(m, n) - 1.0;
                    const Result e = solve(c, nullptr), s = solve(c, &forced);
                    if (e.rc != TENDON_OK || s.rc != TENDON_OK) continue;
                    SCOPED_TRACE(testing::Message() << "m " << m << " n " << n << " d " << d << " variant " << variant);
                    const double tol = 1e-12 * std::max(1.0, e.vmax);
                    EXPECT_EQ(s.flat, e.flat);
                    EXPECT_TRUE(same_rows(s.V, e.V, tol)) << s.V.size() << " vs " << e.V.size() << " vertices";
                    EXPECT_TRUE(same_rows(s.F, e.F, tol)) << s.F.size() << " vs " << e.F.size() << " facets";
                    EXPECT_NEAR(s.va, e.va, tol);
                    EXPECT_NEAR(s.va_direct, e.va_direct, tol);
                    EXPECT_NEAR(s.vmax, e.vmax, tol);
                    ++compared;
                    flats += e.flat;
                }
    // Every design answered on both paths, flat ones (rank-deficient J) included.
    EXPECT_EQ(compared, 2 * 3 * 2 * 6);
    EXPECT_GE(flats, 2 * 3 * 2 * 2);
}

// The number of support queries is capped from max_combinations (never below
// 1000): a design that needs more is refused with the numbers, and the same
// design answers under the default cap.
TEST(SupportPath, QueryCapRefusesWithTheNumbers) {
    std::mt19937 g(60);
    const Case c = random_case(60, 9, 3, false, false, g);
    tendon_settings tiny;
    tendon_settings_default(&tiny);
    tiny.max_combinations = 1.0;
    PolyBuf buf(4096, 4096, 40000, 3);
    EXPECT_STATUS(tendon_velocity_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), c.lo.data(), c.hi.data(),
                                           &tiny, &buf.p, err),
                  TENDON_E_TOO_LARGE,
                  "S_v by support queries needs more than 1000 LPs (the cap from settings.max_combinations = 1 "
                  "for 60 tendons)");
    tendon_error err{};
    EXPECT_EQ(tendon_velocity_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), c.lo.data(), c.hi.data(), nullptr,
                                       &buf.p, &err),
              TENDON_OK)
        << err.message;
    EXPECT_GT(buf.p.n_vertices, 100);
}
