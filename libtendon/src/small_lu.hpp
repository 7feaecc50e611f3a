// Hand-written: 1.8-4.6x Eigen's fixed-capacity PartialPivLU (factor + solve) and 1.3-10x with the exact condition test the callers apply, n = 2..7 (make bench-kernels, benchmarks.md).
//
// LU with partial pivoting, explicit inverses and the exact 1-norm
// condition test on raw row-major n x n buffers. They run once per basis
// (C(m,n) times), once per candidate vertex (2^n C(m,n) times) or once per
// configuration of a map, on matrices with n of 1..6: raw loops on caller
// buffers, so that a polytope costs a few allocations in total and a map
// none per configuration (Eigen's dynamic-size LU, rcond estimate and
// FullPivLU allocate on every call). Internal, inline so that the hot loops
// keep them inlined.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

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

}  // namespace tendon
