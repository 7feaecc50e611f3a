// Force capability: the polytope of tip forces within tension limits, the
// dexterous force f_a and the force ellipsoid (see docs/force.md).
#pragma once

#include "common.hpp"
#include "hpolytope.hpp"
#include "inputs.hpp"
#include "zonotope.hpp"

#include <algorithm>
#include <vector>

namespace tendon {

// A: m x n of rank n (checked by the caller), J: d x n, 0 <= lo < hi.
ForcePolytope force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                             const tendon_settings &st);
// f_a alone: max(0, min_k b_k / |J N_k^T|) over the facets N_k . tau <= b_k of
// Z = A^T [lo, hi]; *origin (optional) set to the origin's TENDON_ORIGIN_*.
double dexterous_force(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                       const tendon_settings &st, int *origin);

// The design-fixed half of dexterous_force, for maps: Z's facets on A and the
// limits scaled by 2^-ea and 2^-et (exact).
struct ForceDesign {
    int ea = 0, et = 0;
    ZonoH Z;
};
ForceDesign force_design(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st);
// Doubles of scratch dexterous_force_at needs for a d x n J.
int force_design_work_size(const ForceDesign &D, int d, int n);
// dexterous_force at one J with D built once: the same operations, so the
// same bits; allocates nothing (work: force_design_work_size doubles).
double dexterous_force_at(const ForceDesign &D, const CMap &J, const tendon_settings &st,
                          double *work, int *origin);

}  // namespace tendon
