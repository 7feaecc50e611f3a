// The H-polytope slice { x : G x <= b } of force_slice.hpp: basic solutions,
// or the polar of a point hull for many rows.
#include "force_slice.hpp"

#include "point_hull.hpp"
#include "small_matrix.hpp"
#include "zonotope.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>
#include <map>

namespace tendon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Affine rank of the points G V.row(idx[k]) (G injective, so the rank of the
// vertices themselves) with the relative threshold rel_tol.
int affine_rank_of(const RowMat &V, const std::vector<int> &idx, const RowMat &G, double rel_tol) {
    if (idx.size() < 2) return 0;
    Mat D(idx.size() - 1, G.rows());
    for (size_t k = 1; k < idx.size(); ++k)
        D.row(k - 1) = (G * (V.row(idx[k]) - V.row(idx[0])).transpose()).transpose();
    Eigen::FullPivLU<Mat> lu(D);
    lu.setThreshold(rel_tol);
    return int(lu.rank());
}

// 1 / (|B|_1 |B^-1|_1) > rank_tol for the r x r basis B.
bool basis_ok(const Small &B, const Eigen::PartialPivLU<Small> &lu, double rank_tol) {
    const Small inv = lu.inverse();
    const double cond = B.cwiseAbs().colwise().sum().maxCoeff() *
                        inv.cwiseAbs().colwise().sum().maxCoeff();
    return std::isfinite(cond) && 1.0 / cond > rank_tol;
}

// The vertices found so far, keyed by their first row value (G x)_0: a new
// point x duplicates a stored y when max |G (y - x)| <= tol, and only a y
// whose key is within tol of x's, plus the rounding of both keys (a few eps
// times |G_0| |x| and |G_0| |y|), can. The stored vertices are grouped by the
// binary exponent of |G_0| |y|, so each group's window is narrow and the
// test runs on the few vertices in the windows instead of on every stored
// one (a pass over all of them per basis is quadratic in the vertex count:
// seconds for limits of 1e300 beside 14). The verdict is the exhaustive test's.
class NearbyVertices {
public:
    NearbyVertices(const RowMat &G, double tol) : G_(G), g0_(G.row(0).cwiseAbs().transpose()), tol_(tol) {}

    bool has_duplicate(const std::vector<Vec> &verts, const Vec &x, double key) const {
        auto dup = [&](int v) { return (G_ * (verts[v] - x)).cwiseAbs().maxCoeff() <= tol_; };
        const double rounding = 8.0 * double(G_.cols() + 1) * DBL_EPSILON;
        const double ax = g0_.dot(x.cwiseAbs());
        if (!std::isfinite(key) || !std::isfinite(ax)) {  // no usable key: every stored vertex
            for (int v = 0; v < int(verts.size()); ++v)
                if (dup(v)) return true;
            return false;
        }
        for (const auto &[e, group] : groups_) {
            const double slack = tol_ + rounding * (ax + std::ldexp(1.0, e + 1));
            for (auto it = group.lower_bound(key - slack); it != group.end() && it->first <= key + slack; ++it)
                if (dup(it->second)) return true;
        }
        return std::any_of(unkeyed_.begin(), unkeyed_.end(), dup);
    }

    void store(std::vector<Vec> &verts, const Vec &x, double key) {
        const int v = int(verts.size());
        verts.push_back(x);
        const double ay = g0_.dot(x.cwiseAbs());
        if (std::isfinite(key) && std::isfinite(ay))
            groups_[ay > 0.0 ? std::ilogb(ay) : INT_MIN / 2].emplace(key, v);
        else
            unkeyed_.push_back(v);
    }

private:
    const RowMat &G_;
    Vec g0_;
    double tol_;
    std::map<int, std::multimap<double, int>> groups_;  // exponent of |G_0| |y| -> key -> vertex
    std::vector<int> unkeyed_;
};

// Basic feasible solutions of d tight rows; tol is absolute in the units of
// b (torques, as the rows of N are unit).
void enumerate_basic_solutions(const RowMat &G, const Vec &b, double tol, const tendon_settings &st,
                        HPoly &P) {
    const int K = int(G.rows()), r = int(G.cols());
    if (K < r) fail(TENDON_E_NUMERICAL, format("force polytope: %d facet rows cannot bound R^%d", K, r));
    if (binomial(K, r) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE,
             format("force polytope: C(%d,%d) bases exceed settings.max_combinations = %g", K, r,
                    st.max_combinations));
    std::vector<int> idx(r);
    for (int a = 0; a < r; ++a) idx[a] = a;
    std::vector<Vec> verts;
    NearbyVertices nearby(G, tol);
    Small B(r, r);
    SmallVec rhs(r);
    do {
        for (int a = 0; a < r; ++a) {
            B.row(a) = G.row(idx[a]);
            rhs[a] = b[idx[a]];
        }
        const Eigen::PartialPivLU<Small> lu(B);
        if (!basis_ok(B, lu, st.rank_tol)) continue;
        const Vec x = lu.solve(rhs);
        if (!x.allFinite()) fail(TENDON_E_NUMERICAL, "a force polytope vertex exceeds the double range");
        const Vec gx = G * x;
        if (((gx - b).array() > tol).any()) continue;
        if (!nearby.has_duplicate(verts, x, gx[0])) nearby.store(verts, x, gx[0]);
    } while (next_combination(idx, K));
    P.V.resize(verts.size(), r);
    for (size_t v = 0; v < verts.size(); ++v) P.V.row(v) = verts[v].transpose();
}

// ---- the slice as the polar of a point hull, for many rows ----------------------
//
// With the origin interior (every b_k > tol), F = { f : G f <= b } is the
// polar of Y = conv{ G_k / b_k }: a facet { y : n.y = c } of Y (c > 0) is the
// vertex n / c of F, and a vertex G_k / b_k of Y is F's facet row k, tight at
// the vertices of the facets of Y through it. One hull of K points instead of
// C(K, r) bases.

// Whether the polar route is used: many bases, the origin interior and well
// inside (every facet plane within 1e4 of the nearest one's distance: the
// points G_k / b_k then span at most 1e4 in size, and the hull's rounding
// stays far below vertex_tol).
bool polar_route(const RowMat &G, const Vec &b, double tol, const tendon_settings &st,
                 std::vector<int> &rows) {
    if (binomial(int(G.rows()), int(G.cols())) <= 5000.0) return false;
    Vec g(G.rows());
    double gmax = 0.0, dmin = kInf, dmax = 0.0;
    for (int k = 0; k < G.rows(); ++k) gmax = std::max(gmax, g[k] = G.row(k).norm());
    for (int k = 0; k < G.rows(); ++k) {
        if (!(g[k] > st.rank_tol * gmax)) {
            if (b[k] < -tol) return false;  // F empty
            continue;                       // no constraint on f
        }
        if (!(b[k] > tol)) return false;
        dmin = std::min(dmin, b[k] / g[k]);
        dmax = std::max(dmax, b[k] / g[k]);
        rows.push_back(k);
    }
    return int(rows.size()) > G.cols() && dmax <= 1e4 * dmin;
}

// The input row of Y equal to (else nearest to) y: point_hull returns
// copies of its input rows.
int row_of(const RowMat &Y, const Eigen::Ref<const Vec> &y) {
    int best = 0;
    double dist = kInf;
    for (int i = 0; i < Y.rows() && dist > 0.0; ++i) {
        const double e = (Y.row(i).transpose() - y).cwiseAbs().maxCoeff();
        if (e < dist) {
            dist = e;
            best = i;
        }
    }
    return best;
}

// F by polarity; false when the hull of Y is not full-dimensional or out of
// reach (TOO_LARGE), so the caller enumerates bases instead.
bool polar_slice(const RowMat &G, const Vec &b, const std::vector<int> &rows,
                 const tendon_settings &st, HPoly &P) {
    const int r = int(G.cols());
    RowMat Y(rows.size(), r);
    for (size_t i = 0; i < rows.size(); ++i) Y.row(i) = G.row(rows[i]) / b[rows[i]];
    Polytope H;
    try {
        H = point_hull(Y, st);
    } catch (const Error &e) {
        if (e.code == TENDON_E_TOO_LARGE) return false;
        throw;
    }
    if (H.flat || H.facets.empty() || !(H.offsets.minCoeff() > 0.0)) return false;
    P.V.resize(H.normals.rows(), r);
    for (int f = 0; f < H.normals.rows(); ++f) P.V.row(f) = H.normals.row(f) / H.offsets[f];
    std::vector<std::vector<int>> through(H.vertices.rows());
    for (size_t f = 0; f < H.facets.size(); ++f)
        for (int v : H.facets[f]) through[v].push_back(int(f));
    for (int v = 0; v < H.vertices.rows(); ++v) {
        P.facet_rows.push_back(rows[row_of(Y, H.vertices.row(v).transpose())]);
        P.facets.push_back(through[v]);
    }
    P.affine_dim = r;
    return true;
}

}  // namespace

HPoly hpolytope(const RowMat &G, const Vec &b, double tol, const tendon_settings &st) {
    HPoly P;
    std::vector<int> rows;
    if (polar_route(G, b, tol, st, rows) && polar_slice(G, b, rows, st, P)) return P;
    P = HPoly();
    enumerate_basic_solutions(G, b, tol, st, P);
    const int nv = int(P.V.rows()), r = int(G.cols());
    if (nv == 0) {
        P.empty = true;
        P.affine_dim = -1;
        return P;
    }
    std::vector<int> all(nv);
    for (int v = 0; v < nv; ++v) all[v] = v;
    P.affine_dim = affine_rank_of(P.V, all, G, st.vertex_tol);
    if (P.affine_dim < r) {
        P.flat = true;
        return P;
    }
    for (int k = 0; k < G.rows(); ++k) {
        std::vector<int> tight;
        for (int v = 0; v < nv; ++v)
            if (std::abs(row_dot(G, k, P.V.data() + size_t(v) * P.V.cols()) - b[k]) <= tol) tight.push_back(v);
        if (int(tight.size()) < r) continue;
        if (affine_rank_of(P.V, tight, G, st.vertex_tol) != r - 1) continue;
        if (std::find(P.facets.begin(), P.facets.end(), tight) != P.facets.end()) continue;
        P.facets.push_back(tight);
        P.facet_rows.push_back(k);
    }
    return P;
}

}  // namespace tendon
