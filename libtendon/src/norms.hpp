// Euclidean norms that neither overflow nor underflow: each entry is divided
// by the largest |entry| before it is squared (entries of 1e200 square to
// inf, denormals to 0, and a plain norm would be inf or 0). x(c) returns
// entry c of the n entries. Internal, inline.
#pragma once

#include <algorithm>
#include <cmath>

namespace tendon {

// The largest |x(c)|, c < n (0 for n = 0).
template <class X>
inline double max_abs(int n, const X &x) {
    double big = 0.0;
    for (int c = 0; c < n; ++c) big = std::max(big, std::abs(x(c)));
    return big;
}

// sqrt(sum_c (x(c) / big)^2): in [1, sqrt(n)] for big = max_abs(n, x) > 0.
template <class X>
inline double norm_over(int n, double big, const X &x) {
    double sum = 0.0;
    for (int c = 0; c < n; ++c) sum += (x(c) / big) * (x(c) / big);
    return std::sqrt(sum);
}

// The Euclidean norm big * norm_over(n, big, x); 0 for a zero vector.
template <class X>
inline double scaled_norm(int n, const X &x) {
    const double big = max_abs(n, x);
    if (!(big > 0.0)) return 0.0;
    return big * norm_over(n, big, x);
}

}  // namespace tendon
