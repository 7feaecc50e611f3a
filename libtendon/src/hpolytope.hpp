// The polytope of every entry point (S_v, S_s, the force polytope F) in V- and
// H-representation, its packing into the C ABI's caller-owned storage, and
// the steps the box polytope and the point hull share: facets from candidate
// halfspaces on known vertices, the face-lattice check, the scaling back and
// the measures.
#pragma once

#include "common.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace tendon {

struct Polytope {
    int dim = 0, affine_dim = 0;
    bool flat = false;
    RowMat vertices;                        // k x dim
    RowMat normals;                         // f x dim, outward unit normals
    Vec offsets;                            // f (signed for F)
    std::vector<std::vector<int>> facets;   // vertex indices per facet
    double inscribed_radius = 0.0;          // v_a or f_a
    double max_norm = 0.0;                  // largest vertex norm: v_max or f_max
};

// The force polytope adds each vertex's tensions and whether F is bounded,
// empty and where the origin lies.
struct ForcePolytope : Polytope {
    bool bounded = true, empty = false;
    int origin = 0;                         // TENDON_ORIGIN_*
    RowMat tensions;                        // k x m, A^T t = J^T f, lo <= t <= hi
    double capacity_margin = 0.0;
};

// Candidate halfspaces normals.row(h) . x <= offsets[h], unit normals, all
// valid for the polytope (a row of M scaled, one side of it).
struct Halfspaces {
    RowMat normals;
    std::vector<double> offsets;
    void add(const double *u, int dim, double b, double sign) {
        const int h = int(offsets.size());
        if (h == normals.rows()) normals.conservativeResize(std::max(8, 2 * h), dim);
        for (int c = 0; c < dim; ++c) normals(h, c) = sign * u[c];
        offsets.push_back(sign * b);
    }
};

// What makes a full-dimensional P's face lattice no d-polytope's (empty when
// it is one): fewer than dim + 1 vertices or facets, or a facet through fewer
// than dim vertices. Rounding in a nearly degenerate point set, or limits
// spanning more than a double's precision, can produce either.
std::string lattice_problem(const Polytope &P);

// Facets of a full-dimensional polytope given its vertices and candidate
// halfspaces (all valid): a halfspace is a facet when its tight vertices
// have affine rank dim-1; duplicate hyperplanes collapse to one facet.
// tol is an absolute distance, rel_tol the relative rank threshold.
void collect_facets(Polytope &P, const Halfspaces &hs, double tol, double rel_tol);

// Vertices and facet offsets times 2^e (exact unless they leave the range).
void unscale(Polytope &P, int e);

// v_max and v_a of P from its vertices and facet offsets: max_norm the
// largest vertex norm, inscribed_radius the smallest offset (0 when flat or
// without facets), at most the smallest vertex norm.
void finish_measures(Polytope &P);

// P into *out: the counts always; TENDON_E_BUFFER_TOO_SMALL (counts set) when
// a capacity is short; every pointer needed is checked before anything is
// written.
void write_polytope(const Polytope &P, tendon_polytope *out);
// F into *out, with its tensions (m per vertex).
void write_polytope(const ForcePolytope &F, int m, tendon_force_set *out);

}  // namespace tendon
