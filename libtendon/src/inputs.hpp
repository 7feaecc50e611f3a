// The checked inputs of the polytope, force and S_s entry points: the shape,
// pointer and finiteness checks of A and J, the speed and tension limits, the
// settings and rank(A) = n, in one order for every entry point.
#pragma once

#include "common.hpp"
#include "rank.hpp"

namespace tendon {

// Shape and finiteness checks of an (A, J) pair.
void check_A_J(int m, int n, const double *A, int d, const double *J);
// The same for A alone (m x n, m, n >= 1).
void check_A(int m, int n, const double *A);
// Speed limits: checks them and returns (lo, hi) with lo = -hi when s_min is NULL.
void read_limits(int m, const double *s_min, const double *s_max, Vec &lo, Vec &hi);
// Tension limits of the C API: t_min NULL = 0; 0 <= t_min < t_max, finite
// (TENDON_E_LIMITS naming the index otherwise).
void read_tension_limits(int m, const double *t_min, const double *t_max, Vec &lo, Vec &hi);

// The inputs of an entry point once checked: A (m x n, rank n), J (d x n;
// 0 x n for S_s), the limits (speeds or tensions) and the settings.
struct CheckedInputs {
    CMap A, J;
    Vec lo, hi;
    tendon_settings st;
};

enum class Limits { speed, tension };

// d of an entry point without a Jacobian (S_s).
constexpr int kNoJacobian = -1;

// The checks of every polytope, force and S_s entry point, in this order: A
// and J (none when d = kNoJacobian), outputs() (the entry point's own output
// pointers, once the inputs are known to be well-formed), the settings, the
// limits lower/upper (speed: s_min NULL = -s_max; tension: t_min NULL = 0),
// rank(A) = n; then body(inputs).
template <class Outputs, class Body>
void checked_inputs(int m, int n, const double *A, int d, const double *J, Limits kind,
                    const double *lower, const double *upper, const tendon_settings *settings,
                    Outputs &&outputs, Body &&body) {
    if (d == kNoJacobian)
        check_A(m, n, A);
    else
        check_A_J(m, n, A, d, J);
    outputs();
    const tendon_settings st = settings_or_default(settings);
    Vec lo, hi;
    if (kind == Limits::speed)
        read_limits(m, lower, upper, lo, hi);
    else
        read_tension_limits(m, lower, upper, lo, hi);
    const CMap Am(A, m, n);
    require_rank(Am, st.rank_tol);
    const bool has_J = d != kNoJacobian;
    body(CheckedInputs{Am, CMap(has_J ? J : A, has_J ? d : 0, n), std::move(lo), std::move(hi), st});
}

}  // namespace tendon
