// Ellipsoid and isotropy, shared with the batch maps and the design code.
#pragma once

#include "common.hpp"

#include <limits>

namespace tendon {

struct EllipsoidResult {
    Vec radii;  // d, descending
    Mat axes;   // d x d, columns
    Mat shape;  // S = J (A^T A)^-1 J^T
    int rank = 0;
    double volume = 0.0, condition = 0.0;
};

// A must have rank n (checked by the caller).
EllipsoidResult velocity_ellipsoid(const CMap &A, const CMap &J, const tendon_settings &st);
tendon_isotropy_result isotropy(const CMap &A, const CMap &J, const tendon_settings &st);
// Shape and finiteness checks of an (A, J) pair.
void check_A_J(int m, int n, const double *A, int d, const double *J);

}  // namespace tendon
