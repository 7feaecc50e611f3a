// Allocation-free kernels shared by the per-configuration C API and the batch
// workspace maps, so that a map equals the per-configuration calls bit for bit.
#pragma once

#include "common.hpp"

namespace tendon {

// Doubles of scratch space square_dexterous_velocity needs for n joints.
inline int square_va_work_size(int n) { return 3 * n * n + n; }

// v_a for a square J (n x n, row-major) by the closed form
//   v_a = min_i min(hi_i, -lo_i) / ||row_i(A J^-1)||   (the paper's measure, section 3).
// A is m x n row-major, lo/hi the m speed limits. J counts as singular (S_v
// flat, *flat = true, v_a = 0) when its 1-norm reciprocal condition number
// 1 / (||J||_1 ||J^-1||_1) is not above rank_tol (square_jacobian_singular,
// rank.hpp). J and the rows of A of
// extreme magnitude are rescaled by powers of two (slow path only), so v_a is
// right from 1e-300 to 1e300. work: square_va_work_size(n)
// doubles. No checks, no allocation: the caller validated everything.
double square_dexterous_velocity(int m, int n, const double *A, const double *J, const double *lo,
                                 const double *hi, double rank_tol, double *work, bool *flat);

}  // namespace tendon
