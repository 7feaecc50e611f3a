// Support queries on P = { q : lo <= A q <= hi } and S_v = J P built from
// them (docs/methods.md, "S_v without enumerating P").
//
// The oracle is a dense primal simplex written here rather than an LP
// library: n <= ~10 variables and m <= ~60 rows make one pivot a few hundred
// flops, the answer must be a vertex solved from its basis (an interior-point
// or tolerance-stopped solver returns a point near a face), and warm starts
// from the previous basis are what make thousands of neighbouring queries
// cheap.
#include "support.hpp"

#include "dense.hpp"
#include "hull.hpp"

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
        const double big = A.row(i).cwiseAbs().maxCoeff();
        if (!(big > 0.0)) continue;  // a zero row constrains nothing
        double rho = 0.0;
        for (int j = 0; j < n; ++j) rho += (A(i, j) / big) * (A(i, j) / big);
        rho = std::sqrt(rho);
        for (int j = 0; j < n; ++j) U_.push_back(A(i, j) / big / rho);
        lo_.push_back(lo[i] / big / rho);
        hi_.push_back(hi[i] / big / rho);
        ++m_;
    }
    basis_.assign(n, 0);
    side_.assign(n, 1);
    perm_.assign(2 * n, 0);
    in_basis_.assign(m_, 0);
    B_.assign(n * n, 0.0);
    LU_ = B_;
    LUt_ = B_;
    x_.assign(n, 0.0);
    lam_ = x_;
    dx_ = x_;
    col_.assign(n * n + n, 0.0);  // the crash's orthonormal rows, then scratch
}

namespace {

// The non-basic row first hit moving from x along dx (Bland: the smallest
// index among equal steps), its side in s and the step in t; -1 when none.
int ratio_test(const std::vector<double> &U, const std::vector<double> &lo, const std::vector<double> &hi,
               const std::vector<char> &in_basis, int n, const double *x, const double *dx,
               double piv_tol, double &t, int &s) {
    double dn = 0.0;
    for (int j = 0; j < n; ++j) dn += dx[j] * dx[j];
    const double tol = piv_tol * std::sqrt(dn);
    int best = -1;
    t = kInf;
    for (int i = 0; i < int(lo.size()); ++i) {
        if (in_basis[i]) continue;
        const double g = dot(&U[size_t(i) * n], dx, n);
        if (std::abs(g) <= tol) continue;
        const double ux = dot(&U[size_t(i) * n], x, n);
        // Slack clipped at 0: a row violated by rounding blocks at once.
        const double step = g > 0.0 ? std::max(0.0, hi[i] - ux) / g : std::min(0.0, lo[i] - ux) / g;
        if (step < t) {
            t = step;
            best = i;
            s = g > 0.0 ? 1 : -1;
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
        const int i = ratio_test(U_, lo_, hi_, in_basis_, n, x_.data(), dx_.data(), kCrashPivotTol, t, s);
        if (i < 0)
            fail(TENDON_E_NUMERICAL,
                 format("support LP: no speed limit bounds the joint velocities along a direction found "
                        "after %d of %d tight rows (structure matrix too close to rank-deficient)",
                        k, n));
        for (int j = 0; j < n; ++j) x_[j] += t * dx_[j];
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

// LU of the basis rows B and of B^T, and the vertex x solved from them.
void SupportOracle::factor_basis() {
    const int n = n_;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            B_[k * n + j] = U_[size_t(basis_[k]) * n + j];
            LUt_[j * n + k] = B_[k * n + j];
        }
    LU_ = B_;
    lu_factor(LU_.data(), perm_.data(), n);
    lu_factor(LUt_.data(), perm_.data() + n, n);
    if (!lu_well_conditioned(B_.data(), LU_.data(), perm_.data(), n, rank_tol_, col_.data()))
        fail(TENDON_E_NUMERICAL,
             format("support LP: a basis of %d tight rows has reciprocal condition number below "
                    "settings.rank_tol = %g (structure matrix too close to rank-deficient)",
                    n, rank_tol_));
    for (int k = 0; k < n; ++k) x_[k] = side_[k] > 0 ? hi_[basis_[k]] : lo_[basis_[k]];
    lu_solve(LU_.data(), perm_.data(), n, x_.data());
}

// The basis position whose row must leave (multiplier of the wrong sign,
// smallest row index: Bland), or -1 when the vertex is optimal.
int SupportOracle::leaving_row(const double *c) {
    const int n = n_;
    std::copy(c, c + n, lam_.begin());
    lu_solve(LUt_.data(), perm_.data() + n, n, lam_.data());  // B^T lam = c
    double scale = 0.0;
    for (int k = 0; k < n; ++k) scale = std::max({scale, std::abs(lam_[k]), std::abs(c[k])});
    int out = -1;
    for (int k = 0; k < n; ++k)
        if (side_[k] * lam_[k] < -kOptTol * scale && (out < 0 || basis_[k] < basis_[out])) out = k;
    return out;
}

// Moves off row basis_[k] into P (the edge direction with the other rows
// kept tight) to the first row hit, which replaces it. False: no row bounds
// the edge (t is then infinite, so the leaving row's own width would).
bool SupportOracle::enter(int k) {
    const int n = n_;
    std::fill(dx_.begin(), dx_.end(), 0.0);
    dx_[k] = -side_[k];
    lu_solve(LU_.data(), perm_.data(), n, dx_.data());  // B dx = -side e_k
    double t;
    int s = 1;
    const int i = ratio_test(U_, lo_, hi_, in_basis_, n, x_.data(), dx_.data(), kPivotTol, t, s);
    // The leaving row itself crosses its interval (a . dx = -+1): when that
    // comes first, the same row stays in the basis at its other limit.
    const int out = basis_[k];
    if (hi_[out] - lo_[out] <= t) {
        side_[k] = -side_[k];
        return true;
    }
    if (i < 0) return false;
    in_basis_[basis_[k]] = 0;
    basis_[k] = i;
    side_[k] = s;
    in_basis_[i] = 1;
    return true;
}

double SupportOracle::maximise(const double *c, double *q) {
    if (!have_basis_) first_vertex(c);
    // Bland's rule terminates in exact arithmetic; the cap turns a rounding
    // cycle into an error instead of a hang.
    const int cap = 50 * (m_ + n_) + 100;
    for (int it = 0;; ++it) {
        factor_basis();
        const int k = leaving_row(c);
        if (k < 0) break;
        if (it == cap || !enter(k))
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

// The search state: the vertices of P found (rows of Q), their images in the
// coordinates K (r x n) of the subspace explored, the origin first.
struct Search {
    SupportOracle oracle;
    const tendon_settings &st;
    long cap, queries = 0;
    int n;
    std::vector<double> Q;  // nq x n
    Mat K;
    RowMat Wk;              // (nq + 1) x r images, row 0 the origin
    std::vector<double> c, q;

    Search(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &s, Mat K0)
        : oracle(A, lo, hi, s.rank_tol), st(s), n(int(A.cols())), K(std::move(K0)), c(n), q(n) {
        // A query costs about m n flops per pivot, a basis of the enumeration
        // about n^3: max_combinations / m queries are of the same order.
        cap = std::max(kMinQueries, long(std::min(s.max_combinations / double(A.rows()), 1e12)));
        images();
    }
    int found() const { return int(Q.size()) / n; }
    void images() {
        const int nq = found(), r = int(K.rows());
        Wk.setZero(nq + 1, r);
        for (int v = 0; v < nq; ++v)
            for (int a = 0; a < r; ++a) Wk(v + 1, a) = K.row(a).dot(Eigen::Map<const Vec>(&Q[size_t(v) * n], n));
    }
    // The points' extent (largest |coordinate|: a Euclidean norm of images
    // near 1e160 would overflow to inf and accept nothing).
    double scale() const { return Wk.cwiseAbs().maxCoeff(); }
    // Queries the unit u (r coordinates); adds the maximiser when its
    // support value exceeds b by more than rounding. True when added.
    bool query(const double *u, double b) {
        if (++queries > cap)
            fail(TENDON_E_TOO_LARGE,
                 format("S_v by support queries needs more than %ld LPs (the cap from "
                        "settings.max_combinations = %g for %d tendons)",
                        cap, st.max_combinations, int(oracle.rows())));
        const int r = int(K.rows());
        for (int j = 0; j < n; ++j) {
            double s = 0.0;
            for (int a = 0; a < r; ++a) s += u[a] * K(a, j);
            c[j] = s;
        }
        const double h = oracle.maximise(c.data(), q.data());
        if (!(h > b + 1e-12 * scale())) return false;
        Q.insert(Q.end(), q.begin(), q.end());
        images();
        return true;
    }
    // Queries u with b the largest u . w over the points found.
    bool query_direction(const double *u) {
        const int r = int(K.rows());
        double b = -kInf;
        for (int v = 0; v < Wk.rows(); ++v) b = std::max(b, Wk.row(v).dot(Eigen::Map<const Vec>(u, r)));
        return query(u, b);
    }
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
    const int r0 = int(S.K.rows());
    std::vector<double> u(r0);
    for (int a = 0; a < r0; ++a)
        for (double s : {1.0, -1.0}) {
            std::fill(u.begin(), u.end(), 0.0);
            u[a] = s;
            S.query_direction(u.data());
        }
    for (;;) {
        const int r = int(S.K.rows());
        if (r == 0) return;
        Mat V;
        const int rw = point_rank(S.Wk, S.st.vertex_tol, V);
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

// The facets of the points found (an interval when r = 1).
std::vector<HullFacet> current_facets(const Search &S) {
    if (S.K.rows() >= 2) return qhull_facets(S.Wk);
    int hi = 0, lo = 0;
    for (int v = 1; v < S.Wk.rows(); ++v) {
        if (S.Wk(v, 0) > S.Wk(hi, 0)) hi = v;
        if (S.Wk(v, 0) < S.Wk(lo, 0)) lo = v;
    }
    return {HullFacet{{1.0}, S.Wk(hi, 0), {hi}}, HullFacet{{-1.0}, -S.Wk(lo, 0), {lo}}};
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
            if (S.query(f.normal.data(), f.offset))
                added = true;
            else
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
    require_finite_velocities(S.Wk);
    if (flat) *flat = int(S.K.rows()) < d;
    if (int(S.K.rows()) < d) return 0.0;
    // The hull of the points found lies inside S_v, so its closest facet is
    // no farther than S_v's: once that facet's support value is its offset
    // it is a facet of S_v, and its offset is v_a. Only the closest facet is
    // refined, not all of them (support_hull).
    for (;;) {
        const std::vector<HullFacet> F = qhull_facets(S.Wk);
        if (F.empty()) fail(TENDON_E_NUMERICAL, "v_a by support queries: qhull returned no facet");
        const HullFacet *closest = &F.front();
        for (const HullFacet &f : F)
            if (f.offset < closest->offset) closest = &f;
        if (!S.query(closest->normal.data(), closest->offset)) return std::max(0.0, closest->offset);
        require_finite_velocities(S.Wk);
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
    H.affine_dim = int(S.K.rows());
    if (H.affine_dim > 0) {
        const std::vector<HullFacet> F = refine_facets(S);
        std::set<int> on;
        for (const HullFacet &f : F) on.insert(f.points.begin(), f.points.end());
        H.extreme.assign(on.begin(), on.end());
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
