// Fuzz target: tendon_posture_map. A small finger, a handful of
// configurations, each with its own A_i and J_i (plain, a copy of the
// previous one, the previous one nudged by 1e-9, or nasty throughout), any
// subset of the five outputs, on 1 and on 2 threads. Invariants: a
// documented status with a message; 1 and 2 threads give identical
// statuses, messages and outputs; a non-finite or rank-deficient A_i is
// reported with "configuration i: "; on success no NaN, v_a >= 0, f_a >= 0,
// and every value equals the per-configuration call (tendon_dexterous_velocity,
// tendon_velocity_ellipsoid, tendon_isotropy, tendon_dexterous_force) bit for bit.
#include "fuzz_common.hpp"

#include <string>

using namespace fuzz;

namespace {

struct Input {
    int m = 1, n = 1, d = 1, k = 0;
    std::vector<double> A, J, slo, shi, tlo, thi;
    const double *s_min = nullptr, *s_max = nullptr, *t_min = nullptr, *t_max = nullptr;
    tendon_settings st{};
    bool hostile = false;
    unsigned want = 0;  // bit 0 v_a, 1 volume, 2 condition, 3 residual, 4 f_a
};

// Matrix c of a stack (rows x cols each) from the previous one or fresh.
void next_matrix(Bytes &in, std::vector<double> &stack, int c, int rows, int cols) {
    const size_t size = static_cast<size_t>(rows) * cols;
    const int mode = c ? in.range(0, 3) : 0;
    std::vector<double> M = mode == 0 ? in.matrix(rows, cols)
                                      : std::vector<double>(stack.end() - long(size), stack.end());
    if (mode == 2) M[0] += 1e-9;
    if (mode == 3) M[in.range(0, int(size) - 1)] = in.nasty();
    stack.insert(stack.end(), M.begin(), M.end());
}

Input decode(Bytes &in) {
    Input x;
    x.n = in.range(1, 4);
    x.d = in.range(1, 4);  // d > n now and then: a dimension error
    x.m = in.range(1, x.n + 3);
    if (in.byte() == 0xff) x.m = 0;
    x.k = in.range(0, 12);
    const int m = x.m > 0 ? x.m : 1;
    for (int c = 0; c < x.k; ++c) {
        next_matrix(in, x.A, c, m, x.n);
        next_matrix(in, x.J, c, x.d, x.n);
    }
    x.A.push_back(0.0);  // storage for k = 0
    x.J.push_back(0.0);
    for (int i = 0; i < m; ++i) {
        x.shi.push_back(in.flag() ? in.value() : in.range(1, 8) / 2.0);
        x.slo.push_back(in.flag() ? in.value() : -in.range(1, 8) / 2.0);
        x.tlo.push_back(in.flag() ? in.value() : in.range(0, 4) / 2.0);
        x.thi.push_back(in.flag() ? in.value() : x.tlo.back() + in.range(1, 16) / 2.0);
    }
    const unsigned limits = in.byte();
    x.s_min = limits & 1u ? x.slo.data() : nullptr;
    x.s_max = limits & 2u ? nullptr : x.shi.data();
    x.t_min = limits & 4u ? x.tlo.data() : nullptr;
    x.t_max = limits & 8u ? nullptr : x.thi.data();
    x.st = settings(in, &x.hostile);
    x.want = in.byte() & 31u;
    return x;
}

struct Run {
    int rc = 0;
    tendon_error err{};
    std::vector<double> out[5];
};

Run run(const Input &x, int threads) {
    Run r;
    double *p[5];
    for (int q = 0; q < 5; ++q) {
        r.out[q].assign(static_cast<size_t>(x.k) + 1, -7.0);
        p[q] = (x.want >> q) & 1u ? r.out[q].data() : nullptr;
    }
    r.rc = tendon_posture_map(x.m, x.n, x.d, x.k, x.A.data(), x.J.data(), x.s_min, x.s_max, x.t_min,
                              x.t_max, threads, &x.st, p[0], p[1], p[2], p[3], p[4], &r.err);
    check_status(r.rc, r.err, threads > 1 ? "tendon_posture_map (2 threads)" : "tendon_posture_map");
    return r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Configuration c's per-configuration calls against the map's outputs.
void check_configuration(const Input &x, const Run &r, int c) {
    const double *A = x.A.data() + static_cast<size_t>(c) * x.m * x.n;
    const double *J = x.J.data() + static_cast<size_t>(c) * x.d * x.n;
    tendon_error e{};
    if (x.want & 1u) {
        double v = -7.0;
        const int rc = tendon_dexterous_velocity(x.m, x.n, A, x.d, J, x.s_min, x.s_max, &x.st, &v, nullptr, &e);
        FUZZ_CHECK(rc == TENDON_OK && same_bits(v, r.out[0][c]) && v >= 0.0,
                   "v_a[%d] = %.17g, tendon_dexterous_velocity = %.17g (%d: %s)", c, r.out[0][c], v, rc,
                   e.message);
    }
    if (x.want & 6u) {
        tendon_ellipsoid_summary s{};
        const int rc = tendon_velocity_ellipsoid(x.m, x.n, A, x.d, J, &x.st, nullptr, nullptr, nullptr, &s, &e);
        FUZZ_CHECK(rc == TENDON_OK, "map ok but tendon_velocity_ellipsoid at %d fails: %s", c, e.message);
        FUZZ_CHECK(!(x.want & 2u) || same_bits(s.volume, r.out[1][c]), "volume[%d] = %.17g vs %.17g", c,
                   r.out[1][c], s.volume);
        FUZZ_CHECK(!(x.want & 4u) || same_bits(s.condition, r.out[2][c]), "condition[%d] = %.17g vs %.17g",
                   c, r.out[2][c], s.condition);
    }
    if (x.want & 8u) {
        tendon_isotropy_result iso{};
        const int rc = tendon_isotropy(x.m, x.n, A, x.d, J, &x.st, &iso, &e);
        FUZZ_CHECK(rc == TENDON_OK && same_bits(iso.residual, r.out[3][c]),
                   "residual[%d] = %.17g, tendon_isotropy = %.17g (%d: %s)", c, r.out[3][c], iso.residual,
                   rc, e.message);
    }
    if (x.want & 16u) {
        double f = -7.0;
        const int rc = tendon_dexterous_force(x.m, x.n, A, x.d, J, x.t_min, x.t_max, &x.st, &f, nullptr, &e);
        FUZZ_CHECK(rc == TENDON_OK && same_bits(f, r.out[4][c]) && f >= 0.0,
                   "f_a[%d] = %.17g, tendon_dexterous_force = %.17g (%d: %s)", c, r.out[4][c], f, rc,
                   e.message);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    const Input x = decode(in);
    if (verbose())
        std::fprintf(stderr, "m %d n %d d %d k %d outputs %#x\n", x.m, x.n, x.d, x.k, x.want);
    dump("A", x.A.data(), x.k * (x.m > 0 ? x.m : 1), x.n);
    dump("J", x.J.data(), x.k * x.d, x.n);
    const Run one = run(x, 1), two = run(x, 2);
    if (verbose()) std::fprintf(stderr, "status %d '%s'\n", one.rc, one.err.message);
    FUZZ_CHECK(one.rc == two.rc && std::strcmp(one.err.message, two.err.message) == 0,
               "1 thread: %d '%s'; 2 threads: %d '%s'", one.rc, one.err.message, two.rc, two.err.message);
    if (one.rc == TENDON_E_NOT_FINITE || one.rc == TENDON_E_RANK_DEFICIENT) {
        // Limits are checked before the stacks only for their own NaN; a
        // stack's non-finite entry or rank names its configuration.
        const std::string msg = one.err.message;
        FUZZ_CHECK(msg.rfind("configuration ", 0) == 0 || msg.find("s_m") != std::string::npos ||
                       msg.find("t_m") != std::string::npos,
                   "status %d without a configuration index: '%s'", one.rc, one.err.message);
    }
    if (one.rc != TENDON_OK) return 0;
    FUZZ_CHECK(!x.hostile || all_finite(&x.st.rank_tol, 4), "hostile settings accepted");
    for (int q = 0; q < 5; ++q) {
        FUZZ_CHECK(std::memcmp(one.out[q].data(), two.out[q].data(), one.out[q].size() * sizeof(double)) == 0,
                   "measure %d differs between 1 and 2 threads", q);
        if ((x.want >> q) & 1u) check_no_nan(one.out[q].data(), static_cast<size_t>(x.k), "posture map");
    }
    for (int c = 0; c < x.k; ++c) check_configuration(x, one, c);
    return 0;
}
