// The fast v_a of redundant fingers (d < n, redundant.cpp) against the full
// velocity polytope's inscribed radius (the hull of J times P's vertices, an
// independent computation), on seeded random designs with asymmetric and
// one-way limits, singular and nearly singular Jacobians, and a
// planar 3R; and the map against the per-configuration calls bit for bit.
#include "helpers.hpp"

#include "../common/polytope_buffers.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace {

struct Design {
    int m, n;
    std::vector<double> A, lo, hi;
};

// The polytope's inscribed radius and flatness, or false when it failed.
bool polytope_radius(const Design &D, int d, const std::vector<double> &J, double &r, bool &flat,
                     double &vmax) {
    tendon_test::PolytopeBuffers buf;
    buf.reserve(d, 20000, 20000, 80000);
    tendon_error err{};
    const int rc = tendon_velocity_polytope(D.m, D.n, D.A.data(), d, J.data(), D.lo.data(),
                                            D.hi.data(), nullptr, &buf.p, &err);
    if (rc != TENDON_OK) return false;
    r = buf.p.inscribed_radius;
    flat = buf.p.flat != 0;
    vmax = buf.p.max_speed;
    return true;
}

double fast_va(const Design &D, int d, const std::vector<double> &J, int &flat) {
    double va = -1.0;
    tendon_error err{};
    EXPECT_EQ(tendon_dexterous_velocity(D.m, D.n, D.A.data(), d, J.data(), D.lo.data(), D.hi.data(),
                                        nullptr, &va, &flat, &err),
              TENDON_OK)
        << err.message;
    return va;
}

Design random_design(std::mt19937 &rng, int n) {
    std::uniform_int_distribution<int> extra(1, 3);
    std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.3, 2.0), coin(0.0, 1.0);
    Design D;
    D.n = n;
    D.m = n + extra(rng);
    D.A.resize(D.m * n);
    for (double &a : D.A) a = u(rng);
    D.lo.resize(D.m);
    D.hi.resize(D.m);
    for (int i = 0; i < D.m; ++i) {
        D.hi[i] = lim(rng);
        D.lo[i] = coin(rng) < 0.2 ? 0.0 : -lim(rng);  // one-way tendons now and then
    }
    return D;
}

// J of rank d, or (kind 1) of rank d-1, or (kind 2) 1e-12 from rank d-1.
std::vector<double> random_jacobian(std::mt19937 &rng, int d, int n, int kind) {
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<double> J(d * n);
    for (double &x : J) x = u(rng);
    if (kind > 0) {
        const double a = u(rng);
        for (int j = 0; j < n; ++j) J[(d - 1) * n + j] = a * J[j];
        if (kind == 2) J[(d - 1) * n + n - 1] += 1e-12;
    }
    return J;
}

}  // namespace

TEST(RedundantVa, MatchesPolytopeOnRandomDesigns) {
    std::mt19937 rng(20261215);
    int compared = 0, exact_zero = 0;
    for (int t = 0; t < 300; ++t) {
        const int n = 3 + t % 3, d = 2 + (t / 3) % 2;
        if (d >= n) continue;
        const Design D = random_design(rng, n);
        for (int kind = 0; kind < 3; ++kind) {
            const std::vector<double> J = random_jacobian(rng, d, n, kind);
            double r = 0, vmax = 0;
            bool pflat = false;
            if (!polytope_radius(D, d, J, r, pflat, vmax)) continue;
            int flat = -1;
            const double va = fast_va(D, d, J, flat);
            EXPECT_EQ(flat != 0, pflat) << "design " << t << " kind " << kind;
            // 1e-12 relative; an origin on a facet leaves rounding (~1e-16 of
            // the polytope's size) on either side of 0.
            EXPECT_NEAR(va, r, 1e-12 * r + 1e-14 * vmax) << "design " << t << " kind " << kind;
            if (kind == 1) {
                EXPECT_EQ(va, 0.0);
            }
            if (va == 0.0) ++exact_zero;
            ++compared;
        }
    }
    EXPECT_GT(compared, 400);
    EXPECT_GT(exact_zero, 50);
}

// A one-way tendon whose row lies in the row space of J puts the origin on a
// facet of S_v: v_a = 0 (here d = 2, n = 3, the first tendon pulls only).
TEST(RedundantVa, OriginOnAFacet) {
    Design D{4, 3, {1, 0, 0, -1, 1, 0, -1, -1, 1, -1, -1, -1}, {0, -1, -1, -1}, {1, 1, 1, 1}};
    const std::vector<double> J = {1, 0, 0, 0, 1, 0.5};
    int flat = -1;
    const double va = fast_va(D, 2, J, flat);
    double r = 0, vmax = 0;
    bool pflat = false;
    ASSERT_TRUE(polytope_radius(D, 2, J, r, pflat, vmax));
    EXPECT_EQ(flat, 0);
    EXPECT_NEAR(va, 0.0, 1e-15);
    EXPECT_NEAR(r, 0.0, 1e-15);
}

// The planar 3R with 4 tendons (d = 2) over a grid, and the map bit for bit.
TEST(RedundantVa, Planar3R) {
    const std::vector<double> lengths = {40, 30, 20};
    tendon_kinematics kin{TENDON_MODEL_PLANAR, 3, lengths.data()};
    Design D{4, 3, {6, 0, 0, -5, 4, 0, -5, -4, 3, -5, -4, -3}, {-1, -1, -1, -1}, {1, 1, 1, 1}};
    std::vector<double> Q;
    for (int a = 0; a < 7; ++a)
        for (int b = 0; b < 7; ++b) Q.insert(Q.end(), {0.3 * a, 0.5 * b - 1.5, 0.4 * a - 1.0});
    const int k = int(Q.size()) / 3;
    std::vector<double> va(k);
    ASSERT_EQ(tendon_dexterity_map(&kin, 4, D.A.data(), D.lo.data(), D.hi.data(), k, Q.data(), 2,
                                   nullptr, va.data(), nullptr, nullptr, nullptr, nullptr),
              TENDON_OK);
    std::vector<double> J(6);
    for (int i = 0; i < k; ++i) {
        ASSERT_EQ(tendon_jacobian(&kin, &Q[3 * i], J.data(), nullptr), TENDON_OK);
        int flat = -1;
        EXPECT_EQ(va[i], fast_va(D, 2, J, flat)) << i;
        double r = 0, vmax = 0;
        bool pflat = false;
        if (polytope_radius(D, 2, J, r, pflat, vmax)) {
            EXPECT_NEAR(va[i], r, 1e-12 * r + 1e-14 * vmax) << i;
        }
    }
}
