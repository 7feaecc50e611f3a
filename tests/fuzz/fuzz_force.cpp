// Fuzz target: force polytope F = { f : J^T f = A^T t, t_min <= t <= t_max },
// the dexterous force f_a and the force ellipsoid (docs/force.md).
// Invariants: documented statuses only; no NaN; every vertex is reached by its
// tension row within the limits with A^T t = J^T f; every vertex satisfies
// every facet inequality and lies on the facets that list it; the flags agree
// with the counts; dexterous_force equals the polytope's f_a.
#include "force_buffers.hpp"
#include "fuzz_common.hpp"

#include <algorithm>

using namespace fuzz;

namespace {

using ForceBuf = tendon_test::ForceBuffers;

struct Problem {
    int m, n, d;
    std::vector<double> A, J, lo, hi;
};

void check_vertices(const Problem &P, const tendon_force_set &F) {
    const int m = P.m, n = P.n, d = P.d;
    double zscale = 0.0, jscale = 0.0;
    for (int i = 0; i < m; ++i) {
        double r = 0.0;
        for (int c = 0; c < n; ++c) r += std::abs(P.A[static_cast<size_t>(i) * n + c]);
        zscale += r * std::max(std::abs(P.lo[i]), std::abs(P.hi[i]));
    }
    for (double x : P.J) jscale = std::max(jscale, std::abs(x));
    for (int v = 0; v < F.n_vertices; ++v) {
        const double *f = F.vertices + static_cast<size_t>(v) * d, *t = F.tensions + static_cast<size_t>(v) * m;
        check_finite(f, static_cast<size_t>(d), "vertex");
        check_finite(t, static_cast<size_t>(m), "tension");
        double fsize = 0.0;
        for (int r = 0; r < d; ++r) fsize = std::max(fsize, std::abs(f[r]));
        for (int i = 0; i < m; ++i)
            FUZZ_CHECK(t[i] >= P.lo[i] && t[i] <= P.hi[i], "vertex %d: t[%d] = %g outside [%g, %g]", v, i, t[i],
                       P.lo[i], P.hi[i]);
        for (int c = 0; c < n; ++c) {
            double at = 0.0, jf = 0.0;
            for (int i = 0; i < m; ++i) at += P.A[static_cast<size_t>(i) * n + c] * t[i];
            for (int r = 0; r < d; ++r) jf += P.J[static_cast<size_t>(r) * n + c] * f[r];
            const double tol = 1e-8 * (zscale + n * jscale * fsize) + 1e-300;
            FUZZ_CHECK(std::abs(at - jf) <= tol, "vertex %d: (A^T t)[%d] = %.17g vs (J^T f) = %.17g", v, c, at, jf);
        }
    }
}

// Smallest / largest pivot of J (d x n) by complete-pivoting elimination
// above 1e-6: facet planes of F are then resolved to rounding level. For a
// nearly singular J a facet normal J N^T / |J N^T| along J's near-null
// direction divides rounding errors of size eps |J| |f| by |J N^T| (vertices
// 3e6 beyond a plane at cond(J) ~ 1e10); the vertices' own tension check
// above holds regardless.
bool well_conditioned(std::vector<double> M, int d, int n) {
    double first = 0.0;
    for (int s = 0; s < d; ++s) {
        int pr = s, pc = 0;
        double big = -1.0;
        for (int i = s; i < d; ++i)
            for (int j = 0; j < n; ++j)
                if (std::abs(M[static_cast<size_t>(i) * n + j]) > big) {
                    big = std::abs(M[static_cast<size_t>(i) * n + j]);
                    pr = i;
                    pc = j;
                }
        if (s == 0) first = big;
        if (!(big > 1e-6 * first) || !(first > 0.0)) return false;
        for (int j = 0; j < n; ++j) std::swap(M[static_cast<size_t>(s) * n + j], M[static_cast<size_t>(pr) * n + j]);
        for (int i = s + 1; i < d; ++i) {
            const double l = M[static_cast<size_t>(i) * n + pc] / M[static_cast<size_t>(s) * n + pc];
            for (int j = 0; j < n; ++j) M[static_cast<size_t>(i) * n + j] -= l * M[static_cast<size_t>(s) * n + j];
        }
    }
    return true;
}

void check_facets(const Problem &P, const tendon_force_set &F) {
    const int d = P.d;
    check_finite(F.normals, static_cast<size_t>(F.n_facets) * d, "normals");
    check_finite(F.offsets, static_cast<size_t>(F.n_facets), "offsets");
    double size = 0.0;
    for (int k = 0; k < F.n_vertices * d; ++k) size = std::max(size, std::abs(F.vertices[k]));
    for (int f = 0; f < F.n_facets; ++f) size = std::max(size, std::abs(F.offsets[f]));
    const double tol = 1e-6 * size + 1e-300;
    for (int f = 0; f < F.n_facets; ++f) {
        const double *u = F.normals + static_cast<size_t>(f) * d;
        for (int v = 0; v < F.n_vertices; ++v) {
            double dot = 0.0;
            for (int r = 0; r < d; ++r) dot += u[r] * F.vertices[static_cast<size_t>(v) * d + r];
            FUZZ_CHECK(dot <= F.offsets[f] + tol, "vertex %d beyond facet %d by %g", v, f, dot - F.offsets[f]);
            const int *b = F.facet_vertices + F.facet_start[f], *e = F.facet_vertices + F.facet_start[f + 1];
            if (std::find(b, e, v) != e)
                FUZZ_CHECK(std::abs(dot - F.offsets[f]) <= tol, "vertex %d listed on facet %d is %g off it", v, f,
                           dot - F.offsets[f]);
        }
    }
}

void check_flags(const tendon_force_set &F) {
    const double s[] = {F.capacity_margin, F.inscribed_radius, F.max_force};
    check_no_nan(s, 3, "force scalars");
    FUZZ_CHECK(F.inscribed_radius >= 0.0, "f_a = %g < 0", F.inscribed_radius);
    if (F.empty) {
        FUZZ_CHECK(F.n_vertices == 0 && F.origin == TENDON_ORIGIN_EXTERIOR && F.inscribed_radius == 0.0,
                   "empty F with %d vertices, origin %d, f_a %g", F.n_vertices, F.origin, F.inscribed_radius);
    } else if (!F.bounded) {
        FUZZ_CHECK(F.max_force == HUGE_VAL && F.n_vertices == 0, "unbounded F: f_max %g, %d vertices", F.max_force,
                   F.n_vertices);
    } else {
        FUZZ_CHECK(F.n_vertices >= 1, "bounded non-empty F without vertices");
        FUZZ_CHECK(std::isfinite(F.max_force), "bounded F with f_max %g", F.max_force);
    }
    if (F.origin != TENDON_ORIGIN_INTERIOR)
        FUZZ_CHECK(F.inscribed_radius == 0.0, "origin %d but f_a = %g", F.origin, F.inscribed_radius);
    if (F.bounded && !F.empty && !F.flat && F.origin == TENDON_ORIGIN_INTERIOR && F.n_facets)
        FUZZ_CHECK(std::abs(F.capacity_margin - F.inscribed_radius) <= 1e-6 * F.max_force + 1e-300,
                   "interior origin: margin %g != f_a %g", F.capacity_margin, F.inscribed_radius);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    Problem P;
    P.n = in.range(1, 4);
    P.m = in.range(1, 7);
    P.d = in.range(1, P.n);
    P.A = in.matrix(P.m, P.n);
    P.J = in.matrix(P.d, P.n);
    P.lo.resize(static_cast<size_t>(P.m));
    P.hi.resize(static_cast<size_t>(P.m));
    const bool null_min = in.flag();
    for (int i = 0; i < P.m; ++i) {
        P.lo[i] = null_min ? 0.0 : (in.flag() ? in.value() : in.range(0, 8) / 2.0);
        P.hi[i] = P.lo[i] + (in.flag() ? in.value() : in.range(1, 8) / 2.0);
    }
    bool hostile = false;
    const tendon_settings st = settings(in, &hostile);
    const int first_cap = in.range(0, 40);
    dump("A", P.A.data(), P.m, P.n);
    dump("J", P.J.data(), P.d, P.n);
    dump("t_min", P.lo.data(), 1, P.m);
    dump("t_max", P.hi.data(), 1, P.m);
    const double *t_min = null_min ? nullptr : P.lo.data();

    tendon_error err{};
    ForceBuf buf;
    buf.reserve(P.d, P.m, first_cap, first_cap, first_cap);
    auto call = [&] {
        return tendon_force_polytope(P.m, P.n, P.A.data(), P.d, P.J.data(), t_min, P.hi.data(), &st, &buf.p, &err);
    };
    int rc = call();
    check_status(rc, err, "tendon_force_polytope");
    if (rc == TENDON_E_BUFFER_TOO_SMALL) {
        const int nv = buf.p.n_vertices, nf = buf.p.n_facets, ni = buf.p.n_incidences;
        FUZZ_CHECK(nv >= 0 && nf >= 0 && ni >= 0 && nv < 1000000 && nf < 1000000 && ni < 100000000,
                   "BUFFER_TOO_SMALL asks for %d vertices %d facets %d incidences", nv, nf, ni);
        buf.reserve(P.d, P.m, nv, nf, ni);
        rc = call();
        check_status(rc, err, "tendon_force_polytope");
        FUZZ_CHECK(rc == TENDON_OK, "second call with the reported capacities gave %d: %s", rc, err.message);
    }
    double fa = -7.0;
    int origin = -7;
    const int rc_fa = tendon_dexterous_force(P.m, P.n, P.A.data(), P.d, P.J.data(), t_min, P.hi.data(), &st, &fa,
                                             &origin, &err);
    check_status(rc_fa, err, "tendon_dexterous_force");
    if (rc == TENDON_OK) {
        check_flags(buf.p);
        check_vertices(P, buf.p);
        if (well_conditioned(P.J, P.d, P.n)) check_facets(P, buf.p);
        // The closed form and the polytope agree, except where the polytope
        // finds F flat or empty within its tolerance (its f_a is then 0).
        if (rc_fa == TENDON_OK && !buf.p.flat && !buf.p.empty)
            FUZZ_CHECK(fa == buf.p.inscribed_radius && origin == buf.p.origin,
                       "dexterous_force %.17g (origin %d) != polytope f_a %.17g (origin %d)", fa, origin,
                       buf.p.inscribed_radius, buf.p.origin);
    }
    double radii[4], shape[16];
    tendon_ellipsoid_summary es{};
    const int rc_e = tendon_force_ellipsoid(P.m, P.n, P.A.data(), P.d, P.J.data(), in.flag() ? P.hi.data() : nullptr,
                                            &st, radii, nullptr, shape, &es, &err);
    check_status(rc_e, err, "tendon_force_ellipsoid");
    if (rc_e == TENDON_OK) {
        check_no_nan(radii, static_cast<size_t>(P.d), "ellipsoid radii");
        for (int k = 0; k < P.d; ++k) FUZZ_CHECK(radii[k] >= 0.0, "radius %g < 0", radii[k]);
    }
    return 0;
}
