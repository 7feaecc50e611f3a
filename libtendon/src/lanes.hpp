// Arithmetic on a lane type: double, or two doubles side by side (Pair, an
// SSE2 register) so that one instruction stream evaluates two independent
// problems. Every operation is the IEEE operation per lane (+ - * / and sqrt
// are correctly rounded; min and max select exactly as std::min and std::max,
// NaN and signed zeros included), so a kernel written once over the lane type
// gives on each lane of Pair the very bits it gives on double.
// Internal: not installed.
#pragma once

#include <algorithm>
#include <cmath>

// TENDON_SCALAR_LANES (a CMake option) builds without Pair, as for a target
// without SSE2, so that the tests can run that configuration too.
#if defined(__SSE2__) && !defined(TENDON_SCALAR_LANES)
#include <emmintrin.h>
#define TENDON_HAVE_PAIR 1
#else
#define TENDON_HAVE_PAIR 0
#endif

namespace tendon {

inline double lane_sqrt(double x) { return std::sqrt(x); }
inline double lane_min(double a, double b) { return std::min(a, b); }
inline double lane_max(double a, double b) { return std::max(a, b); }
inline double lane_abs(double x) { return std::abs(x); }
// x on every lane of V.
template <class V>
inline V splat(double x);
template <>
inline double splat<double>(double x) { return x; }
// A condition holds on every lane (a comparison of doubles is one lane).
inline bool all_lanes(bool c) { return c; }

#if TENDON_HAVE_PAIR
using Pair = __m128d;

inline Pair pair_of(double lane0, double lane1) { return _mm_set_pd(lane1, lane0); }
template <>
inline Pair splat<Pair>(double x) { return _mm_set1_pd(x); }
inline Pair lane_sqrt(Pair x) { return _mm_sqrt_pd(x); }
// minpd(x, y) is x < y ? x : y, so minpd(b, a) is std::min(a, b) = b < a ? b : a
// (and maxpd(b, a) is std::max(a, b) = a < b ? b : a), ties and NaN alike.
inline Pair lane_min(Pair a, Pair b) { return _mm_min_pd(b, a); }
inline Pair lane_min(double a, Pair b) { return _mm_min_pd(b, _mm_set1_pd(a)); }
inline Pair lane_max(Pair a, Pair b) { return _mm_max_pd(b, a); }
inline Pair lane_max(double a, Pair b) { return _mm_max_pd(b, _mm_set1_pd(a)); }
inline Pair lane_abs(Pair x) { return _mm_andnot_pd(_mm_set1_pd(-0.0), x); }
using PairMask = decltype(Pair() < Pair());  // all bits set on the lanes where it holds
inline bool all_lanes(PairMask c) { return _mm_movemask_pd(reinterpret_cast<Pair>(c)) == 3; }
#endif

}  // namespace tendon
