// Force capability: the polytope of tip forces within tension limits, the
// dexterous force f_a and the force ellipsoid (see docs/force.md).
#pragma once

#include "common.hpp"

namespace tendon {

struct ForcePolytope {
    int dim = 0, affine_dim = 0;
    bool flat = false, bounded = true, empty = false;
    int origin = 0;                         // TENDON_ORIGIN_*
    RowMat vertices;                        // k x d
    RowMat tensions;                        // k x m, A^T t = J^T f, lo <= t <= hi
    RowMat normals;                         // f x d, outward unit normals
    Vec offsets;                            // f, signed
    std::vector<std::vector<int>> facets;   // vertex indices per facet
    double inscribed_radius = 0.0, max_force = 0.0, capacity_margin = 0.0;
};

// A: m x n of rank n (checked by the caller), J: d x n, 0 <= lo < hi.
ForcePolytope force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                             const tendon_settings &st);
// f_a alone: max(0, min_k b_k / |J N_k^T|) over the facets N_k . tau <= b_k of
// Z = A^T [lo, hi]; *origin (optional) set to the origin's TENDON_ORIGIN_*.
double dexterous_force(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                       const tendon_settings &st, int *origin);

}  // namespace tendon
