// The polytope of every entry point (S_v, S_s, the force polytope F) in V- and
// H-representation, and its packing into the C ABI's caller-owned storage.
#pragma once

#include "common.hpp"

#include <vector>

namespace tendon {

struct Polytope {
    int dim = 0, affine_dim = 0;
    bool flat = false;
    RowMat vertices;                        // k x dim
    RowMat normals;                         // f x dim, outward unit normals
    Vec offsets;                            // f (signed for F)
    std::vector<std::vector<int>> facets;   // vertex indices per facet
    double inscribed_radius = 0.0;          // v_a or f_a
    double max_norm = 0.0;                  // largest vertex norm: v_max or f_max
};

// The force polytope adds each vertex's tensions and whether F is bounded,
// empty and where the origin lies.
struct ForcePolytope : Polytope {
    bool bounded = true, empty = false;
    int origin = 0;                         // TENDON_ORIGIN_*
    RowMat tensions;                        // k x m, A^T t = J^T f, lo <= t <= hi
    double capacity_margin = 0.0;
};

// P into *out: the counts always; TENDON_E_BUFFER_TOO_SMALL (counts set) when
// a capacity is short; every pointer needed is checked before anything is
// written.
void write_polytope(const Polytope &P, tendon_polytope *out);
// F into *out, with its tensions (m per vertex).
void write_polytope(const ForcePolytope &F, int m, tendon_force_set *out);

}  // namespace tendon
