// The box polytope { x : lo <= M x <= hi } of a full-column-rank M, exact:
// S_s, P = { q : lo <= A q <= hi } behind S_v, and S_v = { v : lo <= A J^-1 v
// <= hi } for a square invertible J.
#pragma once

#include "common.hpp"
#include "hpolytope.hpp"

namespace tendon {

// { x : lo_i 2^k_i <= (M x)_i <= hi_i 2^k_i }, M of full column rank, 0 in
// [lo, hi]. (k, one exponent per row or null for none, lets callers pass a
// row-scaled M without over- or underflowing it.)
Polytope box_polytope(const Eigen::Ref<const Mat> &M, const Vec &lo, const Vec &hi,
                      const tendon_settings &st, const int *k = nullptr);

}  // namespace tendon
