// Small dense kernels on raw row-major n x n buffers: LU with partial
// pivoting, explicit inverses, exact 1-norm condition tests, and the rank by
// complete pivoting. They run once per basis (C(m,n) times), once per
// candidate vertex (2^n C(m,n) times) or once per configuration of a map, on
// matrices with n of 1..6: raw loops on caller buffers, so that a polytope
// costs a few allocations in total and a map none per configuration (Eigen's
// dynamic-size LU, rcond estimate and FullPivLU allocate on every call).
// Internal: not installed, inline so that the hot loops keep them inlined.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "lanes.hpp"

namespace tendon {

// In-place LU with partial pivoting of the row-major n x n matrix a (the
// unblocked LAPACK getf2 order): P a = L U, perm[k] the row swapped with k.
inline void lu_factor(double *a, int *perm, int n) {
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (std::abs(a[i * n + k]) > std::abs(a[p * n + k])) p = i;
        perm[k] = p;
        if (p != k)
            for (int j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
        const double piv = a[k * n + k];
        if (piv == 0.0) continue;  // singular: the callers' pivot or condition test rejects it
        for (int i = k + 1; i < n; ++i) {
            const double l = a[i * n + k] /= piv;
            for (int j = k + 1; j < n; ++j) a[i * n + j] -= l * a[k * n + j];
        }
    }
}

// Solves (L U) x = P b in place in b.
inline void lu_solve(const double *lu, const int *perm, int n, double *b) {
    for (int k = 0; k < n; ++k)
        if (perm[k] != k) std::swap(b[k], b[perm[k]]);
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < i; ++j) b[i] -= lu[i * n + j] * b[j];
    for (int i = n - 1; i >= 0; --i) {
        for (int j = i + 1; j < n; ++j) b[i] -= lu[i * n + j] * b[j];
        b[i] /= lu[i * n + i];
    }
}

// (B^T)^-1 into out (row-major) from the LU of B: row j of out solves
// B x = e_j. Factoring B = M^T gives M^-1 without a transposition.
inline void lu_inverse_of_transpose(const double *lu, const int *perm, int n, double *out) {
    for (int j = 0; j < n; ++j) {
        double *row = out + j * n;
        for (int i = 0; i < n; ++i) row[i] = i == j ? 1.0 : 0.0;
        lu_solve(lu, perm, n, row);
    }
}

// Matrix 1-norm (largest absolute column sum) of a row-major n x n matrix.
inline double norm1(const double *a, int n) {
    double best = 0.0;
    for (int j = 0; j < n; ++j) {
        double col = 0.0;
        for (int i = 0; i < n; ++i) col += std::abs(a[i * n + j]);
        best = std::max(best, col);
    }
    return best;
}

// Whether the matrix b (LU in lu, perm) is well enough conditioned to define
// a vertex. Two tests: the pivots of U (an exactly singular b has a zero
// pivot), and the exact reciprocal 1-norm condition number
// 1 / (|b|_1 |b^-1|_1) > rank_tol, with b^-1 formed column by column in col
// (n doubles). Eigen's rcond() only estimates |b^-1|_1 from below, so it can
// accept a matrix this rejects; forming b^-1 is cheaper at these sizes.
inline bool lu_well_conditioned(const double *b, const double *lu, const int *perm, int n,
                                double rank_tol, double *col) {
    double pmin = std::numeric_limits<double>::infinity(), pmax = 0.0;
    for (int k = 0; k < n; ++k) {
        pmin = std::min(pmin, std::abs(lu[k * n + k]));
        pmax = std::max(pmax, std::abs(lu[k * n + k]));
    }
    if (!(pmin > rank_tol * pmax)) return false;
    double inv_norm = 0.0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) col[i] = i == j ? 1.0 : 0.0;
        lu_solve(lu, perm, n, col);
        double sum = 0.0;
        for (int i = 0; i < n; ++i) sum += std::abs(col[i]);
        inv_norm = std::max(inv_norm, sum);
    }
    const double cond = norm1(b, n) * inv_norm;
    return std::isfinite(cond) && 1.0 / cond > rank_tol;
}

// The singularity test for a square Jacobian, the one the closed-form v_a,
// the maps and the velocity polytope all apply: J (n x n, row-major, J_inv
// its computed inverse) is singular when its 1-norm condition number
// |J|_1 |J^-1|_1 reaches 1 / rank_tol. Written without a division, so an
// inf in J_inv fails it; a NaN column sum is passed over by the max, so the
// callers also check what they compute from J_inv for finiteness.
inline bool square_jacobian_singular(int n, const double *J, const double *J_inv, double rank_tol) {
    double nj = 0.0, ni = 0.0;
    for (int j = 0; j < n; ++j) {
        double sj = 0.0, si = 0.0;
        for (int i = 0; i < n; ++i) {
            sj += std::abs(J[i * n + j]);
            si += std::abs(J_inv[i * n + j]);
        }
        nj = std::max(nj, sj);
        ni = std::max(ni, si);
    }
    return !(nj * ni * rank_tol < 1.0);
}

// J^-1 (n x n, row-major) into inv by Gauss-Jordan elimination with partial
// pivoting in lu (n x n scratch); false when a pivot is exactly zero.
inline bool invert_gauss_jordan(int n, const double *J, double *inv, double *lu) {
    std::copy(J, J + n * n, lu);
    for (int i = 0; i < n * n; ++i) inv[i] = 0.0;
    for (int i = 0; i < n; ++i) inv[i * n + i] = 1.0;
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::abs(lu[r * n + c]) > std::abs(lu[p * n + c])) p = r;
        if (lu[p * n + c] == 0.0) return false;
        if (p != c)
            for (int j = 0; j < n; ++j) {
                std::swap(lu[p * n + j], lu[c * n + j]);
                std::swap(inv[p * n + j], inv[c * n + j]);
            }
        const double r = 1.0 / lu[c * n + c];
        for (int j = 0; j < n; ++j) {
            lu[c * n + j] *= r;
            inv[c * n + j] *= r;
        }
        for (int i = 0; i < n; ++i) {
            if (i == c) continue;
            const double f = lu[i * n + c];
            if (f == 0.0) continue;
            for (int j = 0; j < n; ++j) {
                lu[i * n + j] -= f * lu[c * n + j];
                inv[i * n + j] -= f * inv[c * n + j];
            }
        }
    }
    return true;
}

// J^-1 (n x n, row-major) into inv; returns false when J is exactly singular.
// n = 1..3 in closed form (the adjugate: the fingers of the paper), larger n
// by invert_gauss_jordan in lu (n x n scratch). *doubtful is set when the 3x3
// determinant is below 2^-30 of the magnitude of the products it is made of:
// then it may be rounding noise (J exactly singular, e.g. two equal rows),
// the adjugate "inverse" noise over noise, and the caller inverts again by
// invert_gauss_jordan (a zero pivot for such a J). Above that bound the
// adjugate is accurate to ~2^30 eps and is used as it is.
inline bool invert_small(int n, const double *J, double *inv, double *lu, bool *doubtful) {
    *doubtful = false;
    if (n == 1) {
        if (J[0] == 0.0) return false;
        inv[0] = 1.0 / J[0];
        return true;
    }
    if (n == 2) {
        const double det = J[0] * J[3] - J[1] * J[2];
        if (det == 0.0) return false;
        const double r = 1.0 / det;
        inv[0] = J[3] * r;
        inv[1] = -J[1] * r;
        inv[2] = -J[2] * r;
        inv[3] = J[0] * r;
        return true;
    }
    if (n == 3) {
        const double c00 = J[4] * J[8] - J[5] * J[7];
        const double c01 = J[5] * J[6] - J[3] * J[8];
        const double c02 = J[3] * J[7] - J[4] * J[6];
        const double det = J[0] * c00 + J[1] * c01 + J[2] * c02;
        if (det == 0.0) return false;
        const double size = std::abs(J[0]) * (std::abs(J[4] * J[8]) + std::abs(J[5] * J[7])) +
                            std::abs(J[1]) * (std::abs(J[5] * J[6]) + std::abs(J[3] * J[8])) +
                            std::abs(J[2]) * (std::abs(J[3] * J[7]) + std::abs(J[4] * J[6]));
        *doubtful = !(std::abs(det) > 0x1p-30 * size);
        const double r = 1.0 / det;
        inv[0] = c00 * r;
        inv[1] = (J[2] * J[7] - J[1] * J[8]) * r;
        inv[2] = (J[1] * J[5] - J[2] * J[4]) * r;
        inv[3] = c01 * r;
        inv[4] = (J[0] * J[8] - J[2] * J[6]) * r;
        inv[5] = (J[2] * J[3] - J[0] * J[5]) * r;
        inv[6] = c02 * r;
        inv[7] = (J[1] * J[6] - J[0] * J[7]) * r;
        inv[8] = (J[0] * J[4] - J[1] * J[3]) * r;
        return true;
    }
    return invert_gauss_jordan(n, J, inv, lu);
}

// std::ilogb(x), read from the bits for normal x (the maps' kernels call it
// per configuration; libm's is a call that does not inline).
inline int exponent_of(double x) {
    unsigned long long bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int field = int((bits >> 52) & 0x7ff);
    return field > 0 && field < 0x7ff ? field - 1023 : std::ilogb(x);
}

// v -> v 2^e, rounding exactly as std::ldexp(v, e): one multiplication when
// 2^e is a normal double, with the factor built from its bits (ldexp is a
// libm call per entry), ldexp otherwise.
struct Pow2 {
    int e;
    bool normal;
    double f;
    explicit Pow2(int e_) : e(e_), normal(e_ >= -1022 && e_ <= 1022), f(0.0) {
        if (normal) {
            const unsigned long long bits = static_cast<unsigned long long>(e_ + 1023) << 52;
            std::memcpy(&f, &bits, sizeof f);
        }
    }
    double operator()(double v) const { return normal ? v * f : std::ldexp(v, e); }
};

// The exponent ej of J's largest |entry| (0 for J = 0, as pow2_exponent),
// and Js = J / 2^ej (count entries, exact: largest entry in [1, 2)).
inline int scale_to_unit(const double *J, int count, double *Js) {
    double big = 0.0;
    for (int e = 0; e < count; ++e) big = std::max(big, std::abs(J[e]));
    const int ej = big > 0.0 ? exponent_of(big) : 0;
    const Pow2 down(-ej);
    for (int e = 0; e < count; ++e) Js[e] = down(J[e]);
    return ej;
}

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

// Singular values of the 2x2 upper triangular [[f, g], [0, h]] (LAPACK
// dlas2): both to full relative accuracy, smax * smin = |f h|. f, h != 0.
inline void triangular2_singular_values(double f, double g, double h, double &smax, double &smin) {
    const double fa = std::abs(f), ga = std::abs(g), ha = std::abs(h);
    const double fhmn = std::min(fa, ha), fhmx = std::max(fa, ha);
    if (ga < fhmx) {
        const double as = 1.0 + fhmn / fhmx, at = (fhmx - fhmn) / fhmx, au = (ga / fhmx) * (ga / fhmx);
        const double c = 2.0 / (std::sqrt(as * as + au) + std::sqrt(at * at + au));
        smin = fhmn * c;
        smax = fhmx / c;
        return;
    }
    const double au = fhmx / ga;
    if (au == 0.0) {  // ga is huge next to fhmx: the product is the answer
        smin = (fhmn * fhmx) / ga;
        smax = ga;
        return;
    }
    const double as = 1.0 + fhmn / fhmx, at = (fhmx - fhmn) / fhmx;
    const double c = 1.0 / (std::sqrt(1.0 + (as * au) * (as * au)) + std::sqrt(1.0 + (at * au) * (at * au)));
    smin = 2.0 * ((fhmn * c) * au);
    smax = ga / (c + c);
}

// Reciprocal condition number sigma_d / sigma_1 below which
// small_singular_values declines (the caller's SVD decides there).
constexpr double kFastSvdRcond = 1e-8;

// small_singular_values for d = 3 on either lane type (lanes.hpp): false
// when any lane declines.
template <class V>
inline bool small_singular_values3(const V *t, double rank_tol, V *sv, V &absdet) {
    // Cofactors of T (row-major); C C^T and C^T C have the same eigenvalues.
    const V c[9] = {t[4] * t[8] - t[5] * t[7], t[5] * t[6] - t[3] * t[8], t[3] * t[7] - t[4] * t[6],
                    t[2] * t[7] - t[1] * t[8], t[0] * t[8] - t[2] * t[6], t[1] * t[6] - t[0] * t[7],
                    t[1] * t[5] - t[2] * t[4], t[2] * t[3] - t[0] * t[5], t[0] * t[4] - t[1] * t[3]};
    // T^T T and C^T C as (a00, a11, a22, a01, a02, a12), solved side by side.
    const V g[6] = {t[0] * t[0] + t[3] * t[3] + t[6] * t[6], t[1] * t[1] + t[4] * t[4] + t[7] * t[7],
                    t[2] * t[2] + t[5] * t[5] + t[8] * t[8], t[0] * t[1] + t[3] * t[4] + t[6] * t[7],
                    t[0] * t[2] + t[3] * t[5] + t[6] * t[8], t[1] * t[2] + t[4] * t[5] + t[7] * t[8]};
    const V h[6] = {c[0] * c[0] + c[3] * c[3] + c[6] * c[6], c[1] * c[1] + c[4] * c[4] + c[7] * c[7],
                    c[2] * c[2] + c[5] * c[5] + c[8] * c[8], c[0] * c[1] + c[3] * c[4] + c[6] * c[7],
                    c[0] * c[2] + c[3] * c[5] + c[6] * c[8], c[1] * c[2] + c[4] * c[5] + c[7] * c[8]};
    V s1, s12;
    sym3_max_both(g, h, s1, s12);
    sv[0] = lane_sqrt(s1);
    const V p12 = lane_sqrt(s12);
    absdet = lane_abs(t[0] * c[0] + t[1] * c[1] + t[2] * c[2]);
    sv[2] = absdet / p12;
    sv[1] = lane_min(sv[0], lane_max(sv[2], p12 / sv[0]));
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        if (!all_lanes(lane_abs(sv[i]) < inf) || !all_lanes(sv[i] > 0.0)) return false;
    return all_lanes(sv[2] >= std::max(kFastSvdRcond, 4.0 * rank_tol) * sv[0]) &&
           all_lanes(lane_abs(absdet) < inf);
}

// Singular values (descending, sv[0..d)) and |det| of the square d x d T
// (row-major, d = 1..3) without iteration, as accurate as a backward-stable
// SVD of T (absolute error O(eps sigma_1) per value):
//   d = 2: upper triangular T by dlas2; otherwise sigma_1 from
//   lambda_max(T^T T) (dlae2) and sigma_2 = |det T| / sigma_1;
//   d = 3: sigma_1 = sqrt(lambda_max(T^T T)); the adjugate C = det(T) T^-1
//   has singular values sigma_i sigma_j, so sigma_1 sigma_2 =
//   sqrt(lambda_max(C^T C)); then sigma_2 = that / sigma_1 and
//   sigma_3 = |det T| / (sigma_1 sigma_2).
// C's entries are 2x2 minors of T, each with absolute error O(eps sigma_1^2),
// so sigma_1 sigma_2 is relatively accurate to O(eps sigma_1 / sigma_2); det T
// by cofactors along row 0 has absolute error O(eps sigma_1 * sigma_1
// sigma_2), i.e. O(eps sigma_1 / sigma_3) relative (3 ulps for a triangular
// T): both put the error of sigma_2 and sigma_3 at O(eps sigma_1).
// Returns false, leaving the decision to an SVD, for a zero determinant,
// non-finite results, or sigma_d / sigma_1 below max(kFastSvdRcond,
// 4 rank_tol): there a rank decision at rank_tol could go either way between
// the two methods.
inline bool small_singular_values(int d, const double *T, double rank_tol, double *sv, double &absdet) {
    if (d == 1) {
        sv[0] = absdet = std::abs(T[0]);
    } else if (d == 2) {
        const double a = T[0], b = T[1], c = T[2], e = T[3];
        absdet = std::abs(a * e - b * c);
        if (c == 0.0 && a != 0.0 && e != 0.0) {
            triangular2_singular_values(a, b, e, sv[0], sv[1]);
        } else {
            sv[0] = std::sqrt(sym2_max_eigenvalue(a * a + c * c, a * b + c * e, b * b + e * e));
            sv[1] = std::min(sv[0], absdet / sv[0]);
        }
    } else if (d == 3) {
        return small_singular_values3(T, rank_tol, sv, absdet);
    } else {
        return false;
    }
    for (int i = 0; i < d; ++i)
        if (!(std::isfinite(sv[i]) && sv[i] > 0.0)) return false;
    return sv[d - 1] >= std::max(kFastSvdRcond, 4.0 * rank_tol) * sv[0] && std::isfinite(absdet);
}

// Rotates the rows of the row-major rows x cols T (rows >= cols) to upper
// triangular form by Givens rotations (a QR factorization: the top cols x
// cols block is the R factor, the rest zero; singular values unchanged,
// backward stable). False when a rotation's norm under- or overflows: T is
// then partly rotated and the caller starts again from its own copy.
inline bool givens_triangularize(int rows, int cols, double *T) {
    for (int col = 0; col < cols; ++col)
        for (int row = col + 1; row < rows; ++row) {
            const double x = T[col * cols + col], y = T[row * cols + col];
            if (y == 0.0) continue;
            const double rho = std::sqrt(x * x + y * y);
            if (!(rho > 0x1p-500 && rho < 0x1p500)) return false;
            const double c = x / rho, s = y / rho;
            for (int j = col; j < cols; ++j) {
                const double tc = T[col * cols + j], tr = T[row * cols + j];
                T[col * cols + j] = c * tc + s * tr;
                T[row * cols + j] = c * tr - s * tc;
            }
            T[row * cols + col] = 0.0;
        }
    return true;
}

// Affine dimension of the points V[idx[k] * cols .. + cols) (rows of a
// row-major matrix): the rank of their differences from the first by
// Gaussian elimination with complete pivoting, counting the pivots above
// rel_tol times the largest (the rule of Eigen's FullPivLU::rank() with
// setThreshold(rel_tol), relative so that the rank does not depend on the
// points' scale). D is a caller buffer reused across calls: this runs once
// per candidate facet.
inline int affine_rank(const double *V, int cols, const int *idx, int count, double rel_tol,
                       std::vector<double> &D) {
    const int rows = count - 1;
    if (rows <= 0) return 0;
    const int steps = std::min(rows, cols);
    D.resize(size_t(rows) * cols + steps);  // the differences, then the pivots
    double *piv = D.data() + size_t(rows) * cols;
    for (int k = 0; k < rows; ++k)
        for (int c = 0; c < cols; ++c)
            D[k * cols + c] = V[size_t(idx[k + 1]) * cols + c] - V[size_t(idx[0]) * cols + c];
    double maxpivot = 0.0;
    int nonzero = steps;
    for (int s = 0; s < steps; ++s) {
        int pr = s, pc = s;
        double big = 0.0;
        for (int i = s; i < rows; ++i)
            for (int j = s; j < cols; ++j)
                if (std::abs(D[i * cols + j]) > big) {
                    big = std::abs(D[i * cols + j]);
                    pr = i;
                    pc = j;
                }
        if (big == 0.0) {
            nonzero = s;
            break;
        }
        maxpivot = std::max(maxpivot, big);
        if (pr != s)
            for (int j = 0; j < cols; ++j) std::swap(D[s * cols + j], D[pr * cols + j]);
        if (pc != s)
            for (int i = 0; i < rows; ++i) std::swap(D[i * cols + s], D[i * cols + pc]);
        const double p = D[s * cols + s];
        piv[s] = p;
        for (int i = s + 1; i < rows; ++i) {
            const double l = D[i * cols + s] / p;
            for (int j = s + 1; j < cols; ++j) D[i * cols + j] -= l * D[s * cols + j];
        }
    }
    int r = 0;
    for (int s = 0; s < nonzero; ++s) r += std::abs(piv[s]) > maxpivot * rel_tol;
    return r;
}

}  // namespace tendon
