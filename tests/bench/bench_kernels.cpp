// Hand-written kernels against the libraries that could replace them, side
// by side in one run (make bench-kernels; docs/benchmarks.md):
//   lp    SupportOracle (support.cpp) against CLP's and GLPK's warm-started
//         primal simplex on the same sequence of support queries;
//   hull  point_hull's subset enumeration against its qhull path, k points
//         in 2-D and 3-D;
//   lu    small_lu.hpp's LU against Eigen's PartialPivLU, fixed-capacity and
//         fixed-size, n = 2..7.
// Each section prints one line per size: best-of-5 times and the agreement.
// Usage: bench_kernels [lp|hull|lu]... (all three by default); with
// TENDON_LP_DUMP=DIR the lp section also writes its cases there for
// bench_lp_highs.py (HiGHS through highspy on the same query sequences).
#include "small_lu.hpp"
#include "point_hull.hpp"
#include "polytope.hpp"
#include "support.hpp"

#include <ClpSimplex.hpp>
#include <glpk.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace tendon;

namespace {

template <class F>
double best_seconds(F &&f, int rounds = 5) {
    double best = 1e300;
    for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

// A random design as in pycapacity's benchmark (uniform moment arms) with
// asymmetric two-way limits, and a query sequence: c = J^T u for u along a
// spiral over the sphere (consecutive directions are neighbours, as the
// facets a search queries in turn).
struct LpCase {
    int m, n;
    RowMat A;
    Vec lo, hi;
    std::vector<std::vector<double>> c;
};

LpCase lp_case(int m, int n, int queries, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> U(-1.0, 1.0), H(0.5, 2.0), L(0.3, 2.5);
    LpCase k{m, n, RowMat(m, n), Vec(m), Vec(m), {}};
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) k.A(i, j) = U(g);
        k.hi[i] = H(g);
        k.lo[i] = -L(g);
    }
    RowMat J(3, n);
    for (int a = 0; a < 3; ++a)
        for (int j = 0; j < n; ++j) J(a, j) = U(g);
    double phi = 0.0;  // the spherical spiral: steps of about 3.6 / sqrt(queries)
    for (int q = 0; q < queries; ++q) {
        const double z = 1.0 - 2.0 * (q + 0.5) / queries, r = std::sqrt(1.0 - z * z);
        if (q > 0) phi += 3.6 / std::sqrt(double(queries)) / r;
        const double u[3] = {r * std::cos(phi), r * std::sin(phi), z};
        std::vector<double> c(n, 0.0);
        for (int j = 0; j < n; ++j)
            for (int a = 0; a < 3; ++a) c[j] += u[a] * J(a, j);
        k.c.push_back(c);
    }
    return k;
}

std::vector<double> run_oracle(const LpCase &k) {
    std::vector<double> h;
    tendon_settings st;
    tendon_settings_default(&st);
    CMap A(k.A.data(), k.m, k.n);
    SupportOracle O(A, k.lo, k.hi, st.rank_tol);
    std::vector<double> q(k.n);
    for (const auto &c : k.c) h.push_back(O.maximise(c.data(), q.data()));
    return h;
}

std::vector<double> run_clp(const LpCase &k) {
    ClpSimplex M;
    M.setLogLevel(0);
    std::vector<int> start(k.n + 1), rows;
    std::vector<double> vals, lower(k.n, -COIN_DBL_MAX), upper(k.n, COIN_DBL_MAX), obj(k.n, 0.0);
    for (int j = 0; j < k.n; ++j) {
        start[j] = int(rows.size());
        for (int i = 0; i < k.m; ++i) rows.push_back(i), vals.push_back(k.A(i, j));
    }
    start[k.n] = int(rows.size());
    M.loadProblem(k.n, k.m, start.data(), rows.data(), vals.data(), lower.data(), upper.data(), obj.data(),
                  k.lo.data(), k.hi.data());
    M.setOptimizationDirection(-1.0);  // maximise
    std::vector<double> h;
    for (const auto &c : k.c) {
        for (int j = 0; j < k.n; ++j) M.setObjectiveCoefficient(j, c[j]);
        M.primal(0, 7);  // warm: the previous basis, factorisation and work areas kept
        h.push_back(M.objectiveValue());
    }
    return h;
}

std::vector<double> run_glpk(const LpCase &k) {
    glp_prob *P = glp_create_prob();
    glp_set_obj_dir(P, GLP_MAX);
    glp_add_rows(P, k.m);
    glp_add_cols(P, k.n);
    for (int i = 0; i < k.m; ++i) glp_set_row_bnds(P, i + 1, GLP_DB, k.lo[i], k.hi[i]);
    for (int j = 0; j < k.n; ++j) glp_set_col_bnds(P, j + 1, GLP_FR, 0.0, 0.0);
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    for (int i = 0; i < k.m; ++i)
        for (int j = 0; j < k.n; ++j) ia.push_back(i + 1), ja.push_back(j + 1), ar.push_back(k.A(i, j));
    glp_load_matrix(P, int(ar.size()) - 1, ia.data(), ja.data(), ar.data());
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.meth = GLP_PRIMAL;
    std::vector<double> h;
    for (const auto &c : k.c) {
        for (int j = 0; j < k.n; ++j) glp_set_obj_coef(P, j + 1, c[j]);
        glp_simplex(P, &parm);  // warm: the previous basis
        h.push_back(glp_get_obj_val(P));
    }
    glp_delete_prob(P);
    return h;
}

double max_rel_diff(const std::vector<double> &a, const std::vector<double> &b) {
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(a[i])));
    return d;
}

// The case as text for bench_lp_highs.py: m n, the rows of A, lo, hi, then
// one query c per line.
void dump_case(const LpCase &k, const std::string &dir) {
    FILE *f = std::fopen((dir + "/lp_" + std::to_string(k.m) + "_" + std::to_string(k.n) + ".txt").c_str(), "w");
    if (!f) return;
    std::fprintf(f, "%d %d\n", k.m, k.n);
    for (int i = 0; i < k.m; ++i)
        for (int j = 0; j < k.n; ++j) std::fprintf(f, "%.17g%c", k.A(i, j), j + 1 < k.n ? ' ' : '\n');
    for (const Vec *v : {&k.lo, &k.hi})
        for (int i = 0; i < k.m; ++i) std::fprintf(f, "%.17g%c", (*v)[i], i + 1 < k.m ? ' ' : '\n');
    for (const auto &c : k.c)
        for (int j = 0; j < k.n; ++j) std::fprintf(f, "%.17g%c", c[j], j + 1 < k.n ? ' ' : '\n');
    std::fclose(f);
}

void bench_lp(const char *dump) {
    std::printf("lp: support queries per design, microseconds per query (best of 5 sequences of 2000)\n");
    std::printf("%10s %12s %12s %12s %9s %9s %12s %12s\n", "(m, n)", "SupportOracle", "CLP primal", "GLPK primal",
                "CLP/ours", "GLPK/ours", "|dh| CLP", "|dh| GLPK");
    const int sizes[][2] = {{4, 3}, {6, 3}, {8, 3}, {5, 4}, {8, 4}, {20, 5}, {35, 6}, {50, 7}};
    for (const auto &s : sizes) {
        const LpCase k = lp_case(s[0], s[1], 2000, 1000u * s[0] + s[1]);
        if (dump) dump_case(k, dump);
        std::vector<double> ho, hc, hg;
        const double to = best_seconds([&] { ho = run_oracle(k); });
        const double tc = best_seconds([&] { hc = run_clp(k); });
        const double tg = best_seconds([&] { hg = run_glpk(k); });
        const double per = 1e6 / k.c.size();
        std::printf("(%2d, %d) %12.2f %12.2f %12.2f %9.1f %9.1f %12.1e %12.1e\n", k.m, k.n, to * per, tc * per,
                    tg * per, tc / to, tg / to, max_rel_diff(ho, hc), max_rel_diff(ho, hg));
    }
}

// k points in dim dimensions: on the unit sphere (all extreme) or uniform in
// the cube (most interior).
RowMat hull_points(int k, int dim, bool sphere, std::mt19937 &g) {
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    RowMat W(k, dim);
    for (int i = 0; i < k; ++i) {
        double s = 0.0;
        for (int c = 0; c < dim; ++c) s += (W(i, c) = sphere ? N(g) : U(g)) * W(i, c);
        if (sphere)
            for (int c = 0; c < dim; ++c) W(i, c) /= std::sqrt(s);
    }
    return W;
}

void bench_hull() {
    std::printf("hull: point_hull of k points, milliseconds (best of 5); enumeration only where C(k, d) k <= 1e6\n");
    std::printf("%4s %6s %8s %12s %12s %12s %10s %s\n", "d", "k", "points", "C(k,d) k", "enumeration",
                "qhull", "enum/qhull", "same vertices and facets");
    tendon_settings enumerate, qhull;
    tendon_settings_default(&enumerate);
    qhull = enumerate;
    enumerate.max_combinations = 1e6;  // the enumeration up to its crossover
    qhull.max_combinations = 1.0;      // qhull's facets for every k
    std::mt19937 g(20261216);
    for (int dim : {2, 3})
        for (bool sphere : {true, false})
            for (int k : {4, 5, 6, 8, 10, 12, 16, 20, 30, 50, 100, 126, 1000, 10000}) {
                const RowMat W = hull_points(k, dim, sphere, g);
                const double count = binomial(k, dim) * k;
                Polytope Pq, Pe;
                const double tq = best_seconds([&] { Pq = point_hull(W, qhull); });
                double te = -1.0;
                if (count <= 1e6) te = best_seconds([&] { Pe = point_hull(W, enumerate); });
                const bool same = te < 0.0 || (Pe.vertices.rows() == Pq.vertices.rows() &&
                                               Pe.facets.size() == Pq.facets.size() &&
                                               std::abs(Pe.inscribed_radius - Pq.inscribed_radius) <= 1e-12);
                char e[32] = "-", r[32] = "-";
                if (te >= 0.0) {
                    std::snprintf(e, sizeof e, "%.4f", te * 1e3);
                    std::snprintf(r, sizeof r, "%.2f", te / tq);
                }
                std::printf("%4d %6d %8s %12.3g %12s %12.4f %10s %s\n", dim, k, sphere ? "sphere" : "cube", count, e,
                            tq * 1e3, r, same ? "yes" : "NO");
            }
}

// Factor + one solve (+ the condition test) per matrix, over a batch.
template <int N>
void lu_row(int reps, std::mt19937 &g) {
    constexpr int n = N;
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const int batch = 256;
    std::vector<double> M(batch * n * n), b(batch * n);
    for (double &x : M) x = U(g);
    for (double &x : b) x = U(g);
    double sink = 0.0;
    auto ours = [&](bool cond) {
        double lu[n * n], x[n], col[n];
        int perm[n];
        for (int r = 0; r < reps; ++r)
            for (int t = 0; t < batch; ++t) {
                std::memcpy(lu, &M[t * n * n], sizeof lu);
                lu_factor(lu, perm, n);
                if (cond && !lu_well_conditioned(&M[t * n * n], lu, perm, n, 1e-13, col)) continue;
                std::memcpy(x, &b[t * n], sizeof x);
                lu_solve(lu, perm, n, x);
                sink += x[0];
            }
    };
    using Cap = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, 16, 16>;
    using CapV = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>;
    using Fix = Eigen::Matrix<double, n, n, Eigen::RowMajor>;
    using FixV = Eigen::Matrix<double, n, 1>;
    auto capped = [&](bool cond) {
        Eigen::PartialPivLU<Cap> lu(n);
        for (int r = 0; r < reps; ++r)
            for (int t = 0; t < batch; ++t) {
                lu.compute(Eigen::Map<const Cap>(&M[t * n * n], n, n));
                if (cond && !(lu.rcond() > 1e-13)) continue;
                const CapV x = lu.solve(Eigen::Map<const CapV>(&b[t * n], n));
                sink += x[0];
            }
    };
    auto fixed = [&](bool cond) {
        Eigen::PartialPivLU<Fix> lu;
        for (int r = 0; r < reps; ++r)
            for (int t = 0; t < batch; ++t) {
                lu.compute(Eigen::Map<const Fix>(&M[t * n * n]));
                if (cond && !(lu.rcond() > 1e-13)) continue;
                const FixV x = lu.solve(Eigen::Map<const FixV>(&b[t * n]));
                sink += x[0];
            }
    };
    const double per = 1e9 / (double(reps) * batch);
    const double a = best_seconds([&] { ours(false); }) * per, c = best_seconds([&] { capped(false); }) * per,
                 f = best_seconds([&] { fixed(false); }) * per;
    const double ac = best_seconds([&] { ours(true); }) * per, cc = best_seconds([&] { capped(true); }) * per,
                 fc = best_seconds([&] { fixed(true); }) * per;
    std::printf("%3d %10.1f %10.1f %10.1f %8.2f %8.2f | %10.1f %10.1f %10.1f %8.2f %8.2f   (%g)\n", n, a, c, f,
                c / a, f / a, ac, cc, fc, cc / ac, fc / ac, sink > 0 ? 0.0 : 1.0);
}

void bench_lu() {
    std::printf("lu: ns per matrix, factor + one solve | with the condition test (ours: exact 1-norm; Eigen: rcond "
                "estimate), best of 5\n");
    std::printf("%3s %10s %10s %10s %8s %8s | %10s %10s %10s %8s %8s\n", "n", "small_lu", "Eigen cap16",
                "Eigen fixed", "cap/ours", "fix/ours", "small_lu", "Eigen cap16", "Eigen fixed", "cap/ours",
                "fix/ours");
    std::mt19937 g(7);
    lu_row<2>(2000, g);
    lu_row<3>(2000, g);
    lu_row<4>(1000, g);
    lu_row<5>(1000, g);
    lu_row<6>(500, g);
    lu_row<7>(500, g);
}

}  // namespace

int main(int argc, char **argv) {
    std::vector<std::string> what(argv + 1, argv + argc);
    if (what.empty()) what = {"lp", "hull", "lu"};
    for (const std::string &w : what) {
        if (w == "lp") bench_lp(std::getenv("TENDON_LP_DUMP"));
        else if (w == "hull") bench_hull();
        else if (w == "lu") bench_lu();
        else return std::fprintf(stderr, "unknown section %s (lp, hull, lu)\n", w.c_str()), 2;
        std::printf("\n");
    }
    return 0;
}
