// Isotropic radius sets (issue 4, part 1): pulley radii within bounds, with
// the routing's sign pattern fixed, such that c^2 A^T A = J^T J (eq. 10) for
// some c > 0 while a strictly positive tension vector keeps every tendon taut.
//
// Nonlinear programme solved by Ipopt (TNLP interface), unknowns
//   x = [ r (radii) | L (link lengths, optional) | w = c^2 | t (m tensions) | z (min-max only) ]
// with equality constraints
//   (w (A^T A)_jk - (J^T J)_jk) / ||J^T J||_F = 0   (j <= k, the isotropy condition)
//   (A^T t)_j / r_scale = 0,  sum(t) = m            (internal tension, mean 1)
// and bounds r_min <= r <= r_max, L_min <= L <= L_max, w > 0, t >= margin (so
// min(t)/mean(t) >= margin). Objective: sum ((r - r_nom)/r_nom)^2, or the
// largest radius (epigraph z >= r_p). Multi-start from seeded random points;
// every end point is verified independently (tendon_isotropy's residual and
// positive_tension's margin) before it is called feasible.
//
// Ipopt 3.11 with MUMPS is not thread-safe: every solve holds ipopt_mutex,
// one of the library's two pieces of global state (optimize.cpp has the other).
#include "routing.hpp"

#include "ellipsoid.hpp"
#include "kinematics.hpp"
#include "structure.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>

namespace tendon {

Routing make_routing(int m, int n, const int *pattern, const int *share, int n_radii) {
    require_dims(m, n);
    require_ptr(pattern, "pattern");
    Routing R;
    R.m = m;
    R.n = n;
    R.sign.assign(pattern, pattern + m * n);
    R.group.assign(m * n, -1);
    int nnz = 0;
    for (int e = 0; e < m * n; ++e) {
        if (R.sign[e] < -1 || R.sign[e] > 1)
            fail(TENDON_E_INVALID_ARGUMENT, format("pattern[%d][%d] = %d must be -1, 0 or +1", e / n,
                                                   e % n, R.sign[e]));
        if (R.sign[e]) R.group[e] = share ? share[e] : nnz++;
    }
    if (share) {
        if (n_radii < 1 || n_radii > m * n)
            fail(TENDON_E_DIMENSION, format("n_radii = %d must be in 1..m*n = %d", n_radii, m * n));
        std::vector<char> used(n_radii, 0);
        for (int e = 0; e < m * n; ++e) {
            if (!R.sign[e]) continue;
            if (share[e] < 0 || share[e] >= n_radii)
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("share[%d][%d] = %d must be a radius index in 0..n_radii-1 = %d", e / n,
                            e % n, share[e], n_radii - 1));
            used[share[e]] = 1;
        }
        for (int p = 0; p < n_radii; ++p)
            if (!used[p])
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("radius %d is used by no non-zero entry of the pattern", p));
        R.n_radii = n_radii;
    } else {
        if (n_radii != nnz)
            fail(TENDON_E_DIMENSION,
                 format("without share, n_radii = %d must equal the %d non-zero entries of pattern",
                        n_radii, nnz));
        R.n_radii = nnz;
    }
    if (nnz == 0 && !share) fail(TENDON_E_INVALID_ARGUMENT, "pattern has no non-zero entry");
    return R;
}

namespace {

std::mutex ipopt_mutex;  // Debian's Ipopt 3.11 with sequential MUMPS is not re-entrant: one solve at a time

const char *ipopt_status_name(int s) {
    switch (s) {
        case 0: return "Solve_Succeeded";
        case 1: return "Solved_To_Acceptable_Level";
        case 2: return "Infeasible_Problem_Detected";
        case 3: return "Search_Direction_Becomes_Too_Small";
        case 4: return "Diverging_Iterates";
        case 5: return "User_Requested_Stop";
        case 6: return "Feasible_Point_Found";
        case -1: return "Maximum_Iterations_Exceeded";
        case -2: return "Restoration_Failed";
        case -3: return "Error_In_Step_Computation";
        case -4: return "Maximum_CpuTime_Exceeded";
        case -10: return "Not_Enough_Degrees_Of_Freedom";
        case -11: return "Invalid_Problem_Definition";
        case -12: return "Invalid_Option";
        case -13: return "Invalid_Number_Detected";
        case -100: return "Unrecoverable_Exception";
        case -101: return "NonIpopt_Exception_Thrown";
        case -102: return "Insufficient_Memory";
        case -199: return "Internal_Error";
        default: return "unknown Ipopt status";
    }
}

// The kinematic part: J = J(q; L). With free lengths, J is linear in L for the
// planar and finger3 models, J = sum_l L_l B_l, with B_l = J at unit length l.
struct JacobianModel {
    int n = 0, n_len = 0;
    bool free_lengths = false;
    RowMat J0;                 // fixed J (or J at the nominal lengths)
    std::vector<RowMat> B;     // n_len basis matrices when lengths are free
    Vec L0, Lmin, Lmax;
    RowMat at(const double *L) const {
        if (!free_lengths) return J0;
        RowMat J = RowMat::Zero(n, n);
        for (int l = 0; l < n_len; ++l) J += L[l] * B[l];
        return J;
    }
};

struct Problem {
    Routing R;
    JacobianModel K;
    Vec rmin, rmax, rnom;
    int objective = TENDON_ISO_NOMINAL;
    double margin = 0.05, gscale = 1.0, rscale = 1.0;
    // Variable layout.
    int P = 0, nL = 0, iw = 0, it = 0, iz = -1, nvar = 0, niso = 0, ncon = 0;
    void layout() {
        P = R.n_radii;
        nL = K.free_lengths ? K.n_len : 0;
        iw = P + nL;
        it = iw + 1;
        iz = objective == TENDON_ISO_MIN_MAX_RADIUS ? it + R.m : -1;
        nvar = it + R.m + (iz >= 0 ? 1 : 0);
        niso = R.n * (R.n + 1) / 2;
        ncon = niso + R.n + 1 + (iz >= 0 ? P : 0);
    }
};

class IsoNLP : public Ipopt::TNLP {
  public:
    IsoNLP(const Problem &p, const Vec &x0) : p_(p), x0_(x0) {}
    Vec x_final;
    std::string callback_error;

    bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac, Ipopt::Index &nnz_h,
                      IndexStyleEnum &style) override {
        n = p_.nvar;
        m = p_.ncon;
        nnz_jac = p_.nvar * p_.ncon;  // dense: the problem is tiny
        nnz_h = 0;
        style = C_STYLE;
        return true;
    }

    bool get_bounds_info(Ipopt::Index, Ipopt::Number *xl, Ipopt::Number *xu, Ipopt::Index,
                         Ipopt::Number *gl, Ipopt::Number *gu) override {
        const double inf = 2e19;
        for (int k = 0; k < p_.P; ++k) xl[k] = p_.rmin[k], xu[k] = p_.rmax[k];
        for (int l = 0; l < p_.nL; ++l) xl[p_.P + l] = p_.K.Lmin[l], xu[p_.P + l] = p_.K.Lmax[l];
        xl[p_.iw] = 1e-12;
        xu[p_.iw] = inf;
        for (int i = 0; i < p_.R.m; ++i) xl[p_.it + i] = p_.margin, xu[p_.it + i] = inf;
        if (p_.iz >= 0) xl[p_.iz] = 0.0, xu[p_.iz] = inf;
        const int eq = p_.niso + p_.R.n + 1;
        for (int c = 0; c < p_.ncon; ++c) {
            gl[c] = 0.0;
            gu[c] = c < eq ? 0.0 : inf;
        }
        return true;
    }

    bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number *x, bool, Ipopt::Number *,
                            Ipopt::Number *, Ipopt::Index, bool, Ipopt::Number *) override {
        for (int k = 0; k < n; ++k) x[k] = x0_[k];
        return true;
    }

    bool eval_f(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number &f) override {
        return safely([&] { f = objective(x); });
    }

    bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number *g) override {
        return safely([&] {
            for (int k = 0; k < n; ++k) g[k] = 0.0;
            if (p_.iz >= 0) {
                g[p_.iz] = 1.0 / p_.rscale;
            } else {
                for (int k = 0; k < p_.P; ++k)
                    g[k] = 2.0 * (x[k] - p_.rnom[k]) / (p_.rnom[k] * p_.rnom[k]);
            }
        });
    }

    bool eval_g(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Index, Ipopt::Number *g) override {
        return safely([&] {
            const int m = p_.R.m, n = p_.R.n;
            RowMat A(m, n);
            p_.R.build(x, A.data());
            const RowMat J = p_.K.at(x + p_.P);
            const Mat W = A.transpose() * A, G = J.transpose() * J;
            const double w = x[p_.iw];
            int c = 0;
            for (int j = 0; j < n; ++j)
                for (int k = j; k < n; ++k) g[c++] = (w * W(j, k) - G(j, k)) / p_.gscale;
            for (int j = 0; j < n; ++j) {
                double s = 0.0;
                for (int i = 0; i < m; ++i) s += A(i, j) * x[p_.it + i];
                g[c++] = s / p_.rscale;
            }
            double st = 0.0;
            for (int i = 0; i < m; ++i) st += x[p_.it + i];
            g[c++] = st - m;
            if (p_.iz >= 0)
                for (int k = 0; k < p_.P; ++k) g[c++] = (x[p_.iz] - x[k]) / p_.rscale;
        });
    }

    bool eval_jac_g(Ipopt::Index nv, const Ipopt::Number *x, bool, Ipopt::Index nc, Ipopt::Index,
                    Ipopt::Index *iRow, Ipopt::Index *jCol, Ipopt::Number *val) override {
        if (!val) {
            for (int c = 0, e = 0; c < nc; ++c)
                for (int v = 0; v < nv; ++v, ++e) iRow[e] = c, jCol[e] = v;
            return true;
        }
        return safely([&] { jacobian(x, val); });
    }

    void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number *x,
                           const Ipopt::Number *, const Ipopt::Number *, Ipopt::Index,
                           const Ipopt::Number *, const Ipopt::Number *, Ipopt::Number,
                           const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *) override {
        x_final = Eigen::Map<const Vec>(x, n);
    }

  private:
    const Problem &p_;
    Vec x0_;

    // Trampoline: no exception may escape into Ipopt; returning false makes it stop.
    template <class F>
    bool safely(F &&f) {
        try {
            f();
            return true;
        } catch (const std::exception &e) {
            callback_error = e.what();
        } catch (...) {
            callback_error = "unknown exception";
        }
        return false;
    }

    double objective(const double *x) const {
        if (p_.iz >= 0) return x[p_.iz] / p_.rscale;
        double f = 0.0;
        for (int k = 0; k < p_.P; ++k) {
            const double d = (x[k] - p_.rnom[k]) / p_.rnom[k];
            f += d * d;
        }
        return f;
    }

    void jacobian(const double *x, double *val) const {
        const int m = p_.R.m, n = p_.R.n, nv = p_.nvar;
        RowMat A(m, n);
        p_.R.build(x, A.data());
        const RowMat J = p_.K.at(x + p_.P);
        const Mat W = A.transpose() * A;
        const double w = x[p_.iw];
        std::fill(val, val + p_.ncon * nv, 0.0);
        auto at = [&](int c, int v) -> double & { return val[c * nv + v]; };
        int c = 0;
        for (int j = 0; j < n; ++j)
            for (int k = j; k < n; ++k, ++c) {
                // d W_jk / d r_p = sum_i s_ij [g_ij = p] A_ik + A_ij s_ik [g_ik = p]
                for (int i = 0; i < m; ++i) {
                    const int ej = i * n + j, ek = i * n + k;
                    if (p_.R.sign[ej]) at(c, p_.R.group[ej]) += w * p_.R.sign[ej] * A(i, k) / p_.gscale;
                    if (p_.R.sign[ek]) at(c, p_.R.group[ek]) += w * A(i, j) * p_.R.sign[ek] / p_.gscale;
                }
                for (int l = 0; l < p_.nL; ++l) {
                    // d G_jk / d L_l = (B_l^T J + J^T B_l)_jk
                    const RowMat &B = p_.K.B[l];
                    double dG = 0.0;
                    for (int r = 0; r < n; ++r) dG += B(r, j) * J(r, k) + J(r, j) * B(r, k);
                    at(c, p_.P + l) = -dG / p_.gscale;
                }
                at(c, p_.iw) = W(j, k) / p_.gscale;
            }
        for (int j = 0; j < n; ++j, ++c)
            for (int i = 0; i < m; ++i) {
                const int e = i * n + j;
                if (p_.R.sign[e]) at(c, p_.R.group[e]) += p_.R.sign[e] * x[p_.it + i] / p_.rscale;
                at(c, p_.it + i) = A(i, j) / p_.rscale;
            }
        for (int i = 0; i < m; ++i) at(c, p_.it + i) = 1.0;
        ++c;
        if (p_.iz >= 0)
            for (int k = 0; k < p_.P; ++k, ++c) {
                at(c, p_.iz) = 1.0 / p_.rscale;
                at(c, k) = -1.0 / p_.rscale;
            }
    }
};

struct Candidate {
    bool feasible = false;
    int start = -1, status = 0;
    double residual = std::numeric_limits<double>::infinity(), objective = 0.0, c = 0.0, margin = 0.0;
    Vec radii, lengths, tension;
    RowMat A;
};

// Independent verification of an end point: the core's isotropy residual and
// positive-tension analysis of the A built from the (clamped) radii.
Candidate verify(const Problem &p, const Vec &x, double residual_tol, const tendon_settings &st) {
    Candidate c;
    c.radii = x.head(p.P).cwiseMax(p.rmin).cwiseMin(p.rmax);
    c.lengths = p.nL ? Vec(x.segment(p.P, p.nL).cwiseMax(p.K.Lmin).cwiseMin(p.K.Lmax)) : p.K.L0;
    c.A.resize(p.R.m, p.R.n);
    p.R.build(c.radii.data(), c.A.data());
    const RowMat J = p.K.at(c.lengths.data());
    const CMap Am(c.A.data(), p.R.m, p.R.n), Jm(J.data(), p.R.n, p.R.n);
    if (numerical_rank(Mat(c.A), st.rank_tol) < p.R.n) return c;
    const tendon_isotropy_result iso = isotropy(Am, Jm, st);
    c.residual = iso.residual;
    c.c = iso.c;
    const TensionResult t = positive_tension(Am, st);
    c.margin = t.exists ? t.margin : 0.0;
    c.tension = t.exists ? t.t : Vec::Zero(p.R.m);
    if (p.objective == TENDON_ISO_MIN_MAX_RADIUS)
        c.objective = c.radii.maxCoeff();
    else
        c.objective = ((c.radii - p.rnom).array() / p.rnom.array()).square().sum();
    c.feasible = c.residual <= residual_tol && t.exists && c.margin >= p.margin * (1.0 - 1e-9);
    return c;
}

}  // namespace

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API void tendon_isotropic_options_default(tendon_isotropic_options *o) {
    if (!o) return;
    o->objective = TENDON_ISO_NOMINAL;
    o->tension_margin = 0.05;
    o->n_starts = 8;
    o->seed = 0;
    o->max_iter = 500;
    o->residual_tol = 1e-8;
}

TENDON_API int tendon_isotropic_radii(int m, int n, const int *pattern, const int *share,
                                      int n_radii, const double *J,
                                      const tendon_kinematics *kin, const double *q,
                                      const double *length_min, const double *length_max,
                                      const double *r_min, const double *r_max,
                                      const double *r_nominal,
                                      const tendon_isotropic_options *options, double *A_out,
                                      double *radii_out, double *lengths_out,
                                      double *tension_out, tendon_isotropic_result *result,
                                      tendon_error *err) {
    if (result) *result = tendon_isotropic_result{};
    return guard(err, [&] {
        require_ptr(result, "result");
        tendon_isotropic_options opt;
        tendon_isotropic_options_default(&opt);
        if (options) opt = *options;
        if (opt.objective != TENDON_ISO_NOMINAL && opt.objective != TENDON_ISO_MIN_MAX_RADIUS)
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("options.objective = %d must be TENDON_ISO_NOMINAL (0) or "
                        "TENDON_ISO_MIN_MAX_RADIUS (1)", opt.objective));
        if (!(opt.tension_margin > 0.0 && opt.tension_margin < 1.0))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("options.tension_margin = %g must be in (0, 1): min(t)/mean(t)",
                        opt.tension_margin));
        if (opt.n_starts < 1 || opt.n_starts > 10000)
            fail(TENDON_E_INVALID_ARGUMENT, format("options.n_starts = %d must be in 1..10000", opt.n_starts));
        if (opt.max_iter < 1)
            fail(TENDON_E_INVALID_ARGUMENT, format("options.max_iter = %d must be >= 1", opt.max_iter));
        if (!(opt.residual_tol > 0.0 && opt.residual_tol < 1.0))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("options.residual_tol = %g must be in (0, 1)", opt.residual_tol));
        const tendon_settings st = settings_or_default(nullptr);

        Problem p;
        p.R = make_routing(m, n, pattern, share, n_radii);
        if (m < n + 1)
            fail(TENDON_E_DIMENSION,
                 format("m = %d tendons cannot control n = %d joints: m >= n + 1 needed", m, n));
        const int P = p.R.n_radii;
        require_ptr(r_min, "r_min");
        require_ptr(r_max, "r_max");
        require_finite(r_min, P, "r_min");
        require_finite(r_max, P, "r_max");
        p.rmin = Eigen::Map<const Vec>(r_min, P);
        p.rmax = Eigen::Map<const Vec>(r_max, P);
        for (int k = 0; k < P; ++k)
            if (!(p.rmin[k] > 0.0 && p.rmin[k] <= p.rmax[k]))
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("radius bounds r_min[%d] = %g, r_max[%d] = %g must satisfy 0 < r_min <= r_max",
                            k, p.rmin[k], k, p.rmax[k]));
            else if (!(p.rmax[k] <= 1e100 && p.rmin[k] >= 1e-100))
                // Start points are drawn across the box and A^T A squares the
                // radii: r_max = 1e300 overflowed the Hessian and Ipopt handed
                // NaN to MUMPS, which crashed (SEGV in dmumps_mtransw; found
                // by fuzzing). The same limit as tendon_best_radii.
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("radius bounds r_min[%d] = %g, r_max[%d] = %g must lie in [1e-100, 1e100] "
                            "(only radius ratios matter, so a different length unit does the same)",
                            k, p.rmin[k], k, p.rmax[k]));
        if (r_nominal) {
            require_finite(r_nominal, P, "r_nominal");
            p.rnom = Eigen::Map<const Vec>(r_nominal, P);
            for (int k = 0; k < P; ++k)
                if (!(p.rnom[k] > 0.0))
                    fail(TENDON_E_INVALID_ARGUMENT, format("r_nominal[%d] = %g must be > 0", k, p.rnom[k]));
        } else {
            p.rnom = 0.5 * (p.rmin + p.rmax);
        }
        p.rscale = p.rmax.maxCoeff();
        p.margin = opt.tension_margin;
        p.objective = opt.objective;

        // Kinematics: a fixed J, or J(kin, q) with optional free link lengths.
        p.K.n = n;
        if (kin) {
            check_kinematics(kin);
            if (kin->n_joints != n || task_dim(*kin) != n)
                fail(TENDON_E_DIMENSION,
                     format("kinematics has %d joints and a %d-dimensional task space; isotropy "
                            "synthesis needs a square %dx%d Jacobian", kin->n_joints,
                            task_dim(*kin), n, n));
            require_ptr(q, "q");
            require_finite(q, n, "q");
            p.K.J0.resize(n, n);
            evaluate_kinematics(*kin, q, nullptr, p.K.J0.data());
            if (length_min || length_max) {
                require_ptr(length_min, "length_min");
                require_ptr(length_max, "length_max");
                if (kin->model == TENDON_MODEL_DH)
                    fail(TENDON_E_INVALID_ARGUMENT,
                         "free link lengths are supported for the planar and finger3 models, not DH");
                p.K.free_lengths = true;
                p.K.n_len = kin->model == TENDON_MODEL_FINGER3 ? 3 : n;
                const int nl = p.K.n_len;
                require_finite(length_min, nl, "length_min");
                require_finite(length_max, nl, "length_max");
                p.K.L0 = Eigen::Map<const Vec>(kin->params, nl);
                p.K.Lmin = Eigen::Map<const Vec>(length_min, nl);
                p.K.Lmax = Eigen::Map<const Vec>(length_max, nl);
                for (int l = 0; l < nl; ++l)
                    if (!(p.K.Lmin[l] > 0.0 && p.K.Lmin[l] <= p.K.Lmax[l]))
                        fail(TENDON_E_INVALID_ARGUMENT,
                             format("length bounds length_min[%d] = %g, length_max[%d] = %g must satisfy "
                                    "0 < min <= max", l, p.K.Lmin[l], l, p.K.Lmax[l]));
                    else if (!(p.K.Lmax[l] <= 1e100 && p.K.Lmin[l] >= 1e-100))
                        fail(TENDON_E_INVALID_ARGUMENT,
                             format("length bounds length_min[%d] = %g, length_max[%d] = %g must lie in "
                                    "[1e-100, 1e100]", l, p.K.Lmin[l], l, p.K.Lmax[l]));
                std::vector<double> unit(nl, 0.0);
                for (int l = 0; l < nl; ++l) {
                    std::fill(unit.begin(), unit.end(), 0.0);
                    unit[l] = 1.0;
                    tendon_kinematics k1 = *kin;
                    k1.params = unit.data();
                    RowMat B(n, n);
                    evaluate_kinematics(k1, q, nullptr, B.data());
                    p.K.B.push_back(B);
                }
            } else {
                p.K.n_len = kin->model == TENDON_MODEL_FINGER3 ? 3 : (kin->model == TENDON_MODEL_PLANAR ? n : 0);
                p.K.L0 = p.K.n_len ? Vec(Eigen::Map<const Vec>(kin->params, p.K.n_len)) : Vec();
            }
        } else {
            require_ptr(J, "J (or kinematics and q)");
            require_finite(J, n * n, "J", n);
            p.K.J0 = Eigen::Map<const RowMat>(J, n, n);
        }
        p.layout();
        {
            const RowMat J0 = p.K.free_lengths ? p.K.at(p.K.L0.cwiseMax(p.K.Lmin).cwiseMin(p.K.Lmax).eval().data())
                                               : p.K.J0;
            p.gscale = (J0.transpose() * J0).norm();
            if (!(p.gscale > 0.0))
                fail(TENDON_E_INVALID_ARGUMENT, "J^T J is zero: the fingertip cannot move, no c > 0 exists");
        }
        // Too few unknowns for the equality constraints is left to Ipopt, whose
        // Not_Enough_Degrees_Of_Freedom comes back as TENDON_E_OPTIMIZER (with a hint).
        const int n_eq = p.R.n * (p.R.n + 1) / 2 + p.R.n + 1;
        // Multi-start: start 0 from the nominal radii (and lengths), the others
        // from points drawn by std::mt19937_64 seeded with seed + start.
        Candidate best, closest;
        int total_iter = 0, ok_solves = 0;
        std::string last_error;
        for (int s = 0; s < opt.n_starts; ++s) {
            std::mt19937_64 rng(std::uint64_t(opt.seed) + std::uint64_t(s));
            std::uniform_real_distribution<double> u(0.0, 1.0);
            Vec x0 = Vec::Zero(p.nvar);
            for (int k = 0; k < P; ++k)
                x0[k] = s == 0 ? std::min(std::max(p.rnom[k], p.rmin[k]), p.rmax[k])
                               : p.rmin[k] + u(rng) * (p.rmax[k] - p.rmin[k]);
            for (int l = 0; l < p.nL; ++l)
                x0[P + l] = s == 0 ? std::min(std::max(p.K.L0[l], p.K.Lmin[l]), p.K.Lmax[l])
                                   : p.K.Lmin[l] + u(rng) * (p.K.Lmax[l] - p.K.Lmin[l]);
            {
                RowMat A0(m, n);
                p.R.build(x0.data(), A0.data());
                const RowMat J0 = p.K.at(x0.data() + P);
                const Mat W = A0.transpose() * A0, G = J0.transpose() * J0;
                x0[p.iw] = std::max(1e-6, (W.array() * G.array()).sum() / (W.array() * W.array()).sum());
            }
            for (int i = 0; i < m; ++i) x0[p.it + i] = 1.0;
            if (p.iz >= 0) x0[p.iz] = x0.head(P).maxCoeff();

            Ipopt::SmartPtr<IsoNLP> nlp = new IsoNLP(p, x0);
            int status;
            {
                std::lock_guard<std::mutex> lock(ipopt_mutex);
                Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
                app->Options()->SetIntegerValue("print_level", 0);
                app->Options()->SetStringValue("sb", "yes");
                app->Options()->SetStringValue("hessian_approximation", "limited-memory");
                app->Options()->SetNumericValue("tol", 1e-10);
                app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
                // "Acceptable" must not mean a loose isotropy residual.
                app->Options()->SetNumericValue("acceptable_tol", 1e-9);
                // Radii exactly within their bounds: no relaxation that clamping would undo.
                app->Options()->SetNumericValue("bound_relax_factor", 0.0);
                app->Options()->SetNumericValue("acceptable_constr_viol_tol", 1e-12);
                app->Options()->SetIntegerValue("max_iter", opt.max_iter);
                // A NaN or inf derivative ends the solve with a status (the
                // start is skipped) instead of reaching the linear solver,
                // which does not check its input.
                app->Options()->SetStringValue("check_derivatives_for_naninf", "yes");
                std::istringstream no_options_file;  // never read ./ipopt.opt
                status = int(app->Initialize(no_options_file));
                if (status == int(Ipopt::Solve_Succeeded)) {
                    status = int(app->OptimizeTNLP(nlp));
                    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
                    if (IsValid(stats)) total_iter += stats->IterationCount();
                }
            }
            if (!nlp->callback_error.empty())
                fail(TENDON_E_OPTIMIZER, format("Ipopt stopped (%s) because a callback failed: %s",
                                                ipopt_status_name(status), nlp->callback_error.c_str()));
            if (status <= -10) {
                last_error = format("Ipopt failed with status %d (%s) at start %d", status,
                                    ipopt_status_name(status), s);
                if (status == int(Ipopt::Not_Enough_Degrees_Of_Freedom))
                    last_error += format(": %d equality constraints (isotropy, A^T t = 0, sum t = m) "
                                         "for %d unknowns; share fewer radii", n_eq, p.nvar);
                continue;
            }
            ++ok_solves;
            if (nlp->x_final.size() != p.nvar) continue;
            Candidate c = verify(p, nlp->x_final, opt.residual_tol, st);
            c.start = s;
            c.status = status;
            if (c.feasible && (!best.feasible || c.objective < best.objective - 1e-12)) best = c;
            if (c.residual < closest.residual) closest = c;
        }
        if (ok_solves == 0) fail(TENDON_E_OPTIMIZER, last_error);

        const Candidate &out = best.feasible ? best : closest;
        result->feasible = best.feasible ? 1 : 0;
        result->n_starts = opt.n_starts;
        result->seed = opt.seed;
        result->iterations = total_iter;
        result->best_start = out.start;
        result->solver_status = out.status;
        result->residual = out.residual;
        result->c = out.c;
        result->tension_margin = out.margin;
        result->objective = out.objective;
        if (best.feasible) {
            std::snprintf(result->message, sizeof result->message,
                          "isotropic radius set found (start %d of %d, seed %u, Ipopt %s): residual "
                          "%.2e, c = %.6g, tension margin %.3g",
                          out.start, opt.n_starts, opt.seed, ipopt_status_name(out.status),
                          out.residual, out.c, out.margin);
        } else if (out.start >= 0) {
            std::snprintf(result->message, sizeof result->message,
                          "no isotropic radius set in these bounds (with tension margin %.3g) from %d "
                          "starts, seed %u: smallest residual found %.3e (start %d, Ipopt %s)",
                          p.margin, opt.n_starts, opt.seed, out.residual, out.start,
                          ipopt_status_name(out.status));
        } else {
            std::snprintf(result->message, sizeof result->message,
                          "no isotropic radius set in these bounds from %d starts, seed %u: no start "
                          "gave a full-rank structure matrix", opt.n_starts, opt.seed);
        }
        if (out.start >= 0) {
            if (A_out) std::copy(out.A.data(), out.A.data() + m * n, A_out);
            if (radii_out) std::copy(out.radii.data(), out.radii.data() + P, radii_out);
            if (lengths_out && out.lengths.size())
                std::copy(out.lengths.data(), out.lengths.data() + out.lengths.size(), lengths_out);
            if (tension_out) std::copy(out.tension.data(), out.tension.data() + m, tension_out);
        }
    });
}

}  // extern "C"
