// The paper's two examples, from the reference data generated into
// paper_data.hpp (reports/reference/paper_examples.json).
#pragma once
#include <cmath>
#include <iterator>
#include <vector>

#include "paper_data.hpp"

namespace paper {
const double kPi = 3.14159265358979323846;
inline double deg(double x) { return x * kPi / 180.0; }
const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
inline std::vector<double> values(const double *b, const double *e) { return {b, e}; }
inline std::vector<double> radians(const double *b, const double *e) {
    std::vector<double> out;
    for (const double *p = b; p != e; ++p) out.push_back(deg(*p));
    return out;
}
#define PAPER_ALL(a) std::begin(paper_data::a), std::end(paper_data::a)

// Example 1: planar 2R finger, l = (10, 10/sqrt2), theta = (30, 135) deg.
const std::vector<double> ex1_lengths = values(PAPER_ALL(ex1_lengths));
const std::vector<double> ex1_q = radians(PAPER_ALL(ex1_q_deg));
const std::vector<double> A_k1 = values(PAPER_ALL(A_k1));
const std::vector<double> A_k2 = values(PAPER_ALL(A_k2));

// Example 2: spatial 3-DOF finger, l = (10/sqrt2, 10, 10/sqrt2), theta = (90,45,135) deg.
const std::vector<double> ex2_lengths = values(PAPER_ALL(ex2_lengths));
const std::vector<double> ex2_q = radians(PAPER_ALL(ex2_q_deg));
const std::vector<double> A_k = values(PAPER_ALL(A_k));
const std::vector<double> ex2_smax = values(PAPER_ALL(ex2_smax));
#undef PAPER_ALL
// Figure 6's printed vertices p1..p12.
using paper_data::printed;
using paper_data::printed_va;
using paper_data::printed_vmax;
// Exact values for A_k: v_a = 40/(3 sqrt 3), v_max = sqrt(800/3).
inline double exact_va() { return 40.0 / (3.0 * s3); }
inline double exact_vmax() { return std::sqrt(800.0 / 3.0); }
}  // namespace paper
