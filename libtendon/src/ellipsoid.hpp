// Ellipsoid and isotropy, shared with the batch maps and the design code.
#pragma once

#include "common.hpp"
#include "inputs.hpp"

#include <limits>

namespace tendon {

struct EllipsoidResult {
    Vec radii;  // d, descending
    Mat axes;   // d x d, columns
    Mat shape;  // S = J (A^T A)^-1 J^T
    int rank = 0;
    double volume = 0.0, condition = 0.0;
};

// The configuration-independent part of a design's ellipsoid and isotropy:
// A scaled by 2^-ea (exact), the R of its QR, W = A^T A and <W, W>.
struct EllipsoidDesign {
    int ea = 0, m = 0;  // R is empty when m < n
    Mat R, W;
    Vec R_inv_diag;     // 1 / R(i, i): the maps' forward substitution multiplies
    double ww = 0.0;
};
EllipsoidDesign ellipsoid_design(const CMap &A);

// What the batch maps read; c, residual and isotropic only with isotropy.
struct EllipsoidMeasures {
    int rank = 0;
    double volume = 0.0, condition = 0.0, c = 0.0, residual = 1.0;
    int isotropic = 0;
};
// The measures of J for design D, equal bit for bit to velocity_ellipsoid's
// and isotropy's; no heap allocation for d <= 3, n <= 8.
EllipsoidMeasures ellipsoid_measures(const EllipsoidDesign &D, const CMap &J, const tendon_settings &st,
                                     bool want_ellipsoid, bool want_isotropy);
// ellipsoid_measures of two configurations' Jacobians (J0, J1, both d x n)
// into out[0], out[1], the same bits as two calls; for d = n = 3 the two run
// side by side on the lanes of a Pair (lanes.hpp).
void ellipsoid_measures_pair(const EllipsoidDesign &D, const CMap &J0, const CMap &J1,
                             const tendon_settings &st, bool want_ellipsoid, bool want_isotropy,
                             EllipsoidMeasures *out);

// A must have rank n (checked by the caller).
EllipsoidResult velocity_ellipsoid(const CMap &A, const CMap &J, const tendon_settings &st);
tendon_isotropy_result isotropy(const CMap &A, const CMap &J, const tendon_settings &st);

}  // namespace tendon
