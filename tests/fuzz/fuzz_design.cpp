// Fuzz target: the design tools, tendon_isotropic_radii (Ipopt),
// tendon_best_configuration and tendon_best_radii (NLopt), on small problems
// with tiny start / iteration / evaluation caps so that one input runs in a
// few milliseconds. Invariants: a documented status (TENDON_E_OPTIMIZER
// included) with a message; results inside the given bounds; A_out is the
// routing built from the returned radii; no NaN; every claim (feasible,
// residual, tension margin, v_a) holds when recomputed independently through
// other C API calls (tendon_isotropy, tendon_structure_analyze, tendon_jacobian,
// tendon_dexterous_velocity).
#include "fuzz_common.hpp"

using namespace fuzz;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_design_status(int rc, const tendon_error &err, const char *fn) {
    if (rc == TENDON_E_OPTIMIZER) {  // documented for the design tools
        FUZZ_CHECK(err.code == rc && err.message[0] != 0, "%s: optimiser failure without message", fn);
        return;
    }
    check_status(rc, err, fn);
}

bool terminated(const char *s, size_t cap) { return std::memchr(s, 0, cap) != nullptr; }

// A small finger: model, joints, parameters. square: d = n wanted (isotropy).
struct Finger {
    tendon_kinematics kin{};
    std::vector<double> params;
    int n = 1, np = 0, d = 2;
};

Finger finger(Bytes &in, bool square) {
    Finger f;
    const uint8_t shape = in.byte();
    f.kin.model = 1 + shape % 3;
    if (square)
        f.kin.n_joints = f.kin.model == TENDON_MODEL_PLANAR ? 2 : 3;
    else
        f.kin.n_joints = f.kin.model == TENDON_MODEL_FINGER3 ? 3 : in.range(1, 4);
    if (shape == 0xff) f.kin.model = 0;  // not a model
    f.n = f.kin.n_joints;
    f.np = f.kin.model == TENDON_MODEL_PLANAR ? f.n : f.kin.model == TENDON_MODEL_FINGER3 ? 3 : 4 * f.n;
    f.params.assign(static_cast<size_t>(4) * f.n, 0.0);
    for (int k = 0; k < f.np; ++k) f.params[k] = in.value();
    f.kin.params = f.params.data();
    f.d = f.kin.model == TENDON_MODEL_PLANAR ? 2 : 3;
    return f;
}

// Routing: m x n signs (-1/0/+1; 3 = an invalid sign now and then) and an
// optional share table.
struct Routing {
    std::vector<int> pattern, share;
    int n_radii = 0;
    bool use_share = false;
};

Routing routing(Bytes &in, int m, int n) {
    Routing r;
    r.pattern.resize(static_cast<size_t>(m) * n);
    int nnz = 0;
    for (int &s : r.pattern) {
        const uint8_t b = in.byte();
        s = b == 0xff ? 3 : int(b % 3) - 1;
        nnz += s != 0;
    }
    r.use_share = in.flag();
    r.share.assign(static_cast<size_t>(m) * n, 0);
    if (r.use_share) {
        r.n_radii = in.range(1, std::max(1, nnz));
        for (int &s : r.share) s = in.range(0, r.n_radii - 1);
        if (in.byte() == 0xff) r.share[0] = r.n_radii;  // out of range (if pattern[0] != 0)
    } else {
        r.n_radii = nnz;
        if (in.byte() == 0xff) r.n_radii = nnz + 1;  // wrong count
    }
    return r;
}

// The A the library must build from radii: sign * radius of the entry's group.
std::vector<double> build(const Routing &r, int m, int n, const double *radii) {
    std::vector<double> A(static_cast<size_t>(m) * n, 0.0);
    int next = 0;
    for (int e = 0; e < m * n; ++e)
        if (r.pattern[e]) A[e] = r.pattern[e] * radii[r.use_share ? r.share[e] : next++];
    return A;
}

// Returned radii inside their bounds, and A_out exactly the routing built
// from them; returns that A.
std::vector<double> checked_radii(const Routing &R, int m, int n, const std::vector<double> &radii,
                                  const std::vector<double> &rmin, const std::vector<double> &rmax,
                                  const std::vector<double> &A_out) {
    for (int p = 0; p < R.n_radii; ++p)
        FUZZ_CHECK(radii[p] >= rmin[p] && radii[p] <= rmax[p], "radius %d = %.17g outside [%.17g, %.17g]", p,
                   radii[p], rmin[p], rmax[p]);
    std::vector<double> A = build(R, m, n, radii.data());
    for (int e = 0; e < m * n; ++e)
        FUZZ_CHECK(same_bits(A[e], A_out[e]), "A_out[%d] = %.17g but the radii give %.17g", e, A_out[e], A[e]);
    return A;
}

void dump_routing(const Routing &r, int m, int n) {
    if (!verbose()) return;
    const std::vector<double> sign(r.pattern.begin(), r.pattern.end()), share(r.share.begin(), r.share.end());
    dump("pattern", sign.data(), m, n);
    if (r.use_share) dump("share", share.data(), m, n);
    std::fprintf(stderr, "n_radii %d\n", r.n_radii);
}

// Radius (or length) bounds: mostly 0 < lo <= hi, sometimes nasty.
void bounds(Bytes &in, int count, std::vector<double> &lo, std::vector<double> &hi) {
    lo.resize(static_cast<size_t>(count) + 1);
    hi.resize(static_cast<size_t>(count) + 1);
    for (int p = 0; p < count; ++p) {
        if (in.byte() % 8 == 0) {
            lo[p] = in.nasty();
            hi[p] = in.nasty();
        } else {
            lo[p] = in.range(1, 32) / 8.0;
            hi[p] = lo[p] + in.range(0, 32) / 8.0;
        }
    }
}

// Speed limits as in the polytope target: symmetric, one-sided or any.
const double *limits(Bytes &in, int m, std::vector<double> &lo, std::vector<double> &hi) {
    lo.resize(static_cast<size_t>(m));
    hi.resize(static_cast<size_t>(m));
    const int mode = in.range(0, 2);
    for (int i = 0; i < m; ++i) {
        hi[i] = mode == 1 && in.flag() ? 0.0 : (in.byte() % 8 == 0 ? in.value() : in.range(1, 8) / 2.0);
        lo[i] = mode == 1 && hi[i] != 0.0 ? 0.0 : (in.byte() % 8 == 0 ? in.value() : -in.range(1, 8) / 2.0);
    }
    if (mode == 0) {
        for (int i = 0; i < m; ++i) lo[i] = -hi[i];
        return nullptr;
    }
    return lo.data();
}

double pick(Bytes &in, double usual, std::initializer_list<double> others) {
    const uint8_t b = in.byte();
    if (b % 16 == 15) return in.nasty();
    const int k = b % (int(others.size()) + 1);
    return k == 0 ? usual : others.begin()[k - 1];
}

tendon_optimize_options opt_options(Bytes &in) {
    tendon_optimize_options o;
    tendon_optimize_options_default(&o);
    o.global_algorithm = in.byte() == 0xff ? 3 : in.range(0, 2);
    o.local_algorithm = in.byte() == 0xff ? -1 : in.range(0, 3);
    o.global_evaluations = in.byte() == 0xff ? 0 : in.range(1, 24);
    o.local_evaluations = in.byte() == 0xff ? -1 : in.range(0, 16);
    o.xtol_rel = pick(in, 1e-10, {1e-3, 0.5});
    o.seed = in.byte();
    if (verbose())
        std::fprintf(stderr, "options: global %d (%d evaluations) local %d (%d) xtol_rel %g seed %u\n",
                     o.global_algorithm, o.global_evaluations, o.local_algorithm, o.local_evaluations, o.xtol_rel,
                     o.seed);
    return o;
}

// The v_a a per-configuration call gives at q (J = tendon_jacobian): the
// value the optimisers must report.
double va_at(const Finger &f, int m, const double *A, const double *s_min, const double *s_max,
             const double *q, const char *who) {
    std::vector<double> J(static_cast<size_t>(f.d) * f.n);
    tendon_error e{};
    int r = tendon_jacobian(&f.kin, q, J.data(), &e);
    FUZZ_CHECK(r == TENDON_OK, "%s: tendon_jacobian at its own point fails: %s", who, e.message);
    double v = -7.0;
    r = tendon_dexterous_velocity(m, f.n, A, f.d, J.data(), s_min, s_max, nullptr, &v, nullptr, &e);
    FUZZ_CHECK(r == TENDON_OK, "%s: tendon_dexterous_velocity at its own point fails (%d): %s", who, r,
               e.message);
    return v;
}

// tendon_structure_analyze on A: the margin of its tension vector (0 if none).
double margin_of(int m, int n, const double *A, std::vector<double> *t) {
    tendon_structure_report rep{};
    tendon_error e{};
    const int r = tendon_structure_analyze(m, n, A, nullptr, t ? t->data() : nullptr, &rep, &e);
    FUZZ_CHECK(r == TENDON_OK, "tendon_structure_analyze on a returned A fails (%d): %s", r, e.message);
    return rep.has_tension_vector ? rep.tension_margin : 0.0;
}

void fuzz_isotropic(Bytes &in) {
    const bool use_kin = in.flag();
    Finger f = finger(in, true);
    const int n = use_kin ? f.n : in.range(2, 3);
    const int m = in.range(n, n + 2);  // m = n is rejected (m >= n + 1)
    Routing R = routing(in, m, n);
    std::vector<double> J = in.matrix(n, n), q(static_cast<size_t>(n));
    for (double &x : q) x = in.value();
    const bool free_lengths = use_kin && in.flag();
    std::vector<double> lmin, lmax;
    bounds(in, std::max(f.np, 1), lmin, lmax);
    std::vector<double> rmin, rmax, rnom(static_cast<size_t>(R.n_radii) + 1);
    bounds(in, R.n_radii, rmin, rmax);
    const bool use_nom = in.flag();
    for (int p = 0; p < R.n_radii; ++p) rnom[p] = rmin[p] + (rmax[p] - rmin[p]) * in.range(0, 4) / 4.0;
    tendon_isotropic_options o;
    tendon_isotropic_options_default(&o);
    o.objective = in.byte() == 0xff ? 2 : in.range(0, 1);
    o.tension_margin = pick(in, 0.05, {0.01, 0.2, 0.5});
    o.n_starts = in.range(1, 2);
    o.max_iter = in.byte() == 0xff ? 0 : in.range(1, 4);
    o.residual_tol = pick(in, 1e-8, {1e-4, 0.3});
    o.seed = in.byte();

    dump_routing(R, m, n);
    if (!use_kin) dump("J", J.data(), n, n);
    dump("r_min", rmin.data(), 1, R.n_radii);
    dump("r_max", rmax.data(), 1, R.n_radii);

    const int P = R.n_radii > 0 ? R.n_radii : 1;
    std::vector<double> A_out(static_cast<size_t>(m) * n, -7.0), radii(static_cast<size_t>(P), -7.0),
        lengths(static_cast<size_t>(std::max(f.np, 1)), -7.0), t_out(static_cast<size_t>(m), -7.0);
    tendon_isotropic_result res;
    tendon_error err{};
    tendon_isotropic_problem prob;
    tendon_isotropic_problem_default(&prob);
    prob.routing = {m, n, R.pattern.data(), R.use_share ? R.share.data() : nullptr, R.n_radii};
    prob.J = J.data();
    prob.kin = use_kin ? &f.kin : nullptr;
    prob.q = q.data();
    prob.length_min = free_lengths ? lmin.data() : nullptr;
    prob.length_max = free_lengths ? lmax.data() : nullptr;
    prob.r_min = rmin.data();
    prob.r_max = rmax.data();
    prob.r_nominal = use_nom ? rnom.data() : nullptr;
    const int rc = tendon_isotropic_radii(&prob, &o, A_out.data(), radii.data(), lengths.data(), t_out.data(),
                                          &res, &err);
    check_design_status(rc, err, "tendon_isotropic_radii");
    if (rc != TENDON_OK) return;
    if (verbose()) std::fprintf(stderr, "result: %s\n", res.message);
    FUZZ_CHECK(terminated(res.message, sizeof res.message) && res.message[0], "result message empty");
    FUZZ_CHECK(terminated(res.solver_status_name, sizeof res.solver_status_name) && res.solver_status_name[0] &&
                   std::strcmp(res.solver_status_name, "unknown") != 0,
               "solver_status_name '%.*s' for status %d", int(sizeof res.solver_status_name),
               res.solver_status_name, res.solver_status);
    FUZZ_CHECK(res.feasible == 0 || res.feasible == 1, "feasible = %d", res.feasible);
    FUZZ_CHECK(res.n_starts == o.n_starts && res.best_start >= -1 && res.best_start < o.n_starts,
               "best_start %d of %d", res.best_start, res.n_starts);
    FUZZ_CHECK(!std::isnan(res.residual) && !std::isnan(res.c) && !std::isnan(res.tension_margin) &&
                   !std::isnan(res.objective),
               "NaN in the result: residual %g c %g margin %g objective %g", res.residual, res.c,
               res.tension_margin, res.objective);
    if (res.feasible) FUZZ_CHECK(res.best_start >= 0, "feasible without a start");
    if (res.best_start < 0) return;  // no start gave a full-rank A: nothing written
    FUZZ_CHECK(std::isfinite(res.residual) && res.residual >= 0.0 && std::isfinite(res.c) && res.c >= 0.0,
               "residual %g c %g", res.residual, res.c);
    const std::vector<double> A = checked_radii(R, m, n, radii, rmin, rmax, A_out);

    // J of the returned set: the fixed J, J(kin, q), or J with the returned lengths.
    std::vector<double> Jr = J, lp = f.params;
    if (use_kin) {
        tendon_kinematics k2 = f.kin;
        if (free_lengths) {
            for (int l = 0; l < f.np; ++l) {
                FUZZ_CHECK(lengths[l] >= lmin[l] && lengths[l] <= lmax[l],
                           "length %d = %.17g outside [%.17g, %.17g]", l, lengths[l], lmin[l], lmax[l]);
                lp[l] = lengths[l];
            }
            k2.params = lp.data();
        }
        tendon_error e{};
        FUZZ_CHECK(tendon_jacobian(&k2, q.data(), Jr.data(), &e) == TENDON_OK, "jacobian: %s", e.message);
    }
    tendon_isotropy_result iso{};
    tendon_error e{};
    const int ri = tendon_isotropy(m, n, A.data(), n, Jr.data(), nullptr, &iso, &e);
    check_status(ri, e, "tendon_isotropy");
    FUZZ_CHECK(ri == TENDON_OK, "returned set rejected by tendon_isotropy (%d): %s", ri, e.message);
    // With free lengths the library forms J = sum_l L_l B_l, which rounds
    // differently from tendon_jacobian with those lengths.
    const double slack = free_lengths ? 1e-9 : 0.0;
    if (!free_lengths)
        FUZZ_CHECK(same_bits(iso.residual, res.residual) && same_bits(iso.c, res.c),
                   "reported residual %.17g c %.17g, tendon_isotropy gives %.17g %.17g", res.residual, res.c,
                   iso.residual, iso.c);
    std::vector<double> t(static_cast<size_t>(m), -7.0);
    const double mg = margin_of(m, n, A.data(), &t);
    FUZZ_CHECK(same_bits(mg, res.tension_margin), "reported margin %.17g, tendon_structure_analyze %.17g",
               res.tension_margin, mg);
    for (int i = 0; i < m; ++i)
        FUZZ_CHECK(same_bits(t[i], t_out[i]), "tension_out[%d] = %.17g, analyze gives %.17g", i,
                   t_out[i], t[i]);
    if (res.feasible) {
        FUZZ_CHECK(iso.residual <= o.residual_tol + slack,
                   "claimed isotropic, but tendon_isotropy residual %.17g > %g", iso.residual, o.residual_tol);
        FUZZ_CHECK(mg >= o.tension_margin * (1.0 - 1e-9), "claimed feasible, but tension margin %.17g < %g", mg,
                   o.tension_margin);
    }
}

void fuzz_best_configuration(Bytes &in) {
    Finger f = finger(in, false);
    const int n = f.n, m = in.range(1, n + 3);
    std::vector<double> A = in.matrix(m, n), lo, hi;
    const double *s_min = limits(in, m, lo, hi);
    std::vector<double> qmin(static_cast<size_t>(n)), qmax(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        if (in.byte() % 8 == 0) {
            qmin[j] = in.nasty();
            qmax[j] = in.nasty();
        } else {
            qmin[j] = (int(in.byte()) - 128) / 16.0;
            qmax[j] = qmin[j] + in.range(0, 64) / 16.0;  // width 0 is rejected
        }
    }
    const tendon_optimize_options o = opt_options(in);
    dump("params", f.params.data(), 1, f.np);
    dump("A", A.data(), m, n);
    dump("q_min", qmin.data(), 1, n);
    dump("q_max", qmax.data(), 1, n);

    std::vector<double> q(static_cast<size_t>(n), -7.0);
    tendon_optimum res;
    tendon_error err{};
    const int rc = tendon_best_configuration(&f.kin, m, A.data(), s_min, hi.data(), qmin.data(), qmax.data(),
                                             &o, q.data(), &res, &err);
    check_design_status(rc, err, "tendon_best_configuration");
    if (rc != TENDON_OK) return;
    if (verbose()) std::fprintf(stderr, "result: %s\n", res.message);
    FUZZ_CHECK(terminated(res.message, sizeof res.message) && res.message[0], "result message empty");
    FUZZ_CHECK(terminated(res.global_algorithm, 64) && terminated(res.local_algorithm, 64), "algorithm names");
    for (int j = 0; j < n; ++j)
        FUZZ_CHECK(q[j] >= qmin[j] && q[j] <= qmax[j], "q_out[%d] = %.17g outside [%.17g, %.17g]", j, q[j],
                   qmin[j], qmax[j]);
    FUZZ_CHECK(std::isfinite(res.v_a) && res.v_a >= 0.0, "v_a = %g", res.v_a);
    FUZZ_CHECK(res.global_evaluations >= 1 && res.evaluations >= res.global_evaluations,
               "evaluations %d, global %d", res.evaluations, res.global_evaluations);
    const double v = va_at(f, m, A.data(), s_min, hi.data(), q.data(), "tendon_best_configuration");
    FUZZ_CHECK(same_bits(v, res.v_a), "reported v_a %.17g, tendon_dexterous_velocity at q_out %.17g", res.v_a, v);
}

void fuzz_best_radii(Bytes &in) {
    Finger f = finger(in, false);
    const int n = f.n, m = in.range(1, n + 3);
    Routing R = routing(in, m, n);
    std::vector<double> rmin, rmax, lo, hi;
    bounds(in, R.n_radii, rmin, rmax);
    const double *s_min = limits(in, m, lo, hi);
    const int k = in.range(1, 3);
    std::vector<double> Q(static_cast<size_t>(k) * n);
    for (double &x : Q) x = in.value();
    const int aggregate = in.byte() == 0xff ? 2 : in.range(0, 1);
    const double margin = pick(in, 0.05, {0.01, 0.2, 0.5});
    const int iso_at = in.range(-1, k - 1);
    const tendon_optimize_options o = opt_options(in);
    dump("params", f.params.data(), 1, f.np);
    dump_routing(R, m, n);
    dump("r_min", rmin.data(), 1, R.n_radii);
    dump("r_max", rmax.data(), 1, R.n_radii);
    dump("Q", Q.data(), k, n);
    if (verbose())
        std::fprintf(stderr, "model %d n %d m %d aggregate %d margin %g isotropic_at %d\n", f.kin.model, n, m,
                     aggregate, margin, iso_at);

    const int P = R.n_radii > 0 ? R.n_radii : 1;
    std::vector<double> radii(static_cast<size_t>(P), -7.0), A_out(static_cast<size_t>(m) * n, -7.0);
    tendon_optimum res;
    tendon_error err{};
    tendon_best_radii_problem prob;
    tendon_best_radii_problem_default(&prob);
    prob.kin = &f.kin;
    prob.routing = {m, n, R.pattern.data(), R.use_share ? R.share.data() : nullptr, R.n_radii};
    prob.r_min = rmin.data();
    prob.r_max = rmax.data();
    prob.s_min = s_min;
    prob.s_max = hi.data();
    prob.k = k;
    prob.Q = Q.data();
    prob.aggregate = aggregate;
    prob.tension_margin = margin;
    prob.isotropic_at = iso_at;
    const int rc = tendon_best_radii(&prob, &o, radii.data(), A_out.data(), &res, &err);
    check_design_status(rc, err, "tendon_best_radii");
    if (rc != TENDON_OK) return;
    if (verbose()) std::fprintf(stderr, "result: %s\n", res.message);
    FUZZ_CHECK(terminated(res.message, sizeof res.message) && res.message[0], "result message empty");
    FUZZ_CHECK(res.feasible == 0 || res.feasible == 1, "feasible = %d", res.feasible);
    const std::vector<double> A = checked_radii(R, m, n, radii, rmin, rmax, A_out);
    FUZZ_CHECK(std::isfinite(res.v_a) && res.v_a >= 0.0, "v_a = %g", res.v_a);
    FUZZ_CHECK(!std::isnan(res.tension_margin) && res.tension_margin >= 0.0 && res.tension_margin <= 1.0 + 1e-9,
               "tension margin %g", res.tension_margin);

    // v_a: the aggregate of per-configuration calls on the returned A (when
    // that A has full rank; otherwise the calls reject it and the map kernel
    // behind best_radii still returns a number).
    tendon_error e{};
    std::vector<double> J(static_cast<size_t>(f.d) * n);
    double v = -7.0;
    bool full_rank = true;
    // Singular configurations (flat S_v, v_a = 0) are left out of the
    // aggregate and counted; the comparison is bit for bit when the count is
    // that of the flat configurations (a flat S_v of a full-rank J is not excluded).
    std::vector<double> vs;
    int n_flat = 0;
    for (int c = 0; c < k && full_rank; ++c) {
        FUZZ_CHECK(tendon_jacobian(&f.kin, &Q[static_cast<size_t>(c) * n], J.data(), &e) == TENDON_OK, "J");
        int flat = 0;
        const int r = tendon_dexterous_velocity(m, n, A.data(), f.d, J.data(), s_min, hi.data(), nullptr, &v,
                                                &flat, &e);
        if (r == TENDON_E_RANK_DEFICIENT) {
            full_rank = false;
            break;
        }
        FUZZ_CHECK(r == TENDON_OK, "tendon_dexterous_velocity on the returned A fails (%d): %s", r, e.message);
        if (flat && v == 0.0) ++n_flat;
        else vs.push_back(v);
    }
    FUZZ_CHECK(res.excluded_configurations >= 0 && res.excluded_configurations < k,
               "excluded %d of %d configurations", res.excluded_configurations, k);
    if (full_rank && res.excluded_configurations == n_flat) {
        double agg = aggregate == TENDON_AGGREGATE_MIN ? HUGE_VAL : 0.0;
        for (double x : vs) agg = aggregate == TENDON_AGGREGATE_MIN ? std::min(agg, x) : agg + x / double(vs.size());
        FUZZ_CHECK(same_bits(agg, res.v_a), "reported v_a %.17g, per-configuration calls give %.17g", res.v_a, agg);
    }

    const double mg = margin_of(m, n, A.data(), nullptr);
    if (full_rank)
        FUZZ_CHECK(same_bits(mg, res.tension_margin), "reported margin %.17g, tendon_structure_analyze %.17g",
                   res.tension_margin, mg);
    double residual = -1.0;
    if (iso_at >= 0) {
        FUZZ_CHECK(tendon_jacobian(&f.kin, &Q[static_cast<size_t>(iso_at) * n], J.data(), &e) == TENDON_OK, "J");
        tendon_isotropy_result iso{};
        const int r = tendon_isotropy(m, n, A.data(), f.d, J.data(), nullptr, &iso, &e);
        FUZZ_CHECK(r == TENDON_OK || (r == TENDON_E_RANK_DEFICIENT && !full_rank),
                   "tendon_isotropy on the returned A fails (%d): %s", r, e.message);
        if (r == TENDON_OK) {
            residual = iso.residual;
            FUZZ_CHECK(same_bits(residual, res.isotropy_residual), "reported residual %.17g, tendon_isotropy %.17g",
                       res.isotropy_residual, residual);
        }
    } else {
        FUZZ_CHECK(res.isotropy_residual == -1.0, "isotropy_residual %g without isotropy", res.isotropy_residual);
    }
    if (res.feasible) {
        FUZZ_CHECK(full_rank, "claimed feasible with a rank-deficient A");
        FUZZ_CHECK(mg >= margin * (1.0 - 1e-9), "claimed feasible, but tension margin %.17g < %g", mg, margin);
        if (iso_at >= 0) FUZZ_CHECK(residual <= 1e-8, "claimed feasible, but isotropy residual %.17g", residual);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    switch (in.byte() % 3) {
        case 0: fuzz_isotropic(in); break;
        case 1: fuzz_best_configuration(in); break;
        default: fuzz_best_radii(in); break;
    }
    return 0;
}
