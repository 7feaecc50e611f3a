// Error paths: every check returns its code with a message naming the value.
#include "helpers.hpp"
#include "paper.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace {

TEST(Errors, StatusStringIsTotal) {
    EXPECT_STREQ(tendon_status_string(TENDON_OK), "ok");
    EXPECT_STREQ(tendon_status_string(TENDON_E_LIMITS), "invalid limits");
    EXPECT_STREQ(tendon_status_string(12345), "unknown status");
    EXPECT_STREQ(tendon_status_string(std::numeric_limits<int>::min()), "unknown status");
}

TEST(Errors, SettingsDefaultSetsEveryField) {
    tendon_settings s;
    std::memset(&s, 0xDE, sizeof s);
    tendon_settings_default(&s);
    tendon_settings sentinel;
    std::memset(&sentinel, 0xDE, sizeof sentinel);
    const double *a = &s.rank_tol, *z = &sentinel.rank_tol;
    for (size_t i = 0; i < sizeof s / sizeof(double); ++i) EXPECT_NE(std::memcmp(a + i, z + i, 8), 0);
}

TEST(Errors, InputChecks) {
    const double smax[4] = {2, 2, 2, 4};
    double J[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    PolyBuf b;
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, nullptr, 3, J, nullptr, smax, nullptr, &b.p, err),
                  TENDON_E_NULL_ARGUMENT, "A is NULL");
    EXPECT_STATUS(tendon_velocity_polytope(4, 0, paper::A_k.data(), 3, J, nullptr, smax, nullptr, &b.p, err),
                  TENDON_E_DIMENSION, "n = 0");
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, paper::A_k.data(), 4, J, nullptr, smax, nullptr, &b.p, err),
                  TENDON_E_DIMENSION, "4 rows");
    std::vector<double> A = paper::A_k;
    A[5] = std::nan("");
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, A.data(), 3, J, nullptr, smax, nullptr, &b.p, err),
                  TENDON_E_NOT_FINITE, "A[1][2]");
    const double bad[4] = {2, 2, 0, 4};
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J, nullptr, bad, nullptr, &b.p, err),
                  TENDON_E_LIMITS, "s_max[2] = 0 must be > 0 (no s_min given");
    const double smin[4] = {-1, 0.5, -1, -1};
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J, smin, smax, nullptr, &b.p, err),
                  TENDON_E_LIMITS, "must contain 0");
    const std::vector<double> rankdef = {1, 1, 0, 2, 2, 0, -1, -1, 0, 3, 3, 0};
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, rankdef.data(), 3, J, nullptr, smax, nullptr, &b.p, err),
                  TENDON_E_RANK_DEFICIENT, "rank 1 < n = 3");
    tendon_kinematics k{99, 3, paper::ex2_lengths.data()};
    EXPECT_STATUS(tendon_jacobian(&k, paper::ex2_q.data(), J, err), TENDON_E_INVALID_ARGUMENT,
                  "model = 99");
    tendon_settings st;
    tendon_settings_default(&st);
    st.vertex_tol = -1;
    EXPECT_STATUS(tendon_velocity_polytope(4, 3, paper::A_k.data(), 3, J, nullptr, smax, &st, &b.p, err),
                  TENDON_E_INVALID_ARGUMENT, "vertex_tol");
}

TEST(Errors, NullErrIsAllowed) {
    EXPECT_EQ(tendon_jacobian(nullptr, nullptr, nullptr, nullptr), TENDON_E_NULL_ARGUMENT);
}

}  // namespace

TEST(BuildInfo, NamesTheLibraryAndItsDependencies) {
    const std::string info = tendon_build_info();
    EXPECT_EQ(info.rfind(std::string("libtendon=") + tendon_version() + ";eigen=", 0), 0u) << info;
    EXPECT_NE(info.find(";ipopt="), std::string::npos) << info;
    EXPECT_NE(info.find(";nlopt="), std::string::npos) << info;
    EXPECT_EQ(info.find("unknown"), std::string::npos) << info;
    EXPECT_EQ(tendon_build_info(), tendon_build_info());  // static storage, one string
}
