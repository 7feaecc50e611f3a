// The box polytope { x : lo <= M x <= hi } of a full-column-rank M. Its
// vertices are the feasible solutions of n linearly independent tight rows
// (basic solutions), so each is a true extreme point - never a point inside
// an edge or face - and its facets are the inequalities whose tight vertices
// span n-1 dimensions.
#include "box_polytope.hpp"

#include "norms.hpp"
#include "small_lu.hpp"
#include "rank.hpp"

#include <algorithm>
#include <limits>

namespace tendon {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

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
        // this row cannot be represented on the common scale, exactly. A
        // limit rounded into the subnormals keeps a few bits only, and the
        // vertices it fixes move by that much (9 % for a limit of 7.3e-304
        // beside a row of 8.3e-309 and a limit of 0.5).
        if (!(std::isfinite(l) && std::isfinite(h)) || std::ldexp(l, el - R.E[i]) != R.lo[i] ||
            std::ldexp(h, el - R.E[i]) != R.hi[i])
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

// Whether the vertices lie between two planes of one unit row no farther
// apart than tol, the facet test's tightness tolerance: every vertex is then
// tight on both, neither side can be a facet (the tight set spans all n
// dimensions), and the polytope is flat at that resolution. mark_if_flat's
// affine rank, by pivots, can put such a slab just above vertex_tol: without
// this test a slab of half-width 7e-10 beside extents of 10 would lose its two
// closest facets and report the next ones' distance as v_a.
bool within_slab_of_a_row(const Polytope &P, const UnitRows &R, double tol) {
    for (int i = 0; i < R.kept; ++i) {
        const Vec u = P.vertices * R.U.row(i).transpose();
        if (u.maxCoeff() - u.minCoeff() <= tol) return true;
    }
    return false;
}

// The facets of a full-dimensional box polytope: both sides of every row are
// the candidates. A polytope within a slab of one row (within_slab_of_a_row)
// is marked flat instead.
void box_facets(Polytope &P, const UnitRows &R, double tol_floor, double vertex_tol) {
    const int n = P.dim;
    const double size = P.vertices.size() ? P.vertices.cwiseAbs().maxCoeff() : 0.0;
    const double tol = std::max(tol_floor, vertex_tol * size);
    if (within_slab_of_a_row(P, R, tol)) {
        P.flat = true;
        P.affine_dim = n - 1;
        return;
    }
    Halfspaces hs{RowMat(2 * R.kept, n), {}};
    hs.offsets.reserve(2 * R.kept);
    for (int i = 0; i < R.kept; ++i) {
        hs.add(R.U.row(i).data(), n, R.hi[i], 1.0);
        hs.add(R.U.row(i).data(), n, R.lo[i], -1.0);
    }
    collect_facets(P, hs, tol, vertex_tol);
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

}  // namespace tendon
