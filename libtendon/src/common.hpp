// Internal helpers shared by the concept files: Eigen views of caller arrays,
// the one exception type, input checks that build Ruckig-style messages, and
// the guard every exported function runs through so that no C++ exception
// ever crosses the C boundary.
#pragma once

#include "tendon/tendon.h"

#include "pow2.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace tendon {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using CMap = Eigen::Map<const RowMat>;
using MMap = Eigen::Map<RowMat>;

// The single internal exception: carries a tendon_status and its message.
struct Error : std::runtime_error {
    int code;
    Error(int c, const std::string &msg) : std::runtime_error(msg), code(c) {}
};

// printf-style message builder (messages are short; 256 bytes is the ABI cap).
std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

[[noreturn]] void fail(int code, const std::string &msg);

// Input checks, one place for every message.
void require_ptr(const void *p, const char *name);
void require_dims(int m, int n);  // m >= n + 1 >= 2 is NOT required here, only m,n >= 1
void require_finite(const double *x, int count, const char *name, int cols = 0);
void require_task_dim(int d, int n);

tendon_settings settings_or_default(const tendon_settings *s);

// Singular values, descending. Square 2x2..4x4 matrices (every Jacobian of a
// finger) take a fixed-size JacobiSVD: the same one-sided Jacobi algorithm
// without heap allocation (the allocating one costs a third of a velocity
// polytope).
Vec singular_values(const Eigen::Ref<const Mat> &M);

// ilogb of M's largest |entry| (0 for an empty or zero M): dividing by 2^e
// is exact and brings M to unit size, so products of its entries neither
// overflow nor underflow.
int pow2_exponent(const Eigen::Ref<const RowMat> &M);

// M times 2^-e for every entry (see Pow2).
Mat scaled_by_power_of_two(const Eigen::Ref<const Mat> &M, int e);

// Advances idx (k sorted indices in 0..n-1) to the next k-subset in
// lexicographic order; returns false after the last one.
bool next_combination(std::vector<int> &idx, int n);

// Number of k-subsets of n items, as a double (only compared with caps).
double binomial(int n, int k);

// Write message and code into err (may be NULL); returns code.
int report(tendon_error *err, int code, const char *msg);

// Runs body, converting every exception into a status + message.
template <class F>
int guard(tendon_error *err, F &&body) noexcept {
    try {
        body();
        return report(err, TENDON_OK, "");
    } catch (const Error &e) {
        return report(err, e.code, e.what());
    } catch (const std::bad_alloc &) {
        return report(err, TENDON_E_OUT_OF_MEMORY, "out of memory");
    } catch (const std::exception &e) {
        return report(err, TENDON_E_INTERNAL, e.what());
    } catch (...) {
        return report(err, TENDON_E_INTERNAL, "unknown internal error");
    }
}

}  // namespace tendon
