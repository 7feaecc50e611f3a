// Fuzz target: tendon-velocity polytope S_s, fingertip velocity polytope S_v
// and the dexterous manipulating velocity v_a (paper section 4).
#include "fuzz_common.hpp"

using namespace fuzz;

namespace {

// M = A X^-1 for a square X (n x n) by Gaussian elimination with partial
// pivoting; false when X is (nearly) singular. Used only to check limits.
bool right_solve(const std::vector<double> &A, int m, int n, const std::vector<double> &X,
                 std::vector<double> &M) {
    // Solve X^T M^T = A^T: LU of X^T.
    std::vector<double> L(static_cast<size_t>(n) * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) L[static_cast<size_t>(i) * n + j] = X[static_cast<size_t>(j) * n + i];
    std::vector<int> piv(static_cast<size_t>(n));
    double big = 0.0;
    for (double x : L) big = std::max(big, std::abs(x));
    if (!(big > 0.0)) return false;
    std::vector<double> R(static_cast<size_t>(n) * m);  // columns: rows of A
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) R[static_cast<size_t>(j) * m + i] = A[static_cast<size_t>(i) * n + j];
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::abs(L[static_cast<size_t>(r) * n + c]) > std::abs(L[static_cast<size_t>(p) * n + c])) p = r;
        if (!(std::abs(L[static_cast<size_t>(p) * n + c]) > 1e-6 * big)) return false;
        for (int k = 0; k < n; ++k) std::swap(L[static_cast<size_t>(c) * n + k], L[static_cast<size_t>(p) * n + k]);
        for (int k = 0; k < m; ++k) std::swap(R[static_cast<size_t>(c) * m + k], R[static_cast<size_t>(p) * m + k]);
        for (int r = c + 1; r < n; ++r) {
            const double f = L[static_cast<size_t>(r) * n + c] / L[static_cast<size_t>(c) * n + c];
            for (int k = c; k < n; ++k) L[static_cast<size_t>(r) * n + k] -= f * L[static_cast<size_t>(c) * n + k];
            for (int k = 0; k < m; ++k) R[static_cast<size_t>(r) * m + k] -= f * R[static_cast<size_t>(c) * m + k];
        }
    }
    for (int c = n - 1; c >= 0; --c)
        for (int k = 0; k < m; ++k) {
            double s = R[static_cast<size_t>(c) * m + k];
            for (int j = c + 1; j < n; ++j) s -= L[static_cast<size_t>(c) * n + j] * R[static_cast<size_t>(j) * m + k];
            R[static_cast<size_t>(c) * m + k] = s / L[static_cast<size_t>(c) * n + c];
        }
    M.assign(static_cast<size_t>(m) * n, 0.0);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) M[static_cast<size_t>(i) * n + j] = R[static_cast<size_t>(j) * m + i];
    return all_finite(M.data(), M.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    const int n = in.range(1, 4), m = in.range(1, 7), d = in.range(1, n);
    std::vector<double> A = in.matrix(m, n), J = in.matrix(d, n);
    std::vector<double> lo(static_cast<size_t>(m)), hi(static_cast<size_t>(m));
    const int limit_mode = in.range(0, 3);  // 0: symmetric (s_min NULL), 1: one-sided, 2-3: any
    for (int i = 0; i < m; ++i) {
        hi[i] = limit_mode == 1 && in.flag() ? 0.0 : (in.flag() ? in.value() : in.range(1, 8) / 2.0);
        lo[i] = limit_mode == 1 && hi[i] != 0.0 ? 0.0 : (in.flag() ? in.value() : -in.range(1, 8) / 2.0);
    }
    const double *s_min = limit_mode == 0 ? nullptr : lo.data();
    if (!s_min)
        for (int i = 0; i < m; ++i) lo[i] = -hi[i];
    bool hostile = false;
    tendon_settings st = settings(in, &hostile);
    std::vector<int> ind(static_cast<size_t>(n));
    const bool explicit_set = in.flag();
    for (int a = 0; a < n; ++a) ind[a] = in.range(-1, m);
    const int first_cap = in.range(0, 40);
    // Size mode: max_combinations just below P's C(m, n) 2^n bases, so that
    // S_v and v_a (d <= 3) take the support-query path of large designs,
    // checked by the same invariants.
    if (!hostile && in.flag()) {
        double bases = std::ldexp(1.0, n);
        for (int k = 0; k < n; ++k) bases = bases * (m - k) / (k + 1);
        st.max_combinations = std::max(1.0, bases - 1.0);
    }

    dump("A", A.data(), m, n);
    dump("J", J.data(), d, n);
    dump("s_min", s_min, 1, m);
    dump("s_max", hi.data(), 1, m);
    tendon_error err{};
    PolytopeBuf buf;
    bool ok_limits = all_finite(hi.data(), static_cast<size_t>(m)) && all_finite(lo.data(), static_cast<size_t>(m));

    // S_s in the coordinates of the independent tendons.
    std::vector<int> used(static_cast<size_t>(n), -1);
    int rc = call_polytope(
        [&](tendon_polytope *p, tendon_error *e) {
            return tendon_tendon_polytope(m, n, A.data(), s_min, hi.data(),
                                          explicit_set ? ind.data() : nullptr, &st, used.data(), p, e);
        },
        n, buf, err, "tendon_tendon_polytope", first_cap);
    if (rc == TENDON_OK) {
        FUZZ_CHECK(ok_limits, "non-finite limits accepted");
        // Limits of S_s: s_I itself, and s_D = B s_I from tendon_coordination.
        std::vector<int> ind_out(static_cast<size_t>(n)), dep(static_cast<size_t>(m > n ? m - n : 1));
        std::vector<double> B(static_cast<size_t>(m > n ? (m - n) * n : 1));
        const int rc_c = tendon_coordination(m, n, A.data(), used.data(), &st, ind_out.data(), dep.data(),
                                             B.data(), &err);
        FUZZ_CHECK(rc_c == TENDON_OK, "coordination fails (%d: %s) on the set the polytope used", rc_c, err.message);
        std::vector<double> M(static_cast<size_t>(m) * n, 0.0), l(static_cast<size_t>(m)), h(static_cast<size_t>(m));
        for (int a = 0; a < n; ++a) {
            M[static_cast<size_t>(a) * n + a] = 1.0;
            l[a] = lo[used[a]];
            h[a] = hi[used[a]];
        }
        for (int k = 0; k < m - n; ++k) {
            for (int a = 0; a < n; ++a) M[static_cast<size_t>(n + k) * n + a] = B[static_cast<size_t>(k) * n + a];
            l[n + k] = lo[dep[k]];
            h[n + k] = hi[dep[k]];
        }
        check_polytope(buf.p, n, M.data(), all_finite(B.data(), B.size()) ? m : n, l.data(), h.data(),
                       st.vertex_tol, "tendon_tendon_polytope");
    }

    // S_v, and v_a through the fast path: they must agree.
    rc = call_polytope(
        [&](tendon_polytope *p, tendon_error *e) {
            return tendon_velocity_polytope(m, n, A.data(), d, J.data(), s_min, hi.data(), &st, p, e);
        },
        d, buf, err, "tendon_velocity_polytope", first_cap);
    double va = -7.0;
    int flat = -7;
    const int rc_va = tendon_dexterous_velocity(m, n, A.data(), d, J.data(), s_min, hi.data(), &st, &va,
                                                in.flag() ? &flat : nullptr, &err);
    check_status(rc_va, err, "tendon_dexterous_velocity");
    if (rc_va == TENDON_OK) FUZZ_CHECK(!std::isnan(va) && va >= 0.0, "v_a = %g", va);
    if (rc == TENDON_OK) {
        // Square, well-conditioned J: vertices satisfy lo <= A J^-1 v <= hi.
        std::vector<double> M;
        const bool have_M = d == n && right_solve(A, m, n, J, M);
        check_polytope(buf.p, d, M.data(), have_M ? m : 0, lo.data(), hi.data(), st.vertex_tol,
                       "tendon_velocity_polytope");
        if (rc_va == TENDON_OK) {
            // The two agree to 1e-6 relative, or to the polytope's resolution
            // vertex_tol * v_max: a polytope thinner than that is reported
            // flat (v_a = 0) while the closed form still sees its tiny width.
            // With J far from singular (have_M) they agree to 1e-6 relative;
            // for an ill-conditioned J (pivot ratio below 1e-6) v_a itself is
            // determined only to about cond(J) * eps, and the closed form and
            // the polytope round differently (5e-5 relative seen at cond 1e12).
            const double resolution = 1e3 * st.vertex_tol * buf.p.max_speed;
            const double rel = have_M ? 1e-6 : 1e-2;
            FUZZ_CHECK(std::abs(va - buf.p.inscribed_radius) <=
                           rel * std::max(va, buf.p.inscribed_radius) + resolution + 1e-300,
                       "dexterous_velocity %.17g != polytope v_a %.17g", va, buf.p.inscribed_radius);
            if (flat != -7 && va > 2.0 * resolution)  // same margin as the v_a check above
                FUZZ_CHECK(flat == buf.p.flat, "flat %d vs polytope flat %d", flat, buf.p.flat);
        }
    }
    if (rc != TENDON_OK && rc != TENDON_E_TOO_LARGE && rc != TENDON_E_NUMERICAL && rc_va == TENDON_OK && d == n)
        FUZZ_CHECK(false, "v_a fast path accepts an input the polytope rejects (%d)", rc);
    return 0;
}
