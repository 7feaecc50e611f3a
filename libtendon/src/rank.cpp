// The rank rules of rank.hpp that need an SVD.
#include "rank.hpp"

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

int structure_rank(const CMap &A, double rank_tol) {
    // Singular values relative to the largest: a rank-revealing QR can pass a
    // cond 2e13 A that the SVD calls rank-deficient at rank_tol 1e-13, and
    // the polytope then finds no basis well enough conditioned for a vertex.
    // Scaled by a power of two (exact) first: entries of 1e300 overflow the
    // Householder norms and 1e-300 underflow them.
    return numerical_rank(scaled_by_power_of_two(A, pow2_exponent(A)), rank_tol);
}

void require_rank(const CMap &A, double rank_tol) {
    const int r = structure_rank(A, rank_tol);
    if (r < A.cols())
        fail(TENDON_E_RANK_DEFICIENT,
             format("structure matrix A (%dx%d) has rank %d < n = %d: some joint motions leave every "
                    "tendon still",
                    int(A.rows()), int(A.cols()), r, int(A.cols())));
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
