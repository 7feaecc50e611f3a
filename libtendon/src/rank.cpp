// The rank rules of rank.hpp that need an SVD, and the equilibration the
// structure rank is taken on.
#include "rank.hpp"

#include <algorithm>
#include <climits>

namespace tendon {

int numerical_rank(const Eigen::Ref<const Mat> &M, double rank_tol) {
    if (M.size() == 0) return 0;
    const Vec s = singular_values(M);
    if (s.size() == 0 || !(s[0] > 0.0)) return 0;
    int r = 0;
    for (int i = 0; i < s.size(); ++i)
        if (s[i] > rank_tol * s[0]) ++r;
    return r;
}

Equilibration equilibrate(const CMap &A) {
    const int m = int(A.rows()), n = int(A.cols());
    Equilibration q{std::vector<int>(m, 0), std::vector<int>(n, 0), Mat()};
    Eigen::MatrixXi E(m, n);
    int lo = INT_MAX, hi = INT_MIN;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
            E(i, j) = A(i, j) != 0.0 ? exponent_of(A(i, j)) : INT_MIN;
            if (A(i, j) != 0.0) lo = std::min(lo, E(i, j)), hi = std::max(hi, E(i, j));
        }
    if (hi == INT_MIN || hi - lo <= 8) {
        std::fill(q.row.begin(), q.row.end(), hi == INT_MIN ? 0 : -hi);
        q.scaled = scaled_by_power_of_two(A, pow2_exponent(A));
        return q;
    }
    // Each sweep halves every row's and column's log2 distance from 1; the
    // exponents span at most 2200, so 64 sweeps are far more than enough.
    auto sweep = [&](bool rows) {
        bool moved = false;
        for (int a = 0; a < (rows ? m : n); ++a) {
            int top = INT_MIN;
            for (int b = 0; b < (rows ? n : m); ++b) {
                const int i = rows ? a : b, j = rows ? b : a;
                if (E(i, j) != INT_MIN) top = std::max(top, E(i, j) + q.row[i] + q.col[j]);
            }
            if (top == INT_MIN || top / 2 == 0) continue;
            (rows ? q.row[a] : q.col[a]) -= top / 2;
            moved = true;
        }
        return moved;
    };
    // Rows, then columns, every time (both sweeps run, in this order).
    for (int it = 0; it < 64; ++it) {
        const bool rows_moved = sweep(true);
        const bool cols_moved = sweep(false);
        if (!rows_moved && !cols_moved) break;
    }
    q.scaled.resize(m, n);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) q.scaled(i, j) = std::ldexp(A(i, j), q.row[i] + q.col[j]);
    return q;
}

// A with each column scaled by a power of two to a largest |entry| in [1, 2):
// {t : A^T t = 0} is unchanged (scaling column j scales equation j), so the
// tension vector found is A's own. Rows are left as they are: scaling them
// scales the tensions, and a tendon whose tension is 2^-500 of the others'
// would come back from a scaled null vector as rounding error.
namespace {
// Whether equilibrate kept one power of two for all of A (entries within 2^8).
bool one_power_of_two(const Equilibration &eq) {
    return std::all_of(eq.col.begin(), eq.col.end(), [](int c) { return c == 0; }) &&
           std::all_of(eq.row.begin(), eq.row.end(), [&](int r) { return r == eq.row[0]; });
}
}  // namespace

Mat columns_equilibrated(const CMap &A, const Equilibration &eq) {
    if (one_power_of_two(eq)) return eq.scaled;  // as for every design
    Mat M(A.rows(), A.cols());
    for (int j = 0; j < A.cols(); ++j) {
        const int e = pow2_exponent(A.col(j).transpose());
        for (int i = 0; i < A.rows(); ++i) M(i, j) = std::ldexp(A(i, j), -e);
    }
    return M;
}

int structure_rank(const CMap &A, double rank_tol) {
    // Singular values relative to the largest: a rank-revealing QR can pass a
    // cond 2e13 A that the SVD calls rank-deficient at rank_tol 1e-13, and
    // the polytope then finds no basis well enough conditioned for a vertex.
    // Equilibrated by powers of two (exact) first: entries of 1e300 overflow
    // the Householder norms and 1e-300 underflow them.
    // The larger of the ranks of A equilibrated by rows and columns and by
    // columns alone: row equilibration can round an entry negligible beside
    // its row and column into the denormals and lose rank, column scaling
    // alone cannot see rows of very different sizes; each estimate is at most
    // the rank (up to rank_tol), so the larger is kept. Entries within 2^8:
    // both are A over one power of two.
    const Equilibration eq = equilibrate(A);
    const int r = numerical_rank(eq.scaled, rank_tol);
    if (one_power_of_two(eq)) return r;
    return std::max(r, numerical_rank(columns_equilibrated(A, eq), rank_tol));
}

void require_rank(const CMap &A, double rank_tol) {
    // The velocity, force and ellipsoid computations work on A over one power
    // of two, so they need full rank there, not only once rows and columns
    // are rescaled (a column of 1e308 beside entries of 1 has rank n, but on
    // one scale the other columns sit below rank_tol and the ellipsoid is flat).
    const int n = int(A.cols());
    if (numerical_rank(scaled_by_power_of_two(A, pow2_exponent(A)), rank_tol) >= n) return;
    const int r = structure_rank(A, rank_tol);
    if (r < n)
        fail(TENDON_E_RANK_DEFICIENT,
             format("structure matrix A (%dx%d) has rank %d < n = %d: some joint motions leave every "
                    "tendon still",
                    int(A.rows()), n, r, n));
    int big = 0, small = -1;
    for (int e = 0; e < A.size(); ++e) {
        const double a = std::abs(A.data()[e]);
        if (a > std::abs(A.data()[big])) big = e;
        if (a > 0.0 && (small < 0 || a < std::abs(A.data()[small]))) small = e;
    }
    fail(TENDON_E_RANK_DEFICIENT,
         format("structure matrix A (%dx%d) has rank %d only with its rows and columns rescaled: "
                "A[%d][%d] = %g and A[%d][%d] = %g are too far apart for rank_tol = %g on one scale; "
                "give A in units that keep its radii comparable",
                int(A.rows()), n, n, big / n, big % n, A.data()[big], small / n, small % n,
                A.data()[small], rank_tol));
}


// The number of singular values of svd above rank_tol times the largest.
int rank_of(const Eigen::JacobiSVD<Mat> &svd, double rank_tol) {
    const Vec &sv = svd.singularValues();
    int r = 0;
    for (int i = 0; i < sv.size(); ++i)
        if (sv[0] > 0.0 && sv[i] > rank_tol * sv[0]) ++r;
    return r;
}

int jacobian_rank(const CMap &J, double rank_tol) {
    Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeFullU);
    return rank_of(svd, rank_tol);
}

}  // namespace tendon
