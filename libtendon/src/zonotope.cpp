// Z = A^T [lo, hi] (zonotope.hpp): Z is full-dimensional as A has rank n, and
// its facets are exactly the hyperplanes spanned by n-1 linearly independent
// generators a_i; its vertices are tension corners, found among all 2^q or
// on the facets (2^(n-1) corners each).
#include "zonotope.hpp"

#include "buckets.hpp"
#include "small_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace tendon {

namespace {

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
    void index_row(const ZonoH &Z, int k) {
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

// Corners visited for q generators and (up to) k facets of Z in R^n: all 2^q,
// or 2^(n-1) per facet when that is fewer (corners_from_facets).
double corners_to_visit(int q, double k, int n) { return std::min(std::ldexp(1.0, q), k * std::ldexp(1.0, n - 1)); }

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

}  // namespace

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
        seen.index_row(Z, Z.rows() - 2);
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

void tight_direction(const ZonoH &Z, const Vec &tau, double tol, Vec &w) {
    w.setZero(Z.N.cols());
    for (int k = 0; k < Z.rows(); ++k)
        if (std::abs(row_dot(Z.N, k, tau.data()) - Z.b[k]) <= tol)
            for (int c = 0; c < Z.N.cols(); ++c) w[c] += Z.N(k, c);
}

std::vector<int> corner_generators(const CMap &A) {
    std::vector<int> nz;
    for (int i = 0; i < A.rows(); ++i)
        if (A.row(i).cwiseAbs().maxCoeff() > 0.0) nz.push_back(i);
    return nz;
}

void require_corners_within(int q, double k, int n, const tendon_settings &st) {
    const double count = corners_to_visit(q, k, n);
    if (q > 63 || count > st.max_combinations)
        fail(TENDON_E_TOO_LARGE,
             format("force polytope: %.4g tension corners (2^%d, or 2^%d on each of %.4g facets) "
                    "exceed settings.max_combinations = %g",
                    count, q, n - 1, k, st.max_combinations));
}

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

}  // namespace tendon
