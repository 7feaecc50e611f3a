// The tensions of a force polytope vertex: t within [lo, hi] with A^T t = tau
// for its torque tau on the boundary of Z, and the check that they
// reproduce it.
#pragma once

#include "common.hpp"
#include "zonotope.hpp"

namespace tendon {

// Tensions t within [lo, hi] with A^T t = tau, tau on the face of Z in
// direction w (the generators w fixes at a bound, the rest by basic_tensions).
Vec vertex_tensions(const CMap &A, const Vec &lo, const Vec &hi, const ZonoH &Z, const Vec &tau,
                    const tendon_settings &st);

// The check tendon.h promises for tendon_force_set.tensions: A^T t = tau to
// 1e-9 of the torque scale, t within the limits (after clamping
// rounding-level excursions). Rows of T are the vertices' tau, of Ten their t.
void check_tensions(const CMap &A, const Vec &lo, const Vec &hi, const RowMat &T, RowMat &Ten,
                    double zscale);

}  // namespace tendon
