// The input checks of inputs.hpp.
#include "inputs.hpp"

namespace tendon {

void check_A_J(int m, int n, const double *A, int d, const double *J) {
    require_dims(m, n);
    require_ptr(A, "A");
    require_ptr(J, "J");
    require_task_dim(d, n);
    require_finite(A, m * n, "A", n);
    require_finite(J, d * n, "J", n);
}

void check_A(int m, int n, const double *A) {
    require_dims(m, n);
    require_ptr(A, "A");
    require_finite(A, m * n, "A", n);
}

namespace {

// The checks both kinds of limits start with: upper given, both finite;
// lo and hi sized m.
void require_limit_arrays(int m, const double *lower, const char *lower_name, const double *upper,
                          const char *upper_name, Vec &lo, Vec &hi) {
    require_ptr(upper, upper_name);
    require_finite(upper, m, upper_name);
    if (lower) require_finite(lower, m, lower_name);
    lo.resize(m);
    hi.resize(m);
}

}  // namespace

void read_limits(int m, const double *s_min, const double *s_max, Vec &lo, Vec &hi) {
    require_limit_arrays(m, s_min, "s_min", s_max, "s_max", lo, hi);
    for (int i = 0; i < m; ++i) {
        hi[i] = s_max[i];
        lo[i] = s_min ? s_min[i] : -s_max[i];
        // Without s_min the only limit given is s_max: name it, not the s_min
        // the caller never wrote.
        if (!s_min && !(hi[i] > 0.0))
            fail(TENDON_E_LIMITS,
                 format("tendon speed limit s_max[%d] = %g must be > 0 (no s_min given: the limits "
                        "are [-s_max, s_max])",
                        i, hi[i]));
        if (!(lo[i] < hi[i]))
            fail(TENDON_E_LIMITS,
                 format("tendon speed limit s_min[%d] = %g must be < s_max[%d] = %g", i, lo[i], i, hi[i]));
        // Standing still is always allowed: the limit interval contains 0.
        if (lo[i] > 0.0 || hi[i] < 0.0)
            fail(TENDON_E_LIMITS,
                 format("tendon speed limits [%g, %g] of tendon %d must contain 0", lo[i], hi[i], i));
    }
}

void read_tension_limits(int m, const double *t_min, const double *t_max, Vec &lo, Vec &hi) {
    require_limit_arrays(m, t_min, "t_min", t_max, "t_max", lo, hi);
    for (int i = 0; i < m; ++i) {
        lo[i] = t_min ? t_min[i] : 0.0;
        hi[i] = t_max[i];
        if (lo[i] < 0.0)
            fail(TENDON_E_LIMITS,
                 format("tension limit t_min[%d] = %g must be >= 0 (tendons only pull)", i, lo[i]));
        if (!(lo[i] < hi[i]))
            fail(TENDON_E_LIMITS,
                 format("tension limit t_min[%d] = %g must be < t_max[%d] = %g", i, lo[i], i, hi[i]));
    }
}

}  // namespace tendon
