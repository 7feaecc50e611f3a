// C-API time per velocity polytope (and per v_a) for the paper's Example 2.
// Prints one "name ns_per_call" line per measurement for bench_polytope.py.
#include <tendon/tendon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

template <class F>
double ns_per_call(F &&f, int reps) {
    for (int i = 0; i < reps / 10 + 1; ++i) f();  // warm-up
    double best = 1e300;
    for (int round = 0; round < 5; ++round) {    // best of 5 rounds: least disturbed
        auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < reps; ++i) f();
        auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
    }
    return best;
}

}  // namespace

int main() {
    const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
    const double A[12] = {3 * s6 / 4, 0, 0, -s6 / 4, s3, 0, -s6 / 4, -s3 / 2, 1.5, -s6 / 4, -s3 / 2, -1.5};
    const double l[3] = {10 / s2, 10, 10 / s2};
    const double pi = 3.14159265358979323846;
    const double q[3] = {pi / 2, pi / 4, 3 * pi / 4};
    const double smax[4] = {2, 2, 2, 4};
    tendon_kinematics kin{TENDON_MODEL_FINGER3, 3, l};
    double J[9];
    if (tendon_jacobian(&kin, q, J, nullptr) != TENDON_OK) return 1;

    std::vector<double> V(32 * 3), N(8 * 3), b(8);
    std::vector<int> start(9), inc(8 * 32);
    tendon_polytope P{};
    P.cap_vertices = 32;
    P.cap_facets = 8;
    P.cap_incidences = 8 * 32;
    P.vertices = V.data();
    P.normals = N.data();
    P.offsets = b.data();
    P.facet_start = start.data();
    P.facet_vertices = inc.data();
    int rc = 0;
    const double poly = ns_per_call(
        [&] { rc |= tendon_velocity_polytope(4, 3, A, 3, J, nullptr, smax, nullptr, &P, nullptr); }, 20000);
    double va = 0;
    const double fast = ns_per_call(
        [&] { rc |= tendon_dexterous_velocity(4, 3, A, 3, J, nullptr, smax, nullptr, &va, nullptr, nullptr); },
        200000);
    // Example 2's force polytope, t in [1, 10] N for every tendon (14 vertices).
    const double tmin[4] = {1, 1, 1, 1}, tmax[4] = {10, 10, 10, 10};
    std::vector<double> FV(32 * 3), FT(32 * 4), FN(16 * 3), Fb(16);
    std::vector<int> Fstart(17), Finc(16 * 32);
    tendon_force_set F{};
    F.cap_vertices = 32;
    F.cap_facets = 16;
    F.cap_incidences = 16 * 32;
    F.vertices = FV.data();
    F.tensions = FT.data();
    F.normals = FN.data();
    F.offsets = Fb.data();
    F.facet_start = Fstart.data();
    F.facet_vertices = Finc.data();
    const double force = ns_per_call(
        [&] { rc |= tendon_force_polytope(4, 3, A, 3, J, tmin, tmax, nullptr, &F, nullptr); }, 20000);
    double fa = 0;
    const double fast_f = ns_per_call(
        [&] { rc |= tendon_dexterous_force(4, 3, A, 3, J, tmin, tmax, nullptr, &fa, nullptr, nullptr); },
        100000);
    if (rc != TENDON_OK || P.n_vertices != 12 || F.n_vertices != 14) return 1;
    std::printf("force_polytope_ns %.1f\n", force);
    std::printf("dexterous_force_ns %.1f\n", fast_f);
    std::printf("velocity_polytope_ns %.1f\n", poly);
    std::printf("dexterous_velocity_ns %.1f\n", fast);
    std::printf("vertices %d facets %d v_a %.9f\n", P.n_vertices, P.n_facets, P.inscribed_radius);
    return 0;
}
