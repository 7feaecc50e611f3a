// Posture maps: the dexterity and force measures over k configurations whose
// structure matrix changes with the posture as well as the Jacobian (a
// MuJoCo finger's spatial tendons: A_i = -dL/dq at q_i). The caller evaluates
// A_i and J_i (the C core never links a physics engine); this file checks the
// stacks and runs, per configuration, the very routines behind the
// per-configuration C calls, so each value equals tendon_dexterous_velocity,
// tendon_velocity_ellipsoid, tendon_isotropy and tendon_dexterous_force on
// (A_i, J_i) bit for bit. Unlike the constant-A maps nothing is
// design-fixed: the rank test, the redundant v_a data (d < n), the QR of
// A_i and the facets of A_i^T [t_min, t_max] are built per configuration.
#include "ellipsoid.hpp"
#include "force.hpp"
#include "polytope.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <thread>

namespace tendon {

namespace {

struct PostureJob {
    int m, n, d;
    const double *A, *J;  // k x m x n and k x d x n, row-major
    Vec s_lo, s_hi, t_lo, t_hi;
    tendon_settings st;
    double *v_a, *volume, *condition, *residual, *f_a;
};

// The first non-finite entry of configuration i's matrix M (rows x cols), as
// the single calls name it, with the configuration index in front.
void require_finite_at(long i, const double *M, int rows, int cols, const char *name) {
    for (int e = 0; e < rows * cols; ++e)
        if (!std::isfinite(M[e]))
            fail(TENDON_E_NOT_FINITE, format("configuration %ld: %s[%d][%d] = %g is not finite", i,
                                             name, e / cols, e % cols, M[e]));
}

// Every measure of configuration i into the job's outputs.
void posture_measures(const PostureJob &job, long i) {
    const int m = job.m, n = job.n, d = job.d;
    const CMap Am(job.A + i * long(m) * n, m, n), Jm(job.J + i * long(d) * n, d, n);
    require_rank(Am, job.st.rank_tol);
    if (job.v_a) job.v_a[i] = dexterous_velocity(Am, Jm, job.s_lo, job.s_hi, job.st, nullptr);
    const bool ellipsoid = job.volume || job.condition, iso = job.residual != nullptr;
    if (ellipsoid || iso) {
        const EllipsoidMeasures e = ellipsoid_measures(ellipsoid_design(Am), Jm, job.st, ellipsoid, iso);
        if (job.volume) job.volume[i] = e.volume;
        if (job.condition) job.condition[i] = e.condition;
        if (job.residual) job.residual[i] = e.residual;
    }
    if (job.f_a) job.f_a[i] = dexterous_force(Am, Jm, job.t_lo, job.t_hi, job.st, nullptr);
}

// Configurations [begin, end); a failure names its configuration and stops
// the range there, so the lowest failing index of the range is reported.
void posture_range(const PostureJob &job, long begin, long end) {
    for (long i = begin; i < end; ++i) {
        try {
            posture_measures(job, i);
        } catch (const Error &e) {
            fail(e.code, format("configuration %ld: %s", i, e.what()));
        }
    }
}

// [0, k) in contiguous ranges on nt threads. The failure of the lowest range
// is rethrown: with ranges in index order it is the lowest failing
// configuration, the one a single thread reports.
void run_posture_ranges(const PostureJob &job, long k, int threads) {
    int nt = threads == 0 ? int(std::max(1u, std::thread::hardware_concurrency())) : threads;
    nt = int(std::min<long>(nt, k));
    if (nt <= 1) return posture_range(job, 0, k);
    std::vector<std::exception_ptr> failure(nt);
    std::vector<std::thread> pool;
    pool.reserve(nt);
    try {
        for (int t = 0; t < nt; ++t)
            pool.emplace_back([&job, &failure, t, k, nt] {
                try {
                    posture_range(job, k * t / nt, k * (t + 1) / nt);
                } catch (...) {
                    failure[t] = std::current_exception();
                }
            });
    } catch (...) {
        for (auto &th : pool) th.join();  // a thread could not start: join the others first
        throw;
    }
    for (auto &th : pool) th.join();
    for (auto &f : failure)
        if (f) std::rethrow_exception(f);
}

// Sizes, pointers, thread count and the finiteness of every A_i and J_i.
void check_posture_inputs(int m, int n, int d, int k, const double *A, const double *J,
                          int threads) {
    require_dims(m, n);
    require_task_dim(d, n);
    if (k < 0) fail(TENDON_E_DIMENSION, format("number of configurations k = %d must be >= 0", k));
    if (threads < 0 || threads > 256)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("threads = %d must be in 0..256 (0 = one per hardware core)", threads));
    if (k > std::numeric_limits<int>::max() / (m * n))
        fail(TENDON_E_DIMENSION,
             format("k = %d configurations of a %dx%d structure matrix exceed the int range", k, m, n));
    if (k == 0) return;
    require_ptr(A, "A");
    require_ptr(J, "J");
    for (long i = 0; i < k; ++i) {
        require_finite_at(i, A + i * long(m) * n, m, n, "A");
        require_finite_at(i, J + i * long(d) * n, d, n, "J");
    }
}

}  // namespace

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_posture_map(int m, int n, int d, int k, const double *A, const double *J,
                                  const double *s_min, const double *s_max, const double *t_min,
                                  const double *t_max, int threads, const tendon_settings *settings,
                                  double *v_a, double *volume, double *condition,
                                  double *isotropy_residual, double *f_a, tendon_error *err) {
    return guard(err, [&] {
        check_posture_inputs(m, n, d, k, A, J, threads);
        PostureJob job{m, n, d, A, J, {}, {}, {}, {}, settings_or_default(settings),
                       v_a, volume, condition, isotropy_residual, f_a};
        if (v_a) read_limits(m, s_min, s_max, job.s_lo, job.s_hi);
        if (f_a) read_tension_limits(m, t_min, t_max, job.t_lo, job.t_hi);
        if (k > 0) run_posture_ranges(job, k, threads);
    });
}

}  // extern "C"
