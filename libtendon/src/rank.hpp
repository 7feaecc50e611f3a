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

// The rank of a structure matrix, as structure_report gives it: the rank of A
// equilibrated (see Equilibration), invariant under scaling rows and
// columns, so a column of 1e308 beside entries of 1 does not hide the other
// columns below rank_tol. require_rank, for the entry points that need
// rank(A) = n, also needs it on one common scale, and names the entries
// too far apart when only the rescaled A has it.
int structure_rank(const CMap &A, double rank_tol);
void require_rank(const CMap &A, double rank_tol);

// Powers of two for A's rows and columns such that scaled = diag(2^row) A
// diag(2^col) has each nonzero row's and column's largest |entry| within a
// factor 4 of 1 (Ruiz's equilibration, on exponents: exact, no overflow; an
// entry negligible beside its row and column may round into the denormals).
// Rank and the existence of t > 0 with A^T t = 0 are the same for scaled
// (t = diag(2^row) t'). An A whose entries span at most 2^8 keeps one common
// power of two (row all equal, col 0): rescaling rows and columns by less
// moves no verdict and would change rounding of every ordinary design.
struct Equilibration {
    std::vector<int> row, col;
    Mat scaled;
};
Equilibration equilibrate(const CMap &A);
// A with each column scaled by a power of two (A's own null space of A^T,
// see the definition); A over one power of two when equilibrate kept one.
Mat columns_equilibrated(const CMap &A, const Equilibration &eq);


// The rank of J by singular values relative to the largest (> rank_tol):
// the singularity rule of every d < n path.
int jacobian_rank(const CMap &J, double rank_tol);

// The number of singular values of svd above rank_tol times the largest.
int rank_of(const Eigen::JacobiSVD<Mat> &svd, double rank_tol);

// The singularity test for a square Jacobian, the one the closed-form v_a,
// the maps, the velocity polytope and the force polytope all apply: J (n x n, row-major, J_inv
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
