// Convex hulls of many points through qhull's reentrant library: the
// output-sensitive hull (O(k log k) in 2-D and 3-D) that replaces the C(k, d)
// enumeration of point_hull for large k, and the hull the support-query
// construction of S_v (support.cpp) re-builds as it finds vertices.
#pragma once

#include "common.hpp"

namespace tendon {

// One facet of a hull: outward unit normal, offset (normal . x <= offset on
// the hull), and the input rows on it that qhull reports as its vertices.
struct HullFacet {
    std::vector<double> normal;
    double offset = 0.0;
    std::vector<int> points;  // sorted row indices of W
};

// The facets of the hull of the rows of W (k x dim, dim >= 2, full
// dimensional), with qhull's default merging of coplanar facets (C-0). Each
// offset is the largest normal . w over all rows, so every facet is a valid
// halfspace of the hull. Raises TENDON_E_NUMERICAL with qhull's own first
// message line when qhull fails (degenerate input); never prints.
std::vector<HullFacet> qhull_facets(const RowMat &W);

}  // namespace tendon
