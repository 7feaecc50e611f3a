// Kinematics shared with the batch maps of the design code.
#pragma once

#include "common.hpp"

namespace tendon {

void check_kinematics(const tendon_kinematics *kin);
int task_dim(const tendon_kinematics &kin);
// Writes p (d) and/or J (d x n, row-major); either may be NULL. No checks.
void evaluate_kinematics(const tendon_kinematics &kin, const double *q, double *p, double *J);

}  // namespace tendon
