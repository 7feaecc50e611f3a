// Shared by the libFuzzer targets: a byte decoder that turns arbitrary input
// into small sizes and "nasty" doubles (NaN, +-inf, denormals, 1e+-300, zeros,
// duplicated / near-parallel / rank-deficient rows), and the invariant checks
// every target applies to the C API's results. A target for a new entry-point
// family is one small file: decode with Bytes, call, check with the helpers
// below (see fuzz_structure.cpp for the shortest example) and add one line to
// tests/fuzz/CMakeLists.txt.
#pragma once

#include "polytope_buffers.hpp"
#include "tendon/tendon.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace fuzz {

// Abort with a message: libFuzzer records the input as a crash.
[[noreturn]] inline void violated(const char *what, const char *detail = "") {
    std::fprintf(stderr, "INVARIANT VIOLATED: %s %s\n", what, detail);
    std::abort();
}
#define FUZZ_CHECK(cond, ...)                                                   \
    do {                                                                        \
        if (!(cond)) {                                                          \
            char buf_[512];                                                     \
            std::snprintf(buf_, sizeof buf_, __VA_ARGS__);                      \
            ::fuzz::violated(#cond, buf_);                                      \
        }                                                                       \
    } while (0)

inline bool verbose() {
    static const bool v = std::getenv("FUZZ_VERBOSE") != nullptr;
    return v;
}

// Reads the input front to back; past the end it yields zeros, so every
// input decodes to something.
class Bytes {
   public:
    Bytes(const uint8_t *data, size_t size) : p_(data), end_(data + size) {}
    uint8_t byte() { return p_ < end_ ? *p_++ : 0; }
    // Integer in [lo, hi].
    int range(int lo, int hi) { return lo + int(byte() % unsigned(hi - lo + 1)); }
    bool flag() { return byte() & 1u; }
    double raw_double() {
        double x = 0.0;
        if (end_ - p_ >= 8) {
            std::memcpy(&x, p_, 8);
            p_ += 8;
        }
        return x;
    }
    // A value from the classes listed above; the tag byte picks the class.
    double nasty() {
        const uint8_t tag = byte();
        switch (tag % 16) {
            case 0: return 0.0;
            case 1: return std::numeric_limits<double>::quiet_NaN();
            case 2: return (tag & 0x10) ? -HUGE_VAL : HUGE_VAL;
            case 3: return (tag & 0x10) ? -4.9e-324 : 2.2e-310;  // denormals
            case 4: return (tag & 0x10) ? -1e300 : 1e300;
            case 5: return (tag & 0x10) ? -1e-300 : 1e-300;
            case 6: return raw_double();                         // any bit pattern
            default: {
                // A "normal" value: small integer / 4, times an optional tiny
                // perturbation (near-parallel rows, near-singular J).
                double v = (int(byte()) - 128) / 4.0;
                if (tag & 0x20) v *= 1.0 + (int(byte()) - 128) * 1e-13;
                return v;
            }
        }
    }
    // Mostly-normal value: NaN/inf/extremes only when the tag asks for them,
    // so decoded problems often get past input validation.
    double value() { return flag() ? nasty() : (int(byte()) - 128) / 8.0; }
    // r x c row-major matrix with structure: rows may duplicate an earlier row,
    // be a near-multiple of one (near-parallel), or a sum of two (rank deficient).
    std::vector<double> matrix(int r, int c) {
        std::vector<double> M(static_cast<size_t>(r) * c);
        for (int i = 0; i < r; ++i) {
            const int mode = i ? range(0, 7) : 0;
            const int src = i ? range(0, i - 1) : 0, src2 = i ? range(0, i - 1) : 0;
            const double f = (int(byte()) - 128) / 16.0;
            for (int j = 0; j < c; ++j) {
                double &x = M[static_cast<size_t>(i) * c + j];
                const double a = M[static_cast<size_t>(src) * c + j], b = M[static_cast<size_t>(src2) * c + j];
                switch (mode) {
                    case 1: x = a; break;                                 // duplicated row
                    case 2: x = f * a * (1.0 + (j ? 0.0 : 1e-12)); break; // near-parallel
                    case 3: x = a + b; break;                             // rank deficient
                    default: x = value(); break;
                }
            }
        }
        return M;
    }
    bool empty() const { return p_ >= end_; }

   private:
    const uint8_t *p_, *end_;
};

// Settings: defaults, with the combinatorial cap kept low so one input can
// never run for long (TENDON_E_TOO_LARGE is a documented outcome), and with
// occasional hostile values that must be rejected as invalid arguments.
inline tendon_settings settings(Bytes &in, bool *hostile) {
    tendon_settings s;
    tendon_settings_default(&s);
    s.max_combinations = 2e4;
    *hostile = false;
    if (in.byte() % 16 == 0) {
        *hostile = true;
        double *field[] = {&s.rank_tol, &s.vertex_tol, &s.isotropy_tol, &s.max_combinations};
        *field[in.range(0, 3)] = in.nasty();
    }
    if (verbose())
        std::fprintf(stderr, "settings: rank_tol %g vertex_tol %g isotropy_tol %g max_combinations %g\n",
                     s.rank_tol, s.vertex_tol, s.isotropy_tol, s.max_combinations);
    return s;
}

// With FUZZ_VERBOSE set, prints a decoded input (to reproduce a finding).
inline void dump(const char *name, const double *x, int r, int c) {
    if (!verbose() || !x) return;
    std::fprintf(stderr, "%s (%dx%d) =\n", name, r, c);
    for (int i = 0; i < r; ++i) {
        for (int j = 0; j < c; ++j) std::fprintf(stderr, " %.17g", x[static_cast<size_t>(i) * c + j]);
        std::fprintf(stderr, "\n");
    }
}

inline bool documented(int rc) {
    switch (rc) {
        case TENDON_OK:
        case TENDON_E_NULL_ARGUMENT:
        case TENDON_E_DIMENSION:
        case TENDON_E_NOT_FINITE:
        case TENDON_E_LIMITS:
        case TENDON_E_RANK_DEFICIENT:
        case TENDON_E_SINGULAR_SUBSET:
        case TENDON_E_INVALID_ARGUMENT:
        case TENDON_E_BUFFER_TOO_SMALL:
        case TENDON_E_NUMERICAL:
        case TENDON_E_TOO_LARGE:
            return true;
        default:  // OUT_OF_MEMORY / INTERNAL / OPTIMIZER must not happen here
            return false;
    }
}

// Status OK, or a documented error code with err filled and a non-empty message.
inline void check_status(int rc, const tendon_error &err, const char *fn) {
    if (verbose()) std::fprintf(stderr, "%s -> %d %s\n", fn, rc, err.message);
    FUZZ_CHECK(documented(rc), "%s returned %d (%s): %s", fn, rc, tendon_status_string(rc),
               err.message);
    FUZZ_CHECK(err.code == rc, "%s: err.code %d != return %d", fn, err.code, rc);
    FUZZ_CHECK(std::memchr(err.message, 0, sizeof err.message) != nullptr, "%s: message not NUL-terminated", fn);
    if (rc == TENDON_OK)
        FUZZ_CHECK(err.message[0] == 0, "%s: OK with message '%s'", fn, err.message);
    else
        FUZZ_CHECK(err.message[0] != 0, "%s: error %d with empty message", fn, rc);
}

inline void check_no_nan(const double *x, size_t count, const char *what) {
    for (size_t k = 0; k < count; ++k)
        FUZZ_CHECK(!std::isnan(x[k]), "%s[%zu] is NaN", what, k);
}
inline void check_finite(const double *x, size_t count, const char *what) {
    for (size_t k = 0; k < count; ++k)
        FUZZ_CHECK(std::isfinite(x[k]), "%s[%zu] = %g is not finite", what, k, x[k]);
}

inline bool all_finite(const double *x, size_t count) {
    for (size_t k = 0; k < count; ++k)
        if (!std::isfinite(x[k])) return false;
    return true;
}

// Polytope storage and the buffer-too-small protocol (tests/common).
using PolytopeBuf = tendon_test::PolytopeBuffers;

// Calls fn(&buf.p, &err) once with small capacities, and, on
// BUFFER_TOO_SMALL, once more with exactly the counts it reported; checks
// every status, that the counts asked for are plausible, and that the second
// call then succeeds with the same counts.
template <class F>
int call_polytope(F &&fn, int dim, PolytopeBuf &buf, tendon_error &err, const char *name,
                  int first_cap) {
    const tendon_test::PolytopeCalls c = tendon_test::call_polytope(
        fn, dim, buf, err, first_cap, [name](int rc, const tendon_error &e) { check_status(rc, e, name); });
    FUZZ_CHECK(c.plausible, "%s: BUFFER_TOO_SMALL asks for %d vertices %d facets %d incidences", name,
               c.nv, c.nf, c.ni);
    if (!c.retried) return c.rc;
    FUZZ_CHECK(c.rc == TENDON_OK, "%s: second call with the reported capacities gave %d: %s", name,
               c.rc, err.message);
    FUZZ_CHECK(c.counts_kept, "%s: counts changed between calls", name);
    return c.rc;
}

// Invariants of a successful polytope { x : lo <= M x <= hi } (M is r x dim,
// row-major; pass r = 0 to skip the limit check, e.g. for projected S_v):
//  - no NaN anywhere; vertices, normals, offsets finite;
//  - every vertex satisfies every limit within a tolerance relative to the
//    limit and the row's size;
//  - v_a <= every vertex norm (the ball inside the hull cannot leave it),
//    v_a >= 0, v_max = largest vertex norm, v_a = 0 when flat;
//  - facet_start non-decreasing from 0 to n_incidences, incidences index
//    existing vertices, normals unit length, each facet's vertices on its plane
//    and every vertex on the inner side.
inline void check_polytope(const tendon_polytope &p, int dim, const double *M, int r,
                           const double *lo, const double *hi, double vertex_tol,
                           const char *name) {
    FUZZ_CHECK(p.dim == dim, "%s: dim %d != %d", name, p.dim, dim);
    FUZZ_CHECK(p.n_vertices >= 1, "%s: no vertex (the origin is always inside)", name);
    FUZZ_CHECK(p.affine_dim >= 0 && p.affine_dim <= dim, "%s: affine_dim %d", name, p.affine_dim);
    FUZZ_CHECK(p.flat == (p.affine_dim < dim), "%s: flat %d but affine_dim %d", name, p.flat,
               p.affine_dim);
    const size_t nv = static_cast<size_t>(p.n_vertices);
    check_finite(p.vertices, nv * dim, "vertices");
    check_finite(p.normals, static_cast<size_t>(p.n_facets) * dim, "normals");
    check_finite(p.offsets, static_cast<size_t>(p.n_facets), "offsets");
    FUZZ_CHECK(!std::isnan(p.inscribed_radius) && p.inscribed_radius >= 0.0, "%s: v_a = %g", name,
               p.inscribed_radius);
    FUZZ_CHECK(std::isfinite(p.max_speed), "%s: v_max = %g", name, p.max_speed);
    if (!p.flat)  // a bounded full-dimensional polytope has at least dim+1 facets
        FUZZ_CHECK(p.n_facets >= dim + 1, "%s: full-dimensional but %d facets", name, p.n_facets);
    if (p.flat) FUZZ_CHECK(p.inscribed_radius == 0.0 && p.n_facets == 0, "%s: flat but v_a %g, %d facets", name, p.inscribed_radius, p.n_facets);

    double vmax = 0.0, scale = 0.0;
    for (size_t v = 0; v < nv; ++v) {
        double big = 0.0, s = 0.0;  // norm scaled by the largest entry (no overflow)
        for (int k = 0; k < dim; ++k) big = std::max(big, std::abs(p.vertices[v * dim + k]));
        for (int k = 0; k < dim; ++k)
            if (big > 0) s += (p.vertices[v * dim + k] / big) * (p.vertices[v * dim + k] / big);
        const double norm = big * std::sqrt(s);
        vmax = std::max(vmax, norm);
        FUZZ_CHECK(p.inscribed_radius <= norm * (1.0 + 1e-9) + 1e-300,
                   "%s: v_a = %.17g > |vertex %zu| = %.17g", name, p.inscribed_radius, v, norm);
    }
    scale = std::max(vmax, 1e-300);
    FUZZ_CHECK(std::abs(p.max_speed - vmax) <= 1e-12 * scale, "%s: v_max %.17g != %.17g", name,
               p.max_speed, vmax);

    // Limits: row i of M times each vertex lies in [lo_i, hi_i].
    for (int i = 0; i < r; ++i) {
        double rho = 0.0;
        for (int k = 0; k < dim; ++k) rho = std::max(rho, std::abs(M[static_cast<size_t>(i) * dim + k]));
        for (size_t v = 0; v < nv; ++v) {
            // Within vertex_tol relative to the limit and to |row| |vertex|
            // (the library resolves positions to rounding in the vertex size).
            double s = 0.0, xs = 0.0;
            for (int k = 0; k < dim; ++k) {
                s += M[static_cast<size_t>(i) * dim + k] * p.vertices[v * dim + k];
                xs = std::max(xs, std::abs(p.vertices[v * dim + k]));
            }
            const double mag = rho * xs * dim;
            const double tol = 1e3 * vertex_tol * (std::max(std::abs(lo[i]), std::abs(hi[i])) + mag) + 1e-300;
            FUZZ_CHECK(s <= hi[i] + tol && s >= lo[i] - tol,
                       "%s: vertex %zu gives row %d = %.17g outside [%.17g, %.17g] (tol %g)", name,
                       v, i, s, lo[i], hi[i], tol);
        }
    }

    // Facet incidences and planes.
    FUZZ_CHECK(p.n_facets == 0 || p.facet_start[0] == 0, "%s: facet_start[0] = %d", name,
               p.facet_start[0]);
    FUZZ_CHECK(p.facet_start[p.n_facets] == p.n_incidences, "%s: facet_start[end] %d != %d", name,
               p.facet_start[p.n_facets], p.n_incidences);
    for (int f = 0; f < p.n_facets; ++f) {
        const int a = p.facet_start[f], b = p.facet_start[f + 1];
        FUZZ_CHECK(a <= b && b - a >= dim, "%s: facet %d has incidences %d..%d (dim %d)", name, f,
                   a, b, dim);
        double nn = 0.0;
        for (int k = 0; k < dim; ++k) nn += p.normals[static_cast<size_t>(f) * dim + k] * p.normals[static_cast<size_t>(f) * dim + k];
        FUZZ_CHECK(std::abs(nn - 1.0) <= 1e-9, "%s: normal %d has |n|^2 = %.17g", name, f, nn);
        FUZZ_CHECK(p.offsets[f] >= -1e-9 * scale, "%s: facet %d offset %g < 0 (origin outside)",
                   name, f, p.offsets[f]);
        for (int k = a; k < b; ++k) {
            const int v = p.facet_vertices[k];
            FUZZ_CHECK(v >= 0 && v < p.n_vertices, "%s: facet %d names vertex %d of %d", name, f,
                       v, p.n_vertices);
        }
        for (size_t v = 0; v < nv; ++v) {
            double s = 0.0;
            for (int k = 0; k < dim; ++k) s += p.normals[static_cast<size_t>(f) * dim + k] * p.vertices[v * dim + k];
            FUZZ_CHECK(s <= p.offsets[f] + 1e3 * vertex_tol * scale,
                       "%s: vertex %zu beyond facet %d: %.17g > %.17g", name, v, f, s, p.offsets[f]);
        }
        FUZZ_CHECK(p.inscribed_radius <= std::max(p.offsets[f], 0.0) * (1.0 + 1e-12) + 1e-300,
                   "%s: v_a %.17g > facet %d offset %.17g", name, p.inscribed_radius, f, p.offsets[f]);
    }
}

}  // namespace fuzz
