// Velocity polytopes (paper section 4): the tendon-velocity polytope S_s
// (figure 4), the fingertip velocity polytope S_v (figure 6, eq. 16), and the
// dexterous manipulating velocity v_a (eq. 17).
//
// Everything reduces to one exact routine, `box_polytope`: the polytope
// { x : lo <= M x <= hi } of a full-column-rank M. Its vertices are the
// feasible solutions of n linearly independent tight rows (basic solutions),
// so each is a true extreme point - never a point inside an edge or face - and
// its facets are the inequalities whose tight vertices span n-1 dimensions.
// When J is not square and invertible, S_v = J P is the convex hull of the
// images of P's vertices, computed by `point_hull`.
#include "polytope.hpp"
#include "redundant.hpp"

#include "buckets.hpp"
#include "norms.hpp"
#include "small_lu.hpp"
#include "rank.hpp"
#include "ellipsoid.hpp"
#include "hull.hpp"
#include "structure.hpp"
#include "support.hpp"
#include "workspace.hpp"

#include <algorithm>
#include <limits>

namespace tendon {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Above these counts the enumerations give way to qhull (C(k, d) k for a
// hull of k points) and to support queries (C(m, n) 2^n bases of P), even
// below settings.max_combinations: measured crossovers, docs/benchmarks.md
// (the hull's by make bench-kernels: qhull is faster from about 1e3, 2-D
// k = 13, 3-D k = 9).
constexpr double kHullCrossover = 1e3, kEnumerationCrossover = 1e5;
constexpr int kMaxSupportJoints = 12;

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

bool same_point(const Eigen::Ref<const Vec> &a, const Eigen::Ref<const Vec> &b, double tol) {
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

// What makes a full-dimensional P's face lattice no d-polytope's (empty when
// it is one): fewer than dim + 1 vertices or facets, or a facet through fewer
// than dim vertices. Rounding in a nearly degenerate point set, or limits
// spanning more than a double's precision, can produce either.
std::string lattice_problem(const Polytope &P) {
    const int dim = P.dim, nv = int(P.vertices.rows()), nf = int(P.facets.size());
    if (nv < dim + 1 || nf < dim + 1) return format("%d vertices, %d facets", nv, nf);
    for (const auto &f : P.facets)
        if (int(f.size()) < dim) return format("a facet through %d vertices", int(f.size()));
    return "";
}

// Facets of a full-dimensional polytope given its vertices and candidate
// halfspaces (all valid): a halfspace is a facet when its tight vertices
// have affine rank dim-1; duplicate hyperplanes collapse to one facet.
// tol is an absolute distance, rel_tol the relative rank threshold.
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

// Euclidean norm of row v, scaled by its largest entry: vertices of ~1e200
// (huge J) are finite but their plain norm overflows to v_max = inf.
double row_norm(const RowMat &V, int v) {
    return scaled_norm(int(V.cols()), [&](int c) { return V(v, c); });
}

// Vertices and facet offsets times 2^e (exact unless they leave the range).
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

// For square J: false when J is singular (square_jacobian_singular) or the
// result leaves the double range; otherwise Ms and k with row i of A J^-1 =
// row i of Ms times 2^-k[i]. Each row of A and J as a whole are scaled by
// powers of two and Ms is an LU solve (J_s^T Ms^T = A_s^T), so neither a
// denormal nor a 1e300 J overflows. Rows of A are scaled one by one: scaling
// A by its largest entry turns a row of 9.9e-324 beside one of 10 into 0, and
// the one-way tendon it carries is lost. (Raw LU kernels rather than
// PartialPivLU, whose rcond estimate can call an exactly singular J
// invertible.)
bool scaled_task_matrix(const CMap &A, const CMap &J, const tendon_settings &st, Mat &Ms,
                        std::vector<int> &k) {
    const int m = int(A.rows()), n = int(A.cols());
    const double jmax = J.cwiseAbs().maxCoeff();
    if (!(jmax > 0.0)) return false;
    const int ej = std::ilogb(jmax);
    // Js, and Js^T factored in place: the LU that solves for the rows of Ms,
    // which also gives Js^-1 for the singularity test.
    std::vector<double> js(n * n), lu(n * n), inv(n * n), col(n);
    std::vector<int> perm(n);
    const Pow2 jscale(-ej);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) js[r * n + c] = jscale(J(r, c));
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) lu[r * n + c] = js[c * n + r];
    lu_factor(lu.data(), perm.data(), n);
    lu_inverse_of_transpose(lu.data(), perm.data(), n, inv.data());
    if (square_jacobian_singular(n, js.data(), inv.data(), st.rank_tol)) return false;
    // Row i of Ms solves Js^T y = (row i of A / 2^ea_i)^T.
    Ms.resize(m, n);
    k.assign(m, 0);
    for (int i = 0; i < m; ++i) {
        const double amax = A.row(i).cwiseAbs().maxCoeff();
        const int ea = amax > 0.0 ? std::ilogb(amax) : 0;
        const Pow2 as(-ea);
        for (int c = 0; c < n; ++c) col[c] = as(A(i, c));
        lu_solve(lu.data(), perm.data(), n, col.data());
        for (int c = 0; c < n; ++c) Ms(i, c) = col[c];
        k[i] = ej - ea;  // row i of A J^-1 = row i of Ms 2^(ea - ej)
    }
    return Ms.allFinite();
}

// The non-zero rows of M scaled to unit norm (so that tolerances mean
// distances), with their limits as an O(1) mantissa (lo, hi) and a
// power-of-two exponent E, limit / |row| = mantissa 2^E: neither limits of
// 4.9e-324 nor rows of 1e-300 round or overflow on the way. box_polytope
// brings the rows to one scale and scales the result back.
struct UnitRows {
    RowMat U;
    std::vector<double> lo, hi;
    std::vector<int> E, row_of;  // row_of: the row of M each kept row is
    int kept = 0;
};

// The UnitRows of M (k: box_polytope's row exponents, or null). A zero row
// constrains nothing (0 is within its limits) and is dropped.
UnitRows unit_rows(const Eigen::Ref<const Mat> &M, const Vec &lo, const Vec &hi, const int *k) {
    const int m = int(M.rows()), n = int(M.cols());
    UnitRows R;
    R.U.resize(m, n);
    R.lo.resize(m);
    R.hi.resize(m);
    R.E.resize(m);
    R.row_of.resize(m);
    int kept = 0;
    for (int i = 0; i < m; ++i) {
        // Norm of the row pre-scaled by its largest entry: a plain norm()
        // overflows to inf for entries above ~1e154 (the row would become 0
        // and its limits 0, a false constraint) and underflows to 0 for
        // denormal rows (silently dropping a real constraint).
        const auto row = [&](int c) { return M(i, c); };
        const double big = max_abs(n, row);
        if (!(big > 0.0)) continue;
        const double rho = norm_over(n, big, row);  // in [1, sqrt(n)]
        for (int c = 0; c < n; ++c) R.U(kept, c) = M(i, c) / big / rho;
        const int e = std::ilogb(big);
        const int ex = std::ilogb(std::max(std::abs(lo[i]), std::abs(hi[i])));  // > 0: positive width
        const double d = rho * std::ldexp(big, -e);                               // in [1, 2 sqrt(n))
        R.lo[kept] = std::ldexp(lo[i], -ex) / d;
        R.hi[kept] = std::ldexp(hi[i], -ex) / d;
        R.E[kept] = ex + (k ? k[i] : 0) - e;
        R.row_of[kept] = i;
        ++kept;
    }
    R.kept = kept;
    return R;
}

// Rows whose limits lie more than 2^1900 beyond the nearest one cannot share
// a scale with it (1.2 % error, lost facets), but are often redundant: a
// constraint that far out rarely touches the polytope. The polytope of the
// near rows contains this one; when its vertices satisfy every far row, the
// two are equal (convexity), and the near rows are computed on a scale of
// their own. Returns false (out untouched) when that does not apply.
bool polytope_without_far_rows(const Eigen::Ref<const Mat> &M, const Vec &lo, const Vec &hi,
                               const tendon_settings &st, const int *k, const UnitRows &R,
                               int emin, Polytope &out) {
    const int n = int(M.cols());
    std::vector<int> near, far;
    for (int r = 0; r < R.kept; ++r) (R.E[r] - emin <= 1900 ? near : far).push_back(r);
    if (int(near.size()) < n) return false;
    Mat Mn(near.size(), n);
    Vec lon(near.size()), hin(near.size());
    std::vector<int> kn(near.size());
    for (size_t a = 0; a < near.size(); ++a) {
        const int i = R.row_of[near[a]];
        Mn.row(a) = M.row(i);
        lon[a] = lo[i];
        hin[a] = hi[i];
        kn[a] = k ? k[i] : 0;
    }
    try {
        Polytope Pn = box_polytope(Mn, lon, hin, st, kn.data());
        bool redundant = true;
        for (int r : far) {
            const double l = std::ldexp(R.lo[r], R.E[r]), h = std::ldexp(R.hi[r], R.E[r]);
            for (int v = 0; v < Pn.vertices.rows() && redundant; ++v) {
                double ux = 0.0, size = 0.0;
                for (int c = 0; c < n; ++c) {
                    ux += R.U(r, c) * Pn.vertices(v, c);
                    size = std::max(size, std::abs(Pn.vertices(v, c)));
                }
                const double tol = st.vertex_tol * size;
                redundant = ux <= h + tol && ux >= l - tol;
            }
            if (!redundant) break;
        }
        if (!redundant) return false;
        out = std::move(Pn);
        return true;
    } catch (const Error &) {
        // The near rows alone do not bound a polytope (or fail otherwise):
        // the caller puts all rows on one scale.
        return false;
    }
}

// Brings every row's limits to the common scale 2^-el, in place, and returns
// the noise floor for tolerances: the smallest row extent. (The largest one
// would let one far-away constraint, |1e-300 x| <= 2.5, inflate the tolerance
// of every row to 1e292 and S_s vertices break other limits.)
double to_common_scale(UnitRows &R, int el) {
    double scale = std::numeric_limits<double>::infinity();
    for (int i = 0; i < R.kept; ++i) {
        const double l = std::ldexp(R.lo[i], R.E[i] - el), h = std::ldexp(R.hi[i], R.E[i] - el);
        // Limits more than the double range apart from the others (2^2000):
        // this row cannot be represented on the common scale.
        if (!(std::isfinite(l) && std::isfinite(h)) || (R.lo[i] != 0.0 && l == 0.0) ||
            (R.hi[i] != 0.0 && h == 0.0))
            fail(TENDON_E_NUMERICAL,
                 format("constraint %d: its speed limits, in joint/task units, differ from the others' by "
                        "more than the double range",
                        i));
        R.lo[i] = l;
        R.hi[i] = h;
        scale = std::min(scale, std::max(std::abs(l), std::abs(h)));
    }
    return scale;
}

// The vertices of { x : lo <= U x <= hi } (R on the common scale): every
// feasible basic solution, each once, row-major in verts (a buffer that
// grows by doubling). Returns their number.
int enumerate_vertices(const UnitRows &R, int n, const tendon_settings &st, double tol_floor,
                       std::vector<double> &verts) {
    const int kept = R.kept;
    const RowMat &U = R.U;
    const std::vector<double> &blo = R.lo, &bhi = R.hi;
    verts.reserve(size_t(std::min(binomial(kept, n) * std::ldexp(1.0, n), 4096.0)) * n);
    int nv = 0;
    std::vector<int> idx(n), perm(n);
    for (int i = 0; i < n; ++i) idx[i] = i;
    std::vector<double> B(n * n), LU(n * n), x(n), col(n);
    do {
        for (int a = 0; a < n; ++a)
            for (int c = 0; c < n; ++c) B[a * n + c] = U(idx[a], c);
        LU = B;
        lu_factor(LU.data(), perm.data(), n);
        // A (nearly) singular basis has (nearly) parallel rows: no vertex.
        if (!lu_well_conditioned(B.data(), LU.data(), perm.data(), n, st.rank_tol, col.data())) continue;
        for (unsigned sides = 0; sides < (1u << n); ++sides) {
            for (int a = 0; a < n; ++a) x[a] = (sides >> a & 1u) ? blo[idx[a]] : bhi[idx[a]];
            lu_solve(LU.data(), perm.data(), n, x.data());
            double xsize = 0.0;
            for (int c = 0; c < n; ++c) xsize = std::max(xsize, std::abs(x[c]));
            if (!std::isfinite(xsize))  // never drop a vertex silently
                fail(TENDON_E_NUMERICAL, "a polytope vertex exceeds the double range");
            // Feasibility at rounding level in |x| (U x has error ~ eps |x|):
            // a tolerance of vertex_tol * |x| would let the far-away
            // intersections of nearly parallel rows through as fake vertices
            // of a sliver (v_max 7.8 where the exact polytope has 4.47).
            // Coincidence stays at vertex_tol.
            const double feas_tol = std::max(tol_floor, 1e3 * kEps * xsize);
            const double tol = std::max(tol_floor, st.vertex_tol * xsize);
            bool feasible = true;
            for (int i = 0; i < kept && feasible; ++i) {
                double ux = 0.0;
                for (int c = 0; c < n; ++c) ux += U(i, c) * x[c];
                feasible = ux <= bhi[i] + feas_tol && ux >= blo[i] - feas_tol;
            }
            if (!feasible) continue;
            bool dup = false;
            for (int v = 0; v < nv && !dup; ++v) {
                const double *row = verts.data() + size_t(v) * n;
                dup = true;
                for (int c = 0; c < n && dup; ++c) dup = std::abs(row[c] - x[c]) <= tol;
            }
            if (dup) continue;
            verts.insert(verts.end(), x.begin(), x.end());
            ++nv;
        }
    } while (next_combination(idx, kept));
    return nv;
}

// Flat when the vertices are thinner than vertex_tol in some direction (e.g.
// a limit interval of width 1e-304 next to widths of 1): reported as flat (as
// for a singular J) rather than as a "full-dimensional" polytope with fewer
// than n+1 facets. Sets P.flat and P.affine_dim.
void mark_if_flat(Polytope &P, double vertex_tol) {
    const int nv = int(P.vertices.rows());
    std::vector<int> all(nv);
    for (int v = 0; v < nv; ++v) all[v] = v;
    std::vector<double> D;
    const int r = affine_rank(P.vertices.data(), P.dim, all.data(), nv, vertex_tol, D);
    if (r < P.dim) {
        P.flat = true;
        P.affine_dim = r;
    }
}

// The facets of a full-dimensional box polytope: both sides of every row are
// the candidates.
void box_facets(Polytope &P, const UnitRows &R, double tol_floor, double vertex_tol) {
    const int n = P.dim;
    Halfspaces hs{RowMat(2 * R.kept, n), {}};
    hs.offsets.reserve(2 * R.kept);
    for (int i = 0; i < R.kept; ++i) {
        hs.add(R.U.row(i).data(), n, R.hi[i], 1.0);
        hs.add(R.U.row(i).data(), n, R.lo[i], -1.0);
    }
    const double size = P.vertices.size() ? P.vertices.cwiseAbs().maxCoeff() : 0.0;
    collect_facets(P, hs, std::max(tol_floor, vertex_tol * size), vertex_tol);
}

}  // namespace

Polytope box_polytope(const Eigen::Ref<const Mat> &M, const Vec &lo, const Vec &hi,
                      const tendon_settings &st, const int *k) {
    const int n = int(M.cols());
    UnitRows R = unit_rows(M, lo, hi, k);
    const int kept = R.kept;
    if (kept < n)
        fail(TENDON_E_RANK_DEFICIENT,
             format("only %d non-zero constraint rows for %d dimensions: the polytope is unbounded",
                    kept, n));
    if (n > 30 || binomial(kept, n) * std::ldexp(1.0, n) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE,
             format("vertex enumeration over C(%d,%d)*2^%d bases exceeds settings.max_combinations = %g",
                    kept, n, n, st.max_combinations));

    // One scale for all rows, 2^-el: the smallest row extent (the binding
    // constraints, where precision matters) near 1, unless that puts the
    // largest above 2^960 (vertices lie up to 1/rcond beyond the limits and
    // must not overflow). Scaling by the largest would underflow a binding
    // limit of 4.4e-310 beside one of 1.3e302 to 0; raw units would leave
    // limits of 4.9e-324 one bit of precision and every tolerance 0. On that
    // scale the largest distance goes to 2^960, so the smallest keeps full
    // precision while the span is below about 2^1980; wider spans first try
    // without the far rows.
    const int emin = *std::min_element(R.E.begin(), R.E.begin() + kept);
    const int emax = *std::max_element(R.E.begin(), R.E.begin() + kept);
    if (emax - emin > 1900) {
        Polytope Pn;
        if (polytope_without_far_rows(M, lo, hi, st, k, R, emin, Pn)) return Pn;
    }
    const int el = std::max(emin, emax - 960);
    const double scale = to_common_scale(R, el);
    // Tolerances are relative to the larger of the facet distances and the
    // candidate's own size: the rounding error of U x grows with |x|, and a
    // long thin polytope (J nearly singular) has vertices far beyond its
    // facet distances; with a tolerance from the distances alone its vertices
    // would all fail the tightness test (no facets and v_a = 0 for a
    // full-dimensional S_v). No absolute floor: 1e-300 would exceed a whole
    // polytope with subnormal limits.
    const double tol_floor = st.vertex_tol * scale;
    std::vector<double> verts;
    const int nv = enumerate_vertices(R, n, st, tol_floor, verts);
    // 0 is in the polytope and M has full column rank, so there is at least
    // one vertex; none means every basis failed the condition test. M can
    // have full rank by its singular values and still no basis within
    // rank_tol in the 1-norm (the best basis can be worse than M by a factor
    // of about n sqrt(1 + n (m - n))): the vertices cannot be computed
    // reliably.
    if (nv == 0)
        fail(TENDON_E_NUMERICAL,
             format("no %d of the %d constraint rows form a basis with reciprocal condition number above "
                    "settings.rank_tol = %g: the structure matrix is too close to rank-deficient for "
                    "its polytope's vertices",
                    n, kept, st.rank_tol));

    Polytope P;
    P.dim = n;
    P.affine_dim = n;
    P.vertices = Eigen::Map<const RowMat>(verts.data(), nv, n);
    mark_if_flat(P, st.vertex_tol);
    if (!P.flat) box_facets(P, R, tol_floor, st.vertex_tol);
    const std::string problem = P.flat ? "" : lattice_problem(P);
    if (!problem.empty())
        fail(TENDON_E_NUMERICAL,
             format("the polytope of %d constraint rows in %d dimensions is numerically degenerate (%s; "
                    "the constraint distances span 2^%d): rescale the rows of A or the limits, or raise "
                    "settings.vertex_tol",
                    kept, n, problem.c_str(), emax - emin));
    unscale(P, el);
    finish_measures(P);
    return P;
}

namespace {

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

// S_v for a square J as the box polytope of A J^-1: S_v = { v : lo <= A J^-1 v
// <= hi }. True with P set when that gives a full-dimensional S_v; false when
// the caller must build S_v as J P instead, with *j_singular set when J is
// singular (square_jacobian_singular).
bool square_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                              const tendon_settings &st, Polytope &P, bool *j_singular) {
    Mat Ms;
    std::vector<int> k;
    if (!scaled_task_matrix(A, J, st, Ms, k)) {
        // J singular: S_v is flat by definition, even where A's own near-null
        // direction lines up with J's and the exact J P still has some
        // thickness.
        *j_singular = true;
        return false;
    }
    try {
        P = box_polytope(Ms, lo, hi, st, k.data());
        // J invertible but S_v thinner than vertex_tol (J nearly singular):
        // the ends of the sliver are ill-conditioned intersections in this
        // representation, so the caller builds the flat polytope from J times
        // the vertices of P, as for a singular J. (Its affine dimension is not
        // reused: the merged vertices can under-count it, e.g. 0 for a sliver
        // of length 10; the points of J P are accurate.)
        return !P.flat;
    } catch (const Error &e) {
        // No basis of A J^-1 is well enough conditioned (J passed the
        // singularity test, but cond(J) cond(A) is past 1/rank_tol), or a
        // vertex of A J^-1's polytope left the double range: J P does not
        // divide by J and may still succeed.
        if (e.code != TENDON_E_NUMERICAL) throw;
        return false;
    }
}

}  // namespace

namespace {

// The flat S_v of affine dimension r < d: the hull of the points W (J times
// P's vertices and the origin) inside the r-dimensional span of their leading
// right singular vectors (ws, of W), its vertices returned in task space.
Polytope flat_hull(const RowMat &W, const Eigen::JacobiSVD<Mat> &ws, int r,
                   const tendon_settings &st) {
    const int d = int(W.cols());
    Polytope P;
    P.dim = d;
    P.affine_dim = r;
    P.flat = true;
    if (r == 0) {
        P.vertices = RowMat::Zero(1, d);
        finish_measures(P);
        return P;
    }
    // The affine hull (through the origin, which is inside) is spanned by the
    // leading right singular vectors of the points themselves: equal to
    // range(J) when J is singular, and also right when the flatness comes
    // from a sliver of the limits (not from J).
    const Mat Ur = ws.matrixV().leftCols(r);
    const RowMat Wr = W * Ur;
    const Polytope inner = point_hull(Wr, st);
    // The hull in r coordinates only selects the extreme points; each is
    // returned as it was, J times a vertex of P, not projected back onto the
    // r-dimensional subspace: projecting would move a sliver's vertices by
    // its thickness (up to vertex_tol times its length), enough to break the
    // speed limits by 20 % of a limit. point_hull returns copies of its input
    // rows (up to exact power-of-two scaling), so the nearest input row is
    // the one.
    P.vertices.resize(inner.vertices.rows(), d);
    for (int v = 0; v < inner.vertices.rows(); ++v) {
        int src = 0;
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < Wr.rows(); ++i) {
            const double dist = (Wr.row(i) - inner.vertices.row(v)).cwiseAbs().maxCoeff();
            if (dist < best) {
                best = dist;
                src = i;
            }
        }
        P.vertices.row(v) = W.row(src);
    }
    finish_measures(P);
    return P;
}

// S_v = J P for a projection (d < n) or a square J the A J^-1 path cannot
// use: the hull of J times the vertices of P, flat when J or the points have
// rank below d (always when J is singular).
Polytope projected_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                     const tendon_settings &st, bool j_singular) {
    const int d = int(J.rows());
    const Polytope joint = box_polytope(Mat(A), lo, hi, st);
    // The images of P's vertices, plus the origin: 0 is in P, so it is in
    // S_v exactly. For a nearly rank-deficient A (P a sliver ~1e11 long that
    // J projects across) the images carry large rounding errors and their
    // hull could miss the origin (a facet offset of -0.55); with the origin
    // among the points it never does. It is dropped again if not extreme.
    RowMat W(joint.vertices.rows() + 1, d);
    W.topRows(joint.vertices.rows()) = joint.vertices * J.transpose();
    W.row(joint.vertices.rows()).setZero();
    require_finite_velocities(W);  // before the hull compares inf points
    int r = jacobian_rank(J, st.rank_tol);
    // The points' own rank at vertex_tol (the hull contains the origin, so its
    // affine hull is their span): a J of full rank can still map P onto a set
    // thinner than the tolerance.
    Eigen::JacobiSVD<Mat> ws(Mat(W), Eigen::ComputeFullV);
    r = std::min(r, rank_of(ws, st.vertex_tol));
    if (j_singular) r = std::min(r, d - 1);
    if (r == d) return point_hull(W, st);
    return flat_hull(W, ws, r, st);
}

}  // namespace

namespace {

// S_v from support queries (support.cpp): the hull of the points they found,
// or, when flat, its extreme points (J times vertices of P, as flat_hull).
Polytope support_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                   const tendon_settings &st, bool j_singular) {
    const int d = int(J.rows());
    int r = jacobian_rank(J, st.rank_tol);
    if (j_singular) r = std::min(r, d - 1);
    const SupportHull H = support_hull(A, J, lo, hi, r, st);
    require_finite_velocities(H.W);
    if (H.affine_dim == d) return point_hull(H.W, st);
    Polytope P;
    P.dim = d;
    P.affine_dim = H.affine_dim;
    P.flat = true;
    P.vertices.resize(H.extreme.size(), d);
    for (size_t a = 0; a < H.extreme.size(); ++a) P.vertices.row(a) = H.W.row(H.extreme[a]);
    finish_measures(P);
    return P;
}

}  // namespace

bool support_path(const CMap &A, int d, const tendon_settings &st) {
    // d <= 3; n <= kMaxSupportJoints: the oracle's dense simplex refactors
    // its n x n basis at every pivot.
    if (d > 3 || A.cols() > kMaxSupportJoints) return false;
    int kept = 0;
    for (int i = 0; i < A.rows(); ++i) kept += A.row(i).cwiseAbs().maxCoeff() > 0.0;
    const int n = int(A.cols());
    return n > 30 || binomial(kept, n) * std::ldexp(1.0, n) > std::min(st.max_combinations, kEnumerationCrossover);
}

namespace {

// Every path's result: a vertex or facet offset beyond the double range is an
// error (as the enumeration reports it), never an infinite vertex whose hull
// rules would give v_a = 0.
Polytope finite_or_fail(Polytope P) {
    require_finite_velocities(P.vertices);
    require_finite_velocities(P.normals);
    require_finite_velocities(P.offsets);
    return P;
}

Polytope any_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                               const tendon_settings &st);

}  // namespace

Polytope velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                           const tendon_settings &st) {
    return finite_or_fail(any_velocity_polytope(A, J, lo, hi, st));
}

namespace {

// A square J invertible by the condition test, whose S_v came from J P (no
// basis of A J^-1 was well enough conditioned): P's vertices carry errors
// of about cond(A) eps, which J can spread beyond S_v's own thickness. The
// closed-form v_a is right to cond(J) eps; a hull that disagrees with it by
// more than the resolution vertex_tol v_max is refused, never returned.
void require_closed_form_agrees(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                const tendon_settings &st, const Polytope &P) {
    bool flat = false;
    const double va = dexterous_velocity(A, J, lo, hi, st, &flat);
    if (flat || std::abs(va - P.inscribed_radius) <= st.vertex_tol * P.max_norm) return;
    fail(TENDON_E_NUMERICAL,
         format("S_v cannot be resolved to settings.vertex_tol: its hull from J times P's vertices "
                "has v_a = %.6g, the closed form %.6g; A and J are too ill-conditioned together "
                "(check their condition numbers)",
                P.inscribed_radius, va));
}

Polytope any_velocity_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                               const tendon_settings &st) {
    bool j_singular = false;
    // Beyond the enumeration of P's vertices, S_v from support queries.
    const bool support = support_path(A, int(J.rows()), st);
    if (J.rows() == A.cols()) {
        Polytope P;
        if (!support && square_velocity_polytope(A, J, lo, hi, st, P, &j_singular)) return P;
        if (support) {
            Mat Ms;
            std::vector<int> k;
            j_singular = !scaled_task_matrix(A, J, st, Ms, k);
        }
    }
    if (support) return support_velocity_polytope(A, J, lo, hi, st, j_singular);
    Polytope P = projected_velocity_polytope(A, J, lo, hi, st, j_singular);
    if (J.rows() == A.cols() && !j_singular && !P.flat) require_closed_form_agrees(A, J, lo, hi, st, P);
    return P;
}

}  // namespace

Polytope tendon_space_polytope(const CMap &A, const Vec &lo, const Vec &hi, const int *independent,
                               const tendon_settings &st, std::vector<int> &used) {
    const Coordination c = coordination(A, independent, st);
    used = c.independent;
    // In coordinates s_I, every tendon speed is row i of A A_I^-1 times s_I:
    // exactly e_a for the independent tendon a, and row k of B (computed
    // backward-stably, finite) for dependent tendon k. Forming A A_I^-1
    // numerically would give independent rows off e_a by cond(A_I) * eps (1e-4
    // for a nearly singular A_I: vertices break the tendons' own limits), and
    // overflow for a denormal A_I.
    const int n = int(A.cols());
    Mat M = Mat::Zero(A.rows(), n);
    for (int a = 0; a < n; ++a) M(c.independent[a], a) = 1.0;
    for (size_t k = 0; k < c.dependent.size(); ++k) M.row(c.dependent[k]) = c.B.row(k);
    return box_polytope(M, lo, hi, st);
}

double dexterous_velocity(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                          const tendon_settings &st, bool *flat) {
    const int n = int(A.cols()), d = int(J.rows());
    if (d != n) {
        // The kernel shared with the workspace maps (redundant.cpp): the
        // design-fixed candidate normals, or the polytope near a singularity.
        const RedundantDesign D = redundant_design(A, lo, hi, d, st);
        std::vector<double> work(redundant_work_size(D));
        return redundant_dexterous_velocity(D, A, J, lo, hi, st, work.data(), flat);
    }
    // The allocation-free kernel shared with the workspace maps (workspace.cpp),
    // so that a map and per-configuration calls agree bit for bit.
    std::vector<double> work(square_va_work_size(n));
    return square_dexterous_velocity(int(A.rows()), n, A.data(), J.data(), lo.data(), hi.data(),
                                     st.rank_tol, work.data(), flat);
}


}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_tendon_polytope(int m, int n, const double *A, const double *s_min,
                                      const double *s_max, const int *independent,
                                      const tendon_settings *settings, int *independent_out,
                                      tendon_polytope *out, tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, kNoJacobian, nullptr, Limits::speed, s_min, s_max, settings,
            [&] { require_ptr(out, "out"); },
            [&](const CheckedInputs &in) {
                std::vector<int> used;
                const Polytope P = tendon_space_polytope(in.A, in.lo, in.hi, independent, in.st, used);
                if (independent_out) std::copy(used.begin(), used.end(), independent_out);
                write_polytope(P, out);
            });
    });
}

TENDON_API int tendon_velocity_polytope(int m, int n, const double *A, int d, const double *J,
                                        const double *s_min, const double *s_max,
                                        const tendon_settings *settings, tendon_polytope *out,
                                        tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, d, J, Limits::speed, s_min, s_max, settings, [&] { require_ptr(out, "out"); },
            [&](const CheckedInputs &in) { write_polytope(velocity_polytope(in.A, in.J, in.lo, in.hi, in.st), out); });
    });
}

TENDON_API int tendon_dexterous_velocity(int m, int n, const double *A, int d, const double *J,
                                         const double *s_min, const double *s_max,
                                         const tendon_settings *settings, double *v_a, int *flat,
                                         tendon_error *err) {
    return guard(err, [&] {
        checked_inputs(
            m, n, A, d, J, Limits::speed, s_min, s_max, settings, [&] { require_ptr(v_a, "v_a"); },
            [&](const CheckedInputs &in) {
                bool f = false;
                *v_a = dexterous_velocity(in.A, in.J, in.lo, in.hi, in.st, &f);
                if (flat) *flat = f;
            });
    });
}

}  // extern "C"
