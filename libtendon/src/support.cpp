// Support queries on P = { q : lo <= A q <= hi } and S_v = J P built from
// them (docs/methods.md, "S_v without enumerating P").
//
// Hand-written: 88x CLP's and 43x GLPK's warm-started primal simplex per
// query at (50, 7), 90-400x at finger sizes, HiGHS (highspy) 1 ms per query
// (make bench-kernels, docs/benchmarks.md). n <= ~10 variables and m <= ~60
// rows make one pivot a few hundred flops, and the answer must be a vertex
// solved from its basis (an interior-point or tolerance-stopped solver
// returns a point near a face).
#include "support.hpp"

#include "norms.hpp"
#include "small_lu.hpp"
#include "hull.hpp"
#include "triangle_hull.hpp"

#include <algorithm>
#include <limits>
#include <set>

namespace tendon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A row enters only when |a_i . dx| exceeds this times |dx|: smaller pivots
// would make the next basis nearly singular. The first vertex is built with a
// stricter threshold (any row may be chosen there).
constexpr double kPivotTol = 1e-11, kCrashPivotTol = 1e-9;
// Multipliers of the wrong sign below this (relative) count as optimal.
constexpr double kOptTol = 1e-12;

double dot(const double *a, const double *b, int n) {
    double s = 0.0;
    for (int j = 0; j < n; ++j) s += a[j] * b[j];
    return s;
}

}  // namespace

SupportOracle::SupportOracle(const CMap &A, const Vec &lo, const Vec &hi, double rank_tol)
    : m_(0), n_(int(A.cols())), rank_tol_(rank_tol) {
    const int n = n_;
    U_.reserve(size_t(A.rows()) * n);
    for (int i = 0; i < A.rows(); ++i) {
        // Unit rows (scaled by the largest entry first: no overflow), so that
        // the pivot and feasibility thresholds are distances.
        const auto row = [&](int j) { return A(i, j); };
        const double big = max_abs(n, row);
        if (!(big > 0.0)) continue;  // a zero row constrains nothing
        const double rho = norm_over(n, big, row);
        for (int j = 0; j < n; ++j) U_.push_back(A(i, j) / big / rho);
        lo_.push_back(lo[i] / big / rho);
        hi_.push_back(hi[i] / big / rho);
        ++m_;
    }
    basis_.assign(n, 0);
    side_.assign(n, 1);
    perm_.assign(n, 0);
    in_basis_.assign(m_, 0);
    B_.assign(n * n, 0.0);
    LU_ = B_;
    inv_ = B_;
    x_.assign(n, 0.0);
    lam_ = x_;
    dx_ = x_;
    r_.assign(m_, 0.0);
    g_ = r_;
    col_.assign(n * n + n, 0.0);  // the crash's orthonormal rows, then scratch
}

namespace {

// The non-basic row first hit moving from x along dx (Bland: the smallest
// index among equal steps), its side in s and the step in t; -1 when none.
// r holds U x; g receives U dx for every non-basic row.
int ratio_test(const std::vector<double> &U, const std::vector<double> &lo, const std::vector<double> &hi,
               const std::vector<char> &in_basis, int n, const double *r, const double *dx,
               double piv_tol, double *g, double &t, int &s) {
    double dn = 0.0;
    for (int j = 0; j < n; ++j) dn += dx[j] * dx[j];
    const double tol = piv_tol * std::sqrt(dn);
    int best = -1;
    t = kInf;
    for (int i = 0; i < int(lo.size()); ++i) {
        if (in_basis[i]) continue;
        const double gi = g[i] = dot(&U[size_t(i) * n], dx, n);
        if (std::abs(gi) <= tol) continue;
        // Slack clipped at 0: a row violated by rounding blocks at once.
        const double step = gi > 0.0 ? std::max(0.0, hi[i] - r[i]) / gi : std::min(0.0, lo[i] - r[i]) / gi;
        if (step < t) {
            t = step;
            best = i;
            s = gi > 0.0 ? 1 : -1;
        }
    }
    return best;
}

}  // namespace

// From q = 0 (inside P) n steps: along c with the tight rows projected out
// (any direction left free when c lies in their span), to the first row hit.
// Each row hit is independent of the earlier ones, so n steps reach a vertex.
void SupportOracle::first_vertex(const double *c) {
    const int n = n_;
    double *Q = col_.data();  // orthonormal basis of the tight rows, k x n
    std::fill(x_.begin(), x_.end(), 0.0);
    std::fill(r_.begin(), r_.end(), 0.0);
    std::fill(in_basis_.begin(), in_basis_.end(), 0);
    auto project = [&](double *v, int k) {
        for (int pass = 0; pass < 2; ++pass)
            for (int r = 0; r < k; ++r) {
                const double a = dot(Q + r * n, v, n);
                for (int j = 0; j < n; ++j) v[j] -= a * Q[r * n + j];
            }
    };
    const double cn = std::sqrt(dot(c, c, n));
    for (int k = 0; k < n; ++k) {
        std::copy(c, c + n, dx_.begin());
        project(dx_.data(), k);
        if (!(std::sqrt(dot(dx_.data(), dx_.data(), n)) > 1e-9 * cn)) {
            // c is in the span of the tight rows: the free axis left longest.
            double best = -1.0;
            for (int j = 0; j < n; ++j) {
                std::fill(lam_.begin(), lam_.end(), 0.0);
                lam_[j] = 1.0;
                project(lam_.data(), k);
                const double len = dot(lam_.data(), lam_.data(), n);
                if (len > best) {
                    best = len;
                    dx_ = lam_;
                }
            }
        }
        double t;
        int s = 1;
        const int i = ratio_test(U_, lo_, hi_, in_basis_, n, r_.data(), dx_.data(), kCrashPivotTol, g_.data(), t, s);
        if (i < 0)
            fail(TENDON_E_NUMERICAL,
                 format("support LP: no speed limit bounds the joint velocities along a direction found "
                        "after %d of %d tight rows (structure matrix too close to rank-deficient)",
                        k, n));
        for (int j = 0; j < n; ++j) x_[j] += t * dx_[j];
        for (int row = 0; row < m_; ++row) r_[row] = dot(&U_[size_t(row) * n], x_.data(), n);
        basis_[k] = i;
        side_[k] = s;
        in_basis_[i] = 1;
        double *q = Q + k * n;
        std::copy(&U_[size_t(i) * n], &U_[size_t(i) * n] + n, q);
        project(q, k);
        const double len = std::sqrt(dot(q, q, n));
        for (int j = 0; j < n; ++j) q[j] /= len;
    }
    have_basis_ = true;
}

// The LU of the basis rows B with the exact test of lu_well_conditioned
// (pivots of U, then 1 / (|B|_1 |B^-1|_1) > rank_tol), B^-1 kept by columns
// (inv_), the vertex x solved from the LU and the row values r = U x.
void SupportOracle::refactor() {
    const int n = n_;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) B_[k * n + j] = U_[size_t(basis_[k]) * n + j];
    LU_ = B_;
    lu_factor(LU_.data(), perm_.data(), n);
    double pmin = kInf, pmax = 0.0, inv_norm = 0.0;
    for (int k = 0; k < n; ++k) {
        pmin = std::min(pmin, std::abs(LU_[k * n + k]));
        pmax = std::max(pmax, std::abs(LU_[k * n + k]));
    }
    const bool pivots_ok = pmin > rank_tol_ * pmax;
    for (int k = 0; k < n && pivots_ok; ++k) {
        double *col = &inv_[size_t(k) * n];
        for (int j = 0; j < n; ++j) col[j] = j == k ? 1.0 : 0.0;
        lu_solve(LU_.data(), perm_.data(), n, col);
        double sum = 0.0;
        for (int j = 0; j < n; ++j) sum += std::abs(col[j]);
        inv_norm = std::max(inv_norm, sum);
    }
    const double cond = norm1(B_.data(), n) * inv_norm;
    if (!pivots_ok || !(std::isfinite(cond) && 1.0 / cond > rank_tol_))
        fail(TENDON_E_NUMERICAL,
             format("support LP: a basis of %d tight rows has reciprocal condition number below "
                    "settings.rank_tol = %g (structure matrix too close to rank-deficient)",
                    n, rank_tol_));
    for (int k = 0; k < n; ++k) x_[k] = side_[k] > 0 ? hi_[basis_[k]] : lo_[basis_[k]];
    lu_solve(LU_.data(), perm_.data(), n, x_.data());
    for (int i = 0; i < m_; ++i) r_[i] = dot(&U_[size_t(i) * n], x_.data(), n);
    fresh_ = true;
    stale_rows_ = false;
}

// The basis position whose row must leave (multiplier of the wrong sign,
// smallest row index: Bland), or -1 when the vertex is optimal. The
// multipliers lam = B^-T c are column k of B^-1 dotted with c.
int SupportOracle::leaving_row(const double *c) {
    const int n = n_;
    for (int k = 0; k < n; ++k) lam_[k] = dot(&inv_[size_t(k) * n], c, n);
    double scale = 0.0;
    for (int k = 0; k < n; ++k) scale = std::max({scale, std::abs(lam_[k]), std::abs(c[k])});
    int out = -1;
    for (int k = 0; k < n; ++k)
        if (side_[k] * lam_[k] < -kOptTol * scale && (out < 0 || basis_[k] < basis_[out])) out = k;
    return out;
}

// Row i (at side s) replaces basis row k: B^-1 by the rank-one (Sherman-Morrison) update
// of its columns, col_k / (a_i . col_k) and col_j - (a_i . col_j) col_k'.
// Refactors (with the exact condition test) when the updated inverse says
// the basis is within a factor 100 of the rank_tol bound, or the update
// broke down.
void SupportOracle::replace_row(int k, int i, int s) {
    const int n = n_;
    const double *a = &U_[size_t(i) * n];
    double *v = lam_.data();
    for (int j = 0; j < n; ++j) v[j] = dot(a, &inv_[size_t(j) * n], n);
    in_basis_[basis_[k]] = 0;
    basis_[k] = i;
    in_basis_[i] = 1;
    side_[k] = s;
    fresh_ = false;
    const double piv = v[k];
    if (!(std::abs(piv) > 0.0) || !std::isfinite(piv)) return refactor();
    double *ck = &inv_[size_t(k) * n];
    for (int j = 0; j < n; ++j) ck[j] /= piv;
    double inv_norm = 0.0;
    for (int j = 0; j < n; ++j) {
        double *cj = &inv_[size_t(j) * n];
        if (j != k)
            for (int l = 0; l < n; ++l) cj[l] -= v[j] * ck[l];
        double sum = 0.0;
        for (int l = 0; l < n; ++l) sum += std::abs(cj[l]);
        inv_norm = std::max(inv_norm, sum);
    }
    double bnorm = 0.0;
    for (int j = 0; j < n; ++j) {
        double sum = 0.0;
        for (int l = 0; l < n; ++l) sum += std::abs(U_[size_t(basis_[l]) * n + j]);
        bnorm = std::max(bnorm, sum);
    }
    if (!(bnorm * inv_norm * rank_tol_ < 1e-2)) refactor();
}

// Moves off row basis_[k] into P (the edge direction with the other rows
// kept tight, column k of B^-1) to the first row hit, which replaces it.
// False: no row bounds the edge (t is then infinite, so the leaving row's
// own width would).
bool SupportOracle::enter(int k) {
    const int n = n_;
    if (stale_rows_) {
        for (int i = 0; i < m_; ++i) r_[i] = dot(&U_[size_t(i) * n], x_.data(), n);
        stale_rows_ = false;
    }
    const double *ck = &inv_[size_t(k) * n];
    for (int j = 0; j < n; ++j) dx_[j] = -side_[k] * ck[j];  // B dx = -side e_k
    double t;
    int s = 1;
    const int i = ratio_test(U_, lo_, hi_, in_basis_, n, r_.data(), dx_.data(), kPivotTol, g_.data(), t, s);
    // The leaving row itself crosses its interval (a . dx = -+1): when that
    // comes first, the same row stays in the basis at its other limit.
    const int out = basis_[k];
    const double width = hi_[out] - lo_[out];
    // Row out leaves at a . x = its limit - side t.
    const double out_value = (side_[k] > 0 ? hi_[out] : lo_[out]) - side_[k] * std::min(t, width);
    if (width <= t) {
        t = width;
        side_[k] = -side_[k];
        fresh_ = false;
    } else if (i < 0) {
        return false;
    }
    for (int j = 0; j < n; ++j) x_[j] += t * dx_[j];
    for (int row = 0; row < m_; ++row)
        if (!in_basis_[row]) r_[row] += t * g_[row];
    if (width > t) {
        r_[i] = s > 0 ? hi_[i] : lo_[i];
        r_[out] = out_value;
        replace_row(k, i, s);
    }
    return true;
}

void SupportOracle::basis(int *rows, signed char *sides, double *inv) const {
    for (int k = 0; k < n_; ++k) {
        rows[k] = basis_[k];
        sides[k] = static_cast<signed char>(side_[k]);
    }
    if (inv) std::copy(inv_.begin(), inv_.end(), inv);
}

void SupportOracle::set_basis(const int *rows, const signed char *sides, const double *inv, const double *q) {
    std::fill(in_basis_.begin(), in_basis_.end(), 0);
    for (int k = 0; k < n_; ++k) {
        basis_[k] = rows[k];
        side_[k] = sides[k];
        in_basis_[rows[k]] = 1;
    }
    have_basis_ = true;
    fresh_ = inv && q;
    if (!fresh_) return;
    // The factors of that query's last refactor: its inverse and vertex.
    std::copy(inv, inv + size_t(n_) * n_, inv_.begin());
    std::copy(q, q + n_, x_.begin());
    stale_rows_ = true;
}

double SupportOracle::maximise(const double *c, double *q) {
    if (!have_basis_) first_vertex(c);
    if (!fresh_) refactor();
    // Bland's rule terminates in exact arithmetic; the cap turns a rounding
    // cycle into an error instead of a hang.
    const int cap = 50 * (m_ + n_) + 100;
    for (int it = 0;; ++it) {
        const int k = leaving_row(c);
        if (k < 0) {
            if (fresh_) break;
            refactor();  // optimal by the updated inverse: decided on a fresh LU
            continue;
        }
        if (it >= cap || !enter(k))
            fail(TENDON_E_NUMERICAL,
                 format("support LP: no optimal vertex after %d pivots (%d rows, %d joints)", it, m_, n_));
        ++pivots_;
    }
    std::copy(x_.begin(), x_.end(), q);
    return dot(c, x_.data(), n_);
}

}  // namespace tendon

namespace tendon {

namespace {

// Fewest support queries any design is allowed (a small S_v needs a few
// hundred), whatever settings.max_combinations says.
constexpr long kMinQueries = 1000;
// The basis inverses kept for warm starts (32 MB at most).
constexpr size_t kMaxCached = size_t(1) << 22;

// The search state: the vertices of P found (rows of Q) with the optimal
// bases that gave them, their images in the coordinates K (r x n) of the
// subspace explored (row-major, the origin first).
struct Search {
    SupportOracle oracle;
    const tendon_settings &st;
    long cap, queries = 0;
    int n;
    std::vector<double> Q;           // nq x n
    std::vector<int> rows;           // nq x n basis rows
    std::vector<signed char> sides;  // nq x n basis sides
    std::vector<double> inverses;    // nq x n x n, while under kMaxCached doubles
    Mat K;
    std::vector<double> w;           // (nq + 1) x r images, row 0 the origin
    double extent = 0.0;             // largest |image coordinate|
    std::vector<double> c, q;

    Search(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &s, Mat K0)
        : oracle(A, lo, hi, s.rank_tol), st(s), n(int(A.cols())), K(std::move(K0)), c(n), q(n) {
        // A query costs about m n flops per pivot, a basis of the enumeration
        // about n^3: max_combinations / m queries are of the same order.
        cap = std::max(kMinQueries, long(std::min(s.max_combinations / double(A.rows()), 1e12)));
        images();
    }
    int found() const { return int(Q.size()) / n; }
    int dim() const { return int(K.rows()); }
    int points() const { return found() + 1; }
    const double *point(int v) const { return &w[size_t(v) * dim()]; }
    // The image of vertex v (0-based) of P, appended.
    void add_image(int v) {
        const int r = dim();
        for (int a = 0; a < r; ++a) {
            const double x = K.row(a).dot(Eigen::Map<const Vec>(&Q[size_t(v) * n], n));
            w.push_back(x);
            extent = std::max(extent, std::abs(x));
        }
    }
    void images() {
        w.assign(size_t(dim()), 0.0);
        extent = 0.0;
        for (int v = 0; v < found(); ++v) add_image(v);
    }
    HullPoints view() const { return {w, extent}; }  // r = 3
    RowMat point_matrix() const { return Eigen::Map<const RowMat>(w.data(), points(), dim()); }
    // The largest u . w over the points (u: r coordinates).
    double max_along(const double *u) const {
        const int r = dim();
        double b = -kInf;
        for (int v = 0; v < points(); ++v) b = std::max(b, dot(u, point(v), r));
        return b;
    }
    // Queries the unit u (r coordinates); the maximiser is added when its
    // support value exceeds the largest u . w over the points by more than
    // rounding (1e-12 of their extent). b is a lower bound of that largest
    // value (the offset of a facet through some of the points): a support
    // value within rounding of b is final without comparing every point.
    // Returns the index of the point added, kFinal, or kKnown (the support
    // value is within rounding of an existing point beyond b).
    static constexpr int kFinal = -1, kKnown = -2;
    int query(const double *u, double b, int warm = -1) {
        if (++queries > cap)
            fail(TENDON_E_TOO_LARGE,
                 format("S_v by support queries needs more than %ld LPs (the cap from "
                        "settings.max_combinations = %g for %d tendons)",
                        cap, st.max_combinations, int(oracle.rows())));
        const int r = dim();
        for (int j = 0; j < n; ++j) {
            double s = 0.0;
            for (int a = 0; a < r; ++a) s += u[a] * K(a, j);
            c[j] = s;
        }
        if (warm >= 0) {
            const size_t nn = size_t(n) * n;
            const bool cached = inverses.size() >= (warm + 1) * nn;
            oracle.set_basis(&rows[size_t(warm) * n], &sides[size_t(warm) * n],
                             cached ? &inverses[warm * nn] : nullptr, cached ? &Q[size_t(warm) * n] : nullptr);
        }
        const double h = oracle.maximise(c.data(), q.data());
        const double tol = 1e-12 * extent;
        if (!(h > b + tol)) return kFinal;
        if (!(h > max_along(u) + tol)) return kKnown;
        Q.insert(Q.end(), q.begin(), q.end());
        rows.resize(Q.size());
        sides.resize(Q.size());
        double *inv = nullptr;
        if (inverses.size() + size_t(n) * n <= kMaxCached && inverses.size() == (Q.size() / n - 1) * size_t(n) * n) {
            inverses.resize(inverses.size() + size_t(n) * n);
            inv = &inverses[inverses.size() - size_t(n) * n];
        }
        oracle.basis(&rows[rows.size() - n], &sides[sides.size() - n], inv);
        add_image(found() - 1);
        return points() - 1;
    }
    // Queries u starting from the basis of point v (the origin has none).
    int query_from(const double *u, double b, int v) { return query(u, b, v - 1); }
    bool query_direction(const double *u) { return query(u, max_along(u)) >= 0; }
};

// The number of singular values of W above vertex_tol times the largest
// (the flatness rule of projected_velocity_polytope), V its right vectors.
int point_rank(const RowMat &W, double vertex_tol, Mat &V) {
    // On W scaled by a power of two (exact) to unit size: the singular values
    // of points near 1e308 would overflow to inf, and the rank come out 0.
    const Pow2 down(-pow2_exponent(W));
    Eigen::JacobiSVD<Mat> svd(Mat(W.unaryExpr(down)), Eigen::ComputeFullV);
    V = svd.matrixV();
    const Vec &sv = svd.singularValues();
    int r = 0;
    for (int i = 0; i < sv.size(); ++i)
        if (sv[0] > 0.0 && sv[i] > vertex_tol * sv[0]) ++r;
    return r;
}

// Supports along +-axes, then along the thin directions of the points until
// they span the subspace or S_v is shown to be thinner than vertex_tol there,
// in which case the subspace shrinks to the points' span.
void span_subspace(Search &S) {
    const int r0 = S.dim();
    std::vector<double> u(r0);
    for (int a = 0; a < r0; ++a)
        for (double s : {1.0, -1.0}) {
            std::fill(u.begin(), u.end(), 0.0);
            u[a] = s;
            S.query_direction(u.data());
        }
    for (;;) {
        const int r = S.dim();
        if (r == 0) return;
        Mat V;
        const int rw = point_rank(S.point_matrix(), S.st.vertex_tol, V);
        if (rw == r) return;
        bool added = false;
        for (int j = rw; j < r; ++j)
            for (double s : {1.0, -1.0}) {
                const Vec v = s * V.col(j);
                added = S.query_direction(v.data()) || added;
            }
        if (added) continue;
        S.K = Mat(V.leftCols(rw).transpose() * S.K);
        S.images();
    }
}

// Whether the hull's triangles are the facets of the points' hull: the
// surface is closed (by construction), and convex at every edge (each
// neighbour's far vertex below the triangle's plane, within the queries'
// rounding allowance), so every point lies below every triangle's plane:
// the points it holds are its vertices, and those found inside it when the
// hull was started.
bool supporting(const Search &S, const TriangleHull &Hl) {
    const double tol = 1e-12 * S.extent;
    for (const TriangleHull::Tri &t : Hl.T) {
        if (!t.alive) continue;
        for (int e = 0; e < 3; ++e) {
            const TriangleHull::Tri &g = Hl.T[t.nb[e]];
            for (int k = 0; k < 3; ++k)
                if (!(dot(t.u, S.point(g.v[k]), 3) <= t.b + tol)) return false;
        }
    }
    return true;
}

// Queries every new triangle of the hull once (depth first: neighbouring
// normals in a row, so that warm starts take few pivots), adding the points
// found. True when the hull stayed sound and its triangles are the facets
// of the points' hull, each with its support value at its offset: the hull
// of the points is then S_v. False leaves the certificate to the qhull
// rounds (refine_facets).
bool grow_hull(Search &S) {
    TriangleHull Hl(S.view());
    std::vector<int> stack;
    for (int t = 0; t < int(Hl.T.size()); ++t) stack.push_back(t);
    while (!stack.empty() && !Hl.broken) {
        const int t = stack.back();
        stack.pop_back();
        if (!Hl.T[t].alive || Hl.T[t].done) continue;
        const int p = S.query_from(Hl.T[t].u, Hl.T[t].b, Hl.T[t].v[0]);
        Hl.T[t].done = true;
        if (p >= 0) Hl.add(S.view(), p, t, stack);
    }
    return !Hl.broken && supporting(S, Hl);
}

// v_a by the hull's closest triangle, refined until its support value is
// its offset; true with *va set (the largest normal . w over the points, as
// qhull_facets' offsets) when the hull stayed sound and supporting.
bool grow_closest(Search &S, double *va) {
    TriangleHull Hl(S.view());
    std::vector<int> made;
    while (!Hl.broken) {
        int best = -1;
        for (int t = 0; t < int(Hl.T.size()); ++t)
            if (Hl.T[t].alive && (best < 0 || Hl.T[t].b < Hl.T[best].b)) best = t;
        if (best < 0) return false;
        if (Hl.T[best].done) {
            if (!supporting(S, Hl)) return false;
            *va = std::max(0.0, S.max_along(Hl.T[best].u));
            return true;
        }
        const int p = S.query_from(Hl.T[best].u, Hl.T[best].b, Hl.T[best].v[0]);
        Hl.T[best].done = true;
        if (p < 0) continue;
        require_finite_velocities(Eigen::Map<const RowMat>(S.point(p), 1, S.dim()));
        Hl.add(S.view(), p, best, made);
    }
    return false;
}

// The facets of the points found (an interval when r = 1).
std::vector<HullFacet> current_facets(const Search &S) {
    if (S.dim() >= 2) return qhull_facets(S.point_matrix());
    int hi = 0, lo = 0;
    for (int v = 1; v < S.points(); ++v) {
        if (S.point(v)[0] > S.point(hi)[0]) hi = v;
        if (S.point(v)[0] < S.point(lo)[0]) lo = v;
    }
    return {HullFacet{{1.0}, S.point(hi)[0], {hi}}, HullFacet{{-1.0}, -S.point(lo)[0], {lo}}};
}

// Queries every facet not yet final until a round adds no point: then every
// facet's support value is its offset, and the hull of the points is S_v.
// Returns the final facets.
std::vector<HullFacet> refine_facets(Search &S) {
    std::set<std::vector<int>> final_facets;  // by the points on them
    for (;;) {
        std::vector<HullFacet> F = current_facets(S);
        bool added = false;
        for (const HullFacet &f : F) {
            if (final_facets.count(f.points)) continue;
            const int got = S.query_from(f.normal.data(), f.offset, f.points.front());
            if (got >= 0)
                added = true;
            else if (got == Search::kFinal)
                final_facets.insert(f.points);
        }
        if (!added) return F;
    }
}

}  // namespace

double support_dexterous_velocity(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                  const tendon_settings &st, bool *flat) {
    const int d = int(J.rows());
    Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeFullU);
    Search S(A, lo, hi, st, Mat(svd.matrixU().transpose() * Mat(J)));
    span_subspace(S);
    require_finite_velocities(S.point_matrix());
    if (flat) *flat = S.dim() < d;
    if (S.dim() < d) return 0.0;
    // The hull of the points found lies inside S_v, so its closest facet is
    // no farther than S_v's: once that facet's support value is its offset
    // it is a facet of S_v, and its offset is v_a. Only the closest facet is
    // refined, not all of them (support_hull).
    double va = 0.0;
    if (d == 3 && grow_closest(S, &va)) return va;
    for (;;) {
        const std::vector<HullFacet> F = qhull_facets(S.point_matrix());
        if (F.empty()) fail(TENDON_E_NUMERICAL, "v_a by support queries: qhull returned no facet");
        const HullFacet *closest = &F.front();
        for (const HullFacet &f : F)
            if (f.offset < closest->offset) closest = &f;
        if (S.query_from(closest->normal.data(), closest->offset, closest->points.front()) < 0)
            return std::max(0.0, closest->offset);
        require_finite_velocities(S.point_matrix());
    }
}

SupportHull support_hull(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, int rank,
                         const tendon_settings &st) {
    const int n = int(A.cols()), d = int(J.rows());
    // Coordinates of range(J) along its leading left singular vectors.
    Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeFullU);
    Search S(A, lo, hi, st, Mat(svd.matrixU().leftCols(rank).transpose() * Mat(J)));
    span_subspace(S);
    SupportHull H;
    H.affine_dim = S.dim();
    if (H.affine_dim > 0) {
        if (H.affine_dim == 3 && grow_hull(S)) {
            H.extreme.clear();  // every vertex of S_v among the points; extreme is for flat ones
        } else {
            const std::vector<HullFacet> F = refine_facets(S);
            std::set<int> on;
            for (const HullFacet &f : F) on.insert(f.points.begin(), f.points.end());
            H.extreme.assign(on.begin(), on.end());
        }
    } else {
        H.extreme = {0};
    }
    const int nq = S.found();
    H.W.setZero(nq + 1, d);
    for (int v = 0; v < nq; ++v) H.W.row(v + 1) = J * Eigen::Map<const Vec>(&S.Q[size_t(v) * n], n);
    H.queries = S.queries;
    return H;
}

}  // namespace tendon
