// Force capability (docs/force.md): the force polytope
// F = { f : J^T f = A^T t, lo <= t <= hi }, the dexterous force f_a and the
// force ellipsoid.
//
// Z = A^T [lo, hi] is a zonotope in R^n, full-dimensional as A has rank n.
// Its facets are exactly the hyperplanes spanned by n-1 linearly independent
// rows a_i (generators): for each such normal nu the offsets are
// h(+-nu) = sum_i max(+-nu.a_i lo_i, +-nu.a_i hi_i). With those K rows
// N tau <= b, F = { f : (N J^T) f <= b }, an H-representation in R^d.
//  - d = n, J invertible: F = J^-T Z; its vertices are J^-T times Z's
//    vertices, the corners A^T t of the tension box that are extreme (each
//    with its tension vector t for free), and every row of N is a facet.
//  - d < n: vertices are the basic solutions of d tight rows of N J^T (as
//    box_polytope does), facets the rows whose tight vertices span d-1
//    dimensions; a vertex's tensions are fixed by the face of Z its torque
//    lies on and the rest is a small exact basic-solution problem.
//  - rank J < d (the velocity side's singularity test): F contains a line
//    along null(J^T) when non-empty; it is reported unbounded, and its
//    emptiness, origin and margins come from the bounded set in range(J).
// The small dense solves use Eigen on fixed-capacity matrices (no heap).
#include "force.hpp"

#include "buckets.hpp"
#include "ellipsoid.hpp"
#include "rank.hpp"
#include "polytope.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>
#include <map>

namespace tendon {

namespace {

constexpr int kMaxJoints = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxJoints,
                            kMaxJoints>;
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

// Determinant, written out up to 3 x 3 (every finger up to 4 joints).
double small_det(const Small &M) {
    switch (M.rows()) {
        case 1: return M(0, 0);
        case 2: return M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
        case 3:
            return M(0, 0) * (M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1)) -
                   M(0, 1) * (M(1, 0) * M(2, 2) - M(1, 2) * M(2, 0)) +
                   M(0, 2) * (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0));
        default: return M.determinant();
    }
}

// Unit normal nu of the hyperplane spanned by rows idx (n-1 of them) of the
// unit-row matrix U, by cofactors, sign-normalised (largest entry positive).
// Returns false when the rows are (numerically) dependent.
bool hyperplane_normal(const RowMat &U, const int *idx, int n, double rank_tol, double *nu) {
    Small M(n - 1, n - 1);
    double norm2 = 0.0;
    for (int j = 0; j < n; ++j) {
        for (int a = 0; a < n - 1; ++a)
            for (int c = 0, cc = 0; c < n; ++c)
                if (c != j) M(a, cc++) = U(idx[a], c);
        const double det = small_det(M);
        nu[j] = j % 2 ? -det : det;
        norm2 += nu[j] * nu[j];
    }
    const double norm = std::sqrt(norm2);
    if (!(norm > rank_tol)) return false;
    int big = 0;
    for (int j = 0; j < n; ++j)
        if (std::abs(nu[j]) > std::abs(nu[big])) big = j;
    const double s = nu[big] > 0.0 ? 1.0 / norm : -1.0 / norm;
    for (int j = 0; j < n; ++j) nu[j] *= s;
    return true;
}

// Adds nu and -nu with their support values h(+-nu).
void add_facet_pair(const CMap &A, const Vec &lo, const Vec &hi, const double *nu, ZonoH &Z) {
    const int m = int(A.rows()), n = int(A.cols());
    double hp = 0.0, hm = 0.0;
    for (int i = 0; i < m; ++i) {
        double p = 0.0;
        for (int c = 0; c < n; ++c) p += nu[c] * A(i, c);
        hp += std::max(p * lo[i], p * hi[i]);
        hm += std::max(-p * lo[i], -p * hi[i]);
    }
    double neg[kMaxJoints];
    for (int c = 0; c < n; ++c) neg[c] = -nu[c];
    Z.add(nu, n, hp);
    Z.add(neg, n, hm);
}

bool parallel_to_row(const ZonoH &Z, int k, const double *nu, int n, double tol) {
    double diff = 0.0;
    for (int c = 0; c < n; ++c) diff = std::max(diff, std::abs(Z.N(k, c) - nu[c]));
    return diff <= tol;
}

// Whether nu is within tol (max norm) of a normal already in Z. Normals are
// sign-normalised, so a parallel generator subset gives the same unit vector.
// Up to kLinearScan pairs the rows are scanned; beyond, the pairs are bucketed
// (ProjectionBuckets, buckets.hpp), so that C(m, n-1) subsets (324 632 for 35
// tendons, 6 joints) cost linear, not quadratic, time and Z keeps the same
// rows in the same order as the scan would.
class NormalIndex {
  public:
    NormalIndex(int n, double tol) : n_(n), tol_(tol), buckets_(n, tol) {}
    bool seen(const ZonoH &Z, const double *nu) const {
        const auto near = [&](int k) { return parallel_to_row(Z, k, nu, n_, tol_); };
        if (Z.rows() <= 2 * kLinearScan) {
            for (int k = 0; k < Z.rows(); k += 2)
                if (near(k)) return true;
            return false;
        }
        return buckets_.any(nu, near);
    }
    // Row k (the first of a new pair) of Z.
    void add(const ZonoH &Z, int k) {
        if (Z.rows() > 2 * kLinearScan && buckets_.empty())
            for (int j = 0; j < k; j += 2) buckets_.insert(&Z.N(j, 0), j);
        if (!buckets_.empty()) buckets_.insert(&Z.N(k, 0), k);
    }

  private:
    static constexpr int kLinearScan = 64;
    int n_;
    double tol_;
    ProjectionBuckets buckets_;
};

ZonoH zonotope_facets(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st) {
    const int m = int(A.rows()), n = int(A.cols());
    ZonoH Z;
    Z.N.resize(0, n);
    std::vector<int> nz;
    RowMat U(m, n);
    for (int i = 0; i < m; ++i) {
        const double r = A.row(i).norm();
        Z.scale += r * std::max(std::abs(lo[i]), std::abs(hi[i]));
        if (!(r > 0.0)) continue;
        U.row(int(nz.size())) = A.row(i) / r;
        nz.push_back(i);
    }
    if (n == 1) {
        const double one = 1.0;
        add_facet_pair(A, lo, hi, &one, Z);
        return Z;
    }
    const int q = int(nz.size());
    if (q < n - 1)  // rank n needs n generators; rows of 1e-154 x max|A| are below rounding
        fail(TENDON_E_NUMERICAL,
             format("force polytope: only %d of A's rows are non-zero at double precision, %d needed",
                    q, n - 1));
    // Z keeps up to 2 C(q, n-1) rows (a pair per generator subset): capped
    // as stored rows, so a request is refused before it takes gigabytes.
    if (2.0 * binomial(q, n - 1) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE,
             format("force polytope: C(%d,%d) generator subsets (up to %.4g facets of A^T [t_min, "
                    "t_max]) exceed settings.max_combinations = %g",
                    q, n - 1, 2.0 * binomial(q, n - 1), st.max_combinations));
    Z.N.resize(int(std::min(2.0 * binomial(q, n - 1), 1024.0)), n);
    std::vector<int> idx(n - 1);
    for (int a = 0; a < n - 1; ++a) idx[a] = a;
    std::vector<double> nu(n);
    NormalIndex seen(n, st.vertex_tol);
    do {
        if (!hyperplane_normal(U, idx.data(), n, st.rank_tol, nu.data())) continue;
        if (seen.seen(Z, nu.data())) continue;
        add_facet_pair(A, lo, hi, nu.data(), Z);
        seen.add(Z, Z.rows() - 2);
    } while (next_combination(idx, q));
    // A bounded full-dimensional zonotope in R^n has at least 2n facets; fewer
    // means near-dependent generators fell below rank_tol in every subset.
    if (Z.rows() < 2 * n)
        fail(TENDON_E_NUMERICAL,
             format("force polytope: only %d facets of A^T [t_min, t_max] resolved, a rank-%d A gives "
                    "at least %d: A is too close to rank-deficient (check its condition number)",
                    Z.rows(), n, 2 * n));
    return Z;
}

// Row k of the row-major N times x (x.size() == N.cols()), on raw storage:
// called for every (facet, point) pair.
double row_dot(const RowMat &N, int k, const double *x) {
    const double *row = N.data() + size_t(k) * N.cols();
    double s = 0.0;
    for (int c = 0; c < N.cols(); ++c) s += row[c] * x[c];
    return s;
}

// Sum of the normals of the facets of Z tight at tau (within tol): a
// direction in the relative interior of the normal cone of tau's face.
void tight_direction(const ZonoH &Z, const Vec &tau, double tol, Vec &w) {
    w.setZero(Z.N.cols());
    for (int k = 0; k < Z.rows(); ++k)
        if (std::abs(row_dot(Z.N, k, tau.data()) - Z.b[k]) <= tol)
            for (int c = 0; c < Z.N.cols(); ++c) w[c] += Z.N(k, c);
}

// |w . a_i| = |p| above this counts as non-zero (the generator is fixed by w).
bool fixes(double p, double wnorm, double anorm, double tol) { return std::abs(p) > tol * wnorm * anorm; }

// tau = A^T t, written out: Eigen's product allocates a temporary per corner.
void torque_of(const CMap &A, const Vec &t, Vec &tau) {
    tau.setZero();
    for (int i = 0; i < A.rows(); ++i)
        for (int c = 0; c < A.cols(); ++c) tau[c] += A(i, c) * t[i];
}

// Whether tension corner s (bit a: generator nz[a] at hi) is a vertex of Z:
// every generator is fixed by the tight direction w (the norms |a_i| in
// anorm) with the sign of its side.
bool corner_is_vertex(const CMap &A, const std::vector<int> &nz, const Vec &anorm, unsigned long s,
                      const Vec &w, double tol) {
    const double wnorm = w.norm();
    for (size_t a = 0; a < nz.size(); ++a) {
        const double p = A.row(nz[a]).dot(w);
        if (!fixes(p, wnorm, anorm[nz[a]], tol) || (p > 0.0) != bool(s >> a & 1ul)) return false;
    }
    return true;
}

// The non-zero rows of A: the generators whose tension corners the d = n
// case visits.
std::vector<int> corner_generators(const CMap &A) {
    std::vector<int> nz;
    for (int i = 0; i < A.rows(); ++i)
        if (A.row(i).cwiseAbs().maxCoeff() > 0.0) nz.push_back(i);
    return nz;
}

// Corners visited for q generators and (up to) k facets of Z in R^n: all 2^q,
// or 2^(n-1) per facet when that is fewer (corners_from_facets).
double corners_to_visit(int q, double k, int n) { return std::min(std::ldexp(1.0, q), k * std::ldexp(1.0, n - 1)); }

void require_corners_within(int q, double k, int n, const tendon_settings &st) {
    const double count = corners_to_visit(q, k, n);
    if (q > 63 || count > st.max_combinations)
        fail(TENDON_E_TOO_LARGE,
             format("force polytope: %.4g tension corners (2^%d, or 2^%d on each of %.4g facets) "
                    "exceed settings.max_combinations = %g",
                    count, q, n - 1, k, st.max_combinations));
}

// Candidate corners (bit a: generator nz[a] at hi) from Z's facets: every
// vertex of Z lies on a facet, and a facet spanned by exactly n-1 generators
// is the parallelotope of their ranges, shifted by the other generators at
// the limit its normal picks, so its vertices are 2^(n-1) known corners.
// Sorted, each once. False when a facet holds more than n-1 generators.
bool corners_from_facets(const CMap &A, const std::vector<int> &nz, const Vec &anorm,
                         const ZonoH &Z, double tol, std::vector<unsigned long> &corners) {
    const int n = int(A.cols()), q = int(nz.size());
    std::vector<int> S;
    for (int k = 0; k < Z.rows(); ++k) {
        unsigned long base = 0;
        S.clear();
        for (int a = 0; a < q; ++a) {
            const double p = row_dot(Z.N, k, A.data() + size_t(nz[a]) * n);
            if (!fixes(p, 1.0, anorm[nz[a]], tol)) S.push_back(a);
            else if (p > 0.0) base |= 1ul << a;
        }
        if (int(S.size()) != n - 1) return false;
        for (unsigned long c = 0; c < (1ul << (n - 1)); ++c) {
            unsigned long s = base;
            for (int j = 0; j < n - 1; ++j)
                if (c >> j & 1ul) s |= 1ul << S[j];
            corners.push_back(s);
        }
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    return true;
}

// d = n, J invertible: the extreme corners A^T t of the tension box, t at
// lo_i or hi_i (zero rows at lo), visited in increasing bit order. Rows of T
// are tau, rows of Ten are t.
void zonotope_vertices(const CMap &A, const Vec &lo, const Vec &hi, const ZonoH &Z,
                       const tendon_settings &st, RowMat &T, RowMat &Ten) {
    const int m = int(A.rows()), n = int(A.cols());
    const std::vector<int> nz = corner_generators(A);
    const Vec anorm = A.rowwise().norm();
    const int q = int(nz.size());
    require_corners_within(q, Z.rows(), n, st);
    std::vector<unsigned long> corners;
    const bool by_facets = std::ldexp(1.0, q) > corners_to_visit(q, Z.rows(), n) &&
                           corners_from_facets(A, nz, anorm, Z, st.vertex_tol, corners);
    if (!by_facets && (q > 30 || std::ldexp(1.0, q) > st.max_combinations))
        fail(TENDON_E_TOO_LARGE,
             format("force polytope: 2^%d tension corners (a facet of A^T [t_min, t_max] holds more "
                    "than %d generators) exceed settings.max_combinations = %g",
                    q, n - 1, st.max_combinations));
    const double count = by_facets ? double(corners.size()) : std::ldexp(1.0, q);
    const double tol = st.vertex_tol * Z.scale;
    T.resize(int(std::min(count, 4096.0)), n);
    Ten.resize(T.rows(), m);
    int nv = 0;
    Vec t(m), tau(n), w(n);
    for (unsigned long i = 0; i < (unsigned long)count; ++i) {
        const unsigned long s = by_facets ? corners[i] : i;
        t = lo;
        for (int a = 0; a < q; ++a)
            if (s >> a & 1ul) t[nz[a]] = hi[nz[a]];
        torque_of(A, t, tau);
        tight_direction(Z, tau, tol, w);
        if (!corner_is_vertex(A, nz, anorm, s, w, st.vertex_tol)) continue;
        if (nv == T.rows()) {
            T.conservativeResize(2 * nv, n);
            Ten.conservativeResize(2 * nv, m);
        }
        T.row(nv) = tau.transpose();
        Ten.row(nv++) = t.transpose();
    }
    T.conservativeResize(nv, n);
    Ten.conservativeResize(nv, m);
}

// ---- H-polytope { x : G x <= b } in R^r, G of full column rank r -------------

struct HPoly {
    RowMat V;                               // vertices
    std::vector<int> facet_rows;            // rows of G that are facets
    std::vector<std::vector<int>> facets;   // tight vertices per facet
    bool empty = false, flat = false;
    int affine_dim = 0;
};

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

    void add(std::vector<Vec> &verts, const Vec &x, double key) {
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
        if (!nearby.has_duplicate(verts, x, gx[0])) nearby.add(verts, x, gx[0]);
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

// ---- tensions of a vertex ------------------------------------------------------

// Best basic solution t_R of sum_{i in R} a_i t_i = res within the limits: a
// set S of rank(A_R) rows solved by least squares, the others of R at a bound.
// Returns the violation (box violation / tension scale + residual / torque
// scale); t holds the solution on R.
double basic_tensions(const CMap &A, const std::vector<int> &R, const Vec &lo, const Vec &hi,
                      const Vec &res, double tscale, double zscale, const tendon_settings &st,
                      Vec &t) {
    const int n = int(A.cols()), q = int(R.size());
    Mat AR(n, q);
    for (int a = 0; a < q; ++a) AR.col(a) = A.row(R[a]).transpose();
    const int rho = q ? numerical_rank(AR, st.rank_tol) : 0;
    if (binomial(q, rho) * std::ldexp(1.0, q - rho) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE, "force polytope: tension bases exceed settings.max_combinations");
    double best = kInf;
    Vec cand(t.size());
    std::vector<int> S(rho), rest;
    for (int a = 0; a < rho; ++a) S[a] = a;
    do {
        Mat M(n, rho);
        for (int a = 0; a < rho; ++a) M.col(a) = AR.col(S[a]);
        Eigen::ColPivHouseholderQR<Mat> qr;
        if (rho) {
            qr.compute(M);
            if (qr.rank() < rho) continue;
        }
        rest.clear();
        for (int a = 0; a < q; ++a)
            if (!std::binary_search(S.begin(), S.end(), a)) rest.push_back(a);
        for (unsigned long s = 0; s < (1ul << rest.size()); ++s) {
            Vec rhs = res;
            for (size_t j = 0; j < rest.size(); ++j) {
                const int i = R[rest[j]];
                cand[i] = (s >> j & 1ul) ? hi[i] : lo[i];
                rhs -= A.row(i).transpose() * cand[i];
            }
            Vec tS = rho ? Vec(qr.solve(rhs)) : Vec();
            double viol = rho ? (M * tS - rhs).cwiseAbs().maxCoeff() / zscale
                              : rhs.cwiseAbs().maxCoeff() / zscale;
            for (int a = 0; a < rho; ++a) {
                const int i = R[S[a]];
                cand[i] = tS[a];
                viol += std::max({0.0, lo[i] - tS[a], tS[a] - hi[i]}) / tscale;
            }
            if (viol < best) {
                best = viol;
                for (int i : R) t[i] = cand[i];
            }
            if (best <= 1e-14) return best;
        }
    } while (next_combination(S, q));
    return best;
}

// Tensions t within [lo, hi] with A^T t = tau, tau on the face of Z in
// direction w (the generators w fixes at a bound, the rest by basic_tensions).
Vec vertex_tensions(const CMap &A, const Vec &lo, const Vec &hi, const ZonoH &Z, const Vec &tau,
                    const tendon_settings &st) {
    const int m = int(A.rows());
    const double tscale = hi.cwiseAbs().maxCoeff(), zscale = std::max(Z.scale, DBL_MIN);
    Vec w;
    tight_direction(Z, tau, st.vertex_tol * Z.scale, w);
    for (int attempt = 0; attempt < 2; ++attempt) {
        Vec t = lo;
        std::vector<int> R;
        Vec res = tau;
        for (int i = 0; i < m; ++i) {
            if (!(A.row(i).cwiseAbs().maxCoeff() > 0.0)) continue;
            if (attempt == 0 && fixes(A.row(i).dot(w), w.norm(), A.row(i).norm(), st.vertex_tol)) {
                t[i] = A.row(i).dot(w) > 0.0 ? hi[i] : lo[i];
                res -= A.row(i).transpose() * t[i];
            } else {
                R.push_back(i);
            }
        }
        if (basic_tensions(A, R, lo, hi, res, tscale, zscale, st, t) <= 1e-10) return t;
    }
    fail(TENDON_E_NUMERICAL, "force polytope: no tensions within the limits reproduce a vertex's torque");
}

// The check promised by the header: A^T t = tau to 1e-9 of the torque scale,
// t within the limits (after clamping rounding-level excursions).
void check_tensions(const CMap &A, const Vec &lo, const Vec &hi, const RowMat &T, RowMat &Ten,
                    double zscale) {
    for (int v = 0; v < Ten.rows(); ++v) {
        for (int i = 0; i < Ten.cols(); ++i) Ten(v, i) = std::min(hi[i], std::max(lo[i], Ten(v, i)));
        double res = 0.0;
        for (int c = 0; c < A.cols(); ++c) {
            double tau = 0.0;
            for (int i = 0; i < A.rows(); ++i) tau += A(i, c) * Ten(v, i);
            res = std::max(res, std::abs(tau - T(v, c)));
        }
        if (!(res <= 1e-9 * zscale))
            fail(TENDON_E_NUMERICAL,
                 format("force polytope: the tensions of vertex %d miss its torque by %g (scale %g)", v,
                        res, zscale));
    }
}

// ---- measures --------------------------------------------------------------------

struct OriginInfo {
    int origin = TENDON_ORIGIN_INTERIOR;
    double f_a = kInf;  // min_k b_k / |J N_k^T| over non-zero rows (inf if none)
    bool empty = false; // a zero row with b_k < 0: J^T f never meets Z
};

// g[k] = |Js N_k^T| for every row k of Z (Js d x n, row-major); returns the
// largest. Rows come in pairs (nu, -nu) and negation is exact, so the pair's
// second row has the first's value, bit for bit: computed once (maps). NN > 0
// fixes n at compile time (unrolled loops for the common fingers).
template <int NN>
double row_image_norms(const ZonoH &Z, const double *Js, int d, int n_rt, double *g) {
    const int n = NN > 0 ? NN : n_rt;
    double gmax = 0.0;
    for (int k = 0; k < Z.rows(); k += 2) {
        const double *nu = Z.N.data() + size_t(k) * n;
        double sum = 0.0;
        for (int r = 0; r < d; ++r) {
            double x = 0.0;
            for (int c = 0; c < n; ++c) x += Js[r * n + c] * nu[c];
            sum += x * x;
        }
        g[k] = g[k + 1] = std::sqrt(sum);
        gmax = std::max(gmax, g[k]);
    }
    return gmax;
}

// g: scratch of Z.rows() doubles (the caller's, so maps allocate nothing).
OriginInfo origin_info(const ZonoH &Z, const CMap &J, const tendon_settings &st, double *g) {
    OriginInfo o;
    const double rank_tol = st.rank_tol, tol = st.vertex_tol * Z.scale;
    // |J N_k^T| on J scaled by a power of two (exact): the squares of a J of
    // 1e-200 underflowed to 0 and every row looked constraint-free (f_a inf).
    const int d = int(J.rows()), n = int(J.cols());
    double Js[kMaxJoints * kMaxJoints];  // d <= n <= kMaxJoints
    const Pow2 up(scale_to_unit(J.data(), d * n, Js));
    const double gmax = n == 3   ? row_image_norms<3>(Z, Js, d, n, g)
                        : n == 4 ? row_image_norms<4>(Z, Js, d, n, g)
                                 : row_image_norms<0>(Z, Js, d, n, g);
    double bmin = kInf;
    for (int k = 0; k < Z.rows(); k += 2) {
        const double b0 = Z.b[k], b1 = Z.b[k + 1];
        if (!(g[k] > rank_tol * gmax)) {
            if (b0 < -tol || b1 < -tol) o.empty = true;
            continue;
        }
        const double b = std::min(b0, b1);
        bmin = std::min(bmin, b);
        // Rounded division by the pair's common g > 0 is monotone in the
        // offset: the smaller offset's quotient is the smaller, bit for bit.
        o.f_a = std::min(o.f_a, b / up(g[k]));
    }
    if (o.empty || bmin < -tol) {
        o.origin = TENDON_ORIGIN_EXTERIOR;
        o.f_a = 0.0;
    } else if (!(bmin > tol)) {
        o.origin = TENDON_ORIGIN_BOUNDARY;
        o.f_a = 0.0;
    }
    return o;
}

// The velocity side's singularity test: square J by its 1-norm condition
// number, otherwise by singular values. Returns the rank to use.
int force_jacobian_rank(const CMap &J, const tendon_settings &st) {
    const int d = int(J.rows()), n = int(J.cols());
    if (d != n) return numerical_rank(Mat(J), st.rank_tol);
    const Small Js = J;
    const Eigen::PartialPivLU<Small> lu(Js);
    if (basis_ok(Js, lu, st.rank_tol)) return d;
    return std::min(numerical_rank(Mat(J), st.rank_tol), d - 1);
}

void finish(ForcePolytope &F) {
    F.max_norm = 0.0;
    for (int v = 0; v < F.vertices.rows(); ++v) F.max_norm = std::max(F.max_norm, F.vertices.row(v).stableNorm());
    if (F.empty) {
        F.bounded = true;
        F.origin = TENDON_ORIGIN_EXTERIOR;
        F.inscribed_radius = 0.0;
        F.capacity_margin = -kInf;
        return;
    }
    if (F.flat) {
        F.inscribed_radius = 0.0;
        F.capacity_margin = F.origin == TENDON_ORIGIN_EXTERIOR ? -kInf : 0.0;
    } else if (F.bounded) {
        F.capacity_margin = F.offsets.size() ? F.offsets.minCoeff() : 0.0;
    }
    if (!F.bounded) F.max_norm = kInf;
}

// Facet f of F from row k of Z: normal J N_k^T / |.|, offset b_k / |.|.
void facets_from_rows(const ZonoH &Z, const CMap &J, const std::vector<int> &rows, ForcePolytope &F) {
    const int d = int(J.rows());
    F.normals.resize(rows.size(), d);
    F.offsets.resize(rows.size());
    // On J scaled by a power of two (exact): |J N^T|^2 of a J of 1e300 overflowed.
    const double jmax = J.cwiseAbs().maxCoeff();
    const Pow2 down(jmax > 0.0 ? -std::ilogb(jmax) : 0), up(jmax > 0.0 ? std::ilogb(jmax) : 0);
    for (size_t f = 0; f < rows.size(); ++f) {
        double len2 = 0.0;
        for (int r = 0; r < d; ++r) {
            double x = 0.0;
            for (int c = 0; c < J.cols(); ++c) x += down(J(r, c)) * Z.N(rows[f], c);
            F.normals(f, r) = x;
            len2 += x * x;
        }
        const double len = std::sqrt(len2);
        F.normals.row(f) /= len;
        F.offsets[f] = Z.b[rows[f]] / up(len);
    }
}

void square_case(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, const ZonoH &Z,
                 const tendon_settings &st, ForcePolytope &F) {
    RowMat T;
    zonotope_vertices(A, lo, hi, Z, st, T, F.tensions);
    // Z is full-dimensional, so it has vertices; none means the face test
    // could not resolve them (tension ranges far apart in size, found by
    // fuzzing: t_max 1.9e-301 beside 5).
    if (T.rows() == 0)
        fail(TENDON_E_NUMERICAL,
             "force polytope: no tension corner is resolved as a vertex (tension ranges too far apart)");
    const Small Jt = J.transpose();
    const Eigen::PartialPivLU<Small> lu(Jt);
    F.vertices = RowMat(lu.solve(T.transpose()).transpose());
    if (!F.vertices.allFinite()) fail(TENDON_E_NUMERICAL, "a force polytope vertex exceeds the double range");
    F.affine_dim = F.dim;
    const double tol = st.vertex_tol * Z.scale;
    std::vector<int> rows(Z.rows());
    F.facets.resize(Z.rows());
    for (int k = 0; k < Z.rows(); ++k) {
        std::vector<int> &tight = F.facets[k];
        tight.reserve(T.rows());
        for (int v = 0; v < T.rows(); ++v)
            if (std::abs(row_dot(Z.N, k, T.data() + size_t(v) * T.cols()) - Z.b[k]) <= tol) tight.push_back(v);
        rows[k] = k;
    }
    facets_from_rows(Z, J, rows, F);
    check_tensions(A, lo, hi, T, F.tensions, Z.scale);
}

RowMat zono_rows(const ZonoH &Z) { return Z.N.topRows(Z.rows()); }

void slice_case(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi, const ZonoH &Z,
                const tendon_settings &st, ForcePolytope &F) {
    const RowMat G = zono_rows(Z) * J.transpose();
    const Vec b = Eigen::Map<const Vec>(Z.b.data(), Z.rows());
    HPoly P = hpolytope(G, b, st.vertex_tol * Z.scale, st);
    F.empty = P.empty;
    F.flat = P.flat;
    F.affine_dim = P.affine_dim;
    F.vertices = P.V;
    F.facets = P.facets;
    facets_from_rows(Z, J, P.facet_rows, F);
    const RowMat T = P.V * J;  // rows tau = J^T f
    F.tensions.resize(P.V.rows(), A.rows());
    for (int v = 0; v < P.V.rows(); ++v)
        F.tensions.row(v) = vertex_tensions(A, lo, hi, Z, T.row(v).transpose(), st).transpose();
    check_tensions(A, lo, hi, T, F.tensions, Z.scale);
}

// rank J = r < d: F = { U_r y + z : z in null(J^T), (N V_r S_r) y <= b }.
void singular_case(const CMap &J, const ZonoH &Z, int r, const tendon_settings &st, ForcePolytope &F) {
    F.bounded = false;
    F.affine_dim = F.dim;
    if (r == 0) {  // J = 0: F = R^d or empty
        F.empty = *std::min_element(Z.b.begin(), Z.b.end()) < -st.vertex_tol * Z.scale;
        if (!F.empty) F.capacity_margin = kInf;
        return;
    }
    Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeThinV);
    const Mat VS = svd.matrixV().leftCols(r) * svd.singularValues().head(r).asDiagonal();
    const RowMat G = zono_rows(Z) * VS;
    const Vec b = Eigen::Map<const Vec>(Z.b.data(), Z.rows());
    HPoly P = hpolytope(G, b, st.vertex_tol * Z.scale, st);
    F.empty = P.empty;
    F.flat = P.flat;
    if (P.empty) F.affine_dim = -1;
    else F.affine_dim = P.affine_dim + F.dim - r;
    if (P.empty || P.flat) return;
    // Margins of the bounded set in range(J): the facets' distances.
    double margin = kInf;
    for (int k : P.facet_rows) margin = std::min(margin, b[k] / G.row(k).norm());
    F.capacity_margin = margin;
}

void require_force_exponent(int k) {
    if (k < -1000 || k > 1000)
        fail(TENDON_E_NUMERICAL,
             format("force polytope: the force scale max|A| max(t_max) / max|J| = 2^%d is outside "
                    "the double range; express A, J or the tension limits in other units",
                    k));
}

// F(A, J, [lo, hi]) = 2^(ea + et - ej) F(A 2^-ea, J 2^-ej, [lo, hi] 2^-et),
// with tensions 2^et: exact in binary, and on unit-size data no row norm,
// support value or cofactor under- or overflows (an A of 1e-170 squares to
// zero and would seem to have no generators at all).
struct UnitScaled {
    int ea, ej, et;
    RowMat A, J;
    Vec lo, hi;
    UnitScaled(const CMap &A_, const CMap &J_, const Vec &lo_, const Vec &hi_)
        : ea(pow2_exponent(A_)), ej(pow2_exponent(J_)), et(pow2_exponent(hi_.transpose())),
          A(A_.unaryExpr(Pow2(-ea))), J(J_.unaryExpr(Pow2(-ej))), lo(lo_.unaryExpr(Pow2(-et))),
          hi(hi_.unaryExpr(Pow2(-et))) {}
    // Forces of the unit problem are of order one: beyond 2^+-1000 the
    // caller's forces leave the normal double range (a tension of 1e-300 N
    // through a J of 1e180 gives 1e-480 N, which rounds to zero).
    void require_representable() const { require_force_exponent(force_exponent()); }
    CMap Am() const { return CMap(A.data(), A.rows(), A.cols()); }
    CMap Jm() const { return CMap(J.data(), J.rows(), J.cols()); }
    int force_exponent() const { return ea + et - ej; }
};

// A force (or force-set measure) back in the caller's units; one that leaves
// the double range is refused rather than returned as inf.
double force_in_units(double f, const Pow2 &up) {
    const double v = up(f);
    if (std::isfinite(f) && !std::isfinite(v))
        fail(TENDON_E_NUMERICAL,
             "force polytope: tip forces exceed the double range (express A, J or the tension "
             "limits in other units)");
    return v;
}

// The same for a measure of the whole set (its largest vertex, f_a): one
// that the scaling takes from non-zero to below the normal range (the force
// scale max|A| max(t_max) / max|J| can be in range while the set is not,
// e.g. the long row of A with the tiny limit) would come back as 0, the
// vertices as the origin. Refused, as beyond the range.
double force_measure_in_units(double f, const Pow2 &up) {
    const double v = force_in_units(f, up);
    if (f != 0.0 && !(std::abs(v) >= DBL_MIN))
        fail(TENDON_E_NUMERICAL,
             format("force polytope: tip forces fall below the double range (about 2^%d); express "
                    "A, J or the tension limits in other units",
                    std::ilogb(f) + up.e));
    return v;
}

// Clamped to the caller's limits: scaling a subnormal limit is not exact, a
// tension at its limit in the unit problem may round just outside it.
void scale_back(const UnitScaled &u, const Vec &lo, const Vec &hi, ForcePolytope &F) {
    const Pow2 up(u.force_exponent()), tension(u.et);
    F.vertices = F.vertices.unaryExpr([&](double v) { return force_in_units(v, up); });
    F.offsets = F.offsets.unaryExpr([&](double v) { return force_in_units(v, up); });
    for (int v = 0; v < F.tensions.rows(); ++v)
        for (int i = 0; i < F.tensions.cols(); ++i)
            F.tensions(v, i) = std::clamp(tension(F.tensions(v, i)), lo[i], hi[i]);
    F.inscribed_radius = force_in_units(F.inscribed_radius, up);
    F.max_norm = force_measure_in_units(F.max_norm, up);
    F.capacity_margin = force_in_units(F.capacity_margin, up);
}

ForcePolytope unit_force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                                  const tendon_settings &st) {
    const int d = int(J.rows());
    const int r = force_jacobian_rank(J, st);
    // Refused before Z's C(m, n-1) subsets are spent on a request the
    // corner enumeration cannot answer.
    if (r == d && d == int(A.cols())) {
        const int q = int(corner_generators(A).size()), n = int(A.cols());
        require_corners_within(q, 2.0 * binomial(q, n - 1), n, st);
    }
    const ZonoH Z = zonotope_facets(A, lo, hi, st);
    ForcePolytope F;
    F.dim = d;
    std::vector<double> g(Z.rows());
    const OriginInfo o = origin_info(Z, J, st, g.data());
    F.origin = o.origin;
    F.inscribed_radius = o.f_a;
    if (r < d) singular_case(J, Z, r, st, F);
    else if (d == int(A.cols())) square_case(A, J, lo, hi, Z, st, F);
    else slice_case(A, J, lo, hi, Z, st, F);
    finish(F);
    return F;
}

void require_supported_joints(const CMap &A) {
    if (A.cols() > kMaxJoints)
        fail(TENDON_E_DIMENSION,
             format("force polytope: n = %d joints, at most %d supported", int(A.cols()), kMaxJoints));
}

}  // namespace

ForcePolytope force_polytope(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                             const tendon_settings &st) {
    require_supported_joints(A);
    const UnitScaled u(A, J, lo, hi);
    u.require_representable();
    ForcePolytope F = unit_force_polytope(u.Am(), u.Jm(), u.lo, u.hi, st);
    scale_back(u, lo, hi, F);
    return F;
}

// f_a as two halves, the design's (once) and the configuration's (per J),
// so a map and a single call run the same operations: A and the limits are
// scaled by 2^-ea and 2^-et, J by 2^-ej, exactly as UnitScaled does.
ForceDesign force_design(const CMap &A, const Vec &lo, const Vec &hi, const tendon_settings &st) {
    require_supported_joints(A);
    ForceDesign D;
    D.ea = pow2_exponent(A);
    D.et = pow2_exponent(hi.transpose());
    const RowMat As = A.unaryExpr(Pow2(-D.ea));
    const Vec los = lo.unaryExpr(Pow2(-D.et)), his = hi.unaryExpr(Pow2(-D.et));
    D.Z = zonotope_facets(CMap(As.data(), As.rows(), As.cols()), los, his, st);
    return D;
}

int force_design_work_size(const ForceDesign &D, int d, int n) { return d * n + D.Z.rows(); }

double dexterous_force_at(const ForceDesign &D, const CMap &J, const tendon_settings &st,
                          double *work, int *origin) {
    const int d = int(J.rows()), n = int(J.cols());
    double *Js = work;
    const int ej = scale_to_unit(J.data(), d * n, Js);
    require_force_exponent(D.ea + D.et - ej);
    const OriginInfo o = origin_info(D.Z, CMap(Js, d, n), st, work + d * n);
    if (origin) *origin = o.origin;
    return force_measure_in_units(o.f_a, Pow2(D.ea + D.et - ej));
}

double dexterous_force(const CMap &A, const CMap &J, const Vec &lo, const Vec &hi,
                       const tendon_settings &st, int *origin) {
    require_supported_joints(A);
    // The force scale is refused before the zonotope is built, as force_polytope does.
    require_force_exponent(pow2_exponent(A) + pow2_exponent(hi.transpose()) - pow2_exponent(J));
    const ForceDesign D = force_design(A, lo, hi, st);
    std::vector<double> work(force_design_work_size(D, int(J.rows()), int(J.cols())));
    return dexterous_force_at(D, J, st, work.data(), origin);
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_force_polytope(int m, int n, const double *A, int d, const double *J,
                                     const double *t_min, const double *t_max,
                                     const tendon_settings *settings, tendon_force_set *out,
                                     tendon_error *err) {
    return guard(err, [&] {
        require_ptr(out, "out");
        checked_inputs(
            m, n, A, d, J, Limits::tension, t_min, t_max, settings, [] {},
            [&](const CheckedInputs &in) { write_polytope(force_polytope(in.A, in.J, in.lo, in.hi, in.st), m, out); });
    });
}

TENDON_API int tendon_dexterous_force(int m, int n, const double *A, int d, const double *J,
                                      const double *t_min, const double *t_max,
                                      const tendon_settings *settings, double *f_a, int *origin,
                                      tendon_error *err) {
    return guard(err, [&] {
        require_ptr(f_a, "f_a");
        checked_inputs(
            m, n, A, d, J, Limits::tension, t_min, t_max, settings, [] {},
            [&](const CheckedInputs &in) { *f_a = dexterous_force(in.A, in.J, in.lo, in.hi, in.st, origin); });
    });
}

// The force ellipsoid is the polar of the velocity ellipsoid of (W A, J):
// S = J ((WA)^T (WA))^-1 J^T is the same matrix, its semi-axes are the
// reciprocals along the same axes.
TENDON_API int tendon_force_ellipsoid(int m, int n, const double *A, int d, const double *J,
                                      const double *weights, const tendon_settings *settings,
                                      double *radii, double *axes, double *shape,
                                      tendon_ellipsoid_summary *summary, tendon_error *err) {
    return guard(err, [&] {
        check_A_J(m, n, A, d, J);
        const tendon_settings st = settings_or_default(settings);
        RowMat WA = CMap(A, m, n);
        if (weights) {
            require_finite(weights, m, "weights");
            for (int i = 0; i < m; ++i) {
                if (!(weights[i] > 0.0))
                    fail(TENDON_E_INVALID_ARGUMENT,
                         format("tension scale weights[%d] = %g must be > 0", i, weights[i]));
                WA.row(i) *= weights[i];
            }
            if (!WA.allFinite())
                fail(TENDON_E_NUMERICAL,
                     "force ellipsoid: weights x A exceeds the double range; express the tension "
                     "scales in other units");
        }
        const CMap WAm(WA.data(), m, n), Jm(J, d, n);
        require_rank(WAm, st.rank_tol);
        const EllipsoidResult e = velocity_ellipsoid(WAm, Jm, st);
        const double inf = std::numeric_limits<double>::infinity();
        Vec r(d);
        Mat ax(d, d);
        for (int k = 0; k < d; ++k) {  // ascending velocity radii = descending force radii
            const int src = d - 1 - k;
            r[k] = src < e.rank ? 1.0 / e.radii[src] : inf;
            ax.col(k) = e.axes.col(src);
        }
        if (radii) std::copy(r.data(), r.data() + d, radii);
        if (axes) MMap(axes, d, d) = ax;
        if (shape) MMap(shape, d, d) = e.shape;
        if (summary) {
            const bool full = e.rank == d;
            const double vol = full ? std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0) * r.prod() : inf;
            *summary = tendon_ellipsoid_summary{e.rank, vol, full ? r[0] / r[d - 1] : inf};
        }
    });
}

}  // extern "C"
