// The largest eigenvalue of symmetric positive semi-definite 2x2 and 3x3
// matrices without iteration, to a few ulps relative, on either lane type of
// lanes.hpp (two configurations of a map side by side). Internal, inline.
#pragma once

#include <algorithm>
#include <cmath>

#include "lanes.hpp"

namespace tendon {

// Larger eigenvalue of the symmetric positive semi-definite [[a, b], [b, c]]
// (LAPACK dlae2): a + c >= 0 and the root term are added, never subtracted,
// so it is accurate to a few ulps relative.
inline double sym2_max_eigenvalue(double a, double b, double c) {
    const double sm = a + c, adf = std::abs(a - c), ab = std::abs(b + b);
    double rt;
    if (adf > ab)
        rt = adf * std::sqrt(1.0 + (ab / adf) * (ab / adf));
    else if (adf < ab)
        rt = ab * std::sqrt(1.0 + (adf / ab) * (adf / ab));
    else
        rt = ab * std::sqrt(2.0);
    return 0.5 * (sm + rt);
}

// Two steps of Halley's iteration (cubic convergence) for a simple root of
// f(x) = x^3 - 3 x - 2 r from x (within 0.01 of it, where |f'| >= 4); on
// either lane type of lanes.hpp.
template <class V>
inline V cubic_root_halley(V x, V r) {
    for (int it = 0; it < 2; ++it) {
        const V f = x * (x * x - 3.0) - 2.0 * r, fp = 3.0 * (x * x - 1.0);
        x -= 2.0 * f * fp / (2.0 * fp * fp - 6.0 * x * f);
    }
    return x;
}

// The start of sym3_max_eigenvalue for p1 = a01^2 + a02^2 + a12^2 != 0:
// q = trace / 3, the spread p and r = det(B) / 2 clamped to [-1, 1].
template <class V>
inline void sym3_spread(V a00, V a11, V a22, V a01, V a02, V a12, V p1, V &q, V &p, V &r) {
    q = (a00 + a11 + a22) / 3.0;
    const V b00 = a00 - q, b11 = a11 - q, b22 = a22 - q;
    p = lane_sqrt((b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1) / 6.0);
    const V ip = 1.0 / p;
    const V c00 = b00 * ip, c11 = b11 * ip, c22 = b22 * ip, c01 = a01 * ip, c02 = a02 * ip, c12 = a12 * ip;
    const V det = c00 * (c11 * c22 - c12 * c12) - c01 * (c01 * c22 - c12 * c02) + c02 * (c01 * c12 - c11 * c02);
    r = lane_min(1.0, lane_max(-1.0, 0.5 * det));
}

// The branch point of sym3_max_eigenvalue: r = det(B) / 2 from -0.99 up
// takes the closed form below (an error e in det(B) moves its root x by at
// most 2 e there), r below it the deflation of sym3_close_top.
constexpr double kSym3CloseBelow = -0.99;

// The largest eigenvalue q + p x for r >= kSym3CloseBelow: x = 2 cos(acos(r)
// / 3) is the root in [1.08, 2] of x^3 - 3 x = 2 r. As a function of s =
// sqrt(1 + r) it is smooth on [0.1, sqrt 2] (the square root takes away the
// branch point at r = -1), and the quadratic fit in s below is within 1.1e-3
// of it; Halley's error there is at most 40 e^3 per step, so two steps reach
// 6e-21, below the rounding level.
template <class V>
inline V sym3_upper_root(V q, V p, V r) {
    const V s = lane_sqrt(1.0 + r);
    return q + p * cubic_root_halley(1.00312973 + s * (0.79149353 - 0.06168457 * s), r);
}

// The largest eigenvalue for r < kSym3CloseBelow (the two largest close;
// see sym3_max_eigenvalue).
inline double sym3_close_top(double a00, double a11, double a22, double a01, double a02, double a12,
                             double q, double p, double r) {
    // Below 8 eps q the spread is rounding level: any point of [q + p, q + 2 p]
    // is then within O(eps q).
    if (!(p > 0x1p-49 * q)) return q + 2.0 * p;
    // x3 = 2 cos(acos(r) / 3 + 2 pi / 3), the root in [-2, -1.87] of
    // x^3 - 3 x = 2 r (slope >= 7.6), from a quadratic fit (within 1e-4).
    const double x3 = cubic_root_halley(-1.73862796 + r * (0.3020482 + 0.04074807 * r), r);
    const double l3 = q + p * x3;
    const double r0[3] = {a00 - l3, a01, a02}, r1[3] = {a01, a11 - l3, a12}, r2[3] = {a02, a12, a22 - l3};
    const double *pairs[3][2] = {{r0, r1}, {r0, r2}, {r1, r2}};
    double w[3] = {0.0, 0.0, 0.0}, ww = 0.0;
    for (auto &pr : pairs) {
        const double *x = pr[0], *y = pr[1];
        const double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
        const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (cc > ww) {
            ww = cc;
            for (int i = 0; i < 3; ++i) w[i] = c[i];
        }
    }
    // A - lambda_3 I of rank <= 1: lambda_1 = lambda_2 = q - p x3 / 2 (the roots sum to 0).
    if (!(ww > 0.0) || !std::isfinite(ww)) return q - 0.5 * p * x3;
    const double iw = 1.0 / std::sqrt(ww);
    for (double &x : w) x *= iw;
    // u = e_k x w for the axis k least aligned with w, v = w x u.
    const int k = std::abs(w[0]) <= std::abs(w[1]) ? (std::abs(w[0]) <= std::abs(w[2]) ? 0 : 2)
                                                    : (std::abs(w[1]) <= std::abs(w[2]) ? 1 : 2);
    double u[3] = {0.0, 0.0, 0.0};
    u[(k + 1) % 3] = -w[(k + 2) % 3];
    u[(k + 2) % 3] = w[(k + 1) % 3];
    const double iu = 1.0 / std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double &x : u) x *= iu;
    const double v[3] = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]};
    const double Au[3] = {a00 * u[0] + a01 * u[1] + a02 * u[2], a01 * u[0] + a11 * u[1] + a12 * u[2],
                          a02 * u[0] + a12 * u[1] + a22 * u[2]};
    const double Av[3] = {a00 * v[0] + a01 * v[1] + a02 * v[2], a01 * v[0] + a11 * v[1] + a12 * v[2],
                          a02 * v[0] + a12 * v[1] + a22 * v[2]};
    const double l1 = sym2_max_eigenvalue(u[0] * Au[0] + u[1] * Au[1] + u[2] * Au[2],
                                          u[0] * Av[0] + u[1] * Av[1] + u[2] * Av[2],
                                          v[0] * Av[0] + v[1] * Av[1] + v[2] * Av[2]);
    // In exact arithmetic q + p <= lambda_1 <= q + 2 p (the largest root of x^3 - 3 x = 2 r is in [1, 2]).
    return std::min(q + 2.0 * p, std::max(q + p, l1));
}

// Largest eigenvalue of the symmetric positive semi-definite 3x3 matrix
// [[a00, a01, a02], [a01, a11, a12], [a02, a12, a22]] to a few ulps relative.
// With q = trace / 3, p the spread and B = (A - q I) / p, the eigenvalues are
// q + 2 p cos(acos(det(B) / 2) / 3 + 2 pi j / 3): for the largest both terms
// are >= 0 (no cancellation), and an absolute error eps q / p in det(B)
// moves it by O(eps q) except where acos is steep, det(B) / 2 near -1
// (below kSym3CloseBelow; the two largest eigenvalues close). There the smallest eigenvalue is well
// separated (and the formula flat in it): its eigenvector w comes from a
// cross product of two rows of A - lambda_3 I, accurate to eps q / p, and the
// largest eigenvalue is that of A on the plane orthogonal to w (a 2x2, by
// dlae2), which misses it by O((eps q / p)^2 p) only.
inline double sym3_max_eigenvalue(double a00, double a11, double a22, double a01, double a02,
                                  double a12) {
    const double p1 = a01 * a01 + a02 * a02 + a12 * a12;
    if (p1 == 0.0) return std::max(a00, std::max(a11, a22));
    double q, p, r;
    sym3_spread(a00, a11, a22, a01, a02, a12, p1, q, p, r);
    if (r >= kSym3CloseBelow) return sym3_upper_root(q, p, r);
    return sym3_close_top(a00, a11, a22, a01, a02, a12, q, p, r);
}

#if TENDON_HAVE_PAIR
// sym3_max_eigenvalue on each lane of a = (a00, a11, a22, a01, a02, a12):
// side by side where both lanes take the common branch (p1 != 0, r >=
// kSym3CloseBelow), else one lane after the other. The same bits as two
// calls, in about the time of one: the cost is the dependency chain of two
// square roots and four divisions, which the lanes share.
inline Pair sym3_max_eigenvalue_lanes(const Pair *a) {
    const Pair p1 = a[3] * a[3] + a[4] * a[4] + a[5] * a[5];
    if (!(p1[0] == 0.0) && !(p1[1] == 0.0)) {
        Pair q, p, r;
        sym3_spread(a[0], a[1], a[2], a[3], a[4], a[5], p1, q, p, r);
        if (r[0] >= kSym3CloseBelow && r[1] >= kSym3CloseBelow) return sym3_upper_root(q, p, r);
    }
    return pair_of(sym3_max_eigenvalue(a[0][0], a[1][0], a[2][0], a[3][0], a[4][0], a[5][0]),
                   sym3_max_eigenvalue(a[0][1], a[1][1], a[2][1], a[3][1], a[4][1], a[5][1]));
}

// The largest eigenvalues of g and h (6 entries each, as above), lane by lane.
inline void sym3_max_both(const Pair *g, const Pair *h, Pair &lg, Pair &lh) {
    lg = sym3_max_eigenvalue_lanes(g);
    lh = sym3_max_eigenvalue_lanes(h);
}
#endif

// The largest eigenvalues of g and h, solved side by side on the two lanes
// of a Pair where there is one.
inline void sym3_max_both(const double *g, const double *h, double &lg, double &lh) {
#if TENDON_HAVE_PAIR
    Pair a[6];
    for (int i = 0; i < 6; ++i) a[i] = pair_of(g[i], h[i]);
    const Pair l = sym3_max_eigenvalue_lanes(a);
    lg = l[0];
    lh = l[1];
#else
    lg = sym3_max_eigenvalue(g[0], g[1], g[2], g[3], g[4], g[5]);
    lh = sym3_max_eigenvalue(h[0], h[1], h[2], h[3], h[4], h[5]);
#endif
}

}  // namespace tendon
