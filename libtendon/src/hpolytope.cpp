// The one facet writer of hpolytope.hpp: tendon_polytope and tendon_force_set
// hold the same V- and H-representation fields.
#include "hpolytope.hpp"

namespace tendon {

namespace {

// The counts of P into out; fails with TENDON_E_BUFFER_TOO_SMALL when a
// capacity is short (label names the polytope in the message).
template <class Out>
void write_counts(const Polytope &P, Out *out, const char *label) {
    int inc = 0;
    for (const auto &f : P.facets) inc += int(f.size());
    out->dim = P.dim;
    out->n_vertices = int(P.vertices.rows());
    out->n_facets = int(P.facets.size());
    out->n_incidences = inc;
    out->affine_dim = P.affine_dim;
    out->flat = P.flat;
    out->inscribed_radius = P.inscribed_radius;
    if (out->cap_vertices < out->n_vertices || out->cap_facets < out->n_facets ||
        out->cap_incidences < inc)
        fail(TENDON_E_BUFFER_TOO_SMALL,
             format("%s needs %d vertices, %d facets, %d incidences; capacities are %d, %d, %d", label,
                    out->n_vertices, out->n_facets, inc, out->cap_vertices, out->cap_facets,
                    out->cap_incidences));
}

// The pointers the facets need (field names prefixed by what).
template <class Out>
void require_facet_storage(const Out *out, const std::string &what) {
    if (out->n_facets) {
        require_ptr(out->normals, (what + ".normals").c_str());
        require_ptr(out->offsets, (what + ".offsets").c_str());
        require_ptr(out->facet_vertices, (what + ".facet_vertices").c_str());
    }
    require_ptr(out->facet_start, (what + ".facet_start").c_str());
}

// The vertices and the facets (normals, offsets, incidences) of P.
template <class Out>
void write_faces(const Polytope &P, Out *out) {
    if (out->n_vertices) MMap(out->vertices, out->n_vertices, P.dim) = P.vertices;
    int pos = 0;
    for (int f = 0; f < out->n_facets; ++f) {
        for (int k = 0; k < P.dim; ++k) out->normals[f * P.dim + k] = P.normals(f, k);
        out->offsets[f] = P.offsets[f];
        out->facet_start[f] = pos;
        for (int v : P.facets[f]) out->facet_vertices[pos++] = v;
    }
    out->facet_start[out->n_facets] = pos;
}

}  // namespace

void write_polytope(const Polytope &P, tendon_polytope *out) {
    out->max_speed = P.max_norm;
    write_counts(P, out, "polytope");
    if (out->n_vertices) require_ptr(out->vertices, "polytope.vertices");
    require_facet_storage(out, "polytope");
    write_faces(P, out);
}

void write_polytope(const ForcePolytope &F, int m, tendon_force_set *out) {
    out->bounded = F.bounded;
    out->empty = F.empty;
    out->origin = F.origin;
    out->capacity_margin = F.capacity_margin;
    out->max_force = F.max_norm;
    write_counts(F, out, "force polytope");
    if (out->n_vertices) {
        require_ptr(out->vertices, "force_polytope.vertices");
        require_ptr(out->tensions, "force_polytope.tensions");
    }
    require_facet_storage(out, "force_polytope");
    if (out->n_vertices) MMap(out->tensions, out->n_vertices, m) = F.tensions;
    write_faces(F, out);
}

}  // namespace tendon
