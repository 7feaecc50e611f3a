// Scaling by powers of two: exact in binary, so data brought to unit size
// keeps its bits, and products of its entries neither overflow nor
// underflow. Internal, inline for the maps' per-configuration kernels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tendon {

// std::ilogb(x), read from the bits for normal x (the maps' kernels call it
// per configuration; libm's is a call that does not inline).
inline int exponent_of(double x) {
    unsigned long long bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int field = int((bits >> 52) & 0x7ff);
    return field > 0 && field < 0x7ff ? field - 1023 : std::ilogb(x);
}

// v -> v 2^e, rounding exactly as std::ldexp(v, e): one multiplication when
// 2^e is a normal double, with the factor built from its bits (ldexp is a
// libm call per entry), ldexp otherwise.
struct Pow2 {
    int e;
    bool normal;
    double f;
    explicit Pow2(int e_) : e(e_), normal(e_ >= -1022 && e_ <= 1022), f(0.0) {
        if (normal) {
            const unsigned long long bits = static_cast<unsigned long long>(e_ + 1023) << 52;
            std::memcpy(&f, &bits, sizeof f);
        }
    }
    double operator()(double v) const { return normal ? v * f : std::ldexp(v, e); }
};

// The exponent ej of J's largest |entry| (0 for J = 0, as pow2_exponent),
// and Js = J / 2^ej (count entries, exact: largest entry in [1, 2)).
inline int scale_to_unit(const double *J, int count, double *Js) {
    double big = 0.0;
    for (int e = 0; e < count; ++e) big = std::max(big, std::abs(J[e]));
    const int ej = big > 0.0 ? exponent_of(big) : 0;
    const Pow2 down(-ej);
    for (int e = 0; e < count; ++e) Js[e] = down(J[e]);
    return ej;
}

}  // namespace tendon
