// Fuzz target: workspace maps (tendon_dexterity_map, tendon_force_map). A small finger of any
// kinematics model, a handful of configurations (nasty ones included), any
// subset of the outputs, on 1 and on 2 threads. Invariants: a documented
// status with a message; no NaN; v_a >= 0 and finite; every value equals the
// per-configuration call (tendon_jacobian, then tendon_dexterous_velocity,
// tendon_velocity_ellipsoid, tendon_isotropy) bit for bit, as tendon.h
// promises; 1 and 2 threads give identical statuses, messages and outputs.
// The f_a map (tension limits from the input): f_a >= 0, never NaN, equal to
// tendon_dexterous_force at each configuration bit for bit, the same on 1 and
// 2 threads.
#include "fuzz_common.hpp"

using namespace fuzz;

namespace {

bool same_bits(const double *a, const double *b, size_t count) {
    return std::memcmp(a, b, count * sizeof(double)) == 0;
}

// Tension limits, mostly valid (0 <= t_min < t_max), sometimes nasty or
// reversed; t_min NULL (= 0) for one input in four.
void tension_limits(Bytes &in, int m, std::vector<double> &tlo, std::vector<double> &thi, bool &floor) {
    tlo.assign(static_cast<size_t>(m), 0.0);
    thi.assign(static_cast<size_t>(m), 0.0);
    floor = in.range(0, 3) != 0;
    for (int i = 0; i < m; ++i) {
        tlo[i] = in.flag() ? in.value() : in.range(0, 4) / 2.0;
        thi[i] = in.flag() ? in.value() : tlo[i] + in.range(1, 16) / 2.0;
    }
}

void check_force_map(const tendon_kinematics &kin, int m, const std::vector<double> &A, int k,
                     const double *Qp, const tendon_settings &st, const std::vector<double> &tlo,
                     const std::vector<double> &thi, bool floor) {
    const double *t_min = floor ? tlo.data() : nullptr;
    const size_t kk = static_cast<size_t>(k) + 1;
    std::vector<double> fa[2];
    tendon_error err[2] = {};
    int rc[2];
    for (int t = 0; t < 2; ++t) {
        fa[t].assign(kk, -7.0);
        rc[t] = tendon_force_map(&kin, m, A.data(), t_min, thi.data(), k, Qp, t + 1, &st, fa[t].data(),
                                 &err[t]);
        check_status(rc[t], err[t], t ? "tendon_force_map (2 threads)" : "tendon_force_map");
    }
    FUZZ_CHECK(rc[0] == rc[1] && std::strcmp(err[0].message, err[1].message) == 0,
               "force map, 1 thread: %d '%s'; 2 threads: %d '%s'", rc[0], err[0].message, rc[1],
               err[1].message);
    if (rc[0] != TENDON_OK) return;
    FUZZ_CHECK(same_bits(fa[0].data(), fa[1].data(), kk), "f_a differs between 1 and 2 threads");
    check_no_nan(fa[0].data(), static_cast<size_t>(k), "f_a");
    int d = 0;
    tendon_error e{};
    FUZZ_CHECK(tendon_task_dim(&kin, &d, &e) == TENDON_OK, "task_dim fails after force map ok: %s",
               e.message);
    std::vector<double> J(static_cast<size_t>(d) * kin.n_joints);
    for (int c = 0; c < k; ++c) {
        int r = tendon_jacobian(&kin, Qp + static_cast<size_t>(c) * kin.n_joints, J.data(), &e);
        FUZZ_CHECK(r == TENDON_OK, "force map ok but tendon_jacobian at q_%d fails: %s", c, e.message);
        double f = -7.0;
        r = tendon_dexterous_force(m, kin.n_joints, A.data(), d, J.data(), t_min, thi.data(), &st, &f,
                                   nullptr, &e);
        check_status(r, e, "tendon_dexterous_force");
        FUZZ_CHECK(r == TENDON_OK, "force map ok but tendon_dexterous_force at q_%d fails (%d): %s", c,
                   r, e.message);
        FUZZ_CHECK(same_bits(&f, &fa[0][c], 1) && f >= 0.0,
                   "map f_a[%d] = %.17g but tendon_dexterous_force = %.17g", c, fa[0][c], f);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    tendon_kinematics kin;
    const uint8_t shape = in.byte();
    kin.model = 1 + shape % 3;  // planar, finger3, DH
    kin.n_joints = kin.model == TENDON_MODEL_FINGER3 ? 3 : in.range(1, 4);
    if (shape == 0xff) kin.model = 4;     // not a model
    if (shape == 0xfe) kin.n_joints = 0;  // out of range
    const int n = kin.n_joints > 0 ? kin.n_joints : 1;
    const int np = kin.model == TENDON_MODEL_PLANAR ? n : kin.model == TENDON_MODEL_FINGER3 ? 3 : 4 * n;
    std::vector<double> params(static_cast<size_t>(4) * n);
    for (int k = 0; k < np; ++k) params[k] = in.value();
    kin.params = params.data();
    const int m = in.range(1, n + 3);
    std::vector<double> A = in.matrix(m, n);

    std::vector<double> lo(static_cast<size_t>(m)), hi(static_cast<size_t>(m));
    const int limit_mode = in.range(0, 3);  // 0: symmetric (s_min NULL), 1: one-sided, 2: any, 3: s_max NULL
    for (int i = 0; i < m; ++i) {
        hi[i] = limit_mode == 1 && in.flag() ? 0.0 : (in.flag() ? in.value() : in.range(1, 8) / 2.0);
        lo[i] = limit_mode == 1 && hi[i] != 0.0 ? 0.0 : (in.flag() ? in.value() : -in.range(1, 8) / 2.0);
    }
    const double *s_min = limit_mode == 0 || limit_mode == 3 ? nullptr : lo.data();
    const double *s_max = limit_mode == 3 ? nullptr : hi.data();
    if (!s_min)
        for (int i = 0; i < m; ++i) lo[i] = -hi[i];

    // Configurations: plain values, a copy of the previous one, all zeros
    // (links aligned: singular for chains), the previous one nudged by 1e-9,
    // or nasty values throughout.
    const int k = in.range(0, 16);
    std::vector<double> Q(static_cast<size_t>(k) * n + 1);
    for (int c = 0; c < k; ++c) {
        const int mode = in.range(0, 7);
        for (int j = 0; j < n; ++j) {
            double &x = Q[static_cast<size_t>(c) * n + j];
            const double prev = c ? Q[static_cast<size_t>(c - 1) * n + j] : 0.0;
            switch (mode) {
                case 1: x = prev; break;
                case 2: x = 0.0; break;
                case 3: x = prev + (j ? 0.0 : 1e-9); break;
                case 4: x = in.nasty(); break;
                default: x = in.value(); break;
            }
        }
    }
    const double *Qp = in.byte() == 0xff ? nullptr : Q.data();
    bool hostile = false;
    const tendon_settings st = settings(in, &hostile);
    const unsigned want = in.byte();  // which outputs (bit 0 v_a, 1 volume, 2 condition, 3 residual)
    std::vector<double> tlo, thi;
    bool floor = false;
    tension_limits(in, m, tlo, thi, floor);
    check_force_map(kin, m, A, k, Qp, st, tlo, thi, floor);

    dump("params", params.data(), 1, np);
    dump("A", A.data(), m, n);
    dump("s_min", s_min, 1, m);
    dump("s_max", s_max, 1, m);
    dump("Q", Qp, k, n);
    if (verbose()) std::fprintf(stderr, "model %d n %d m %d k %d outputs %#x\n", kin.model, kin.n_joints, m, k, want & 15u);

    // outputs[t][measure]: k doubles each (+1 so that k = 0 has storage),
    // prefilled with a marker that must be overwritten.
    const size_t kk = static_cast<size_t>(k) + 1;
    std::vector<double> out[2][4];
    tendon_error err[2] = {};
    int rc[2];
    for (int t = 0; t < 2; ++t) {
        for (auto &o : out[t]) o.assign(kk, -7.0);
        double *p[4];
        for (int q = 0; q < 4; ++q) p[q] = (want >> q) & 1u ? out[t][q].data() : nullptr;
        rc[t] = tendon_dexterity_map(&kin, m, A.data(), s_min, s_max, k, Qp, t + 1, &st, p[0], p[1],
                                     p[2], p[3], &err[t]);
        check_status(rc[t], err[t], t ? "tendon_dexterity_map (2 threads)" : "tendon_dexterity_map");
    }
    FUZZ_CHECK(rc[0] == rc[1] && std::strcmp(err[0].message, err[1].message) == 0,
               "1 thread: %d '%s'; 2 threads: %d '%s'", rc[0], err[0].message, rc[1], err[1].message);
    if (rc[0] != TENDON_OK) return 0;
    FUZZ_CHECK(!hostile || all_finite(&st.rank_tol, 4), "hostile settings accepted");
    for (int q = 0; q < 4; ++q)
        FUZZ_CHECK(same_bits(out[0][q].data(), out[1][q].data(), kk),
                   "measure %d differs between 1 and 2 threads", q);
    const double *va = out[0][0].data(), *vol = out[0][1].data(), *cond = out[0][2].data(),
                 *res = out[0][3].data();
    if (want & 1u) check_finite(va, static_cast<size_t>(k), "v_a");
    // The volume of a finger with links of 1e300 leaves the double range: it
    // is then +inf, as tendon_velocity_ellipsoid returns it (compared below
    // bit for bit), never NaN; the condition is +inf when flat.
    if (want & 2u) check_no_nan(vol, static_cast<size_t>(k), "volume");
    if (want & 4u) check_no_nan(cond, static_cast<size_t>(k), "condition");
    if (want & 8u) check_finite(res, static_cast<size_t>(k), "isotropy_residual");

    // Per configuration: the separate calls, bit for bit. The map accepted the
    // inputs, so each of them must accept this configuration's J as well.
    int d = 0;
    tendon_error e{};
    FUZZ_CHECK(tendon_task_dim(&kin, &d, &e) == TENDON_OK, "task_dim fails after map ok: %s", e.message);
    std::vector<double> J(static_cast<size_t>(d) * n);
    for (int c = 0; c < k; ++c) {
        const double *q = Qp + static_cast<size_t>(c) * n;
        int r = tendon_jacobian(&kin, q, J.data(), &e);
        check_status(r, e, "tendon_jacobian");
        FUZZ_CHECK(r == TENDON_OK, "map ok but tendon_jacobian at q_%d fails: %s", c, e.message);
        dump("J", J.data(), d, n);
        if (want & 1u) {
            FUZZ_CHECK(va[c] >= 0.0, "v_a[%d] = %g < 0", c, va[c]);
            double v = -7.0;
            r = tendon_dexterous_velocity(m, n, A.data(), d, J.data(), s_min, s_max, &st, &v, nullptr, &e);
            check_status(r, e, "tendon_dexterous_velocity");
            FUZZ_CHECK(r == TENDON_OK, "map ok but tendon_dexterous_velocity at q_%d fails (%d): %s", c, r,
                       e.message);
            FUZZ_CHECK(same_bits(&v, &va[c], 1), "map v_a[%d] = %.17g but tendon_dexterous_velocity = %.17g",
                       c, va[c], v);
        }
        if (want & 6u) {
            tendon_ellipsoid_summary s{};
            r = tendon_velocity_ellipsoid(m, n, A.data(), d, J.data(), &st, nullptr, nullptr, nullptr, &s, &e);
            check_status(r, e, "tendon_velocity_ellipsoid");
            FUZZ_CHECK(r == TENDON_OK, "map ok but tendon_velocity_ellipsoid at q_%d fails (%d): %s", c, r,
                       e.message);
            if (want & 2u)
                FUZZ_CHECK(same_bits(&s.volume, &vol[c], 1) && vol[c] >= 0.0,
                           "map volume[%d] = %.17g but tendon_velocity_ellipsoid = %.17g", c, vol[c], s.volume);
            if (want & 4u)
                FUZZ_CHECK(same_bits(&s.condition, &cond[c], 1) && cond[c] >= 1.0,
                           "map condition[%d] = %.17g but tendon_velocity_ellipsoid = %.17g", c, cond[c],
                           s.condition);
        }
        if (want & 8u) {
            tendon_isotropy_result iso{};
            r = tendon_isotropy(m, n, A.data(), d, J.data(), &st, &iso, &e);
            check_status(r, e, "tendon_isotropy");
            FUZZ_CHECK(r == TENDON_OK, "map ok but tendon_isotropy at q_%d fails (%d): %s", c, r, e.message);
            FUZZ_CHECK(same_bits(&iso.residual, &res[c], 1) && res[c] >= 0.0 && res[c] <= 1.0 + 1e-12,
                       "map residual[%d] = %.17g but tendon_isotropy = %.17g", c, res[c], iso.residual);
        }
    }
    return 0;
}
