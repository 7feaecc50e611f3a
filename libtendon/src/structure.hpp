// Structure-matrix analysis shared with the polytope and design code.
#pragma once

#include "common.hpp"

namespace tendon {

struct TensionResult {
    bool exists = false;
    double margin = 0.0;  // min(t)/mean(t) of the returned vector
    Vec t;                // smallest entry 1
};

struct StructureAnalysis {
    int rank = 0;
    TensionResult tension;
    bool contiguous = false;
    bool pseudo_triangular = false;
    bool controllable = false;
    unsigned reasons = 0;
    std::string reason_text;
};

struct Coordination {
    std::vector<int> independent, dependent;
    Mat AI;          // rows of the independent tendons
    Mat B;           // (m-n) x n: s_dep = B s_ind
};

TensionResult positive_tension(const CMap &A, const tendon_settings &st);
StructureAnalysis analyze_structure(const CMap &A, const tendon_settings &st);
std::vector<int> best_conditioned_subset(const CMap &A, const tendon_settings &st);
Coordination coordination(const CMap &A, const int *independent, const tendon_settings &st);

}  // namespace tendon
