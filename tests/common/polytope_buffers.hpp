// Caller-owned output storage for tendon_velocity_polytope and
// tendon_tendon_polytope, and the buffer-too-small protocol (call; on
// TENDON_E_BUFFER_TOO_SMALL call again with exactly the counts reported).
// Shared by the C++ tests (tests/cpp/helpers.hpp) and the fuzz targets
// (tests/fuzz/fuzz_common.hpp), which check the outcome each their own way.
#pragma once

#include "tendon/tendon.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

namespace tendon_test {

// count copies of fill in storage of exactly count elements (so that ASan
// sees a write past it), never NULL, also for a count of 0.
template <class T>
std::vector<T> exact(size_t count, T fill) {
    std::vector<T> x;
    x.reserve(std::max<size_t>(count, 1));
    x.assign(count, fill);
    return x;
}

struct PolytopeBuffers {
    std::vector<double> vertices, normals, offsets;
    std::vector<int> facet_start, facet_vertices;
    tendon_polytope p{};

    // Fresh storage for nv vertices, nf facets and ni incidences in dim
    // dimensions, p pointing at it. Each buffer is allocated at exactly its
    // size (so that ASan sees a write past it) but never NULL, also for a
    // capacity of 0; doubles are 0, indices -1 (visible if never written).
    void reserve(int dim, int nv, int nf, int ni) {
        vertices = exact<double>(static_cast<size_t>(nv) * dim, 0.0);
        normals = exact<double>(static_cast<size_t>(nf) * dim, 0.0);
        offsets = exact<double>(static_cast<size_t>(nf), 0.0);
        facet_start = exact<int>(static_cast<size_t>(nf) + 1, -1);
        facet_vertices = exact<int>(static_cast<size_t>(ni), -1);
        std::memset(&p, 0, sizeof p);
        p.cap_vertices = nv;
        p.cap_facets = nf;
        p.cap_incidences = ni;
        p.vertices = vertices.data();
        p.normals = normals.data();
        p.offsets = offsets.data();
        p.facet_start = facet_start.data();
        p.facet_vertices = facet_vertices.data();
    }

    // Coordinate k of vertex i of the last result.
    double v(int i, int k) const { return p.vertices[i * p.dim + k]; }

};

// What call_polytope saw.
struct PolytopeCalls {
    int rc = 0;                  // status of the last call
    bool retried = false;        // the first call said BUFFER_TOO_SMALL and was repeated
    bool plausible = true;       // the counts it asked for were plausible (else no retry)
    int nv = 0, nf = 0, ni = 0;  // the counts the first call asked for, when too small
    bool counts_kept = true;     // the repeated call reported the same counts
};

// Calls fn(&buf.p, &err) with capacities first_cap and, on
// TENDON_E_BUFFER_TOO_SMALL, once more with exactly the counts it reported
// (unless they are implausible: negative or huge, never allocated).
// check(rc, err) runs after each call, before err is overwritten.
template <class F, class Check>
PolytopeCalls call_polytope(F &&fn, int dim, PolytopeBuffers &buf, tendon_error &err, int first_cap,
                            Check &&check) {
    PolytopeCalls c;
    buf.reserve(dim, first_cap, first_cap, first_cap);
    c.rc = fn(&buf.p, &err);
    check(c.rc, err);
    if (c.rc != TENDON_E_BUFFER_TOO_SMALL) return c;
    c.nv = buf.p.n_vertices;
    c.nf = buf.p.n_facets;
    c.ni = buf.p.n_incidences;
    c.plausible = c.nv >= 0 && c.nf >= 0 && c.ni >= 0 && c.nv < 1000000 && c.nf < 1000000 &&
                  c.ni < 100000000;
    if (!c.plausible) return c;
    buf.reserve(dim, c.nv, c.nf, c.ni);
    c.retried = true;
    c.rc = fn(&buf.p, &err);
    check(c.rc, err);
    c.counts_kept =
        buf.p.n_vertices == c.nv && buf.p.n_facets == c.nf && buf.p.n_incidences == c.ni;
    return c;
}

}  // namespace tendon_test
