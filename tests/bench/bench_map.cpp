// Workspace-map benchmark: throughput of tendon_dexterity_map
// against a minimal hand-written loop computing the same v_a for the paper's
// Example 2 finger, the scaling over k = 1e3 .. 1e7, and 1 vs 2 threads; the
// f_a map (tendon_force_map) beside the v_a map on three fingers.
// Not a test: it prints a table. Usage: bench_map [max_k] (default 1e7).
#include <tendon/tendon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
const double L[3] = {10 / s2, 10.0, 10 / s2};
const double A[12] = {3 * s6 / 4, 0, 0, -s6 / 4, s3, 0, -s6 / 4, -s3 / 2, 1.5, -s6 / 4, -s3 / 2, -1.5};
const double SMAX[4] = {2, 2, 2, 4};

// The baseline: eq. (21) Jacobian, 3x3 inverse by cofactors, rows of A J^-1,
// v_a = min_i s_i0 / ||row_i||. Everything the map does for this finger, and
// nothing else (no singularity test beyond det == 0). Two variants: with the
// finger's data as compile-time constants (the compiler folds A's zeros), and
// with L, A, s_max read through pointers at run time, as a loop over a design
// loaded from a file would.
const double *volatile g_L = L, *volatile g_A = A, *volatile g_S = SMAX;

template <bool Folded>
void hand_loop_impl(const double *Q, long k, double *out) {
    const double *L_ = Folded ? L : g_L, *A_ = Folded ? A : g_A, *S_ = Folded ? SMAX : g_S;
    for (long c = 0; c < k; ++c) {
        const double *q = Q + 3 * c;
        const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
        const double c2 = std::cos(q[1]), s2_ = std::sin(q[1]);
        const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
        const double r = L_[0] + L_[1] * c2 + L_[2] * c23, h = L_[1] * s2_ + L_[2] * s23;
        const double J[9] = {-r * s1, -h * c1, -L_[2] * s23 * c1, r * c1, -h * s1, -L_[2] * s1 * s23,
                             0.0, L_[1] * c2 + L_[2] * c23, L_[2] * c23};
        const double c00 = J[4] * J[8] - J[5] * J[7], c01 = J[5] * J[6] - J[3] * J[8],
                     c02 = J[3] * J[7] - J[4] * J[6];
        const double det = J[0] * c00 + J[1] * c01 + J[2] * c02;
        if (det == 0.0) {
            out[c] = 0.0;
            continue;
        }
        const double id = 1.0 / det;
        const double I[9] = {c00 * id, (J[2] * J[7] - J[1] * J[8]) * id, (J[1] * J[5] - J[2] * J[4]) * id,
                             c01 * id, (J[0] * J[8] - J[2] * J[6]) * id, (J[2] * J[3] - J[0] * J[5]) * id,
                             c02 * id, (J[1] * J[6] - J[0] * J[7]) * id, (J[0] * J[4] - J[1] * J[3]) * id};
        double va = INFINITY;
        for (int i = 0; i < 4; ++i) {
            const double *a = A_ + 3 * i;
            const double x = a[0] * I[0] + a[1] * I[3] + a[2] * I[6];
            const double y = a[0] * I[1] + a[1] * I[4] + a[2] * I[7];
            const double z = a[0] * I[2] + a[1] * I[5] + a[2] * I[8];
            va = std::min(va, S_[i] / std::sqrt(x * x + y * y + z * z));
        }
        out[c] = va;
    }
}

void hand_loop(const double *Q, long k, double *out) { hand_loop_impl<true>(Q, k, out); }
void hand_loop_runtime(const double *Q, long k, double *out) { hand_loop_impl<false>(Q, k, out); }

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best-of-repeats nanoseconds per configuration, repeating to >= 0.3 s in total.
template <class F>
double time_ns(long k, F &&f) {
    double best = 1e300, spent = 0.0;
    int reps = 0;
    while (reps < 3 || (spent < 0.3 && reps < 1000)) {
        const double t0 = now();
        f();
        const double dt = now() - t0;
        best = std::min(best, dt);
        spent += dt;
        ++reps;
    }
    return best / double(k) * 1e9;
}

}  // namespace


// Redundant fingers (d < n) beside Example 2, one run: ns per configuration
// of the v_a map on one thread, and of the path the map took before the
// design-fixed candidate normals (Jacobian + the full velocity polytope's
// inscribed radius per configuration, tendon_velocity_polytope).
struct RedundantCase {
    const char *name;
    tendon_kinematics kin;
    int m, d;
    const double *A, *lo, *hi;
    std::vector<double> qlo, qhi;
};

double polytope_loop_ns(const RedundantCase &c, const std::vector<double> &Q, long k) {
    const int n = c.kin.n_joints;
    std::vector<double> J(c.d * n), V(4000 * c.d), N(4000 * c.d), off(4000);
    std::vector<int> fs(4001), fv(16000);
    tendon_polytope p{};
    p.vertices = V.data();
    p.normals = N.data();
    p.offsets = off.data();
    p.facet_start = fs.data();
    p.facet_vertices = fv.data();
    p.cap_vertices = 4000;
    p.cap_facets = 4000;
    p.cap_incidences = 16000;
    volatile double sink = 0.0;
    return time_ns(k, [&] {
        for (long i = 0; i < k; ++i) {
            tendon_jacobian(&c.kin, &Q[i * n], J.data(), nullptr);
            if (tendon_velocity_polytope(c.m, n, c.A, c.d, J.data(), c.lo, c.hi, nullptr, &p, nullptr) == 0)
                sink = sink + p.inscribed_radius;
        }
    });
}

struct ForceCase {
    const double *tlo, *thi;  // tension limits of the finger of the same index
};

// Example 2, finger4 and a planar 3R finger with their speed limits; the
// tension limits of the shipped designs (Example 2: 1..10 N, finger4: 1..40/40/30/25/25 N).
const tendon_kinematics kEx2{TENDON_MODEL_FINGER3, 3, L};
const double dh4[16] = {2, M_PI / 2, 0, 0, 40, 0, 0, 0, 25, 0, 0, 0, 18, 0, 0, 0};
const double A4[20] = {6, 0, 0, 0, -4, 7, 0, 0, -4, -5, 5, 0, -4, -5, -4, 4, -4, -5, -4, -4};
const double lo4[5] = {-40, -40, -40, -40, -30}, hi4[5] = {40, 40, 40, 40, 60};
const double L3[3] = {40, 30, 20};
const double A3[12] = {6, 0, 0, -5, 4, 0, -5, -4, 3, -5, -4, -3};
const double lo3[4] = {-1, -1, -1, -1}, hi3[4] = {1, 1, 1, 1};
const double lo2[4] = {-2, -2, -2, -4};
const double d2r = M_PI / 180;
const RedundantCase kCases[3] = {
    {"Example 2 (finger3, d = n = 3)", kEx2, 4, 3, A, lo2, SMAX, {-1, 0, 0}, {1, 1.6, 2.4}},
    {"finger4 (DH, n = 4, m = 5, d = 3)", {TENDON_MODEL_DH, 4, dh4}, 5, 3, A4, lo4, hi4,
     {-20 * d2r, 0, 0, 0}, {20 * d2r, 90 * d2r, 100 * d2r, 80 * d2r}},
    {"planar 3R, 4 tendons (d = 2)", {TENDON_MODEL_PLANAR, 3, L3}, 4, 2, A3, lo3, hi3,
     {0, 0, 0}, {1.6, 1.6, 1.6}}};
const double tlo2[4] = {1, 1, 1, 1}, thi2[4] = {10, 10, 10, 10};
const double tlo4[5] = {1, 1, 1, 1, 1}, thi4[5] = {40, 40, 30, 25, 25};
const double tlo3[4] = {0.5, 0.5, 0.5, 0.5}, thi3[4] = {12, 12, 10, 8};
const ForceCase kForce[3] = {{tlo2, thi2}, {tlo4, thi4}, {tlo3, thi3}};

void bench_redundant() {
    const RedundantCase *cases = kCases;
    const long k = 20000, kp = 200;
    std::printf("\nv_a map, 1 thread, k = %ld configurations uniform in the joint ranges (seed 20261215);\n", k);
    std::printf("ns per configuration, best of >= 3 repeats; before = Jacobian + full polytope per\n");
    std::printf("configuration (%ld configurations), the map's d < n path before the candidate normals\n\n", kp);
    std::printf("%-36s | %10s | %12s | %8s | %s\n", "finger", "map", "before", "speed-up", "map / Example 2");
    double t_ex2 = 0.0;
    for (int ci = 0; ci < 3; ++ci) {
        const RedundantCase &c = cases[ci];
        const int n = c.kin.n_joints;
        std::mt19937_64 rng(20261215);
        std::vector<double> Q(k * n), va(k);
        for (long i = 0; i < k; ++i)
            for (int j = 0; j < n; ++j)
                Q[i * n + j] = std::uniform_real_distribution<double>(c.qlo[j], c.qhi[j])(rng);
        tendon_error err{};
        const double t = time_ns(k, [&] {
            if (tendon_dexterity_map(&c.kin, c.m, c.A, c.lo, c.hi, int(k), Q.data(), 1, nullptr,
                                     va.data(), nullptr, nullptr, nullptr, &err) != 0) {
                std::fprintf(stderr, "tendon_dexterity_map failed: %s\n", err.message);
                std::exit(1);
            }
        });
        if (t_ex2 == 0.0) t_ex2 = t;
        const double tb = polytope_loop_ns(c, Q, kp);
        std::printf("%-36s | %10.1f | %12.1f | %8.1f | %.1f\n", c.name, t, tb, tb / t, t / t_ex2);
        std::fflush(stdout);
    }
}

// The f_a map beside the v_a map, same fingers and configurations, one run:
// ns per configuration on one thread and their ratio.
void bench_force(const RedundantCase *cases, const ForceCase *force, int count) {
    const long k = 20000;
    std::printf("\nf_a map (tendon_force_map) beside the v_a map (tendon_dexterity_map, v_a only), 1 thread,\n");
    std::printf("k = %ld configurations uniform in the joint ranges (seed 20261215); ns per configuration,\n", k);
    std::printf("best of >= 3 repeats, both in this run\n\n");
    std::printf("%-36s | %10s | %10s | %s\n", "finger", "v_a map", "f_a map", "f_a / v_a");
    for (int i = 0; i < count; ++i) {
        const RedundantCase &c = cases[i];
        const int n = c.kin.n_joints;
        std::mt19937_64 rng(20261215);
        std::vector<double> Q(k * n), va(k), fa(k);
        for (long q = 0; q < k; ++q)
            for (int j = 0; j < n; ++j)
                Q[q * n + j] = std::uniform_real_distribution<double>(c.qlo[j], c.qhi[j])(rng);
        tendon_error err{};
        const double tv = time_ns(k, [&] {
            if (tendon_dexterity_map(&c.kin, c.m, c.A, c.lo, c.hi, int(k), Q.data(), 1, nullptr,
                                     va.data(), nullptr, nullptr, nullptr, &err) != 0) {
                std::fprintf(stderr, "tendon_dexterity_map failed: %s\n", err.message);
                std::exit(1);
            }
        });
        const double tf = time_ns(k, [&] {
            if (tendon_force_map(&c.kin, c.m, c.A, force[i].tlo, force[i].thi, int(k), Q.data(), 1,
                                 nullptr, fa.data(), &err) != 0) {
                std::fprintf(stderr, "tendon_force_map failed: %s\n", err.message);
                std::exit(1);
            }
        });
        std::printf("%-36s | %10.1f | %10.1f | %.2f\n", c.name, tv, tf, tf / tv);
        std::fflush(stdout);
    }
}

int main(int argc, char **argv) {
    const long max_k = argc > 1 ? std::atol(argv[1]) : 10000000L;
    std::mt19937_64 rng(20261214);  // fixed seed
    std::uniform_real_distribution<double> u0(-1.0, 1.0), u1(0.0, 1.6), u2(0.0, 2.4);
    std::vector<double> Q(3 * max_k);
    for (long c = 0; c < max_k; ++c) {
        Q[3 * c] = u0(rng);
        Q[3 * c + 1] = u1(rng);
        Q[3 * c + 2] = u2(rng);
    }
    std::vector<double> hand(max_k), map(max_k);
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, L};
    tendon_error err{};
    auto run_map = [&](long k, int threads, double *va, double *vol, double *cond, double *res) {
        if (tendon_dexterity_map(&kin, 4, A, nullptr, SMAX, int(k), Q.data(), threads, nullptr, va,
                                 vol, cond, res, &err) != 0) {
            std::fprintf(stderr, "tendon_dexterity_map failed: %s\n", err.message);
            std::exit(1);
        }
    };

    bench_redundant();
    bench_force(kCases, kForce, 3);
    if (argc > 2) return 0;  // bench_map K redundant: only the redundant and force tables
    std::printf("\nv_a map of the paper's Example 2 finger (finger3, m = 4), one call per k\n");
    std::printf("configurations uniform in [-1,1]x[0,1.6]x[0,2.4] rad, seed 20261214; ns per configuration,\n");
    std::printf("best of >= 3 repeats. hand = hand loop with the finger as compile-time constants,\n");
    std::printf("hand rt = the same loop reading L, A, s_max at run time; ratio = map(1 thread) / hand;\n");
    std::printf("speed-up = map 1 thread / map 2 threads; dev = max |map - hand| / hand\n\n");
    std::printf("%10s | %7s | %7s | %7s | %6s | %7s | %7s | %8s | %s\n", "k", "hand", "hand rt",
                "map 1t", "ratio", "rt ratio", "map 2t", "speed-up", "dev");
    std::printf("-----------+---------+---------+---------+--------+----------+---------+----------+--------\n");
    for (long k = 1000; k <= max_k; k *= 10) {
        const double th = time_ns(k, [&] { hand_loop(Q.data(), k, hand.data()); });
        const double tr = time_ns(k, [&] { hand_loop_runtime(Q.data(), k, hand.data()); });
        const double t1 = time_ns(k, [&] { run_map(k, 1, map.data(), nullptr, nullptr, nullptr); });
        const double t2 = time_ns(k, [&] { run_map(k, 2, map.data(), nullptr, nullptr, nullptr); });
        double dev = 0.0;
        for (long c = 0; c < k; ++c) dev = std::max(dev, std::abs(map[c] - hand[c]) / hand[c]);
        std::printf("%10ld | %7.1f | %7.1f | %7.1f | %6.2f | %8.2f | %7.1f | %8.2f | %.0e\n", k, th, tr,
                    t1, t1 / th, t1 / tr, t2, t1 / t2, dev);
        std::fflush(stdout);
    }

    // The four measures beside the hand loop and the v_a map, alternating
    // so that the three see the same load; the best of each is compared.
    const long kf = std::min(max_k, 100000L);
    std::vector<double> vol(kf), cond(kf), res(kf);
    double f1 = 1e300, f2 = 1e300, fh = 1e300, fv = 1e300;
    for (int round = 0; round < 5; ++round) {
        fh = std::min(fh, time_ns(kf, [&] { hand_loop(Q.data(), kf, hand.data()); }));
        fv = std::min(fv, time_ns(kf, [&] { run_map(kf, 1, map.data(), nullptr, nullptr, nullptr); }));
        f1 = std::min(f1, time_ns(kf, [&] { run_map(kf, 1, map.data(), vol.data(), cond.data(), res.data()); }));
        f2 = std::min(f2, time_ns(kf, [&] { run_map(kf, 2, map.data(), vol.data(), cond.data(), res.data()); }));
    }
    std::printf("\nall four measures (v_a, volume, condition, isotropy residual), k = %ld, best of 5 rounds:\n", kf);
    std::printf("  1 thread %.1f ns/config, 2 threads %.1f ns/config; hand loop %.1f, v_a map %.1f ns/config\n",
                f1, f2, fh, fv);
    std::printf("  all four / hand loop = %.2f, v_a map / hand loop = %.2f\n", f1 / fh, fv / fh);
    return 0;
}
