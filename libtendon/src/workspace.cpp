// Workspace maps: v_a, ellipsoid volume and condition number and the
// isotropy residual (tendon_dexterity_map), and the dexterous force f_a
// (tendon_force_map), over k configurations in one call, optionally on several
// threads. Each thread owns its scratch buffers, allocated once before its
// loop; the v_a path then allocates nothing per configuration.
//
// Exactness: every per-configuration quantity is computed by the very routine
// behind the per-configuration C call (square_dexterous_velocity below is the
// square-J path of tendon_dexterous_velocity; velocity_ellipsoid and isotropy
// are those of ellipsoid.cpp), so a map equals those calls bit for bit. A
// 3-joint square finger runs two configurations at a time on the lanes of a
// Pair (lanes.hpp) through the same templates the single calls run on double.
#include "workspace.hpp"

#include "small_lu.hpp"
#include "rank.hpp"
#include "ellipsoid.hpp"
#include "force.hpp"
#include "kinematics.hpp"
#include "lanes.hpp"
#include "polytope.hpp"
#include "redundant.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <thread>

namespace tendon {

namespace {

// ||a J'^-1|| for one row a of A, with a scaled by a power of two first: the
// slow path for rows whose squared norm would over- or underflow. Returns the
// norm of (a / 2^ea) J'^-1 and sets ea; 0 for a zero row.
inline double scaled_row_norm(int n, const double *a, const double *inv, double *row, int &ea) {
    double amax = 0.0;
    for (int l = 0; l < n; ++l) amax = std::max(amax, std::abs(a[l]));
    ea = 0;
    if (!(amax > 0.0)) return 0.0;
    ea = std::ilogb(amax);
    for (int j = 0; j < n; ++j) row[j] = 0.0;
    for (int l = 0; l < n; ++l) {
        const double al = std::ldexp(a[l], -ea);
        for (int j = 0; j < n; ++j) row[j] += al * inv[l * n + j];
    }
    double rr = 0.0;
    for (int j = 0; j < n; ++j) rr += row[j] * row[j];
    return std::sqrt(rr);
}

// The closed form on J = 2^eJ J' (J' the argument, inv = J'^-1):
//   h_i = min(hi_i, -lo_i) / ||A_i J^-1|| = 2^eJ min(hi_i, -lo_i) / ||A_i J'^-1||.
// NN > 0 fixes n at compile time (unrolled loops for the paper's fingers).
template <int NN>
inline double closed_form(int m, int n_rt, const double *A, const double *J, const double *inv,
                          int eJ, const double *lo, const double *hi, double rank_tol, bool *flat,
                          double *row) {
    const int n = NN > 0 ? NN : n_rt;
    if (square_jacobian_singular(n, J, inv, rank_tol)) {
        if (flat) *flat = true;
        return 0.0;
    }
    if (flat) *flat = false;
    double va = std::numeric_limits<double>::infinity();
    // A local row for fixed n keeps it in registers (no aliasing with A or inv).
    double local[NN > 0 ? NN : 1];
    if (NN > 0) row = local;
    for (int i = 0; i < m; ++i) {
        const double *a = A + i * n;
        for (int j = 0; j < n; ++j) row[j] = 0.0;
        for (int l = 0; l < n; ++l) {
            const double al = a[l];
            const double *il = inv + l * n;
            for (int j = 0; j < n; ++j) row[j] += al * il[j];
        }
        double rr = 0.0;
        for (int j = 0; j < n; ++j) rr += row[j] * row[j];
        const double lim = std::min(hi[i], -lo[i]);
        double h;
        if (rr > 0x1p-900 && rr < 0x1p900) {
            h = lim / std::sqrt(rr);
            if (eJ) h = std::ldexp(h, eJ);
        } else {
            int ea = 0;
            const double r = scaled_row_norm(n, a, inv, row, ea);
            if (!(r > 0.0)) continue;  // a zero row constrains nothing
            h = std::ldexp(lim / r, eJ - ea);
        }
        va = std::min(va, h);
    }
    return va;
}

// The common case of the closed form for n = 3 on either lane type of
// lanes.hpp: |J| within 2^-200..2^200, an adjugate determinant clear of the
// rounding level (invert_small's test), a 1-norm condition number below
// 1 / rank_tol (square_jacobian_singular's), every row of A J^-1 of a squared
// norm within 2^-900..2^900 and a finite v_a. False when any lane misses one:
// square_va then decides that configuration by its general code, which covers
// every case. Written once for both lane types, so that the map's two
// configurations per Pair get the bits of the single call.
template <class V>
inline bool square_va3_common(int m, const double *A, const V *J, const double *lo, const double *hi,
                              double rank_tol, V &va) {
    V jmax = lane_abs(J[0]);
    for (int e = 1; e < 9; ++e) jmax = lane_max(jmax, lane_abs(J[e]));
    if (!all_lanes(jmax > 0x1p-200) || !all_lanes(jmax < 0x1p200)) return false;
    const V c00 = J[4] * J[8] - J[5] * J[7], c01 = J[5] * J[6] - J[3] * J[8], c02 = J[3] * J[7] - J[4] * J[6];
    const V det = J[0] * c00 + J[1] * c01 + J[2] * c02;
    const V size = lane_abs(J[0]) * (lane_abs(J[4] * J[8]) + lane_abs(J[5] * J[7])) +
                   lane_abs(J[1]) * (lane_abs(J[5] * J[6]) + lane_abs(J[3] * J[8])) +
                   lane_abs(J[2]) * (lane_abs(J[3] * J[7]) + lane_abs(J[4] * J[6]));
    if (!all_lanes(lane_abs(det) > 0x1p-30 * size)) return false;
    const V r = 1.0 / det;
    const V inv[9] = {c00 * r, (J[2] * J[7] - J[1] * J[8]) * r, (J[1] * J[5] - J[2] * J[4]) * r,
                      c01 * r, (J[0] * J[8] - J[2] * J[6]) * r, (J[2] * J[3] - J[0] * J[5]) * r,
                      c02 * r, (J[1] * J[6] - J[0] * J[7]) * r, (J[0] * J[4] - J[1] * J[3]) * r};
    V nj = lane_abs(J[0]) + lane_abs(J[3]) + lane_abs(J[6]), ni = lane_abs(inv[0]) + lane_abs(inv[3]) + lane_abs(inv[6]);
    for (int j = 1; j < 3; ++j) {
        nj = lane_max(nj, lane_abs(J[j]) + lane_abs(J[3 + j]) + lane_abs(J[6 + j]));
        ni = lane_max(ni, lane_abs(inv[j]) + lane_abs(inv[3 + j]) + lane_abs(inv[6 + j]));
    }
    if (!all_lanes(nj * ni * rank_tol < 1.0)) return false;
    va = splat<V>(std::numeric_limits<double>::infinity());
    for (int i = 0; i < m; ++i) {
        const double *a = A + 3 * i;
        const V x = a[0] * inv[0] + a[1] * inv[3] + a[2] * inv[6];
        const V y = a[0] * inv[1] + a[1] * inv[4] + a[2] * inv[7];
        const V z = a[0] * inv[2] + a[1] * inv[5] + a[2] * inv[8];
        const V rr = x * x + y * y + z * z;
        if (!all_lanes(rr > 0x1p-900) || !all_lanes(rr < 0x1p900)) return false;
        va = lane_min(va, std::min(hi[i], -lo[i]) / lane_sqrt(rr));
    }
    if (!all_lanes(lane_abs(va) < std::numeric_limits<double>::infinity())) return false;
    va = va + 0.0;  // -0 (a zero floor s_min_i = -0 s) reads as 0, as the polytope's radius does
    return true;
}

template <int NN>
double square_va(int m, int n, const double *A, const double *J, const double *lo,
                 const double *hi, double rank_tol, double *work, bool *flat) {
    // For fixed n the inverse lives in a local array, so that it can stay in
    // registers (a pointer into work might alias J); the values are the same.
    double inv_local[NN > 0 ? NN * NN : 1];
    double *inv = NN > 0 ? inv_local : work, *lu = work + n * n, *row = work + 2 * n * n,
           *Js = work + 2 * n * n + n;
    const int nn = NN > 0 ? NN : n;
    if (NN == 3) {
        double va;
        if (square_va3_common(m, A, J, lo, hi, rank_tol, va)) {
            if (flat) *flat = false;
            return va;
        }
    }
    // J of extreme scale (|J| outside 2^-200..2^200) is inverted as J' = J / 2^eJ,
    // a power of two, so the adjugate's products neither overflow nor underflow.
    double jmax = 0.0;
    for (int e = 0; e < nn * nn; ++e) jmax = std::max(jmax, std::abs(J[e]));
    int eJ = 0;
    const double *Jw = J;
    if (!(jmax > 0x1p-200 && jmax < 0x1p200) && jmax > 0.0 && std::isfinite(jmax)) {
        eJ = std::ilogb(jmax);
        for (int e = 0; e < nn * nn; ++e) Js[e] = std::ldexp(J[e], -eJ);
        Jw = Js;
    }
    bool doubtful = false;
    if (!invert_small(nn, Jw, inv, lu, &doubtful) || (doubtful && !invert_gauss_jordan(nn, Jw, inv, lu))) {
        if (flat) *flat = true;
        return 0.0;
    }
    const double va = closed_form<NN>(m, n, A, Jw, inv, eJ, lo, hi, rank_tol, flat, row);
    // Every row of A J^-1 of zero or non-finite norm: impossible for a J that
    // is invertible in floating point, so J is numerically singular in a way
    // the condition test misses (rows of 1e-300 next to 10): the fingertip
    // polytope is flat there, as the polytope path reports.
    if (!std::isfinite(va)) {
        if (flat) *flat = true;
        return 0.0;
    }
    return va + 0.0;  // -0 (a zero floor s_min_i = -0 s) reads as 0, as the polytope's radius does
}

}  // namespace

double square_dexterous_velocity(int m, int n, const double *A, const double *J, const double *lo,
                                 const double *hi, double rank_tol, double *work, bool *flat) {
    switch (n) {
        case 1: return square_va<1>(m, n, A, J, lo, hi, rank_tol, work, flat);
        case 2: return square_va<2>(m, n, A, J, lo, hi, rank_tol, work, flat);
        case 3: return square_va<3>(m, n, A, J, lo, hi, rank_tol, work, flat);
        case 4: return square_va<4>(m, n, A, J, lo, hi, rank_tol, work, flat);
        default: return square_va<0>(m, n, A, J, lo, hi, rank_tol, work, flat);
    }
}

namespace {

// v_a of two configurations of a 3-joint square finger (J0, J1): the common
// case side by side on the lanes of a Pair, any other one by the single call.
void square_va3_pair(int m, const double *A, const double *J0, const double *J1, const double *lo,
                     const double *hi, double rank_tol, double *work, double &va0, double &va1) {
#if TENDON_HAVE_PAIR
    Pair J[9], va;
    for (int e = 0; e < 9; ++e) J[e] = pair_of(J0[e], J1[e]);
    if (square_va3_common(m, A, J, lo, hi, rank_tol, va)) {
        va0 = va[0];
        va1 = va[1];
        return;
    }
#endif
    va0 = square_dexterous_velocity(m, 3, A, J0, lo, hi, rank_tol, work, nullptr);
    va1 = square_dexterous_velocity(m, 3, A, J1, lo, hi, rank_tol, work, nullptr);
}

struct MapJob {
    const tendon_kinematics *kin;
    int m, n, d;
    const double *A;
    const Vec *lo, *hi;
    const double *Q;
    tendon_settings st;
    double *v_a, *volume, *condition, *residual;
    const RedundantDesign *redundant;  // design-fixed v_a data for d < n
    const EllipsoidDesign *ellipsoid;  // design-fixed ellipsoid/isotropy data
};

// v_a of configuration k for d < n: the kernel of tendon_dexterous_velocity
// on the design data built once per map call (work: redundant_work_size).
double redundant_map_va(const MapJob &job, const CMap &Am, const CMap &Jm, double *work) {
    return redundant_dexterous_velocity(*job.redundant, Am, Jm, *job.lo, *job.hi, job.st, work,
                                        nullptr);
}

// The ellipsoid measures e of configuration k into the job's outputs.
void store_ellipsoid(const MapJob &job, const EllipsoidMeasures &e, long k) {
    if (job.volume) job.volume[k] = e.volume;
    if (job.condition) job.condition[k] = e.condition;
    if (job.residual) job.residual[k] = e.residual;
}

// Configurations [begin, end) of the job; scratch allocated once, here. A
// 3-joint square finger takes its configurations two at a time (on the
// lanes of a Pair: square_va3_pair, ellipsoid_measures_pair), the same values
// as one at a time.
void run_range(const MapJob &job, long begin, long end) {
    const int m = job.m, n = job.n, d = job.d;
    std::vector<double> J(d * n), J2(d * n), work(square_va_work_size(n));
    std::vector<double> rwork(job.redundant ? redundant_work_size(*job.redundant) : 0);
    const CMap Am(job.A, m, n);
    const CMap Jm(J.data(), d, n), Jm2(J2.data(), d, n);
    const bool paired = d == 3 && n == 3;
    const bool ellipsoid = job.volume || job.condition || job.residual;
    for (long k = begin; k < end; ++k) {
        const double *q = job.Q + k * n;
        evaluate_kinematics(*job.kin, q, nullptr, J.data());
        if (paired && k + 1 < end) {
            evaluate_kinematics(*job.kin, q + n, nullptr, J2.data());
            if (job.v_a)
                square_va3_pair(m, job.A, J.data(), J2.data(), job.lo->data(), job.hi->data(),
                                job.st.rank_tol, work.data(), job.v_a[k], job.v_a[k + 1]);
            if (ellipsoid) {
                EllipsoidMeasures e[2];
                ellipsoid_measures_pair(*job.ellipsoid, Jm, Jm2, job.st, job.volume || job.condition,
                                        job.residual, e);
                store_ellipsoid(job, e[0], k);
                store_ellipsoid(job, e[1], k + 1);
            }
            ++k;
            continue;
        }
        if (job.v_a) {
            if (d == n)
                job.v_a[k] = square_dexterous_velocity(m, n, job.A, J.data(), job.lo->data(),
                                                       job.hi->data(), job.st.rank_tol, work.data(),
                                                       nullptr);
            else
                job.v_a[k] = redundant_map_va(job, Am, Jm, rwork.data());
        }
        if (ellipsoid)
            store_ellipsoid(job, ellipsoid_measures(*job.ellipsoid, Jm, job.st, job.volume || job.condition,
                                                    job.residual),
                            k);
    }
}

// The checks every map runs before its design data: kinematics, A, k, Q, threads.
void check_map_inputs(const tendon_kinematics *kin, int m, const double *A, int k, const double *Q,
                      int threads) {
    check_kinematics(kin);
    const int n = kin->n_joints, d = task_dim(*kin);
    require_dims(m, n);
    // d <= n as in every per-configuration call: a planar chain of 1
    // joint or a DH chain of 1-2 joints (d > n) has fewer singular values
    // than the ellipsoid and isotropy measures read.
    require_task_dim(d, n);
    require_ptr(A, "A");
    require_finite(A, m * n, "A", n);
    if (k < 0) fail(TENDON_E_DIMENSION, format("number of configurations k = %d must be >= 0", k));
    if (threads < 0 || threads > 256)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("threads = %d must be in 0..256 (0 = one per hardware core)", threads));
    if (k > std::numeric_limits<int>::max() / n)
        fail(TENDON_E_DIMENSION, format("k = %d configurations of %d joints exceed the int range", k, n));
    if (k > 0) require_ptr(Q, "Q");
    if (k > 0) require_finite(Q, k * n, "Q", n);
}

// Configurations [0, k) in contiguous chunks on the requested threads (1 =
// the calling thread, 0 = one per core); each thread catches its own failure,
// reported after the join.
template <class Range>
void run_chunks(long k, int threads, const Range &range) {
    int nt = threads == 0 ? int(std::max(1u, std::thread::hardware_concurrency())) : threads;
    nt = int(std::min<long>(nt, k));
    if (nt <= 1) {
        range(0, k);
        return;
    }
    std::vector<std::exception_ptr> failure(nt);
    std::vector<std::thread> pool;
    pool.reserve(nt);
    try {
        for (int t = 0; t < nt; ++t) {
            const long b = k * t / nt, e = k * (t + 1) / nt;
            pool.emplace_back([&range, &failure, t, b, e] {
                try {
                    range(b, e);
                } catch (...) {
                    failure[t] = std::current_exception();
                }
            });
        }
    } catch (...) {
        // A thread could not be started: join the running ones before reporting.
        for (auto &th : pool) th.join();
        throw;
    }
    for (auto &th : pool) th.join();
    for (auto &f : failure)
        if (f) std::rethrow_exception(f);
}

// f_a over configurations [begin, end): the design half of
// tendon_dexterous_force built once per call (D), the configuration half per
// J in scratch allocated here, once.
void run_force_range(const tendon_kinematics &kin, int n, int d, const ForceDesign &D,
                     const double *Q, const tendon_settings &st, double *f_a, long begin, long end) {
    std::vector<double> J(d * n), work(force_design_work_size(D, d, n));
    const CMap Jm(J.data(), d, n);
    for (long k = begin; k < end; ++k) {
        evaluate_kinematics(kin, Q + k * n, nullptr, J.data());
        try {
            f_a[k] = dexterous_force_at(D, Jm, st, work.data(), nullptr);
        } catch (const Error &e) {
            // Which of the k configurations: the caller cannot tell otherwise.
            fail(e.code, format("configuration %ld: %s", k, e.what()));
        }
    }
}

}  // namespace

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_dexterity_map(const tendon_kinematics *kin, int m, const double *A,
                                    const double *s_min, const double *s_max, int k,
                                    const double *Q, int threads, const tendon_settings *settings,
                                    double *v_a, double *volume, double *condition,
                                    double *isotropy_residual, tendon_error *err) {
    return guard(err, [&] {
        check_map_inputs(kin, m, A, k, Q, threads);
        const int n = kin->n_joints, d = task_dim(*kin);
        const tendon_settings st = settings_or_default(settings);
        CMap Am(A, m, n);
        require_rank(Am, st.rank_tol);
        Vec lo, hi;
        if (v_a) read_limits(m, s_min, s_max, lo, hi);
        if (k == 0) return;

        RedundantDesign rd;
        if (v_a && d < n) rd = redundant_design(Am, lo, hi, d, st);
        EllipsoidDesign ed;
        if (volume || condition || isotropy_residual) ed = ellipsoid_design(Am);
        MapJob job{kin, m, n, d, A, &lo, &hi, Q, st, v_a, volume, condition, isotropy_residual,
                   v_a && d < n ? &rd : nullptr, &ed};
        run_chunks(k, threads, [&job](long b, long e) { run_range(job, b, e); });
    });
}

TENDON_API int tendon_force_map(const tendon_kinematics *kin, int m, const double *A,
                                const double *t_min, const double *t_max, int k, const double *Q,
                                int threads, const tendon_settings *settings, double *f_a,
                                tendon_error *err) {
    return guard(err, [&] {
        check_map_inputs(kin, m, A, k, Q, threads);
        const int n = kin->n_joints, d = task_dim(*kin);
        if (k > 0) require_ptr(f_a, "f_a");
        const tendon_settings st = settings_or_default(settings);
        const CMap Am(A, m, n);
        require_rank(Am, st.rank_tol);
        Vec lo, hi;
        read_tension_limits(m, t_min, t_max, lo, hi);
        if (k == 0) return;
        const ForceDesign D = force_design(Am, lo, hi, st);
        run_chunks(k, threads, [&](long b, long e) { run_force_range(*kin, n, d, D, Q, st, f_a, b, e); });
    });
}

}  // extern "C"
