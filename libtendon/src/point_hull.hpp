// The convex hull of full-dimensional points: S_v = J P when J is not square
// and invertible (the images of P's vertices), and the polar of the force
// slice. Facets by enumerating dim-subsets of the points, or by qhull above
// the crossover; a point is a vertex when the normals of the facets through
// it span the space.
#pragma once

#include "common.hpp"
#include "hpolytope.hpp"

namespace tendon {

// Convex hull of full-dimensional points (rows).
Polytope point_hull(const RowMat &W, const tendon_settings &st);

}  // namespace tendon
