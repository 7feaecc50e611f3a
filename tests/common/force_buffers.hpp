// Caller-owned output storage for tendon_force_polytope, each buffer at
// exactly its capacity (so ASan sees a write past it) and never NULL.
// Shared by the C++ tests and the fuzz target, as polytope_buffers.hpp is.
#pragma once

#include "polytope_buffers.hpp"

namespace tendon_test {

struct ForceBuffers {
    std::vector<double> vertices, tensions, normals, offsets;
    std::vector<int> facet_start, facet_vertices;
    tendon_force_set p{};

    ForceBuffers() = default;
    ForceBuffers(int nv, int nf, int ni, int d, int m) { reserve(d, m, nv, nf, ni); }

    // Room for nv vertices (d coordinates, m tensions each), nf facets and
    // ni incidences; doubles 0, indices -1 (visible if never written).
    void reserve(int d, int m, int nv, int nf, int ni) {
        vertices = exact<double>(static_cast<size_t>(nv) * d, 0.0);
        tensions = exact<double>(static_cast<size_t>(nv) * m, 0.0);
        normals = exact<double>(static_cast<size_t>(nf) * d, 0.0);
        offsets = exact<double>(static_cast<size_t>(nf), 0.0);
        facet_start = exact<int>(static_cast<size_t>(nf) + 1, -1);
        facet_vertices = exact<int>(static_cast<size_t>(ni), -1);
        std::memset(&p, 0, sizeof p);
        p.cap_vertices = nv;
        p.cap_facets = nf;
        p.cap_incidences = ni;
        p.vertices = vertices.data();
        p.tensions = tensions.data();
        p.normals = normals.data();
        p.offsets = offsets.data();
        p.facet_start = facet_start.data();
        p.facet_vertices = facet_vertices.data();
    }

};

}  // namespace tendon_test
