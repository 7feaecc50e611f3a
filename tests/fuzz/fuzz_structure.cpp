// Fuzz target: structure analysis + coordination relation (paper section 2).
#include "fuzz_common.hpp"

using namespace fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    const uint8_t shape = in.byte();
    int m = in.range(1, 8), n = in.range(1, 6);
    if (shape == 0xff) m = 0;          // out-of-range sizes must be rejected
    if (shape == 0xfe) n = 65;
    std::vector<double> A = in.matrix(m > 0 ? m : 1, n);
    bool hostile = false;
    const tendon_settings st = settings(in, &hostile);
    const bool use_tension = in.flag();

    dump("A", A.data(), m, n);
    tendon_error err{};
    tendon_structure_report rep;
    std::vector<double> t(static_cast<size_t>(m > 0 ? m : 1) + 1, -7.0);
    int rc = tendon_structure_analyze(m, n, A.data(), &st, use_tension ? t.data() : nullptr, &rep, &err);
    check_status(rc, err, "tendon_structure_analyze");
    if (rc == TENDON_OK) {
        FUZZ_CHECK(!hostile || (st.rank_tol > 0 && st.vertex_tol > 0 && st.isotropy_tol > 0 &&
                                st.max_combinations > 0 && all_finite(&st.rank_tol, 4)),
                   "hostile settings accepted");
        FUZZ_CHECK(rep.rank >= 0 && rep.rank <= std::min(m, n), "rank %d", rep.rank);
        FUZZ_CHECK(std::memchr(rep.reason_text, 0, sizeof rep.reason_text), "reason_text not terminated");
        FUZZ_CHECK(rep.controllable == (rep.reasons == 0), "controllable %d reasons %u", rep.controllable, rep.reasons);
        FUZZ_CHECK((rep.reasons == 0) == (rep.reason_text[0] == 0), "reasons %u vs text '%s'", rep.reasons, rep.reason_text);
        FUZZ_CHECK(!std::isnan(rep.tension_margin) && rep.tension_margin >= 0 && rep.tension_margin <= 1 + 1e-9,
                   "tension_margin %g", rep.tension_margin);
        FUZZ_CHECK(rep.has_tension_vector == (rep.tension_margin > 0), "margin %g vs has %d",
                   rep.tension_margin, rep.has_tension_vector);
        if (rep.pseudo_triangular) FUZZ_CHECK(m == n + 1 && rep.contiguous, "pseudo_triangular");
        if (use_tension) {
            check_finite(t.data(), static_cast<size_t>(m), "tension");
            if (rep.has_tension_vector) {
                double tmin = HUGE_VAL;
                for (int i = 0; i < m; ++i) tmin = std::min(tmin, t[i]);
                FUZZ_CHECK(std::abs(tmin - 1.0) <= 1e-9, "min tension %.17g != 1", tmin);
                // A^T t = 0 up to the numerical rank: singular values below
                // rank_tol * sigma_max count as 0, so the residual is bounded
                // by rank_tol * max|A| * sum(t) (times the sizes), not entry-wise.
                // Summed on A / 2^ilogb(max|A|) (exact): the condition is
                // scale-free, and the plain sum of an A near the double range
                // overflows whatever t is.
                double amax = 0.0, tsum = 0.0;
                for (int i = 0; i < m * n; ++i) amax = std::max(amax, std::abs(A[i]));
                const int ea = amax > 0.0 ? std::ilogb(amax) : 0;
                for (int i = 0; i < m; ++i) tsum += std::abs(t[i]);
                const double bound = 1e3 * st.rank_tol * std::ldexp(amax, -ea) * tsum * m * n + 1e-300;
                for (int j = 0; j < n; ++j) {
                    double s = 0.0;
                    for (int i = 0; i < m; ++i) s += std::ldexp(A[static_cast<size_t>(i) * n + j], -ea) * t[i];
                    FUZZ_CHECK(std::abs(s) <= bound, "(A^T t)[%d] = %g (bound %g, A scaled by 2^%d)", j, s,
                               bound, -ea);
                }
            } else {
                for (int i = 0; i < m; ++i) FUZZ_CHECK(t[i] == 0.0, "tension[%d] = %g without vector", i, t[i]);
            }
        }
    }

    // Coordination: best-conditioned choice or decoded indices (maybe invalid).
    std::vector<int> ind_in(static_cast<size_t>(n) + 1), ind_out(static_cast<size_t>(n) + 1, -1), dep_out(static_cast<size_t>(m > n ? m - n : 1), -1);
    const bool explicit_set = in.flag();
    for (int a = 0; a < n; ++a) ind_in[a] = in.range(-1, m);
    std::vector<double> B(static_cast<size_t>(m > n ? (m - n) * n : 1), -7.0);
    rc = tendon_coordination(m, n, A.data(), explicit_set ? ind_in.data() : nullptr, &st,
                             ind_out.data(), dep_out.data(), B.data(), &err);
    check_status(rc, err, "tendon_coordination");
    if (rc == TENDON_OK) {
        std::vector<int> seen(static_cast<size_t>(m), 0);
        for (int a = 0; a < n; ++a) {
            FUZZ_CHECK(ind_out[a] >= 0 && ind_out[a] < m, "independent_out[%d] = %d", a, ind_out[a]);
            FUZZ_CHECK(!seen[ind_out[a]]++, "independent_out repeats %d", ind_out[a]);
            if (explicit_set) FUZZ_CHECK(ind_out[a] == ind_in[a], "independent_out differs from input");
        }
        for (int k = 0; k < m - n; ++k) {
            FUZZ_CHECK(dep_out[k] >= 0 && dep_out[k] < m && !seen[dep_out[k]]++, "dependent_out[%d] = %d", k, dep_out[k]);
            if (k) FUZZ_CHECK(dep_out[k] > dep_out[k - 1], "dependent_out not ascending");
        }
        check_no_nan(B.data(), static_cast<size_t>(m > n ? (m - n) * n : 0), "B");
        // s_dep = B s_ind: row dep_out[k] of A equals B[k] * A_I (relative).
        // Summed in long double (a 15-bit exponent on the x86-64 and AArch64
        // targets): B is finite, but B[k][a] * A_I[a][j] need not be when
        // A_I is nearly singular and A_D near the double range.
        static_assert(std::numeric_limits<long double>::max_exponent >= 2 * std::numeric_limits<double>::max_exponent,
                      "the residual check needs a long double that holds products of doubles");
        using L = long double;
        if (all_finite(B.data(), static_cast<size_t>(m > n ? (m - n) * n : 0)))
            for (int k = 0; k < m - n; ++k) {
                // Norm-wise residual bound: |B_k| |A_I| + |A_D row| (a backward-
                // stable B leaves entry-wise errors of eps times these norms).
                L bnorm = 0.0, anorm = 0.0, dnorm = 0.0;
                for (int a = 0; a < n; ++a) bnorm += std::abs(L(B[static_cast<size_t>(k) * n + a]));
                for (int a = 0; a < n; ++a)
                    for (int j = 0; j < n; ++j) anorm = std::max(anorm, std::abs(L(A[static_cast<size_t>(ind_out[a]) * n + j])));
                for (int j = 0; j < n; ++j) dnorm = std::max(dnorm, std::abs(L(A[static_cast<size_t>(dep_out[k]) * n + j])));
                // (+ underflow: B = A_D / A_I may be below the double range)
                const L mag = bnorm * anorm + dnorm + 1e3L * 2.2250738585072014e-308L * anorm;
                for (int j = 0; j < n; ++j) {
                    L s = 0.0;
                    for (int a = 0; a < n; ++a)
                        s += L(B[static_cast<size_t>(k) * n + a]) * L(A[static_cast<size_t>(ind_out[a]) * n + j]);
                    const L d = A[static_cast<size_t>(dep_out[k]) * n + j];
                    FUZZ_CHECK(std::abs(s - d) <= 1e-6L * mag + 1e-300L,
                               "B A_I != A_D at (%d,%d): %.17Lg vs %.17Lg", k, j, s, d);
                }
            }
    }
    return 0;
}
