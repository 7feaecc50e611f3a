// The slice F = { f : G f <= b } of the force polytope for d < n (G = N J^T)
// and for a singular J (G = N V_r S_r in range(J)): an H-polytope in R^r, G
// of full column rank r, whose vertices are the basic feasible solutions of
// r tight rows (or, for many rows with the origin well inside, the facets
// of the polar point hull) and whose facets are the rows whose tight
// vertices span r-1 dimensions.
#pragma once

#include "common.hpp"

#include <vector>

namespace tendon {

// { x : G x <= b } in R^r by its vertices and the rows of G that are facets.
struct HPoly {
    RowMat V;                               // vertices
    std::vector<int> facet_rows;            // rows of G that are facets
    std::vector<std::vector<int>> facets;   // tight vertices per facet
    bool empty = false, flat = false;
    int affine_dim = 0;
};

// { x : G x <= b }: empty (affine_dim -1), flat (affine_dim < r, no facets)
// or full-dimensional with its facets; tol is absolute in the units of b.
HPoly hpolytope(const RowMat &G, const Vec &b, double tol, const tendon_settings &st);

}  // namespace tendon
