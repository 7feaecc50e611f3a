// Every rank rule of the library in one place: the numerical rank by
// singular values, the rank of a structure matrix, the singularity test of a
// square Jacobian, the rank of a Jacobian by singular values and the affine
// rank of a set of points.
#pragma once

#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tendon {

// Numerical rank by singular values relative to the largest one.
int numerical_rank(const Eigen::Ref<const Mat> &M, double rank_tol);

// The rank of a structure matrix: the one rule of structure_report and of
// every entry point that needs rank(A) = n (require_rank).
int structure_rank(const CMap &A, double rank_tol);
void require_rank(const CMap &A, double rank_tol);

// The rank of J by singular values relative to the largest (> rank_tol):
// the singularity rule of every d < n path.
int jacobian_rank(const CMap &J, double rank_tol);

// The number of singular values of svd above rank_tol times the largest.
int rank_of(const Eigen::JacobiSVD<Mat> &svd, double rank_tol);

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
