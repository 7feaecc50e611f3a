// Singular values of small square matrices (d = 1..3) without iteration, as
// accurate as a backward-stable SVD, and the Givens QR that brings a tall
// matrix to such a square. Internal, inline for the maps' kernels.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "lanes.hpp"
#include "small_eigen.hpp"

namespace tendon {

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

}  // namespace tendon
