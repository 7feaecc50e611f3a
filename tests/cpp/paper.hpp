// The paper's two examples (DIGEST.md), typed in from the reference data.
#pragma once
#include <cmath>
#include <vector>

namespace paper {
const double kPi = 3.14159265358979323846;
inline double deg(double x) { return x * kPi / 180.0; }
const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);

// Example 1: planar 2R finger, l = (10, 10/sqrt2), theta = (30, 135) deg.
const std::vector<double> ex1_lengths = {10.0, 10.0 / s2};
const std::vector<double> ex1_q = {deg(30), deg(135)};
const std::vector<double> A_k1 = {4 / s3, 0, -2 / s3, 2, -2 / s3, -2};
const std::vector<double> A_k2 = {2.4, 0, -2.5, 2, -1.5, -2.5};

// Example 2: spatial 3-DOF finger, l = (10/sqrt2, 10, 10/sqrt2), theta = (90,45,135) deg.
const std::vector<double> ex2_lengths = {10 / s2, 10.0, 10 / s2};
const std::vector<double> ex2_q = {deg(90), deg(45), deg(135)};
const std::vector<double> A_k = {3 * s6 / 4, 0, 0,            //
                                 -s6 / 4, s3, 0,              //
                                 -s6 / 4, -s3 / 2, 1.5,       //
                                 -s6 / 4, -s3 / 2, -1.5};
const std::vector<double> ex2_smax = {2, 2, 2, 4};
// Figure 6's printed vertices p1..p12.
const double printed[12][3] = {
    {-7.6976, -10.8862, -9.4278}, {0, -8.1649, -14.1418}, {-7.6976, -2.7216, -14.1418},
    {7.6976, 2.7216, 14.1418},    {7.6976, 10.8862, 9.4278}, {0, 8.1646, 14.1418},
    {-7.6976, -10.8862, 0},       {7.6976, -5.4430, 9.4282}, {-7.6976, 5.4430, 9.4278},
    {7.6976, -5.4430, -9.4278},   {7.6976, 10.8862, 0},      {-7.6976, 5.4430, -9.4278}};
const double printed_va = 7.6976, printed_vmax = 16.329;
// Exact values for A_k: v_a = 40/(3 sqrt 3), v_max = sqrt(800/3).
inline double exact_va() { return 40.0 / (3.0 * s3); }
inline double exact_vmax() { return std::sqrt(800.0 / 3.0); }
}  // namespace paper
