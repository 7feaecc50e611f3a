// The one facet writer of hpolytope.hpp (tendon_polytope and tendon_force_set
// hold the same V- and H-representation fields), and the steps box_polytope
// and point_hull share.
#include "hpolytope.hpp"

#include "norms.hpp"
#include "pow2.hpp"
#include "rank.hpp"

#include <limits>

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

std::string lattice_problem(const Polytope &P) {
    const int dim = P.dim, nv = int(P.vertices.rows()), nf = int(P.facets.size());
    if (nv < dim + 1 || nf < dim + 1) return format("%d vertices, %d facets", nv, nf);
    for (const auto &f : P.facets)
        if (int(f.size()) < dim) return format("a facet through %d vertices", int(f.size()));
    return "";
}

void collect_facets(Polytope &P, const Halfspaces &hs, double tol, double rel_tol) {
    const int dim = P.dim, nv = int(P.vertices.rows());
    std::vector<std::vector<int>> seen;
    std::vector<int> chosen, tight;
    std::vector<double> D;
    tight.reserve(nv);
    for (int h = 0; h < int(hs.offsets.size()); ++h) {
        tight.clear();
        for (int v = 0; v < nv; ++v) {
            double dot = 0.0;
            for (int c = 0; c < dim; ++c) dot += P.vertices(v, c) * hs.normals(h, c);
            if (std::abs(dot - hs.offsets[h]) <= tol) tight.push_back(v);
        }
        if (int(tight.size()) < dim) continue;
        if (affine_rank(P.vertices.data(), dim, tight.data(), int(tight.size()), rel_tol, D) != dim - 1)
            continue;
        if (std::find(seen.begin(), seen.end(), tight) != seen.end()) continue;
        seen.push_back(tight);
        chosen.push_back(h);
    }
    P.normals.resize(chosen.size(), dim);
    P.offsets.resize(chosen.size());
    for (size_t f = 0; f < chosen.size(); ++f) {
        P.normals.row(f) = hs.normals.row(chosen[f]);
        P.offsets[f] = hs.offsets[chosen[f]];
    }
    P.facets = std::move(seen);
}

namespace {

// Euclidean norm of row v, scaled by its largest entry: vertices of ~1e200
// (huge J) are finite but their plain norm overflows to v_max = inf.
double row_norm(const RowMat &V, int v) {
    return scaled_norm(int(V.cols()), [&](int c) { return V(v, c); });
}

}  // namespace

void unscale(Polytope &P, int e) {
    if (e == 0) return;
    const Pow2 scale(e);
    P.vertices = P.vertices.unaryExpr(scale);
    P.offsets = P.offsets.unaryExpr(scale);
    if (!P.vertices.allFinite())
        fail(TENDON_E_NUMERICAL, "a polytope vertex exceeds the double range");
}

void finish_measures(Polytope &P) {
    double vmin = std::numeric_limits<double>::infinity(), vmax = 0.0;
    for (int v = 0; v < P.vertices.rows(); ++v) {
        const double r = row_norm(P.vertices, v);
        vmin = std::min(vmin, r);
        vmax = std::max(vmax, r);
    }
    P.max_norm = vmax;
    if (P.flat || P.offsets.size() == 0) {
        P.inscribed_radius = 0.0;
    } else {
        // The origin lies inside (0 is within every speed limit), so every
        // offset is >= 0; tolerance noise below zero is clipped. The ball
        // cannot reach past a vertex either: with the origin itself a vertex
        // (lower limits 0), rounding would leave v_a = 1.1e-16 instead of 0.
        P.inscribed_radius = std::max(0.0, P.offsets.minCoeff());
        if (P.vertices.rows()) P.inscribed_radius = std::min(P.inscribed_radius, vmin);
    }
}

}  // namespace tendon
