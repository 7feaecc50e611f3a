// The force side's fixed-capacity Eigen matrices: n <= kMaxJoints, so the
// small dense solves of Z's cofactors, the slice's bases and J^-T allocate
// nothing (no heap).
#pragma once

#include "common.hpp"

namespace tendon {

// The most joints the force polytope and f_a support.
constexpr int kMaxJoints = 16;
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxJoints,
                            kMaxJoints>;
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

}  // namespace tendon
