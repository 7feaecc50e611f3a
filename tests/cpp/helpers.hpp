// Small helpers for the C API tests: owned polytope buffers and status checks.
#pragma once
#include <gtest/gtest.h>
#include <tendon/tendon.h>

#include "polytope_buffers.hpp"

#include <string>
#include <vector>

// Polytope storage (tests/common) with capacities ample for every test
// polytope unless a test asks for others.
struct PolyBuf : tendon_test::PolytopeBuffers {
    explicit PolyBuf(int cap_v = 512, int cap_f = 512, int cap_i = 8192, int dim = 4) {
        reserve(dim, cap_v, cap_f, cap_i);
    }
};

#define EXPECT_STATUS(call, want, substr)                                        \
    do {                                                                         \
        tendon_error e_{};                                                       \
        int rc_ = [&](tendon_error *err) { return call; }(&e_);                  \
        EXPECT_EQ(rc_, want) << e_.message;                                      \
        EXPECT_EQ(e_.code, want);                                                \
        EXPECT_NE(std::string(e_.message).find(substr), std::string::npos)       \
            << "message was: " << e_.message;                                    \
    } while (0)
