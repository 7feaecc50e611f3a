// Kinematics shared with the batch maps of the design code.
#pragma once

#include "common.hpp"

namespace tendon {

void check_kinematics(const tendon_kinematics *kin);
int task_dim(const tendon_kinematics &kin);
// Writes p (d), J (d x n, row-major) and/or the joint axes' origins
// (n x d, row-major); any may be NULL. No checks.
void evaluate_kinematics(const tendon_kinematics &kin, const double *q, double *p, double *J,
                         double *joints = nullptr);

}  // namespace tendon
