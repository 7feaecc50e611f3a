// The support oracle of P = { q : lo <= A q <= hi } (a dense bounded-row
// simplex), and S_v = J P built from support queries alone, run to
// exactness: the path for designs whose vertex enumeration (C(m, n) 2^n
// bases) is out of reach, e.g. musculoskeletal sizes m 20-50, n 5-7.
#pragma once

#include "common.hpp"

namespace tendon {

// An image J q beyond the double range is an error on every path, never an
// infinite vertex (whose hull rules would give v_a = 0, and whose
// differences are NaN).
template <class M>
void require_finite_velocities(const M &W) {
    if (!W.allFinite()) fail(TENDON_E_NUMERICAL, "a velocity polytope vertex exceeds the double range");
}

// max c . q over P by the primal simplex on the rows of A: a basis is n
// linearly independent rows, each tight at one of its limits, and the
// answer is the vertex solved from its basis by LU (exact to rounding, never
// a point inside a face). Pivots update the explicit basis inverse by rank
// one (n^2 flops, against n^3 for a refactorisation); each query ends on a
// fresh LU of its optimal basis, with the exact 1-norm condition test, the
// optimality re-checked on it. Warm-started from the previous query's basis
// or from one given (set_basis); Bland's rule (smallest row index enters and
// leaves) against cycling; all buffers sized at construction, none
// allocated while pivoting. P must be bounded (rank A = n, checked by the
// callers) and contain 0.
class SupportOracle {
public:
    SupportOracle(const CMap &A, const Vec &lo, const Vec &hi, double rank_tol);
    // The support value c . q and the maximising vertex q (n doubles).
    double maximise(const double *c, double *q);
    long pivots() const { return pivots_; }
    int rows() const { return m_; }
    int joints() const { return n_; }
    // The optimal basis of the last query (n rows of A's non-zero rows, each
    // side +1 at hi, -1 at lo) and, if inv is given, its inverse (n x n).
    void basis(int *rows, signed char *sides, double *inv) const;
    // Starts the next query from a basis basis() returned; with its inverse
    // and vertex (the last query's q) no refactorisation is needed.
    void set_basis(const int *rows, const signed char *sides, const double *inv, const double *q);

private:
    int m_, n_;
    double rank_tol_;
    long pivots_ = 0;
    bool have_basis_ = false, fresh_ = false, stale_rows_ = false;
    std::vector<double> U_, lo_, hi_;         // unit rows and their limits
    std::vector<int> basis_, side_, perm_;    // side +1: at hi, -1: at lo
    std::vector<char> in_basis_;
    std::vector<double> B_, LU_, inv_, x_, r_, g_, lam_, dx_, col_;
    void first_vertex(const double *c);
    void refactor();
    int leaving_row(const double *c);
    bool enter(int k);
    void replace_row(int k, int i, int s);
};

// The points that span S_v = J P, from support queries: J times the vertices
// of P found (every extreme point of S_v among them), the origin last.
// affine_dim is S_v's dimension (< d: flat, by its width along the thin
// directions against vertex_tol); when flat, extreme lists the rows of W that
// are S_v's extreme points. rank is the number of directions of range(J) to
// explore (jacobian_rank, less when J is declared singular). Raises
// TENDON_E_TOO_LARGE when the queries exceed the cap from
// settings.max_combinations.
struct SupportHull {
    RowMat W;
    int affine_dim = 0;
    std::vector<int> extreme;
    long queries = 0;
};
SupportHull support_hull(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, int rank,
                         const tendon_settings &st);

// v_a of S_v = J P from support queries, for a J of full rank d (the caller
// decides singularity): the closest facet of the points' hull refined until
// its support value is its offset. *flat (if given) is set when S_v is
// thinner than vertex_tol in some direction (v_a = 0), the flatness rule of
// support_hull. Same cap and errors as support_hull.
double support_dexterous_velocity(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                  const tendon_settings &st, bool *flat);

}  // namespace tendon
