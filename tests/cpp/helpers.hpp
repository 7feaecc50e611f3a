// Small helpers for the C API tests: owned polytope buffers and status checks.
#pragma once
#include <gtest/gtest.h>
#include <tendon/tendon.h>

#include "polytope_buffers.hpp"

#include <random>
#include <string>
#include <vector>

// Polytope storage (tests/common) with capacities ample for every test
// polytope unless a test asks for others.
struct PolyBuf : tendon_test::PolytopeBuffers {
    explicit PolyBuf(int cap_v = 512, int cap_f = 512, int cap_i = 8192, int dim = 4) {
        reserve(dim, cap_v, cap_f, cap_i);
    }
};

// k configurations of n joints uniform in [-3, 3] (seeded), configuration 0
// straight (singular for the planar chains and finger3): the maps' test grid.
inline std::vector<double> straight_then_uniform(int n, int k, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    std::vector<double> Q(size_t(k) * n);
    for (double &x : Q) x = u(rng);
    for (int j = 0; j < n; ++j) Q[j] = 0.0;
    return Q;
}

#define EXPECT_STATUS(call, want, substr)                                        \
    do {                                                                         \
        tendon_error e_{};                                                       \
        int rc_ = [&](tendon_error *err) { return call; }(&e_);                  \
        EXPECT_EQ(rc_, want) << e_.message;                                      \
        EXPECT_EQ(e_.code, want);                                                \
        EXPECT_NE(std::string(e_.message).find(substr), std::string::npos)       \
            << "message was: " << e_.message;                                    \
    } while (0)
