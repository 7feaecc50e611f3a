// Isotropic radius sets: pulley radii within bounds, with the routing's sign
// pattern fixed, such that the velocity ellipsoid is a sphere for some c > 0
// while a strictly positive tension vector keeps every tendon taut. The
// criterion is tendon_isotropy's: c^2 A^T A = J^T J (eq. 10) for a square J;
// J (A^T A)^-1 J^T = c^2 I_d for a redundant finger (d < n), where eq. 10 can
// never hold (J^T J has rank d < n, A^T A rank n).
//
// Nonlinear programme solved by Ipopt (TNLP interface), unknowns
//   x = [ r (radii) | L (link lengths, optional) | w = c^2 | t (m tensions) | z (min-max only) ]
// with equality constraints
//   d = n: (w (A^T A)_jk - (J^T J)_jk) / g_scale = 0   (j <= k, n(n+1)/2 of them)
//   d < n: (S_jk - w delta_jk) / g_scale = 0,  S = J (A^T A)^-1 J^T   (j <= k, d(d+1)/2)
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
#include "rank.hpp"
#include "structure.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>

namespace tendon {

namespace {

std::mutex ipopt_mutex;  // Debian's Ipopt 3.11 with sequential MUMPS is not re-entrant: one solve at a time

// Every ApplicationReturnStatus of Ipopt 3.11 (IpReturnCodes_inc.h) by its
// enumerator name. The switch has no default, so -Wswitch (in -Wall) names
// any enumerator a newer Ipopt adds; the range check keeps the cast defined.
constexpr const char *ipopt_status_name(int s) {
    if (s < int(Ipopt::Internal_Error) || s > int(Ipopt::Feasible_Point_Found)) return "unknown";
    switch (static_cast<Ipopt::ApplicationReturnStatus>(s)) {
        case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
        case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
        case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
        case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
        case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
        case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
        case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
        case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
        case Ipopt::Restoration_Failed: return "Restoration_Failed";
        case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
        case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
        case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
        case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
        case Ipopt::Invalid_Option: return "Invalid_Option";
        case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
        case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
        case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
        case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
        case Ipopt::Internal_Error: return "Internal_Error";
    }
    return "unknown";
}

constexpr std::size_t longest_ipopt_status_name() {
    std::size_t longest = 0;
    for (int s = int(Ipopt::Internal_Error); s <= int(Ipopt::Feasible_Point_Found); ++s) {
        std::size_t len = 0;
        for (const char *c = ipopt_status_name(s); *c; ++c) ++len;
        if (len > longest) longest = len;
    }
    return longest;
}
static_assert(longest_ipopt_status_name() < TENDON_SOLVER_STATUS_NAME_SIZE,
              "tendon_isotropic_result.solver_status_name must hold every Ipopt status name");

// The kinematic part: J = J(q; L), d x n. With free lengths, J is linear in L
// for the planar and finger3 models, J = sum_l L_l B_l, with B_l = J at unit length l.
struct JacobianModel {
    int n = 0, d = 0, n_len = 0;
    bool free_lengths = false;
    RowMat J0;                 // fixed J (or J at the nominal lengths)
    std::vector<RowMat> B;     // n_len basis matrices when lengths are free
    Vec L0, Lmin, Lmax;
    RowMat at(const double *L) const {
        if (!free_lengths) return J0;
        RowMat J = RowMat::Zero(d, n);
        for (int l = 0; l < n_len; ++l) J += L[l] * B[l];
        return J;
    }
};

// Thrown where S = J (A^T A)^-1 J^T is undefined (A without full column
// rank): the evaluation reports failure and Ipopt cuts its step back, or
// skips the start when it is the starting point. Not a callback error.
struct UndefinedPoint {};

// S and its factors for the redundant criterion: Y = J W^-1 (d x n) and
// Z = A Y^T (m x d), W = A^T A (positive definite for a full-rank A).
struct RedundantTerms {
    RowMat Y, Z;
    Mat S;
};

RedundantTerms redundant_terms(const RowMat &A, const RowMat &J) {
    Eigen::LLT<Mat> llt(Mat(A.transpose() * A));
    if (llt.info() != Eigen::Success) throw UndefinedPoint{};
    RedundantTerms t;
    t.Y = llt.solve(Mat(J.transpose())).transpose();
    t.Z = A * t.Y.transpose();
    const Mat S = t.Y * J.transpose();
    t.S = 0.5 * (S + S.transpose());
    if (!t.S.allFinite() || !t.Y.allFinite()) throw UndefinedPoint{};
    return t;
}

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
        niso = K.d * (K.d + 1) / 2;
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
            int c = isotropy_values(A, p_.K.at(x + p_.P), x[p_.iw], g);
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

    // Trampoline: no exception may escape into Ipopt; returning false makes it
    // stop (a callback error) or, at an undefined point, cut its step back.
    template <class F>
    bool safely(F &&f) {
        try {
            f();
            return true;
        } catch (const UndefinedPoint &) {
            return false;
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

    // The isotropy constraints' values (the first niso entries of g).
    int isotropy_values(const RowMat &A, const RowMat &J, double w, double *g) const {
        const int n = p_.R.n, d = p_.K.d;
        int c = 0;
        if (d == n) {
            const Mat W = A.transpose() * A, G = J.transpose() * J;
            for (int j = 0; j < n; ++j)
                for (int k = j; k < n; ++k) g[c++] = (w * W(j, k) - G(j, k)) / p_.gscale;
        } else {
            const Mat S = redundant_terms(A, J).S;
            for (int j = 0; j < d; ++j)
                for (int k = j; k < d; ++k) g[c++] = (S(j, k) - (j == k ? w : 0.0)) / p_.gscale;
        }
        return c;
    }

    // d < n: dS/dr_p = -Y (D_p^T A + A^T D_p) Y^T with D_p = dA/dr_p (the signs
    // of radius p's entries), dS/dL_l = B_l Y^T + Y B_l^T, dS_jj/dw = -1.
    void redundant_isotropy_jacobian(const RowMat &A, const RowMat &J, double *val) const {
        const int m = p_.R.m, n = p_.R.n, d = p_.K.d, nv = p_.nvar;
        const RedundantTerms t = redundant_terms(A, J);
        auto at = [&](int c, int v) -> double & { return val[c * nv + v]; };
        int c = 0;
        for (int j = 0; j < d; ++j)
            for (int k = j; k < d; ++k, ++c) {
                for (int i = 0; i < m; ++i)
                    for (int l = 0; l < n; ++l) {
                        const int e = i * n + l;
                        if (p_.R.sign[e])
                            at(c, p_.R.group[e]) -=
                                p_.R.sign[e] * (t.Y(j, l) * t.Z(i, k) + t.Z(i, j) * t.Y(k, l)) / p_.gscale;
                    }
                for (int q = 0; q < p_.nL; ++q) {
                    const RowMat &B = p_.K.B[q];
                    double dS = 0.0;
                    for (int r = 0; r < n; ++r) dS += B(j, r) * t.Y(k, r) + t.Y(j, r) * B(k, r);
                    at(c, p_.P + q) = dS / p_.gscale;
                }
                if (j == k) at(c, p_.iw) = -1.0 / p_.gscale;
            }
    }

    void square_isotropy_jacobian(const RowMat &A, const RowMat &J, double w, double *val) const {
        const int m = p_.R.m, n = p_.R.n, nv = p_.nvar;
        const Mat W = A.transpose() * A;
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
    }

    void jacobian(const double *x, double *val) const {
        const int m = p_.R.m, n = p_.R.n, nv = p_.nvar;
        RowMat A(m, n);
        p_.R.build(x, A.data());
        const RowMat J = p_.K.at(x + p_.P);
        std::fill(val, val + p_.ncon * nv, 0.0);
        auto at = [&](int c, int v) -> double & { return val[c * nv + v]; };
        if (p_.K.d == n)
            square_isotropy_jacobian(A, J, x[p_.iw], val);
        else
            redundant_isotropy_jacobian(A, J, val);
        int c = p_.niso;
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
    const CMap Am(c.A.data(), p.R.m, p.R.n), Jm(J.data(), p.K.d, p.R.n);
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

tendon_isotropic_options read_isotropic_options(const tendon_isotropic_options *options) {
    tendon_isotropic_options opt;
    tendon_isotropic_options_default(&opt);
    if (options) opt = *options;
    if (opt.objective != TENDON_ISO_NOMINAL && opt.objective != TENDON_ISO_MIN_MAX_RADIUS)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("options.objective = %d must be TENDON_ISO_NOMINAL (0) or "
                    "TENDON_ISO_MIN_MAX_RADIUS (1)", opt.objective));
    if (!(opt.tension_margin > 0.0 && opt.tension_margin < 1.0))
        fail(TENDON_E_INVALID_ARGUMENT,
             format("options.tension_margin = %g must be in (0, 1): min(t)/mean(t)", opt.tension_margin));
    if (opt.n_starts < 1 || opt.n_starts > 10000)
        fail(TENDON_E_INVALID_ARGUMENT, format("options.n_starts = %d must be in 1..10000", opt.n_starts));
    if (opt.max_iter < 1)
        fail(TENDON_E_INVALID_ARGUMENT, format("options.max_iter = %d must be >= 1", opt.max_iter));
    if (!(opt.residual_tol > 0.0 && opt.residual_tol < 1.0))
        fail(TENDON_E_INVALID_ARGUMENT, format("options.residual_tol = %g must be in (0, 1)", opt.residual_tol));
    return opt;
}

// Radius bounds (the rule shared with tendon_best_radii) and the nominal radii.
void read_radii(Problem &p, const tendon_isotropic_problem &pr) {
    const int P = p.R.n_radii;
    check_bounds(P, pr.r_min, pr.r_max, "r_min", "r_max");
    p.rmin = Eigen::Map<const Vec>(pr.r_min, P);
    p.rmax = Eigen::Map<const Vec>(pr.r_max, P);
    if (pr.r_nominal) {
        require_finite(pr.r_nominal, P, "r_nominal");
        p.rnom = Eigen::Map<const Vec>(pr.r_nominal, P);
        for (int k = 0; k < P; ++k)
            if (!(p.rnom[k] > 0.0))
                fail(TENDON_E_INVALID_ARGUMENT, format("r_nominal[%d] = %g must be > 0", k, p.rnom[k]));
    } else {
        p.rnom = 0.5 * (p.rmin + p.rmax);
    }
    p.rscale = p.rmax.maxCoeff();
}

// Free link lengths: J is linear in them, J = sum_l L_l B_l with B_l the
// Jacobian at unit length l and the others zero.
void read_free_lengths(JacobianModel &K, const tendon_kinematics &kin, const double *q,
                       const double *length_min, const double *length_max) {
    const int n = K.n;
    require_ptr(length_min, "length_min");
    require_ptr(length_max, "length_max");
    if (kin.model == TENDON_MODEL_DH)
        fail(TENDON_E_INVALID_ARGUMENT, "free link lengths are supported for the planar and finger3 models, not DH");
    K.free_lengths = true;
    K.n_len = kin.model == TENDON_MODEL_FINGER3 ? 3 : n;
    const int nl = K.n_len;
    check_bounds(nl, length_min, length_max, "length_min", "length_max");
    K.L0 = Eigen::Map<const Vec>(kin.params, nl);
    K.Lmin = Eigen::Map<const Vec>(length_min, nl);
    K.Lmax = Eigen::Map<const Vec>(length_max, nl);
    std::vector<double> unit(nl, 0.0);
    for (int l = 0; l < nl; ++l) {
        std::fill(unit.begin(), unit.end(), 0.0);
        unit[l] = 1.0;
        tendon_kinematics k1 = kin;
        k1.params = unit.data();
        RowMat B(K.d, n);
        evaluate_kinematics(k1, q, nullptr, B.data());
        K.B.push_back(B);
    }
}

// The kinematic part: a fixed d x n J, or J(kin, q) with optional free link lengths.
JacobianModel read_jacobian(const tendon_isotropic_problem &pr, int n) {
    JacobianModel K;
    K.n = n;
    if (!pr.kin) {
        require_ptr(pr.J, "J (or kinematics and q)");
        if (pr.J_rows < 0 || pr.J_rows > n)
            fail(TENDON_E_DIMENSION,
                 format("J_rows = %d must be 0 (a square J) or 1..n = %d: a Jacobian with more rows "
                        "than joints cannot be isotropic", pr.J_rows, n));
        K.d = pr.J_rows ? pr.J_rows : n;
        require_finite(pr.J, K.d * n, "J", n);
        K.J0 = Eigen::Map<const RowMat>(pr.J, K.d, n);
        return K;
    }
    const tendon_kinematics &kin = *pr.kin;
    check_kinematics(&kin);
    if (kin.n_joints != n)
        fail(TENDON_E_DIMENSION,
             format("kinematics has %d joints but the routing has n = %d columns", kin.n_joints, n));
    K.d = task_dim(kin);
    require_task_dim(K.d, n);
    require_ptr(pr.q, "q");
    require_finite(pr.q, n, "q");
    K.J0.resize(K.d, n);
    evaluate_kinematics(kin, pr.q, nullptr, K.J0.data());
    if (pr.length_min || pr.length_max) {
        read_free_lengths(K, kin, pr.q, pr.length_min, pr.length_max);
    } else {
        K.n_len = kin.model == TENDON_MODEL_FINGER3 ? 3 : (kin.model == TENDON_MODEL_PLANAR ? n : 0);
        K.L0 = K.n_len ? Vec(Eigen::Map<const Vec>(kin.params, K.n_len)) : Vec();
    }
    return K;
}

// The size of the isotropy constraints' terms at the nominal point: ||J^T J||
// (d = n); ||S|| at the nominal radii (d < n), or ||J J^T|| / max(r)^2 where
// those radii give a rank-deficient A.
double isotropy_scale(const Problem &p, const RowMat &J0) {
    if (p.K.d == p.R.n) return (J0.transpose() * J0).norm();
    RowMat A(p.R.m, p.R.n);
    p.R.build(p.rnom.cwiseMax(p.rmin).cwiseMin(p.rmax).eval().data(), A.data());
    try {
        const double s = redundant_terms(A, J0).S.norm();
        if (s > 0.0 && std::isfinite(s)) return s;
    } catch (const UndefinedPoint &) {
    }
    return (J0 * J0.transpose()).norm() / (p.rscale * p.rscale);
}

Problem read_problem(const tendon_isotropic_problem &pr, const tendon_isotropic_options &opt) {
    Problem p;
    p.R = make_routing(pr.routing);
    const int m = p.R.m, n = p.R.n;
    if (m < n + 1)
        fail(TENDON_E_DIMENSION, format("m = %d tendons cannot control n = %d joints: m >= n + 1 needed", m, n));
    read_radii(p, pr);
    p.margin = opt.tension_margin;
    p.objective = opt.objective;
    p.K = read_jacobian(pr, n);
    p.layout();
    const RowMat J0 =
        p.K.free_lengths ? p.K.at(p.K.L0.cwiseMax(p.K.Lmin).cwiseMin(p.K.Lmax).eval().data()) : p.K.J0;
    if (!((J0.transpose() * J0).norm() > 0.0))
        fail(TENDON_E_INVALID_ARGUMENT, "J^T J is zero: the fingertip cannot move, no c > 0 exists");
    p.gscale = isotropy_scale(p, J0);
    return p;
}

// The least-squares c^2 at a start: <W, G>/<W, W> (d = n), trace(S)/d (d < n;
// the scale of S where A is rank-deficient there).
double start_c2(const Problem &p, const RowMat &A0, const RowMat &J0) {
    if (p.K.d == p.R.n) {
        const Mat W = A0.transpose() * A0, G = J0.transpose() * J0;
        return std::max(1e-6, (W.array() * G.array()).sum() / (W.array() * W.array()).sum());
    }
    try {
        return std::max(1e-12, redundant_terms(A0, J0).S.trace() / p.K.d);
    } catch (const UndefinedPoint &) {
        return std::max(1e-12, p.gscale / std::sqrt(double(p.K.d)));
    }
}

// Start 0 from the nominal radii (and lengths), start s > 0 from a point drawn
// by std::mt19937_64 seeded with seed + s; w is the least-squares c^2 there.
Vec start_point(const Problem &p, int s, unsigned seed) {
    const int P = p.P, m = p.R.m, n = p.R.n;
    std::mt19937_64 rng(std::uint64_t(seed) + std::uint64_t(s));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vec x0 = Vec::Zero(p.nvar);
    for (int k = 0; k < P; ++k)
        x0[k] = s == 0 ? std::min(std::max(p.rnom[k], p.rmin[k]), p.rmax[k])
                       : p.rmin[k] + u(rng) * (p.rmax[k] - p.rmin[k]);
    for (int l = 0; l < p.nL; ++l)
        x0[P + l] = s == 0 ? std::min(std::max(p.K.L0[l], p.K.Lmin[l]), p.K.Lmax[l])
                           : p.K.Lmin[l] + u(rng) * (p.K.Lmax[l] - p.K.Lmin[l]);
    RowMat A0(m, n);
    p.R.build(x0.data(), A0.data());
    x0[p.iw] = start_c2(p, A0, p.K.at(x0.data() + P));
    for (int i = 0; i < m; ++i) x0[p.it + i] = 1.0;
    if (p.iz >= 0) x0[p.iz] = x0.head(P).maxCoeff();
    return x0;
}

// One Ipopt solve under ipopt_mutex; returns its ApplicationReturnStatus and
// adds its iterations to *iterations.
int solve(const Ipopt::SmartPtr<IsoNLP> &nlp, int max_iter, int *iterations) {
    std::lock_guard<std::mutex> lock(ipopt_mutex);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
    o->SetIntegerValue("print_level", 0);
    o->SetStringValue("sb", "yes");
    o->SetStringValue("hessian_approximation", "limited-memory");
    o->SetNumericValue("tol", 1e-10);
    o->SetNumericValue("constr_viol_tol", 1e-12);
    // "Acceptable" must not mean a loose isotropy residual.
    o->SetNumericValue("acceptable_tol", 1e-9);
    // Radii exactly within their bounds: no relaxation that clamping would undo.
    o->SetNumericValue("bound_relax_factor", 0.0);
    o->SetNumericValue("acceptable_constr_viol_tol", 1e-12);
    o->SetIntegerValue("max_iter", max_iter);
    // A NaN or inf derivative ends the solve with a status (the start is
    // skipped) instead of reaching the linear solver, which does not check
    // its input.
    o->SetStringValue("check_derivatives_for_naninf", "yes");
    std::istringstream no_options_file;  // never read ./ipopt.opt
    int status = int(app->Initialize(no_options_file));
    if (status == int(Ipopt::Solve_Succeeded)) {
        status = int(app->OptimizeTNLP(nlp));
        Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
        if (IsValid(stats)) *iterations += stats->IterationCount();
    }
    return status;
}

// The outcome of the multi-start: the best feasible set and the set of
// smallest residual.
struct Search {
    Candidate best, closest;
    int iterations = 0, ok_solves = 0;
    std::string last_error;
};

// Runs start s and files its verified end point into *search. Ipopt statuses
// <= -10 (invalid problem and worse) skip the start; a callback error fails.
void run_start(const Problem &p, const tendon_isotropic_options &opt, const tendon_settings &st, int s,
               Search *search) {
    Ipopt::SmartPtr<IsoNLP> nlp = new IsoNLP(p, start_point(p, s, opt.seed));
    const int status = solve(nlp, opt.max_iter, &search->iterations);
    if (!nlp->callback_error.empty())
        fail(TENDON_E_OPTIMIZER, format("Ipopt stopped (%s) because a callback failed: %s",
                                        ipopt_status_name(status), nlp->callback_error.c_str()));
    if (status <= -10) {
        search->last_error =
            format("Ipopt failed with status %d (%s) at start %d", status, ipopt_status_name(status), s);
        // Too few unknowns for the equality constraints is left to Ipopt to
        // find: its status then comes back as TENDON_E_OPTIMIZER, with a hint.
        if (status == int(Ipopt::Not_Enough_Degrees_Of_Freedom))
            search->last_error += format(": %d equality constraints (isotropy, A^T t = 0, sum t = m) "
                                         "for %d unknowns; share fewer radii",
                                         p.niso + p.R.n + 1, p.nvar);
        return;
    }
    ++search->ok_solves;
    if (nlp->x_final.size() != p.nvar) return;
    Candidate c = verify(p, nlp->x_final, opt.residual_tol, st);
    c.start = s;
    c.status = status;
    if (c.feasible && (!search->best.feasible || c.objective < search->best.objective - 1e-12))
        search->best = c;
    if (c.residual < search->closest.residual) search->closest = c;
}

void write_message(tendon_isotropic_result *r, const Candidate &out, bool feasible, const Problem &p,
                   const tendon_isotropic_options &opt) {
    if (feasible) {
        std::snprintf(r->message, sizeof r->message,
                      "isotropic radius set found (start %d of %d, seed %u, Ipopt %s): residual "
                      "%.2e, c = %.6g, tension margin %.3g",
                      out.start, opt.n_starts, opt.seed, ipopt_status_name(out.status), out.residual, out.c,
                      out.margin);
    } else if (out.start >= 0) {
        std::snprintf(r->message, sizeof r->message,
                      "no isotropic radius set in these bounds (with tension margin %.3g) from %d "
                      "starts, seed %u: smallest residual found %.3e (start %d, Ipopt %s)",
                      p.margin, opt.n_starts, opt.seed, out.residual, out.start, ipopt_status_name(out.status));
    } else {
        std::snprintf(r->message, sizeof r->message,
                      "no isotropic radius set in these bounds from %d starts, seed %u: no start "
                      "gave a full-rank structure matrix", opt.n_starts, opt.seed);
    }
}

void write_isotropic_result(tendon_isotropic_result *r, const Search &search, const Problem &p,
                  const tendon_isotropic_options &opt) {
    const bool feasible = search.best.feasible;
    const Candidate &out = feasible ? search.best : search.closest;
    r->feasible = feasible ? 1 : 0;
    r->n_starts = opt.n_starts;
    r->seed = opt.seed;
    r->iterations = search.iterations;
    r->best_start = out.start;
    r->solver_status = out.status;
    std::snprintf(r->solver_status_name, sizeof r->solver_status_name, "%s", ipopt_status_name(out.status));
    r->residual = out.residual;
    r->c = out.c;
    r->tension_margin = out.margin;
    r->objective = out.objective;
    write_message(r, out, feasible, p, opt);
}

// Copies the returned set into the caller's optional outputs (nothing when no
// start gave a usable set).
void write_outputs(const Candidate &out, const Problem &p, double *A_out, double *radii_out,
                   double *lengths_out, double *tension_out) {
    if (out.start < 0) return;
    const int m = p.R.m, n = p.R.n;
    if (A_out) std::copy(out.A.data(), out.A.data() + m * n, A_out);
    if (radii_out) std::copy(out.radii.data(), out.radii.data() + p.P, radii_out);
    if (lengths_out && out.lengths.size())
        std::copy(out.lengths.data(), out.lengths.data() + out.lengths.size(), lengths_out);
    if (tension_out) std::copy(out.tension.data(), out.tension.data() + m, tension_out);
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

TENDON_API void tendon_isotropic_problem_default(tendon_isotropic_problem *p) {
    if (!p) return;
    p->routing = routing_default();
    p->J = nullptr;
    p->kin = nullptr;
    p->q = nullptr;
    p->length_min = nullptr;
    p->length_max = nullptr;
    p->r_min = nullptr;
    p->r_max = nullptr;
    p->r_nominal = nullptr;
    p->J_rows = 0;
}

TENDON_API int tendon_isotropic_radii(const tendon_isotropic_problem *problem,
                                      const tendon_isotropic_options *options, double *A_out,
                                      double *radii_out, double *lengths_out, double *tension_out,
                                      tendon_isotropic_result *result, tendon_error *err) {
    if (result) *result = tendon_isotropic_result{};
    return guard(err, [&] {
        require_ptr(problem, "problem");
        require_ptr(result, "result");
        const tendon_isotropic_options opt = read_isotropic_options(options);
        const tendon_settings st = settings_or_default(nullptr);
        const Problem p = read_problem(*problem, opt);
        Search search;
        for (int s = 0; s < opt.n_starts; ++s) run_start(p, opt, st, s, &search);
        if (search.ok_solves == 0) fail(TENDON_E_OPTIMIZER, search.last_error);
        write_isotropic_result(result, search, p, opt);
        write_outputs(search.best.feasible ? search.best : search.closest, p, A_out, radii_out, lengths_out,
                      tension_out);
    });
}

}  // extern "C"
