// Near-duplicate search by bucketing on a fixed generic projection
// p(x) = w . x: two items within tol of each other (max norm) project within
// ||w||_1 tol, so with cells twice that wide they fall into the same or
// adjacent cells, and a query reads three buckets. Finding the repeated items
// among k then costs O(k) instead of the pairwise scan's O(k^2), and the
// answers (and so every caller's output order) are the scan's.
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace tendon {

class ProjectionBuckets {
  public:
    ProjectionBuckets(int dim, double tol) : w_(dim) {
        double w1 = 0.0;
        for (int c = 0; c < dim; ++c) w1 += (w_[c] = 1.0 / std::sqrt(2.0 + c));  // generic, fixed
        cell_ = std::max(2.0 * w1 * tol, 4.0 * DBL_EPSILON * w1);
    }
    bool empty() const { return buckets_.empty(); }
    void insert(const double *x, int id) { buckets_[key(x)].push_back(id); }
    // Whether near(id) holds for an item in x's cell or an adjacent one.
    template <class Near>
    bool any(const double *x, Near &&near) const {
        const long long k = key(x);
        for (long long b = k - 1; b <= k + 1; ++b) {
            const auto it = buckets_.find(b);
            if (it == buckets_.end()) continue;
            for (int id : it->second)
                if (near(id)) return true;
        }
        return false;
    }

  private:
    long long key(const double *x) const {
        double p = 0.0;
        for (size_t c = 0; c < w_.size(); ++c) p += w_[c] * x[c];
        return (long long)std::floor(p / cell_);
    }
    std::vector<double> w_;
    double cell_ = 0.0;
    std::unordered_map<long long, std::vector<int>> buckets_;
};

}  // namespace tendon
