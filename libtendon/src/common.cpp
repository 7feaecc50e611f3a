// Status strings, version, settings, and the input checks of common.hpp.
#include "common.hpp"

#include <algorithm>
#include <climits>

#include "version.h"

#include <cstdarg>
#include <limits>

namespace tendon {

std::string format(const char *fmt, ...) {
    char buf[TENDON_MESSAGE_SIZE];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return buf;
}

void fail(int code, const std::string &msg) { throw Error(code, msg); }

int report(tendon_error *err, int code, const char *msg) {
    if (err) {
        err->code = code;
        std::snprintf(err->message, sizeof err->message, "%s", msg ? msg : "");
    }
    return code;
}

void require_ptr(const void *p, const char *name) {
    if (!p) fail(TENDON_E_NULL_ARGUMENT, format("%s is NULL", name));
}

// Sizes are capped so that m*n products and subset counts stay far from int
// overflow; fingers have a handful of joints and tendons.
static constexpr int kMaxSize = 64;

void require_dims(int m, int n) {
    if (n < 1 || n > kMaxSize)
        fail(TENDON_E_DIMENSION, format("number of joints n = %d must be in 1..%d", n, kMaxSize));
    if (m < 1 || m > kMaxSize)
        fail(TENDON_E_DIMENSION, format("number of tendons m = %d must be in 1..%d", m, kMaxSize));
}

void require_task_dim(int d, int n) {
    if (d < 1 || d > n)
        fail(TENDON_E_DIMENSION,
             format("Jacobian has %d rows but must have 1..n = %d rows (one per task direction)", d, n));
}

void require_finite(const double *x, int count, const char *name, int cols) {
    for (int k = 0; k < count; ++k) {
        if (!std::isfinite(x[k])) {
            if (cols > 0)
                fail(TENDON_E_NOT_FINITE, format("%s[%d][%d] = %g is not finite", name, k / cols,
                                                 k % cols, x[k]));
            fail(TENDON_E_NOT_FINITE, format("%s[%d] = %g is not finite", name, k, x[k]));
        }
    }
}

void read_limits(int m, const double *s_min, const double *s_max, Vec &lo, Vec &hi) {
    require_ptr(s_max, "s_max");
    require_finite(s_max, m, "s_max");
    if (s_min) require_finite(s_min, m, "s_min");
    lo.resize(m);
    hi.resize(m);
    for (int i = 0; i < m; ++i) {
        hi[i] = s_max[i];
        lo[i] = s_min ? s_min[i] : -s_max[i];
        // Without s_min the only limit given is s_max: name it, not the s_min
        // the caller never wrote.
        if (!s_min && !(hi[i] > 0.0))
            fail(TENDON_E_LIMITS,
                 format("tendon speed limit s_max[%d] = %g must be > 0 (no s_min given: the limits "
                        "are [-s_max, s_max])",
                        i, hi[i]));
        if (!(lo[i] < hi[i]))
            fail(TENDON_E_LIMITS,
                 format("tendon speed limit s_min[%d] = %g must be < s_max[%d] = %g", i, lo[i], i, hi[i]));
        // Standing still is always allowed: the limit interval contains 0.
        if (lo[i] > 0.0 || hi[i] < 0.0)
            fail(TENDON_E_LIMITS,
                 format("tendon speed limits [%g, %g] of tendon %d must contain 0", lo[i], hi[i], i));
    }
}

namespace {
template <int N>
Vec fixed_singular_values(const Eigen::Ref<const Mat> &M) {
    const Eigen::Matrix<double, N, N> F = M;
    return Eigen::JacobiSVD<Eigen::Matrix<double, N, N>>(F).singularValues();
}
}  // namespace

Vec singular_values(const Eigen::Ref<const Mat> &M) {
    // A tall matrix has the singular values of the R of its QR (Householder
    // QR is backward stable), which is square: the fixed-size path below
    // applies to every structure matrix of a finger with up to 4 joints.
    if (M.rows() > M.cols()) {
        const Eigen::HouseholderQR<Mat> qr(M);
        const Mat R = qr.matrixQR().topRows(M.cols()).triangularView<Eigen::Upper>();
        return singular_values(R);
    }
    if (M.rows() < M.cols()) return singular_values(M.transpose());
    if (M.rows() == M.cols()) {
        switch (M.rows()) {
            case 2: return fixed_singular_values<2>(M);
            case 3: return fixed_singular_values<3>(M);
            case 4: return fixed_singular_values<4>(M);
            default: break;
        }
    }
    return Eigen::JacobiSVD<Mat>(M).singularValues();
}

int pow2_exponent(const Eigen::Ref<const RowMat> &M) {
    const double big = M.size() ? M.cwiseAbs().maxCoeff() : 0.0;
    return big > 0.0 ? exponent_of(big) : 0;
}

Mat scaled_by_power_of_two(const Eigen::Ref<const Mat> &M, int e) {
    return M.unaryExpr(Pow2(-e));
}

int numerical_rank(const Eigen::Ref<const Mat> &M, double rank_tol) {
    if (M.size() == 0) return 0;
    const Vec s = singular_values(M);
    if (s.size() == 0 || !(s[0] > 0.0)) return 0;
    int r = 0;
    for (int i = 0; i < s.size(); ++i)
        if (s[i] > rank_tol * s[0]) ++r;
    return r;
}

Equilibration equilibrate(const CMap &A) {
    const int m = int(A.rows()), n = int(A.cols());
    Equilibration q{std::vector<int>(m, 0), std::vector<int>(n, 0), Mat()};
    Eigen::MatrixXi E(m, n);
    int lo = INT_MAX, hi = INT_MIN;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
            E(i, j) = A(i, j) != 0.0 ? exponent_of(A(i, j)) : INT_MIN;
            if (A(i, j) != 0.0) lo = std::min(lo, E(i, j)), hi = std::max(hi, E(i, j));
        }
    if (hi == INT_MIN || hi - lo <= 8) {
        std::fill(q.row.begin(), q.row.end(), hi == INT_MIN ? 0 : -hi);
        q.scaled = scaled_by_power_of_two(A, pow2_exponent(A));
        return q;
    }
    // Each sweep halves every row's and column's log2 distance from 1; the
    // exponents span at most 2200, so 64 sweeps are far more than enough.
    auto sweep = [&](bool rows) {
        bool moved = false;
        for (int a = 0; a < (rows ? m : n); ++a) {
            int top = INT_MIN;
            for (int b = 0; b < (rows ? n : m); ++b) {
                const int i = rows ? a : b, j = rows ? b : a;
                if (E(i, j) != INT_MIN) top = std::max(top, E(i, j) + q.row[i] + q.col[j]);
            }
            if (top == INT_MIN || top / 2 == 0) continue;
            (rows ? q.row[a] : q.col[a]) -= top / 2;
            moved = true;
        }
        return moved;
    };
    for (int it = 0; it < 64; ++it)
        if (!(sweep(true) | sweep(false))) break;
    q.scaled.resize(m, n);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) q.scaled(i, j) = std::ldexp(A(i, j), q.row[i] + q.col[j]);
    return q;
}

// A with each column scaled by a power of two to a largest |entry| in [1, 2):
// {t : A^T t = 0} is unchanged (scaling column j scales equation j), so the
// tension vector found is A's own. Rows are left as they are: scaling them
// scales the tensions, and a tendon whose tension is 2^-500 of the others'
// would come back from a scaled null vector as rounding error.
namespace {
// Whether equilibrate kept one power of two for all of A (entries within 2^8).
bool one_power_of_two(const Equilibration &eq) {
    return std::all_of(eq.col.begin(), eq.col.end(), [](int c) { return c == 0; }) &&
           std::all_of(eq.row.begin(), eq.row.end(), [&](int r) { return r == eq.row[0]; });
}
}  // namespace

Mat columns_equilibrated(const CMap &A, const Equilibration &eq) {
    if (one_power_of_two(eq)) return eq.scaled;  // as for every design
    Mat M(A.rows(), A.cols());
    for (int j = 0; j < A.cols(); ++j) {
        const int e = pow2_exponent(A.col(j).transpose());
        for (int i = 0; i < A.rows(); ++i) M(i, j) = std::ldexp(A(i, j), -e);
    }
    return M;
}

int structure_rank(const CMap &A, double rank_tol) {
    // Singular values relative to the largest: a rank-revealing QR can pass a
    // cond 2e13 A that the SVD calls rank-deficient at rank_tol 1e-13, and
    // the polytope then finds no basis well enough conditioned for a vertex.
    // Equilibrated by powers of two (exact) first: entries of 1e300 overflow
    // the Householder norms and 1e-300 underflow them.
    // The larger of the ranks of A equilibrated by rows and columns and by
    // columns alone: row equilibration can round an entry negligible beside
    // its row and column into the denormals and lose rank, column scaling
    // alone cannot see rows of very different sizes; each estimate is at most
    // the rank (up to rank_tol), so the larger is kept. Entries within 2^8:
    // both are A over one power of two.
    const Equilibration eq = equilibrate(A);
    const int r = numerical_rank(eq.scaled, rank_tol);
    if (one_power_of_two(eq)) return r;
    return std::max(r, numerical_rank(columns_equilibrated(A, eq), rank_tol));
}

void require_rank(const CMap &A, double rank_tol) {
    // The velocity, force and ellipsoid computations work on A over one power
    // of two, so they need full rank there, not only once rows and columns
    // are rescaled (a column of 1e308 beside entries of 1 has rank n, but on
    // one scale the other columns sit below rank_tol and the ellipsoid is flat).
    const int n = int(A.cols());
    if (numerical_rank(scaled_by_power_of_two(A, pow2_exponent(A)), rank_tol) >= n) return;
    const int r = structure_rank(A, rank_tol);
    if (r < n)
        fail(TENDON_E_RANK_DEFICIENT,
             format("structure matrix A (%dx%d) has rank %d < n = %d: some joint motions leave every "
                    "tendon still",
                    int(A.rows()), n, r, n));
    int big = 0, small = -1;
    for (int e = 0; e < A.size(); ++e) {
        const double a = std::abs(A.data()[e]);
        if (a > std::abs(A.data()[big])) big = e;
        if (a > 0.0 && (small < 0 || a < std::abs(A.data()[small]))) small = e;
    }
    fail(TENDON_E_RANK_DEFICIENT,
         format("structure matrix A (%dx%d) has rank %d only with its rows and columns rescaled: "
                "A[%d][%d] = %g and A[%d][%d] = %g are too far apart for rank_tol = %g on one scale; "
                "give A in units that keep its radii comparable",
                int(A.rows()), n, n, big / n, big % n, A.data()[big], small / n, small % n,
                A.data()[small], rank_tol));
}

bool next_combination(std::vector<int> &idx, int n) {
    const int k = int(idx.size());
    if (k > n) return false;  // no k-subset exists
    int i = k - 1;
    while (i >= 0 && idx[i] == n - k + i) --i;
    if (i < 0) return false;
    ++idx[i];
    for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
    return true;
}

double binomial(int n, int k) {
    if (k < 0 || k > n) return 0.0;
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

tendon_settings settings_or_default(const tendon_settings *s) {
    tendon_settings d;
    tendon_settings_default(&d);
    if (!s) return d;
    auto positive = [](double v, const char *name) {
        if (!(std::isfinite(v) && v > 0.0))
            fail(TENDON_E_INVALID_ARGUMENT, format("settings.%s = %g must be finite and > 0", name, v));
    };
    // rank_tol and vertex_tol are relative: below machine epsilon they cannot
    // be resolved (a denormal rank_tol lets a rank-1 A through and the
    // ellipsoid/isotropy come back NaN), and at 1 or more every matrix has
    // rank 0 (any vector would pass as a "tension vector" with A^T t != 0).
    auto relative = [](double v, const char *name) {
        const double eps = std::numeric_limits<double>::epsilon();
        if (!(std::isfinite(v) && v >= eps && v < 1.0))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("settings.%s = %g must be a relative tolerance in [%g, 1)", name, v, eps));
    };
    relative(s->rank_tol, "rank_tol");
    relative(s->vertex_tol, "vertex_tol");
    // The isotropy residual lies in [0, 1] (c = 0 already gives 1), so a
    // tolerance of 1 or more would call every finger isotropic.
    if (!(std::isfinite(s->isotropy_tol) && s->isotropy_tol > 0.0 && s->isotropy_tol < 1.0))
        fail(TENDON_E_INVALID_ARGUMENT,
             format("settings.isotropy_tol = %g must be in (0, 1)", s->isotropy_tol));
    positive(s->max_combinations, "max_combinations");
    return *s;
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API const char *tendon_status_string(int code) {
    switch (code) {
        case TENDON_OK: return "ok";
        case TENDON_E_NULL_ARGUMENT: return "null argument";
        case TENDON_E_DIMENSION: return "dimension error";
        case TENDON_E_NOT_FINITE: return "non-finite input";
        case TENDON_E_LIMITS: return "invalid limits";
        case TENDON_E_RANK_DEFICIENT: return "rank-deficient structure matrix";
        case TENDON_E_SINGULAR_SUBSET: return "singular independent tendon set";
        case TENDON_E_INVALID_ARGUMENT: return "invalid argument";
        case TENDON_E_BUFFER_TOO_SMALL: return "buffer too small";
        case TENDON_E_NUMERICAL: return "numerical failure";
        case TENDON_E_TOO_LARGE: return "problem too large";
        case TENDON_E_OPTIMIZER: return "optimiser failure";
        case TENDON_E_OUT_OF_MEMORY: return "out of memory";
        case TENDON_E_INTERNAL: return "internal error";
        default: return "unknown status";
    }
}

TENDON_API const char *tendon_version(void) { return TENDON_VERSION_STRING; }

TENDON_API void tendon_settings_default(tendon_settings *s) {
    if (!s) return;
    s->rank_tol = 1e-13;
    s->vertex_tol = 1e-9;
    s->isotropy_tol = 1e-9;
    s->max_combinations = 2e7;
}

}  // extern "C"
