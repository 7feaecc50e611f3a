// A triangulated convex hull of points in 3-D grown one point at a time
// (beneath-beyond): the support-query construction of S_v (support.cpp)
// adds each point it finds beyond a triangle and queries only the triangles
// that point makes.
#pragma once

#include <cstddef>
#include <vector>

namespace tendon {

// The points the hull is built on: count rows of 3 coordinates (row-major,
// growing as points are found), extent their largest |coordinate|.
struct HullPoints {
    const std::vector<double> &w;
    double extent;
    int points() const { return int(w.size()) / 3; }
    const double *point(int v) const { return &w[std::size_t(v) * 3]; }
};

// A triangulated hull of the points found in 3-D, grown one point at a time
// (beneath-beyond: the triangles a new point sees are replaced by a cone
// from their horizon to it), so that each new triangle is queried once
// instead of re-hulling all points per round. Any step it cannot take
// cleanly (a horizon that is not one cycle, a cone triangle without a normal
// or facing the inner point) marks it broken; support.cpp then certifies S_v
// by qhull rounds instead.
class TriangleHull {
public:
    struct Tri {
        int v[3], nb[3];  // vertices (outward counter-clockwise); nb[e] across v[e] v[e+1]
        double u[3], b;   // unit outward normal, offset
        bool alive, done;
    };
    std::vector<Tri> T;
    bool broken = false;

    // The hull of the points of S (r = 3), from the tetrahedron of four of
    // them spanning the most volume, the others added one by one.
    explicit TriangleHull(const HullPoints &S);
    // Adds point p, beyond triangle f; the triangles made go to made.
    void add(const HullPoints &S, int p, int f, std::vector<int> &made);

private:
    double inner_[3] = {0.0, 0.0, 0.0};  // a point strictly inside
    double eps_ = 0.0;                   // visibility threshold (distance)
    std::vector<int> mark_, at_;
    int epoch_ = 0;
    int make(const HullPoints &S, int a, int b, int c);
    int tetrahedron(const HullPoints &S, int *t);
};


}  // namespace tendon
