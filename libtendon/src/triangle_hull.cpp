#include "triangle_hull.hpp"

#include <algorithm>
#include <cmath>

namespace tendon {

namespace {

double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void sub3(const double *a, const double *b, double *out) {
    for (int k = 0; k < 3; ++k) out[k] = a[k] - b[k];
}
void cross3(const double *a, const double *b, double *out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

// Triangle (a, b, c) with its outward normal and offset; broken when it has
// no normal or the inner point is not strictly inside it.
int TriangleHull::make(const HullPoints &S, int a, int b, int c) {
    Tri t{{a, b, c}, {-1, -1, -1}, {0.0, 0.0, 0.0}, 0.0, true, false};
    double e1[3], e2[3];
    sub3(S.point(b), S.point(a), e1);
    sub3(S.point(c), S.point(a), e2);
    cross3(e1, e2, t.u);
    const double len = std::sqrt(dot3(t.u, t.u));
    if (!(len > 0.0) || !std::isfinite(len)) broken = true;
    for (double &x : t.u) x /= len;
    t.b = std::max({dot3(t.u, S.point(a)), dot3(t.u, S.point(b)), dot3(t.u, S.point(c))});
    if (!(dot3(t.u, inner_) < t.b - eps_)) broken = true;
    T.push_back(t);
    return int(T.size()) - 1;
}

// The four points of S spanning the most volume, greedily: the farthest
// from the origin, the farthest from it, from their line, from their plane.
// Returns false when they span no volume (S is then left to qhull).
int TriangleHull::tetrahedron(const HullPoints &S, int *t) {
    auto farthest = [&](auto dist) {
        int best = 0;
        double bd = -1.0;
        for (int v = 0; v < S.points(); ++v) {
            const double dv = dist(S.point(v));
            if (dv > bd) bd = dv, best = v;
        }
        return best;
    };
    double e1[3], e2[3], nrm[3];
    t[0] = farthest([&](const double *p) { return dot3(p, p); });
    t[1] = farthest([&](const double *p) { sub3(p, S.point(t[0]), e1); return dot3(e1, e1); });
    sub3(S.point(t[1]), S.point(t[0]), e1);
    t[2] = farthest([&](const double *p) {
        double d[3], x[3];
        sub3(p, S.point(t[0]), d);
        cross3(e1, d, x);
        return dot3(x, x);
    });
    sub3(S.point(t[2]), S.point(t[0]), e2);
    cross3(e1, e2, nrm);
    t[3] = farthest([&](const double *p) {
        double d[3];
        sub3(p, S.point(t[0]), d);
        return std::abs(dot3(nrm, d));
    });
    double d[3];
    sub3(S.point(t[3]), S.point(t[0]), d);
    const double vol = std::abs(dot3(nrm, d)), e = S.extent;
    return vol > 1e-9 * e * e * e;
}

TriangleHull::TriangleHull(const HullPoints &S) {
    eps_ = 1e-13 * S.extent;
    int t[4];
    if (!tetrahedron(S, t)) {
        broken = true;
        return;
    }
    for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c) inner_[c] += 0.25 * S.point(t[k])[c];
    // Faces (a, b, c) with the fourth point behind them.
    double e1[3], e2[3], nrm[3], d[3];
    sub3(S.point(t[1]), S.point(t[0]), e1);
    sub3(S.point(t[2]), S.point(t[0]), e2);
    cross3(e1, e2, nrm);
    sub3(S.point(t[3]), S.point(t[0]), d);
    if (dot3(nrm, d) > 0.0) std::swap(t[1], t[2]);
    const int f[4][3] = {{t[0], t[1], t[2]}, {t[0], t[3], t[1]}, {t[1], t[3], t[2]}, {t[0], t[2], t[3]}};
    for (auto &face : f) make(S, face[0], face[1], face[2]);
    // Neighbours: the triangle holding the reversed edge.
    for (int a = 0; a < 4; ++a)
        for (int e = 0; e < 3; ++e)
            for (int b = 0; b < 4; ++b)
                for (int g = 0; g < 3; ++g)
                    if (T[b].v[g] == T[a].v[(e + 1) % 3] && T[b].v[(g + 1) % 3] == T[a].v[e]) T[a].nb[e] = b;
    std::vector<int> made;
    for (int v = 0; v < S.points() && !broken; ++v) {
        if (v == t[0] || v == t[1] || v == t[2] || v == t[3]) continue;
        for (int g = 0; g < int(T.size()); ++g)
            if (T[g].alive && dot3(T[g].u, S.point(v)) - T[g].b > eps_) {
                add(S, v, g, made);
                break;
            }
    }
}

void TriangleHull::add(const HullPoints &S, int p, int f, std::vector<int> &made) {
    const double *x = S.point(p);
    if (++epoch_ == 0 || mark_.size() < T.size()) mark_.assign(T.size() + 1024, 0), epoch_ = 1;
    // The triangles p sees, connected to f.
    std::vector<int> seen{f}, horizon;  // horizon: triangle, edge pairs
    mark_[f] = epoch_;
    for (size_t s = 0; s < seen.size(); ++s) {
        const Tri &t = T[seen[s]];
        for (int e = 0; e < 3; ++e) {
            const int g = t.nb[e];
            if (mark_[g] == epoch_) continue;
            if (dot3(T[g].u, x) - T[g].b > eps_) {
                mark_[g] = epoch_;
                seen.push_back(g);
            } else {
                horizon.push_back(seen[s]);
                horizon.push_back(e);
            }
        }
    }
    // One cycle of horizon edges: each start vertex once, followed around.
    const int H = int(horizon.size()) / 2;
    if (at_.size() < size_t(S.points())) at_.assign(size_t(S.points()) + 1024, -1);
    std::vector<int> order;
    for (int h = 0; h < H && !broken; ++h) {
        const int a = T[horizon[2 * h]].v[horizon[2 * h + 1]];
        if (at_[a] >= 0) broken = true;
        at_[a] = h;
    }
    // From edge 0 back to it in exactly H steps, so every edge once; a cone
    // needs three.
    if (H < 3) broken = true;
    for (int h = 0, step = 1; !broken && step <= H; ++step) {
        order.push_back(h);
        const Tri &t = T[horizon[2 * h]];
        h = at_[t.v[(horizon[2 * h + 1] + 1) % 3]];
        if (h < 0 || (h == 0) != (step == H)) broken = true;
    }
    for (int h = 0; h < H; ++h) at_[T[horizon[2 * h]].v[horizon[2 * h + 1]]] = -1;
    if (broken) return;
    for (int s : seen) T[s].alive = false;
    const int first = int(T.size());
    for (int k = 0; k < H; ++k) {
        const int t = horizon[2 * order[k]], e = horizon[2 * order[k] + 1];
        const int a = T[t].v[e], b = T[t].v[(e + 1) % 3], g = T[t].nb[e];
        const int id = make(S, a, b, p);
        T[id].nb[0] = g;
        for (int ge = 0; ge < 3; ++ge)
            if (T[g].nb[ge] == t) T[g].nb[ge] = id;
        T[id].nb[1] = first + (k + 1) % H;
        T[id].nb[2] = first + (k + H - 1) % H;
        made.push_back(id);
    }
}

}  // namespace tendon
