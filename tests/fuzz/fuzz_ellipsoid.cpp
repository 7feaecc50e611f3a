// Fuzz target: velocity manipulability ellipsoid + isotropy (paper section 3).
#include "fuzz_common.hpp"

using namespace fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    Bytes in(data, size);
    const int n = in.range(1, 5), m = in.range(1, 7);
    int d = in.range(1, n);
    if (in.byte() == 0xff) d = n + 1;  // too many task rows: must be rejected
    std::vector<double> A = in.matrix(m, n), J = in.matrix(d, n);
    bool hostile = false;
    const tendon_settings st = settings(in, &hostile);
    const bool want[4] = {in.flag(), in.flag(), in.flag(), in.flag()};

    dump("A", A.data(), m, n);
    dump("J", J.data(), d, n);
    tendon_error err{};
    std::vector<double> radii(static_cast<size_t>(d) + 1, -7.0), axes(static_cast<size_t>(d) * d + 1, -7.0), shape(static_cast<size_t>(d) * d + 1, -7.0);
    tendon_ellipsoid_summary sum{-7, -7.0, -7.0};
    int rc = tendon_velocity_ellipsoid(m, n, A.data(), d, J.data(), &st, want[0] ? radii.data() : nullptr,
                                       want[1] ? axes.data() : nullptr, want[2] ? shape.data() : nullptr,
                                       want[3] ? &sum : nullptr, &err);
    check_status(rc, err, "tendon_velocity_ellipsoid");
    if (rc == TENDON_OK) {
        if (want[0]) {
            check_no_nan(radii.data(), static_cast<size_t>(d), "radii");
            for (int i = 0; i < d; ++i) {
                FUZZ_CHECK(radii[i] >= 0.0, "radii[%d] = %g", i, radii[i]);
                if (i) FUZZ_CHECK(radii[i] <= radii[i - 1], "radii not descending");
            }
        }
        if (want[1]) check_no_nan(axes.data(), static_cast<size_t>(d) * d, "axes");
        if (want[2]) check_no_nan(shape.data(), static_cast<size_t>(d) * d, "shape");
        if (want[3]) {
            FUZZ_CHECK(sum.rank >= 0 && sum.rank <= d, "rank %d", sum.rank);
            FUZZ_CHECK(!std::isnan(sum.volume) && sum.volume >= 0.0, "volume %g", sum.volume);
            FUZZ_CHECK(!std::isnan(sum.condition) && sum.condition >= 1.0 - 1e-12, "condition %g", sum.condition);
            if (sum.rank < d)
                FUZZ_CHECK(sum.volume == 0.0 && std::isinf(sum.condition),
                           "flat ellipsoid with volume %g condition %g", sum.volume, sum.condition);
        }
        // Semi-axes are orthonormal directions (when finite).
        if (want[1] && all_finite(axes.data(), static_cast<size_t>(d) * d))
            for (int a = 0; a < d; ++a)
                for (int b = 0; b < d; ++b) {
                    double s = 0.0;
                    for (int k = 0; k < d; ++k) s += axes[static_cast<size_t>(k) * d + a] * axes[static_cast<size_t>(k) * d + b];
                    FUZZ_CHECK(std::abs(s - (a == b)) <= 1e-9, "axes not orthonormal (%d,%d): %g", a, b, s);
                }
    }

    tendon_isotropy_result iso{-7, -7.0, -7.0};
    const int rc2 = tendon_isotropy(m, n, A.data(), d, J.data(), &st, &iso, &err);
    check_status(rc2, err, "tendon_isotropy");
    if (rc2 == TENDON_OK) {
        FUZZ_CHECK(!std::isnan(iso.c) && iso.c >= 0.0, "c = %g", iso.c);
        FUZZ_CHECK(!std::isnan(iso.residual) && iso.residual >= 0.0, "residual = %g", iso.residual);
        FUZZ_CHECK(iso.isotropic == (iso.residual <= st.isotropy_tol), "isotropic %d residual %g",
                   iso.isotropic, iso.residual);
    }
    // Both reject the same inputs (same checks, same order).
    if (rc != TENDON_OK || rc2 != TENDON_OK) FUZZ_CHECK(rc == rc2, "ellipsoid %d vs isotropy %d", rc, rc2);
    return 0;
}
