// Dexterous configurations and radii, with NLopt.
// v_a is a minimum over facets, so not smooth: a global derivative-free search
// (GN_DIRECT_L by default) followed by a local derivative-free polish
// (LN_SBPLX by default; LN_COBYLA when isotropy is imposed as a constraint).
//
// Callbacks follow NLopt's trampoline pattern: no exception leaves a callback;
// it records the reason, calls nlopt_force_stop and the error is reported after
// the solve returns. NLopt's random generator is process-global (this build has
// no thread-local state), so the stochastic algorithms (CRS2, ISRES) seed it
// and run under nlopt_rng_mutex; DIRECT-L and the local polish are deterministic.
#include "routing.hpp"
#include "ellipsoid.hpp"
#include "kinematics.hpp"
#include "rank.hpp"
#include "polytope.hpp"
#include "structure.hpp"
#include "workspace.hpp"

#include <nlopt.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <mutex>

namespace tendon {

namespace {

std::mutex nlopt_rng_mutex;

nlopt_algorithm global_algorithm(int a) {
    switch (a) {
        case TENDON_GLOBAL_DIRECT_L: return NLOPT_GN_DIRECT_L;
        case TENDON_GLOBAL_CRS2: return NLOPT_GN_CRS2_LM;
        case TENDON_GLOBAL_ISRES: return NLOPT_GN_ISRES;
        default:
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("options.global_algorithm = %d is not a TENDON_GLOBAL_* value (0..2)", a));
    }
}

nlopt_algorithm local_algorithm(int a) {
    switch (a) {
        case TENDON_LOCAL_SBPLX: return NLOPT_LN_SBPLX;
        case TENDON_LOCAL_NELDERMEAD: return NLOPT_LN_NELDERMEAD;
        case TENDON_LOCAL_BOBYQA: return NLOPT_LN_BOBYQA;
        case TENDON_LOCAL_NONE: return NLOPT_NUM_ALGORITHMS;
        default:
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("options.local_algorithm = %d is not a TENDON_LOCAL_* value (0..3)", a));
    }
}

const char *nlopt_status_name(nlopt_result r) {
    switch (r) {
        case NLOPT_FAILURE: return "NLOPT_FAILURE";
        case NLOPT_INVALID_ARGS: return "NLOPT_INVALID_ARGS";
        case NLOPT_OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
        case NLOPT_ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
        case NLOPT_FORCED_STOP: return "NLOPT_FORCED_STOP";
        case NLOPT_SUCCESS: return "NLOPT_SUCCESS";
        case NLOPT_STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
        case NLOPT_FTOL_REACHED: return "NLOPT_FTOL_REACHED";
        case NLOPT_XTOL_REACHED: return "NLOPT_XTOL_REACHED";
        case NLOPT_MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
        case NLOPT_MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
        default: return "unknown NLopt status";
    }
}

const char *short_name(nlopt_algorithm a) {
    switch (a) {
        case NLOPT_GN_DIRECT_L: return "GN_DIRECT_L";
        case NLOPT_GN_CRS2_LM: return "GN_CRS2_LM";
        case NLOPT_GN_ISRES: return "GN_ISRES";
        case NLOPT_LN_SBPLX: return "LN_SBPLX";
        case NLOPT_LN_NELDERMEAD: return "LN_NELDERMEAD";
        case NLOPT_LN_BOBYQA: return "LN_BOBYQA";
        case NLOPT_LN_COBYLA: return "LN_COBYLA";
        default: return "none";
    }
}

// One objective to maximise over a box, with the trampoline state and the
// caller's progress callback.
struct Objective {
    std::function<double(const double *)> f;  // value to maximise
    int evaluations = 0;
    std::string error;
    nlopt_opt current = nullptr;
    tendon_progress_fn progress = nullptr;
    void *progress_data = nullptr;
    int progress_every = 100, budget = 0;
};

double trampoline(unsigned n, const double *x, double *grad, void *data) {
    auto *o = static_cast<Objective *>(data);
    (void)n;
    if (grad) return 0.0;  // derivative-free algorithms only
    try {
        ++o->evaluations;
        if (o->progress && o->evaluations % o->progress_every == 0)
            o->progress(o->evaluations, o->budget, o->progress_data);
        return -o->f(x);  // NLopt minimises
    } catch (const std::exception &e) {
        o->error = e.what();
    } catch (...) {
        o->error = "unknown exception";
    }
    nlopt_force_stop(o->current);
    return std::numeric_limits<double>::infinity();
}

struct Constraint {
    std::function<double(const double *)> h;  // h(x) = 0 (equality) or <= 0
    Objective *owner;
};

double constraint_trampoline(unsigned, const double *x, double *grad, void *data) {
    auto *c = static_cast<Constraint *>(data);
    if (grad) return 0.0;
    try {
        return c->h(x);
    } catch (const std::exception &e) {
        c->owner->error = e.what();
    } catch (...) {
        c->owner->error = "unknown exception";
    }
    nlopt_force_stop(c->owner->current);
    return 0.0;
}

struct OptResult {
    std::vector<double> x;
    double value = -std::numeric_limits<double>::infinity();
    int evaluations = 0, global_evaluations = 0;
    nlopt_result global_status = NLOPT_SUCCESS, local_status = NLOPT_SUCCESS;
};

void check_setter(nlopt_result r, const char *what) {
    if (r != NLOPT_SUCCESS)
        fail(TENDON_E_OPTIMIZER, format("NLopt rejected %s (%s)", what, nlopt_status_name(r)));
}

// RAII for nlopt_opt so that every exit path destroys it; set up to maximise
// obj over [lo, hi] with an evaluation budget.
struct Opt {
    nlopt_opt o;
    Opt(nlopt_algorithm a, const std::vector<double> &lo, const std::vector<double> &hi,
        Objective &obj, int maxeval)
        : o(nlopt_create(a, unsigned(lo.size()))) {
        if (!o) fail(TENDON_E_OUT_OF_MEMORY, "nlopt_create failed");
        obj.current = o;
        try {
            check_setter(nlopt_set_lower_bounds(o, lo.data()), "the lower bounds");
            check_setter(nlopt_set_upper_bounds(o, hi.data()), "the upper bounds");
            check_setter(nlopt_set_min_objective(o, trampoline, &obj), "the objective");
            check_setter(nlopt_set_maxeval(o, maxeval), "the evaluation budget");
        } catch (...) {
            nlopt_destroy(o);
            throw;
        }
    }
    ~Opt() { nlopt_destroy(o); }
    Opt(const Opt &) = delete;
    Opt &operator=(const Opt &) = delete;
};

void check_status(nlopt_result r, const Objective &obj, const char *phase, const char *algo) {
    if (!obj.error.empty())
        fail(TENDON_E_OPTIMIZER, format("NLopt %s (%s) stopped with %s: the objective failed: %s", phase,
                                        algo, nlopt_status_name(r), obj.error.c_str()));
    if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED)
        fail(TENDON_E_OPTIMIZER, format("NLopt %s (%s) failed with status %d (%s)", phase, algo, int(r),
                                        nlopt_status_name(r)));
}

// Global search over [lo, hi], then a local polish from its best point. The
// polish may add inequality constraints h(x) <= 0: then LN_COBYLA is used.
OptResult maximise(Objective &obj, const std::vector<double> &lo, const std::vector<double> &hi,
                   const tendon_optimize_options &opt, const std::vector<Constraint *> &ineq) {
    const unsigned n = unsigned(lo.size());
    const nlopt_algorithm ga = global_algorithm(opt.global_algorithm);
    const nlopt_algorithm la = !ineq.empty() ? NLOPT_LN_COBYLA : local_algorithm(opt.local_algorithm);
    obj.progress = opt.progress;
    obj.progress_data = opt.progress_data;
    obj.progress_every = opt.progress_every;
    obj.budget = opt.global_evaluations + (la != NLOPT_NUM_ALGORITHMS ? opt.local_evaluations : 0);
    OptResult out;
    std::vector<double> x(n);
    for (unsigned i = 0; i < n; ++i) x[i] = 0.5 * (lo[i] + hi[i]);
    double fmin = 0.0;
    {
        Opt g(ga, lo, hi, obj, opt.global_evaluations);
        if (ga == NLOPT_GN_DIRECT_L) {
            out.global_status = nlopt_optimize(g.o, x.data(), &fmin);
        } else {
            std::lock_guard<std::mutex> lock(nlopt_rng_mutex);
            nlopt_srand(opt.seed);
            out.global_status = nlopt_optimize(g.o, x.data(), &fmin);
        }
        check_status(out.global_status, obj, "global search", short_name(ga));
    }
    out.global_evaluations = obj.evaluations;
    // DIRECT works in scaled coordinates and can return a point one rounding
    // error outside [lo, hi] (at an optimum on a bound); NLopt then refuses to
    // start the polish there with NLOPT_INVALID_ARGS. Clamp it back.
    for (unsigned i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], lo[i]), hi[i]);
    out.x = x;
    out.value = -fmin;
    if (la != NLOPT_NUM_ALGORITHMS && opt.local_evaluations > 0) {
        Opt l(la, lo, hi, obj, opt.local_evaluations);
        check_setter(nlopt_set_xtol_rel(l.o, opt.xtol_rel), "xtol_rel");
        for (Constraint *c : ineq)
            check_setter(nlopt_add_inequality_constraint(l.o, constraint_trampoline, c, 0.0),
                         "an inequality constraint");
        std::vector<double> y = x;
        double f2 = 0.0;
        out.local_status = nlopt_optimize(l.o, y.data(), &f2);
        check_status(out.local_status, obj, "local polish", short_name(la));
        // Keep the polish only when it improved (constrained: always, it enforces the constraint).
        if (!ineq.empty() || -f2 >= out.value) {
            out.x = y;
            out.value = -f2;
        }
    }
    out.evaluations = obj.evaluations;
    return out;
}

void write_optimum(tendon_optimum *r, const OptResult &o, const tendon_optimize_options &opt,
                  bool constrained) {
    r->evaluations = o.evaluations;
    r->global_evaluations = o.global_evaluations;
    r->global_status = int(o.global_status);
    r->local_status = int(o.local_status);
    r->seed = opt.seed;
    std::snprintf(r->global_algorithm, sizeof r->global_algorithm, "%s",
                  short_name(global_algorithm(opt.global_algorithm)));
    const nlopt_algorithm la = constrained ? NLOPT_LN_COBYLA : local_algorithm(opt.local_algorithm);
    std::snprintf(r->local_algorithm, sizeof r->local_algorithm, "%s",
                  short_name(la));
}

tendon_optimize_options read_optimize_options(const tendon_optimize_options *options) {
    tendon_optimize_options opt;
    tendon_optimize_options_default(&opt);
    if (options) opt = *options;
    global_algorithm(opt.global_algorithm);
    local_algorithm(opt.local_algorithm);
    if (opt.global_evaluations < 1)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("options.global_evaluations = %d must be >= 1", opt.global_evaluations));
    if (opt.local_evaluations < 0)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("options.local_evaluations = %d must be >= 0", opt.local_evaluations));
    if (!(opt.xtol_rel > 0.0 && opt.xtol_rel < 1.0))
        fail(TENDON_E_INVALID_ARGUMENT, format("options.xtol_rel = %g must be in (0, 1)", opt.xtol_rel));
    if (opt.progress_every < 1)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("options.progress_every = %d must be >= 1 (evaluations between progress calls)",
                    opt.progress_every));
    return opt;
}

void read_box(int n, const double *lo, const double *hi, const char *lo_name, const char *hi_name,
              std::vector<double> &l, std::vector<double> &h) {
    require_ptr(lo, lo_name);
    require_ptr(hi, hi_name);
    require_finite(lo, n, lo_name);
    require_finite(hi, n, hi_name);
    l.assign(lo, lo + n);
    h.assign(hi, hi + n);
    for (int i = 0; i < n; ++i)
        if (!(l[i] < h[i]))
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("%s[%d] = %g must be < %s[%d] = %g", lo_name, i, l[i], hi_name, i, h[i]));
}

// v_a at q for (A, kin): the per-configuration routine of the maps.
struct VaEvaluator {
    const tendon_kinematics *kin;
    int m, n, d;
    Vec lo, hi;
    tendon_settings st;
    std::vector<double> J, work;
    VaEvaluator(const tendon_kinematics *k, int m_, const Vec &lo_, const Vec &hi_,
                const tendon_settings &s)
        : kin(k), m(m_), n(k->n_joints), d(task_dim(*k)), lo(lo_), hi(hi_), st(s),
          J(d * n), work(square_va_work_size(n)) {}
    double operator()(const double *A, const double *q) {
        evaluate_kinematics(*kin, q, nullptr, J.data());
        if (d == n)
            return square_dexterous_velocity(m, n, A, J.data(), lo.data(), hi.data(), st.rank_tol,
                                             work.data(), nullptr);
        return dexterous_velocity(CMap(A, m, n), CMap(J.data(), d, n), lo, hi, st, nullptr);
    }
    // The library's singularity rule at q, the one operator() applies: d < n,
    // rank J < d by jacobian_rank (the polytope's test); d = n, the closed
    // form's reciprocal-condition test, which reads J only (A is any full-rank
    // structure matrix). Either way S_v is flat and v_a = 0 for every A.
    bool singular(const double *A, const double *q) {
        evaluate_kinematics(*kin, q, nullptr, J.data());
        if (d < n) return jacobian_rank(CMap(J.data(), d, n), st.rank_tol) < d;
        bool flat = false;
        square_dexterous_velocity(m, n, A, J.data(), lo.data(), hi.data(), st.rank_tol, work.data(), &flat);
        return flat;
    }
};

// The checked inputs of tendon_best_radii.
struct RadiiProblem {
    const tendon_kinematics *kin = nullptr;
    Routing R;
    int m = 0, n = 0, P = 0, k = 0, aggregate = TENDON_AGGREGATE_MIN, isotropic_at = -1;
    Vec lo, hi;                  // tendon speed limits
    std::vector<double> rl, rh;  // radius bounds, the NLopt search box
    const double *Q = nullptr;
    double margin = 0.05;
};

void read_configurations(RadiiProblem &p, const tendon_best_radii_problem &pr) {
    const int n = p.n, k = pr.k;
    if (k < 1) fail(TENDON_E_DIMENSION, format("k = %d configurations: at least one needed", k));
    if (k > std::numeric_limits<int>::max() / n)
        fail(TENDON_E_DIMENSION, format("k = %d configurations exceed the int range", k));
    require_ptr(pr.Q, "Q");
    require_finite(pr.Q, k * n, "Q", n);
    p.k = k;
    p.Q = pr.Q;
}

void read_design_goal(RadiiProblem &p, const tendon_best_radii_problem &pr) {
    if (pr.aggregate != TENDON_AGGREGATE_MIN && pr.aggregate != TENDON_AGGREGATE_MEAN)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("aggregate = %d must be TENDON_AGGREGATE_MIN (0) or TENDON_AGGREGATE_MEAN (1)",
                    pr.aggregate));
    if (!(pr.tension_margin > 0.0 && pr.tension_margin < 1.0))
        fail(TENDON_E_INVALID_ARGUMENT,
             format("tension_margin = %g must be in (0, 1): min(t)/mean(t)", pr.tension_margin));
    if (pr.isotropic_at < -1 || pr.isotropic_at >= p.k)
        fail(TENDON_E_INVALID_ARGUMENT,
             format("isotropic_at = %d must be -1 (no isotropy) or a configuration index 0..%d",
                    pr.isotropic_at, p.k - 1));
    p.aggregate = pr.aggregate;
    p.margin = pr.tension_margin;
    p.isotropic_at = pr.isotropic_at;
}

RadiiProblem read_radii_problem(const tendon_best_radii_problem &pr, const double *radii_out,
                                const tendon_optimum *result) {
    RadiiProblem p;
    check_kinematics(pr.kin);
    p.kin = pr.kin;
    p.R = make_routing(pr.routing);
    p.m = p.R.m;
    p.n = p.R.n;
    p.P = p.R.n_radii;
    if (p.n != pr.kin->n_joints)
        fail(TENDON_E_DIMENSION, format("routing.n = %d columns but the kinematics has %d joints", p.n,
                                        pr.kin->n_joints));
    require_task_dim(task_dim(*pr.kin), p.n);  // as in tendon_best_configuration
    require_ptr(radii_out, "radii_out");
    require_ptr(result, "result");
    read_limits(p.m, pr.s_min, pr.s_max, p.lo, p.hi);
    check_bounds(p.P, pr.r_min, pr.r_max, "r_min", "r_max");
    read_box(p.P, pr.r_min, pr.r_max, "r_min", "r_max", p.rl, p.rh);
    read_configurations(p, pr);
    read_design_goal(p, pr);
    return p;
}

// The design measures of a radius set: v_a aggregated over the configurations
// (after scaling the set down to its bounds), the tension margin and the
// isotropy residual. Scratch buffers are members: one evaluator per call.
struct RadiiDesign {
    const RadiiProblem &p;
    tendon_settings st;
    VaEvaluator va;
    RowMat A, Jiso;
    std::vector<double> scaled;
    std::vector<int> active;  // the configurations that are not singular
    int failed = 0;           // v_a evaluations that raised an error

    RadiiDesign(const RadiiProblem &p_, const tendon_settings &s)
        : p(p_), st(s), va(p_.kin, p_.m, p_.lo, p_.hi, s), A(p_.m, p_.n), scaled(p_.P) {
        if (p.isotropic_at >= 0) {
            Jiso.resize(task_dim(*p.kin), p.n);
            evaluate_kinematics(*p.kin, p.Q + p.isotropic_at * p.n, nullptr, Jiso.data());
        }
    }

    // v_a(alpha r) = v_a(r) / alpha while isotropy and the tension margin are
    // scale-free: the candidate is scaled down until one radius meets its
    // lower bound (alpha = min_p r_p / r_min_p >= 1 inside the box). The
    // quotient r_p / (r_p / r_min_p) can round one ulp below r_min_p, so the
    // radius that defines alpha is set to its bound exactly and the others are
    // kept inside theirs: the result lies in the box and a second rescale
    // leaves it unchanged (alpha = 1).
    const double *rescale(const double *r) {
        double alpha = std::numeric_limits<double>::infinity();
        int tight = 0;
        for (int q = 0; q < p.P; ++q)
            if (r[q] / p.rl[q] < alpha) alpha = r[q] / p.rl[q], tight = q;
        if (!(alpha > 1.0)) {
            std::copy(r, r + p.P, scaled.begin());
            return scaled.data();
        }
        for (int q = 0; q < p.P; ++q) scaled[q] = std::min(std::max(r[q] / alpha, p.rl[q]), p.rh[q]);
        scaled[tight] = p.rl[tight];
        return scaled.data();
    }

    // Leaves out the configurations where v_a = 0 for every radius set (a
    // singular J): they would pin the worst case at 0 and make the search flat.
    void exclude_singular() {
        p.R.build(p.rh.data(), A.data());
        for (int c = 0; c < p.k; ++c)
            if (!va.singular(A.data(), p.Q + c * p.n)) active.push_back(c);
        if (active.empty())
            fail(TENDON_E_INVALID_ARGUMENT,
                 format("all %d configurations are singular (rank J < d = %d, e.g. Q[0]): v_a = 0 "
                        "there for every radius set, so there is nothing to maximise; choose "
                        "configurations away from the singularities (a straight finger is one)",
                        p.k, va.d));
    }

    // v_a at configuration c; an error there counts as 0 (v_a's lower bound)
    // instead of ending the search.
    double va_at(int c) {
        try {
            return va(A.data(), p.Q + c * p.n);
        } catch (const Error &) {
            ++failed;
            return 0.0;
        }
    }

    // The design value: the aggregate of v_a over the configurations that are not singular.
    double value(const double *r) {
        p.R.build(rescale(r), A.data());
        const bool worst = p.aggregate == TENDON_AGGREGATE_MIN;
        double agg = worst ? std::numeric_limits<double>::infinity() : 0.0;
        for (int c : active) {
            const double v = va_at(c);
            agg = worst ? std::min(agg, v) : agg + v / double(active.size());
        }
        return agg;
    }

    // Controllability: margin of the best positive tension vector (0 when none).
    double margin(const double *r) {
        p.R.build(r, A.data());
        const CMap Am(A.data(), p.m, p.n);
        if (numerical_rank(Mat(A), st.rank_tol) < p.n) return 0.0;
        const TensionResult t = positive_tension(Am, st);
        return t.exists ? t.margin : 0.0;
    }

    double iso_residual(const double *r) {
        p.R.build(r, A.data());
        // tendon_isotropy's criterion: eq. 10 for d = n, J (A^T A)^-1 J^T = c^2 I for d < n.
        return isotropy(CMap(A.data(), p.m, p.n), CMap(Jiso.data(), Jiso.rows(), p.n), st).residual;
    }
};

// Global phase: infeasible radii score below every feasible design. With
// isotropy imposed, the polish is LN_COBYLA under residual <= 1e-9 and
// margin >= tension_margin.
OptResult search_radii(RadiiDesign &d, const tendon_optimize_options &opt) {
    const RadiiProblem &p = d.p;
    const double scale = d.value(p.rh.data()) + 1.0;
    Objective obj;
    obj.f = [&](const double *r) {
        const double mg = d.margin(r);
        double f = mg >= p.margin ? d.value(r) : -scale * (1.0 + p.margin - mg);
        if (p.isotropic_at >= 0) f -= scale * 10.0 * d.iso_residual(r);
        return f;
    };
    Constraint iso_c{[&](const double *r) { return d.iso_residual(r) - 1e-9; }, &obj};
    Constraint tension_c{[&](const double *r) { return p.margin - d.margin(r); }, &obj};
    const bool constrained = p.isotropic_at >= 0;
    return maximise(obj, p.rl, p.rh, opt,
                    constrained ? std::vector<Constraint *>{&iso_c, &tension_c} : std::vector<Constraint *>{});
}

void write_radii_result(tendon_optimum *r, RadiiDesign &d, const double *radii, const OptResult &o) {
    const RadiiProblem &p = d.p;
    r->v_a = d.value(radii);
    r->tension_margin = d.margin(radii);
    r->isotropy_residual = p.isotropic_at >= 0 ? d.iso_residual(radii) : -1.0;
    r->feasible = r->tension_margin >= p.margin * (1.0 - 1e-9) &&
                  (p.isotropic_at < 0 || r->isotropy_residual <= 1e-8);
    r->excluded_configurations = p.k - int(d.active.size());
    r->failed_evaluations = d.failed;
    const std::string iso =
        p.isotropic_at >= 0 ? format(", isotropy residual %.2e", r->isotropy_residual) : std::string();
    std::string notes;
    if (r->excluded_configurations)
        notes += format("; %d of %d configurations excluded: J singular there (v_a = 0 for any radii)",
                        r->excluded_configurations, p.k);
    if (d.failed) notes += format("; %d v_a evaluations failed and counted as 0", d.failed);
    std::snprintf(r->message, sizeof r->message,
                  "%s radii: %s v_a = %.10g, tension margin %.3g%s after %d evaluations (%s, %s)%s",
                  r->feasible ? "best" : "no feasible", p.aggregate == TENDON_AGGREGATE_MIN ? "worst-case" : "mean",
                  r->v_a, r->tension_margin, iso.c_str(), o.evaluations, r->global_algorithm, r->local_algorithm,
                  notes.c_str());
}

}  // namespace

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API void tendon_optimize_options_default(tendon_optimize_options *o) {
    if (!o) return;
    o->global_algorithm = TENDON_GLOBAL_DIRECT_L;
    o->local_algorithm = TENDON_LOCAL_SBPLX;
    o->global_evaluations = 3000;
    o->local_evaluations = 2000;
    o->xtol_rel = 1e-10;
    o->seed = 0;
    o->progress = nullptr;
    o->progress_data = nullptr;
    o->progress_every = 100;
}

TENDON_API int tendon_best_configuration(const tendon_kinematics *kin, int m, const double *A,
                                         const double *s_min, const double *s_max,
                                         const double *q_min, const double *q_max,
                                         const tendon_optimize_options *options, double *q_out,
                                         tendon_optimum *result, tendon_error *err) {
    if (result) *result = tendon_optimum{};
    return guard(err, [&] {
        check_kinematics(kin);
        const int n = kin->n_joints;
        require_dims(m, n);
        // d <= n, as tendon_dexterous_velocity requires (its polytope path
        // projects an n-dimensional P into d <= n dimensions).
        require_task_dim(task_dim(*kin), n);
        require_ptr(A, "A");
        require_ptr(q_out, "q_out");
        require_ptr(result, "result");
        require_finite(A, m * n, "A", n);
        const tendon_settings st = settings_or_default(nullptr);
        require_rank(CMap(A, m, n), st.rank_tol);
        Vec lo, hi;
        read_limits(m, s_min, s_max, lo, hi);
        std::vector<double> ql, qh;
        read_box(n, q_min, q_max, "q_min", "q_max", ql, qh);
        const tendon_optimize_options opt = read_optimize_options(options);
        VaEvaluator va(kin, m, lo, hi, st);
        Objective obj;
        obj.f = [&](const double *q) { return va(A, q); };
        const OptResult o = maximise(obj, ql, qh, opt, {});
        // NLopt's local polish can end one ulp outside the box (q = -3.8750000000000004
        // for q_min = -3.875): the answer is inside it, always.
        for (int j = 0; j < n; ++j) q_out[j] = std::min(std::max(o.x[j], ql[j]), qh[j]);
        write_optimum(result, o, opt, false);
        // Re-evaluate at the returned point: the reported v_a is exactly v_a(q_out).
        result->v_a = va(A, q_out);
        std::snprintf(result->message, sizeof result->message,
                      "best configuration: v_a = %.10g after %d evaluations (%s %d, then %s: %s)",
                      result->v_a, o.evaluations, result->global_algorithm, o.global_evaluations,
                      result->local_algorithm, nlopt_status_name(o.local_status));
    });
}

TENDON_API void tendon_best_radii_problem_default(tendon_best_radii_problem *p) {
    if (!p) return;
    p->kin = nullptr;
    p->routing = routing_default();
    p->r_min = nullptr;
    p->r_max = nullptr;
    p->s_min = nullptr;
    p->s_max = nullptr;
    p->k = 0;
    p->Q = nullptr;
    p->aggregate = TENDON_AGGREGATE_MIN;
    p->tension_margin = 0.05;
    p->isotropic_at = -1;
}

TENDON_API int tendon_best_radii(const tendon_best_radii_problem *problem,
                                 const tendon_optimize_options *options, double *radii_out,
                                 double *A_out, tendon_optimum *result, tendon_error *err) {
    if (result) *result = tendon_optimum{};
    return guard(err, [&] {
        require_ptr(problem, "problem");
        const tendon_settings st = settings_or_default(nullptr);
        const RadiiProblem p = read_radii_problem(*problem, radii_out, result);
        const tendon_optimize_options opt = read_optimize_options(options);
        RadiiDesign d(p, st);
        d.exclude_singular();
        const bool constrained = p.isotropic_at >= 0;
        OptResult o = search_radii(d, opt);
        for (int r = 0; r < p.P; ++r) o.x[r] = std::min(std::max(o.x[r], p.rl[r]), p.rh[r]);
        const double *best = d.rescale(o.x.data());
        std::copy(best, best + p.P, radii_out);
        p.R.build(radii_out, d.A.data());
        if (A_out) std::copy(d.A.data(), d.A.data() + p.m * p.n, A_out);
        write_optimum(result, o, opt, constrained);
        write_radii_result(result, d, radii_out, o);
    });
}

}  // extern "C"
