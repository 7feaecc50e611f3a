// The zonotope Z = A^T [lo, hi] in R^n of a structure matrix A of rank n
// (docs/force.md): its facets, the hyperplanes spanned by n-1 linearly
// independent rows a_i (generators), and its vertices, the corners A^T t of
// the tension box that are extreme.
#pragma once

#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tendon {

// Zonotope Z = A^T [lo, hi] as { tau : N tau <= b }, unit rows, in pairs
// (nu, -nu).
struct ZonoH {
    RowMat N;
    std::vector<double> b;
    double scale = 0.0;  // sum_i |a_i| max(|lo_i|, |hi_i|): the torque scale
    void add(const double *nu, int n, double h) {
        const int k = int(b.size());
        if (k == N.rows()) N.conservativeResize(std::max(8, 2 * k), n);
        for (int c = 0; c < n; ++c) N(k, c) = nu[c];
        b.push_back(h);
    }
    int rows() const { return int(b.size()); }
};

// Z's facets: for each normal nu of n-1 generators (each once, sign-normalised)
// the pair nu, -nu with the support values h(+-nu) = sum_i max(+-nu.a_i lo_i,
// +-nu.a_i hi_i). TENDON_E_TOO_LARGE beyond settings.max_combinations,
// TENDON_E_NUMERICAL when fewer than the 2n facets of a rank-n A resolve.
ZonoH zonotope_facets(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st);

// Row k of the row-major N times x (x.size() == N.cols()), on raw storage:
// called for every (facet, point) pair.
inline double row_dot(const RowMat &N, int k, const double *x) {
    const double *row = N.data() + size_t(k) * N.cols();
    double s = 0.0;
    for (int c = 0; c < N.cols(); ++c) s += row[c] * x[c];
    return s;
}

// Sum of the normals of the facets of Z tight at tau (within tol): a
// direction in the relative interior of the normal cone of tau's face.
void tight_direction(const ZonoH &Z, const Vec &tau, double tol, Vec &w);

// |w . a_i| = |p| above this counts as non-zero (the generator is fixed by w).
inline bool fixes(double p, double wnorm, double anorm, double tol) { return std::abs(p) > tol * wnorm * anorm; }

// The non-zero rows of A: the generators whose tension corners the d = n
// case visits.
std::vector<int> corner_generators(const CMap &A);

// TENDON_E_TOO_LARGE when the tension corners the d = n case visits for q
// generators and (up to) k facets of Z in R^n exceed settings.max_combinations.
void require_corners_within(int q, double k, int n, const tendon_settings &st);

// d = n, J invertible: the extreme corners A^T t of the tension box, t at
// lo_i or hi_i (zero rows at lo), visited in increasing bit order. Rows of T
// are tau, rows of Ten are t.
void zonotope_vertices(const CMap &A, const Vec &lo, const Vec &hi, const ZonoH &Z,
                       const tendon_settings &st, RowMat &T, RowMat &Ten);

}  // namespace tendon
