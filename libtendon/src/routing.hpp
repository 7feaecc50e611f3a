// A routing (the sign pattern of A and the radius each entry uses), shared by
// the isotropic synthesis (Ipopt, isotropic.cpp) and the NLopt optimisers.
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

// Checks pattern (m x n of -1/0/+1) and share (NULL or m x n radius indices
// below n_radii; NULL = one radius per non-zero entry, numbered row-major).
Routing make_routing(int m, int n, const int *pattern, const int *share, int n_radii);

}  // namespace tendon
