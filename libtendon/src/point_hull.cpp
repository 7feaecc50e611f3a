// The convex hull of points that span their space (point_hull.hpp): the
// subset enumeration, exact for any dimension, and qhull's facets beyond
// the crossover or where the enumeration's face lattice is inconsistent.
#include "point_hull.hpp"

#include "buckets.hpp"
#include "hull.hpp"

#include <algorithm>
#include <limits>

namespace tendon {

namespace {

// Above this count (C(k, d) k for a hull of k points) the enumeration gives
// way to qhull, even below settings.max_combinations: a measured crossover,
// docs/benchmarks.md (make bench-kernels: qhull is faster from about 1e3,
// 2-D k = 13, 3-D k = 9).
constexpr double kHullCrossover = 1e3;

bool same_point(const Eigen::Ref<const Vec> &a, const Eigen::Ref<const Vec> &b, double tol) {
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

Polytope point_hull_scaled(const RowMat &W_in, const tendon_settings &st);

}  // namespace

Polytope point_hull(const RowMat &W_in, const tendon_settings &st) {
    // On the points scaled by a power of two to a largest entry in [1, 2),
    // and back (as box_polytope does): tiny points (1e-310) would lose their
    // precision and a tolerance floor would merge them all.
    const double big = W_in.size() ? W_in.cwiseAbs().maxCoeff() : 0.0;
    if (!(big > 0.0) || !std::isfinite(big)) return point_hull_scaled(W_in, st);
    const int e = std::ilogb(big);
    Polytope P = point_hull_scaled(W_in.unaryExpr([e](double v) { return std::ldexp(v, -e); }), st);
    unscale(P, e);
    finish_measures(P);
    return P;
}

namespace {

// Whether p is within tol of one of pts (all of them up to 256 points, else
// those B finds near p).
bool seen_point(const Vec &p, const std::vector<Vec> &pts, ProjectionBuckets &B, double tol) {
    if (pts.size() <= 256) {
        for (const Vec &q : pts)
            if (same_point(p, q, tol)) return true;
        return false;
    }
    if (B.empty())
        for (size_t i = 0; i < pts.size(); ++i) B.insert(pts[i].data(), int(i));
    return B.any(p.data(), [&](int i) { return same_point(p, pts[i], tol); });
}

// The rows of W_in without the ones within tol (max norm) of an earlier one:
// the hull's candidate points, each once, in their order.
RowMat distinct_points(const RowMat &W_in, double tol) {
    const int dim = int(W_in.cols());
    std::vector<Vec> pts;
    ProjectionBuckets B(dim, tol);
    for (int i = 0; i < W_in.rows(); ++i) {
        Vec p = W_in.row(i).transpose();
        if (seen_point(p, pts, B, tol)) continue;
        if (!B.empty()) B.insert(p.data(), int(pts.size()));
        pts.push_back(p);
    }
    const int k = int(pts.size());
    // Fewer than dim+1 distinct points span no dim-dimensional hull; the
    // enumeration in hull_halfspaces would index past W. Callers pass points
    // of numerical rank dim.
    if (k < dim + 1)
        fail(TENDON_E_NUMERICAL,
             format("convex hull of %d distinct points in %d dimensions is degenerate", k, dim));
    RowMat W(k, dim);
    for (int i = 0; i < k; ++i) W.row(i) = pts[i].transpose();
    return W;
}

// The supporting hyperplanes through dim-subsets of the points W: each
// affinely independent subset spans a hyperplane, a candidate facet when
// every point lies on one side (within tol).
Halfspaces hull_halfspaces(const RowMat &W, const tendon_settings &st, double tol) {
    const int dim = int(W.cols()), k = int(W.rows());
    Halfspaces hs{RowMat(0, dim), {}};
    if (dim == 1) {
        // An interval: its two end points are the facets.
        const double one = 1.0;
        hs.add(&one, 1, W.col(0).maxCoeff(), 1.0);
        hs.add(&one, 1, W.col(0).minCoeff(), -1.0);
        return hs;
    }
    std::vector<int> idx(dim);
    for (int i = 0; i < dim; ++i) idx[i] = i;
    Mat D(dim - 1, dim);
    do {
        for (int a = 1; a < dim; ++a) D.row(a - 1) = W.row(idx[a]) - W.row(idx[0]);
        Eigen::FullPivLU<Mat> lu(D);
        lu.setThreshold(st.vertex_tol);
        if (lu.rank() != dim - 1) continue;  // affinely dependent points
        Vec u = lu.kernel().col(0);
        u.normalize();
        const double b = u.dot(W.row(idx[0]));
        const Vec proj = W * u;
        if (proj.maxCoeff() - b <= tol)
            hs.add(u.data(), dim, b, 1.0);
        else if (proj.minCoeff() - b >= -tol)
            hs.add(u.data(), dim, b, -1.0);
    } while (next_combination(idx, k));
    return hs;
}

// The facets qhull finds on W, as candidate halfspaces (collect_facets then
// merges coplanar ones and applies the same tightness rule as for the
// enumerated candidates).
Halfspaces qhull_halfspaces(const RowMat &W) {
    const int dim = int(W.cols());
    const std::vector<HullFacet> F = qhull_facets(W);
    Halfspaces hs{RowMat(F.size(), dim), {}};
    hs.offsets.reserve(F.size());
    for (const HullFacet &f : F) hs.add(f.normal.data(), dim, f.offset, 1.0);
    return hs;
}

// Keeps only the extreme points of P (its vertices are all of W, its facets
// found on them) and re-indexes the facets: a point is a vertex when the
// facets through it have normals spanning the space.
void keep_extreme_points(Polytope &P, const RowMat &W) {
    const int dim = P.dim, k = int(W.rows());
    std::vector<int> keep, new_index(k, -1);
    std::vector<std::vector<int>> through(k);  // the facets through each point, in order
    for (size_t f = 0; f < P.facets.size(); ++f)
        for (int v : P.facets[f]) through[v].push_back(int(f));
    for (int v = 0; v < k; ++v) {
        const std::vector<int> &on = through[v];
        Mat Nv(on.size(), dim);
        for (size_t a = 0; a < on.size(); ++a) Nv.row(a) = P.normals.row(on[a]);
        if (on.size() >= size_t(dim) && Eigen::FullPivLU<Mat>(Nv).rank() == dim) {
            new_index[v] = int(keep.size());
            keep.push_back(v);
        }
    }
    RowMat V(keep.size(), dim);
    for (size_t a = 0; a < keep.size(); ++a) V.row(a) = W.row(keep[a]);
    P.vertices = V;
    for (auto &f : P.facets) {
        std::vector<int> g;
        for (int v : f)
            if (new_index[v] >= 0) g.push_back(new_index[v]);
        f = g;
    }
}

// P from qhull's facets as qhull found them (each with its own vertices), so
// that the face lattice is consistent by construction.
void qhull_polytope(Polytope &P, const RowMat &W) {
    const int dim = P.dim;
    const std::vector<HullFacet> F = qhull_facets(W);
    std::vector<char> on(W.rows(), 0);
    for (const HullFacet &f : F)
        for (int v : f.points) on[v] = 1;
    std::vector<int> new_index(W.rows(), -1), keep;
    for (int v = 0; v < int(W.rows()); ++v)
        if (on[v]) {
            new_index[v] = int(keep.size());
            keep.push_back(v);
        }
    P.vertices.resize(keep.size(), dim);
    for (size_t a = 0; a < keep.size(); ++a) P.vertices.row(a) = W.row(keep[a]);
    P.normals.resize(F.size(), dim);
    P.offsets.resize(F.size());
    P.facets.assign(F.size(), {});
    for (size_t f = 0; f < F.size(); ++f) {
        for (int c = 0; c < dim; ++c) P.normals(f, c) = F[f].normal[c];
        P.offsets[f] = F[f].offset;
        for (int v : F[f].points) P.facets[f].push_back(new_index[v]);
    }
}

// Convex hull of points (rows of W_in) that span all `dim` dimensions, on
// points point_hull has scaled. Facets by enumerating dim-subsets of points
// (hull_halfspaces), vertices by the facets through them
// (keep_extreme_points). Exact for any dim; the cost C(k, dim) is capped by
// settings.
Polytope point_hull_scaled(const RowMat &W_in, const tendon_settings &st) {
    const int dim = int(W_in.cols());
    double scale = 0.0;
    for (int i = 0; i < W_in.rows(); ++i) scale = std::max(scale, W_in.row(i).norm());
    const double tol = st.vertex_tol * scale;
    const RowMat W = distinct_points(W_in, tol);
    const int k = int(W.rows());

    Polytope P;
    P.dim = dim;
    P.affine_dim = dim;
    // qhull's facets above the crossover (or the cap): below it the subset
    // enumeration, whose results the small cases keep bit for bit.
    const bool many = dim >= 2 && binomial(k, dim) * k > std::min(st.max_combinations, kHullCrossover);
    // Facets on all points, then keep only extreme points and re-index.
    P.vertices = W;
    collect_facets(P, many ? qhull_halfspaces(W) : hull_halfspaces(W, st, tol), tol, st.vertex_tol);
    keep_extreme_points(P, W);
    std::string problem = lattice_problem(P);
    // A sliver whose short edges are near the tolerance can give facets that
    // disagree on which points are extreme (each facet's tight set is taken at
    // tol); qhull's own facets and their vertices decide there.
    if (!problem.empty() && dim >= 2) {
        qhull_polytope(P, W);
        problem = lattice_problem(P);
    }
    if (!problem.empty())
        fail(TENDON_E_NUMERICAL,
             format("convex hull of %d points in %d dimensions is numerically degenerate (%s): the "
                    "points form a sliver thinner than settings.vertex_tol can resolve; rescale J or A, "
                    "or raise vertex_tol",
                    k, dim, problem.c_str()));
    finish_measures(P);
    return P;
}

}  // namespace

}  // namespace tendon
