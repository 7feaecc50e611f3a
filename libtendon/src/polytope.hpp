// Polytope computations shared with the batch maps and the design code.
#pragma once

#include "common.hpp"
#include "hpolytope.hpp"
#include "inputs.hpp"
#include "rank.hpp"

namespace tendon {

Polytope velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                           const tendon_settings &st);
// Whether S_v (task dimension d) is built from support queries: d <= 3, n <=
// 12, and enumerating the vertices of P = { q : lo <= A q <= hi } (C(m, n)
// 2^n bases over A's non-zero rows) is beyond the crossover or the cap.
bool support_path(const CMap &A, int d, const tendon_settings &st);
// v_a without vertices; *flat set when S_v is flat.
double dexterous_velocity(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                          const tendon_settings &st, bool *flat);

}  // namespace tendon
