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
