// The routing of both optimisers and the bound rule they share.
#include "routing.hpp"

namespace tendon {

namespace {

void check_pattern(Routing &R, const int *share, int &nnz) {
    const int m = R.m, n = R.n;
    nnz = 0;
    for (int e = 0; e < m * n; ++e) {
        if (R.sign[e] < -1 || R.sign[e] > 1)
            fail(TENDON_E_INVALID_ARGUMENT, format("pattern[%d][%d] = %d must be -1, 0 or +1", e / n,
                                                   e % n, R.sign[e]));
        if (R.sign[e]) R.group[e] = share ? share[e] : nnz++;
    }
}

void check_share(const Routing &R, const int *share, int n_radii) {
    const int m = R.m, n = R.n;
    if (n_radii < 1 || n_radii > m * n)
        fail(TENDON_E_DIMENSION, format("n_radii = %d must be in 1..m*n = %d", n_radii, m * n));
    std::vector<char> used(n_radii, 0);
    for (int e = 0; e < m * n; ++e) {
        if (!R.sign[e]) continue;
        if (share[e] < 0 || share[e] >= n_radii)
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("share[%d][%d] = %d must be a radius index in 0..n_radii-1 = %d", e / n, e % n,
                        share[e], n_radii - 1));
        used[share[e]] = 1;
    }
    for (int p = 0; p < n_radii; ++p)
        if (!used[p])
            fail(TENDON_E_INVALID_ARGUMENT, format("radius %d is used by no non-zero entry of the pattern", p));
}

}  // namespace

Routing make_routing(const tendon_routing &r) {
    const int m = r.m, n = r.n;
    require_dims(m, n);
    require_ptr(r.pattern, "pattern");
    Routing R;
    R.m = m;
    R.n = n;
    R.sign.assign(r.pattern, r.pattern + m * n);
    R.group.assign(m * n, -1);
    int nnz = 0;
    check_pattern(R, r.share, nnz);
    if (r.share) {
        check_share(R, r.share, r.n_radii);
        R.n_radii = r.n_radii;
    } else {
        if (r.n_radii != nnz)
            fail(TENDON_E_DIMENSION,
                 format("without share, n_radii = %d must equal the %d non-zero entries of pattern",
                        r.n_radii, nnz));
        R.n_radii = nnz;
    }
    if (nnz == 0 && !r.share) fail(TENDON_E_INVALID_ARGUMENT, "pattern has no non-zero entry");
    return R;
}

// Both optimisers square the bounds' scale: Ipopt's A^T A from start points
// drawn across the box (at r_max = 1e300 the Hessian overflowed and MUMPS
// crashed on the NaN), NLopt's LN_COBYLA its steps of the box size (at 1e200
// it never returned). Squares of [1e-100, 1e100] stay normal doubles, and only
// radius ratios matter, so a different length unit brings any design inside.
void check_bounds(int count, const double *lo, const double *hi, const char *lo_name,
                  const char *hi_name) {
    require_ptr(lo, lo_name);
    require_ptr(hi, hi_name);
    require_finite(lo, count, lo_name);
    require_finite(hi, count, hi_name);
    for (int p = 0; p < count; ++p) {
        if (!(lo[p] > 0))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("%s[%d] = %g must be positive: it bounds a pulley radius", lo_name, p, lo[p]));
        if (!(lo[p] >= TENDON_RADIUS_MIN))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("%s[%d] = %g must be >= 1e-100 (only ratios matter: choose a smaller length unit)",
                        lo_name, p, lo[p]));
        if (!(hi[p] <= TENDON_RADIUS_MAX))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("%s[%d] = %g must be <= 1e100 (only ratios matter: choose a larger length unit)",
                        hi_name, p, hi[p]));
        if (!(lo[p] <= hi[p]))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("%s[%d] = %g must be <= %s[%d] = %g", lo_name, p, lo[p], hi_name, p, hi[p]));
    }
}

}  // namespace tendon
