// v_a of a redundant finger (d < n) without a convex hull: a minimum of
// support values over a candidate set of facet normals that is fixed by the
// design (A, limits), evaluated per configuration in a few thousand flops and
// no allocation. The derivation is in docs/methods.md.
#pragma once

#include "common.hpp"

namespace tendon {

// Design-fixed data: the vertices of P = { q : lo <= A q <= hi } and the
// candidate edge directions of P (null vectors of the rank-(n-1) subsets of
// n-1 rows of A, unit, each once up to sign), both scaled by powers of two.
struct RedundantDesign {
    int n = 0, d = 0, nv = 0, ne = 0;
    bool usable = false;     // false: every configuration takes the exact path
    bool support = false;    // beyond the enumeration: v_a by support queries
    int eV = 0;              // vertices are V' 2^eV
    double rhoV = 0.0;       // sigma_min / sigma_max of the vertex matrix
    std::vector<double> V;   // nv x n, row-major, scaled
    std::vector<double> E;   // ne x n, row-major, unit rows
};

// Builds the design-fixed data for task dimension d (usable for d = 1..3,
// d < n, a full-dimensional P and a capped number of candidates). Raises
// the polytope's own error when P's vertices cannot be enumerated.
RedundantDesign redundant_design(const CMap &A, const Vec &lo, const Vec &hi, int d,
                                 const tendon_settings &st);

// Doubles of scratch space redundant_fast_va needs.
inline int redundant_work_size(const RedundantDesign &D) {
    return D.d * D.n + D.d * D.nv + D.d * D.ne + 8;
}

// The fast v_a for one J (d x n, row-major). Returns false (va untouched)
// when J is close enough to rank-deficient (by a conservative bound, against
// rank_tol and vertex_tol) that the exact polytope must decide; otherwise
// sets va (S_v is then full-dimensional, not flat). No allocation.
bool redundant_fast_va(const RedundantDesign &D, const double *J, const tendon_settings &st,
                       double *work, double &va);

// v_a for d < n: the fast kernel where it decides, else the exact verdict of
// velocity_polytope (its flat rule, its inscribed radius). *flat as there.
double redundant_dexterous_velocity(const RedundantDesign &D, const CMap &A, const CMap &J,
                                    const Vec &lo, const Vec &hi, const tendon_settings &st,
                                    double *work, bool *flat);

}  // namespace tendon
