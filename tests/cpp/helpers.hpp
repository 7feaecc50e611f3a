// Small helpers for the C API tests: owned polytope buffers and status checks.
#pragma once
#include <gtest/gtest.h>
#include <tendon/tendon.h>

#include <string>
#include <vector>

struct PolyBuf {
    std::vector<double> vertices, normals, offsets;
    std::vector<int> start, incid;
    tendon_polytope p{};
    explicit PolyBuf(int cap_v = 512, int cap_f = 512, int cap_i = 8192, int dim = 4)
        : vertices(cap_v * dim), normals(cap_f * dim), offsets(cap_f), start(cap_f + 1), incid(cap_i) {
        p.cap_vertices = cap_v;
        p.cap_facets = cap_f;
        p.cap_incidences = cap_i;
        p.vertices = vertices.data();
        p.normals = normals.data();
        p.offsets = offsets.data();
        p.facet_start = start.data();
        p.facet_vertices = incid.data();
    }
    double v(int i, int k) const { return p.vertices[i * p.dim + k]; }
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
