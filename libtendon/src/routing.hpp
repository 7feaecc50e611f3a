// A routing (the sign pattern of A and the radius each entry uses) and the
// radius-bound rule, shared by the isotropic synthesis (Ipopt, isotropic.cpp)
// and the NLopt optimisers (optimize.cpp).
#pragma once

#include "common.hpp"

namespace tendon {

// A routing: the sign pattern of A and which radius each non-zero entry uses.
struct Routing {
    int m = 0, n = 0, n_radii = 0;
    std::vector<int> sign;   // m*n, row-major, -1/0/+1
    std::vector<int> group;  // m*n, radius index of each non-zero entry, -1 where sign is 0
    // A (m x n, row-major) from radii.
    void build(const double *radii, double *A) const {
        for (int e = 0; e < m * n; ++e) A[e] = sign[e] ? sign[e] * radii[group[e]] : 0.0;
    }
};

// The routing's defaults in the problems' _default functions: zero sizes, NULL.
inline tendon_routing routing_default() { return tendon_routing{0, 0, nullptr, nullptr, 0}; }

// Checks pattern (m x n of -1/0/+1) and share (NULL or m x n radius indices
// below n_radii; NULL = one radius per non-zero entry, numbered row-major).
Routing make_routing(const tendon_routing &r);

// The one rule for radius bounds of both optimisers: count pairs, non-NULL,
// finite, TENDON_RADIUS_MIN <= lo[p] <= hi[p] <= TENDON_RADIUS_MAX, with a
// message naming the index and value ("r_min[2] = 0 must be >= 1e-100").
// Link-length bounds follow the same rule under their own names.
void check_bounds(int count, const double *lo, const double *hi, const char *lo_name,
                  const char *hi_name);

}  // namespace tendon
